//! The balls of a bearing: where each one is, which ones sit over a defect,
//! and the restoring force they transmit (Eqs. 1-3).
//!
//! Ball j sits at θ_j = θ_c + 2π j / N_b (j from 0). One sine/cosine pair of
//! the cage angle per evaluation gives every ball's direction through a
//! table of the offsets' sines and cosines; the loop over the balls has no
//! branch, so the compiler can vectorize it.

use std::f64::consts::TAU;

use super::contact::{defect_clearance_wrapped, hertz_force};
use super::parameters::{BearingGeometry, Defect, MAX_BALLS};

/// The fixed angular pattern of the balls in the cage.
#[derive(Debug, Clone)]
pub struct BallSet {
    count: usize,
    spacing_rad: f64,
    offset_cos: [f64; MAX_BALLS],
    offset_sin: [f64; MAX_BALLS],
    /// 1 for a ball, 0 for the padding up to the next multiple of four.
    weight: [f64; MAX_BALLS],
}

impl BallSet {
    /// `count` balls evenly spaced (validated to be 3..=MAX_BALLS).
    pub fn new(count: usize) -> Self {
        let spacing_rad = TAU / count as f64;
        let mut offset_cos = [0.0; MAX_BALLS];
        let mut offset_sin = [0.0; MAX_BALLS];
        let mut weight = [0.0; MAX_BALLS];
        for j in 0..count {
            let (s, c) = (j as f64 * spacing_rad).sin_cos();
            offset_cos[j] = c;
            offset_sin[j] = s;
            weight[j] = 1.0;
        }
        BallSet {
            count,
            spacing_rad,
            offset_cos,
            offset_sin,
            weight,
        }
    }

    /// N_b.
    pub fn count(&self) -> usize {
        self.count
    }

    /// 2π / N_b.
    pub fn spacing_rad(&self) -> f64 {
        self.spacing_rad
    }

    /// (cos θ_j, sin θ_j) from (cos θ_c, sin θ_c).
    #[inline]
    pub fn direction(&self, cage: (f64, f64), j: usize) -> (f64, f64) {
        let (c, s) = cage;
        (
            c * self.offset_cos[j] - s * self.offset_sin[j],
            s * self.offset_cos[j] + c * self.offset_sin[j],
        )
    }

    /// Eq. 3 without defects for both bearings at once:
    /// Σ_j K_c max(δ_j, 0)^{3/2} (cos θ_j, sin θ_j), with δ_j of Eq. 1 for
    /// each bearing's rotor displacement `relative` to its pedestal and its
    /// cage direction `cages` (the same for both without slip). The balls
    /// go four at a time through independent lanes (padding balls weigh 0),
    /// so the sums vectorize without reordering any addition at run time.
    #[inline]
    pub fn restoring_forces(
        &self,
        geometry: &BearingGeometry,
        cages: [(f64, f64); 2],
        relative: [[f64; 2]; 2],
    ) -> [[f64; 2]; 2] {
        // Without slip both cages are one: each ball's direction is
        // rotated once for both bearings (the same numbers either way).
        if cages[0] == cages[1] {
            self.restoring_forces_with::<true>(geometry, cages, relative)
        } else {
            self.restoring_forces_with::<false>(geometry, cages, relative)
        }
    }

    #[inline(always)]
    // `lane` indexes the accumulators and, offset by `base`, four tables.
    #[allow(clippy::needless_range_loop)]
    fn restoring_forces_with<const ONE_CAGE: bool>(
        &self,
        geometry: &BearingGeometry,
        cages: [(f64, f64); 2],
        relative: [[f64; 2]; 2],
    ) -> [[f64; 2]; 2] {
        const LANES: usize = 4;
        let mut sums = [[[0.0; LANES]; 2]; 2];
        let padded = self.count.div_ceil(LANES) * LANES;
        let rotate = |(c1, s1): (f64, f64), j: usize| {
            (
                c1 * self.offset_cos[j] - s1 * self.offset_sin[j],
                s1 * self.offset_cos[j] + c1 * self.offset_sin[j],
            )
        };
        for base in (0..padded).step_by(LANES) {
            for lane in 0..LANES {
                let j = base + lane;
                let shared = rotate(cages[0], j);
                for (bearing, r) in relative.iter().enumerate() {
                    let (c, s) = if ONE_CAGE {
                        shared
                    } else {
                        rotate(cages[bearing], j)
                    };
                    let deformation = (r[0] * c + r[1] * s - geometry.clearance_m).max(0.0);
                    let q = self.weight[j]
                        * geometry.contact_stiffness
                        * deformation
                        * deformation.sqrt();
                    sums[bearing][0][lane] += q * c;
                    sums[bearing][1][lane] += q * s;
                }
            }
        }
        sums.map(|axes| axes.map(|lanes| (lanes[0] + lanes[1]) + (lanes[2] + lanes[3])))
    }

    /// The balls over a defect, given ball 0's angle past the defect's
    /// leading edge, `angle_past_edge` in [0, 2π).
    #[inline]
    pub fn window(&self, defect: &Defect, angle_past_edge: f64) -> DefectWindow {
        // Ball positions past the edge are r + i·spacing (mod 2π) with
        // r = angle mod spacing; the ball at r is ball (N − q) mod N.
        let q = super::angle::floor(angle_past_edge / self.spacing_rad);
        let r = (angle_past_edge - q * self.spacing_rad).clamp(0.0, self.spacing_rad);
        let q = (q as usize).min(self.count - 1);
        let inside = if r < defect.width_rad {
            (((defect.width_rad - r) / self.spacing_rad).ceil() as usize).min(self.count)
        } else {
            0
        };
        DefectWindow {
            first_ball: below(self.count - q, self.count),
            count: inside,
            first_angle: r,
            spacing_rad: self.spacing_rad,
            ball_count: self.count,
            defect: *defect,
        }
    }
}

/// i mod n. Ball indices wrap at most once, where a subtraction does: an
/// integer division costs tens of cycles on the right-hand side's path.
/// (The empty window has n = 1, so larger i reach the division.)
#[inline]
fn below(i: usize, n: usize) -> usize {
    if i < n {
        i
    } else if i < 2 * n {
        i - n
    } else {
        i % n
    }
}

/// The run of consecutive balls that sit over one defect at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefectWindow {
    first_ball: usize,
    count: usize,
    first_angle: f64,
    spacing_rad: f64,
    ball_count: usize,
    defect: Defect,
}

impl DefectWindow {
    /// A window with no ball in it.
    pub const EMPTY: DefectWindow = DefectWindow {
        first_ball: 0,
        count: 0,
        first_angle: 0.0,
        spacing_rad: 1.0,
        ball_count: 1,
        defect: Defect {
            depth_m: 0.0,
            width_rad: 1.0,
            angle_rad: 0.0,
        },
    };

    /// The balls over the defect.
    pub fn balls(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.count).map(|i| below(self.first_ball + i, self.ball_count))
    }

    /// The balls over the defect with their angles past its leading edge.
    pub fn balls_with_angles(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        (0..self.count).map(|i| {
            (
                below(self.first_ball + i, self.ball_count),
                self.first_angle + i as f64 * self.spacing_rad,
            )
        })
    }

    /// Whether ball j is over the defect.
    #[inline]
    pub fn contains(&self, j: usize) -> bool {
        below(j + self.ball_count - self.first_ball, self.ball_count) < self.count
    }

    /// The extra clearance the half-sine defect gives ball j (Eq. 2):
    /// h sin(π u / φ_d) for u, its angle past the leading edge, in [0, φ_d).
    #[inline]
    pub fn clearance(&self, j: usize) -> f64 {
        let i = below(j + self.ball_count - self.first_ball, self.ball_count);
        if i >= self.count {
            return 0.0;
        }
        defect_clearance_wrapped(&self.defect, self.first_angle + i as f64 * self.spacing_rad)
    }
}

/// Eq. 3 with the defects of Eq. 2 for one bearing: its healthy restoring
/// force `healthy` corrected for the few balls that sit over one of the
/// bearing's (at most two) race defects, and for ball 0's own defect,
/// whose extra clearance at this instant is `ball_dip`
/// ([`super::ball_defect`]).
#[inline]
pub fn with_defects(
    healthy: [f64; 2],
    balls: &BallSet,
    geometry: &BearingGeometry,
    cage: (f64, f64),
    relative: [f64; 2],
    windows: &[DefectWindow; 2],
    ball_dip: f64,
) -> [f64; 2] {
    let mut force = healthy;
    let mut correct = |j: usize, extra: f64| {
        if extra != 0.0 {
            let (c, s) = balls.direction(cage, j);
            let nominal = relative[0] * c + relative[1] * s - geometry.clearance_m;
            let change = hertz_force(geometry.contact_stiffness, nominal - extra)
                - hertz_force(geometry.contact_stiffness, nominal);
            force[0] += change * c;
            force[1] += change * s;
        }
    };
    let own = |j: usize| if j == 0 { ball_dip } else { 0.0 };
    for j in windows[0].balls() {
        correct(
            j,
            windows[0].clearance(j) + windows[1].clearance(j) + own(j),
        );
    }
    for j in windows[1].balls() {
        if !windows[0].contains(j) {
            correct(j, windows[1].clearance(j) + own(j));
        }
    }
    if ball_dip != 0.0 && !windows[0].contains(0) && !windows[1].contains(0) {
        correct(0, ball_dip);
    }
    force
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::contact::defect_clearance;

    fn geometry() -> BearingGeometry {
        BearingGeometry {
            pitch_diameter_m: 0.0449,
            ball_diameter_m: 0.0072,
            ball_count: 8,
            contact_stiffness: 8e9,
            clearance_m: 1e-5,
        }
    }

    /// The same force summed ball by ball with every ball's defect
    /// clearance computed from its own angle.
    fn reference_force(cage: f64, relative: [f64; 2], defects: &[(Defect, f64)]) -> [f64; 2] {
        let g = geometry();
        let mut f = [0.0; 2];
        for j in 0..g.ball_count {
            let theta = cage + TAU * j as f64 / g.ball_count as f64;
            let extra: f64 = defects
                .iter()
                .map(|(d, edge)| defect_clearance(d, theta - edge))
                .sum();
            let delta =
                relative[0] * theta.cos() + relative[1] * theta.sin() - g.clearance_m - extra;
            let q = hertz_force(g.contact_stiffness, delta);
            f[0] += q * theta.cos();
            f[1] += q * theta.sin();
        }
        f
    }

    #[test]
    fn windowed_defects_match_ball_by_ball_sum() {
        let g = geometry();
        let balls = BallSet::new(8);
        let narrow = Defect {
            depth_m: 3e-6,
            width_rad: 0.3,
            angle_rad: 0.0,
        };
        let wide = Defect {
            depth_m: 2e-6,
            width_rad: 1.9,
            angle_rad: 0.0,
        };
        for k in 0..400 {
            let cage = -3.0 + k as f64 * 0.0371;
            let relative = [1.2e-5 * (k as f64).cos(), -1.4e-5];
            for (d0, e0, d1, e1) in [
                (narrow, 4.5, wide, 4.0),
                (wide, 1.0, narrow, 4.6),
                (narrow, 0.2, narrow, 0.25),
            ] {
                let window = |d: &Defect, edge: f64| balls.window(d, (cage - edge).rem_euclid(TAU));
                let windows = [window(&d0, e0), window(&d1, e1)];
                let cs = (cage.cos(), cage.sin());
                let healthy = balls.restoring_forces(&g, [cs; 2], [relative, [0.0; 2]])[0];
                let f = with_defects(healthy, &balls, &g, cs, relative, &windows, 0.0);
                let r = reference_force(cage, relative, &[(d0, e0), (d1, e1)]);
                for a in 0..2 {
                    assert!(
                        (f[a] - r[a]).abs() < 1e-9 * (1.0 + r[a].abs()),
                        "cage {cage}: {f:?} vs {r:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn window_finds_the_ball_over_a_narrow_defect() {
        let balls = BallSet::new(8);
        let d = Defect {
            depth_m: 1e-3,
            width_rad: 1e-3,
            angle_rad: 0.0,
        };
        // Ball 3 is 0.4e-3 rad past the edge when ball 0 is 0.4e-3 + 5·(2π/8) past it.
        let w = balls.window(&d, 0.4e-3 + 5.0 * TAU / 8.0);
        assert_eq!(w.balls().collect::<Vec<_>>(), vec![3]);
        assert!((w.clearance(3) - 1e-3 * (std::f64::consts::PI * 0.4).sin()).abs() < 1e-12);
        assert_eq!(w.clearance(2), 0.0);
        assert_eq!(balls.window(&d, 0.5).balls().count(), 0);
    }
}
