//! A localized defect on a rolling element (not in the paper, whose defects
//! sit on the races; `docs/design/MODEL.md#ball-defect`).
//!
//! The defect sits on ball 0, the ball at the cage angle θ_c. Its place on
//! the ball is the spin phase ψ, the ball's rotation about its own axis
//! relative to the cage: ψ = ψ₀ + ∫ω_b dt. Rolling without sliding on the
//! fixed outer race ties the spin to the cage, ω_b = k_ψ ω_c with
//! k_ψ = (1 + (d_b/D_b) cos α) / (d_b/D_b), so ψ = ψ₀ + k_ψ θ_c exactly,
//! whatever the speed history, with the cage lag and the random slip of
//! the cage carried along: no state is added. The defect faces the outer
//! race at ψ ≡ 0 and the inner race at ψ ≡ π (mod 2π); at each it adds the
//! half-sine clearance of a race defect (Eq. 2), h sin(π u/φ) for u ∈ [0, φ)
//! past the face, to ball 0's contact deformation (Eq. 1). The two windows
//! form one lattice of spacing π in ψ, so the edge search of
//! [`super::defect_edges`] applies with π in place of the ball spacing.

use std::f64::consts::PI;

use super::angle::floor;
use super::defect_edges::{contact_switch_angles, first_crossing_time, RelativeMotion};
use super::parameters::Defect;

/// ψ between the two faces (outer race at 0, inner race at π).
pub const FACE_SPACING: f64 = PI;

/// dψ/dθ_c = ω_b / ω_c for balls of diameter `ball_diameter` on pitch
/// diameter `pitch_diameter` at contact angle `contact_angle_rad`:
/// ω_b = (D_b/(2 d_b))(1 − (d_b/D_b)² cos²α) ω_s and
/// ω_c = (1 − (d_b/D_b) cos α) ω_s / 2.
pub fn spin_per_cage_angle(ball_diameter: f64, pitch_diameter: f64, contact_angle_rad: f64) -> f64 {
    let ratio = ball_diameter / pitch_diameter * contact_angle_rad.cos();
    (1.0 + ratio) * pitch_diameter / ball_diameter
}

/// Which race the defect on the ball faces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Face {
    Outer,
    Inner,
}

/// The face the defect is over at spin phase `psi` (unwrapped), with the
/// phase past that face's leading edge, if the defect is over one.
#[inline]
pub fn face_at(defect: &Defect, psi: f64) -> Option<(Face, f64)> {
    let turns = floor(psi / FACE_SPACING);
    let u = (psi - turns * FACE_SPACING).clamp(0.0, FACE_SPACING);
    if u >= defect.width_rad {
        return None;
    }
    let face = if (turns as i64).rem_euclid(2) == 0 {
        Face::Outer
    } else {
        Face::Inner
    };
    Some((face, u))
}

/// The extra clearance of ball 0 at spin phase `psi` (Eq. 2 on the ball)
/// and its derivative by ψ; both 0 between the faces.
#[inline]
pub fn dip(defect: &Defect, psi: f64) -> (f64, f64) {
    match face_at(defect, psi) {
        Some((_, u)) => {
            let k = PI / defect.width_rad;
            let (s, c) = (k * u).sin_cos();
            (defect.depth_m * s, defect.depth_m * k * c)
        }
        None => (0.0, 0.0),
    }
}

/// The first τ in (0, `horizon`] at which ball 0, loaded with the
/// deformation `nominal` without the ball's dip, loses or regains contact
/// over a face, for the spin phase moving as `motion` (its `angle` is ψ
/// unwrapped). Switches within `eps` of an edge are the edges' own events.
pub fn next_contact_switch(
    defect: &Defect,
    motion: &RelativeMotion,
    nominal: f64,
    eps: f64,
    horizon: f64,
) -> Option<f64> {
    let (lost, regained) = contact_switch_angles(nominal, defect.depth_m, defect.width_rad)?;
    if lost <= eps {
        return None;
    }
    let forward = motion.rate > 0.0 || (motion.rate == 0.0 && motion.acceleration > 0.0);
    let turns = floor(motion.angle / FACE_SPACING);
    let mut u = (motion.angle - turns * FACE_SPACING).clamp(0.0, FACE_SPACING);
    // A step that ended on the leading edge may leave the phase a rounding
    // error short of it: count it as on the edge (as for the races).
    if forward && FACE_SPACING - u < eps {
        u -= FACE_SPACING;
    }
    if !(u > -eps && u < defect.width_rad + eps) {
        return None;
    }
    let passed = (1e-6 * lost).max(eps);
    let target = if forward {
        [lost, regained].into_iter().find(|&x| x - u > passed)
    } else {
        [regained, lost].into_iter().find(|&x| u - x > passed)
    }?;
    first_crossing_time(motion.rate, motion.acceleration, target - u).filter(|&tau| tau <= horizon)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn defect() -> Defect {
        Defect {
            depth_m: 1e-4,
            width_rad: 0.2,
            angle_rad: 0.0,
        }
    }

    #[test]
    fn spin_ratio_is_bsf_over_ftf() {
        // d/D = 0.2, α = 0: BSF/f_s = 2.5 (1 − 0.04) = 2.4, FTF/f_s = 0.4.
        let k = spin_per_cage_angle(0.2, 1.0, 0.0);
        assert!((k - 2.4 / 0.4).abs() < 1e-12, "{k}");
    }

    #[test]
    fn faces_alternate_every_half_turn() {
        let d = defect();
        assert_eq!(face_at(&d, 0.1).map(|f| f.0), Some(Face::Outer));
        assert_eq!(face_at(&d, PI + 0.1).map(|f| f.0), Some(Face::Inner));
        assert_eq!(face_at(&d, 2.0 * PI + 0.1).map(|f| f.0), Some(Face::Outer));
        assert_eq!(face_at(&d, -PI + 0.1).map(|f| f.0), Some(Face::Inner));
        assert_eq!(face_at(&d, 0.3), None);
        let (h, slope) = dip(&d, PI + 0.1);
        assert!((h - 1e-4).abs() < 1e-16 && slope.abs() < 1e-15);
        assert_eq!(dip(&d, 1.0), (0.0, 0.0));
    }

    #[test]
    fn contact_switch_follows_the_dip() {
        let d = defect();
        let motion = RelativeMotion {
            angle: 4.0 * PI + 0.01,
            rate: 2.0,
            acceleration: 0.0,
        };
        let nominal = 1e-6;
        let tau = next_contact_switch(&d, &motion, nominal, 1e-12, 1.0).unwrap();
        let u = 0.01 + 2.0 * tau;
        assert!((1e-4 * (PI * u / 0.2).sin() - nominal).abs() < 1e-15, "{u}");
        assert!(u > 0.1, "the regain, past the middle");
        assert_eq!(next_contact_switch(&d, &motion, -1e-6, 1e-12, 1.0), None);
    }
}
