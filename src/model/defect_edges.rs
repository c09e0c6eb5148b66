//! When the next ball reaches a defect edge: the times the integrator must
//! end a step on, so that no ball is carried across a defect inside a step.
//!
//! Ball j is past a defect's leading edge by u_j = u_0 + 2π j / N_b (mod 2π).
//! A ball enters or leaves the defect exactly when u_0 mod (2π / N_b) equals
//! 0 or φ_d mod (2π / N_b), so the edges of all balls form two lattices of
//! spacing 2π / N_b in u_0 and the next one is found without a loop over
//! the balls. Under a speed ramp u_0 is a quadratic in time.

/// Which way a ball crosses an edge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeCrossing {
    /// A ball moves onto the defect.
    Entry,
    /// A ball leaves the defect.
    Exit,
    /// A loaded ball over the defect loses or regains contact: where the
    /// dip h sin(π u / φ_d) equals the ball's deformation without the defect.
    /// With h ≫ δ this lies within δ φ_d / (π h) of an edge, a fraction of a
    /// nanosecond at 1000 rad/s, so the force is a near step there.
    ContactSwitch,
    /// The cage angle reaches a knot of its random slip (see
    /// [`super::slip`]): the cage speed changes there, and the edge lattice
    /// of the next knot interval applies. Not a defect event.
    SlipKnot,
}

/// The angles past the leading edge where a ball whose deformation without
/// the defect is `nominal` loses and regains contact, if it is loaded and
/// the defect is deep enough to unload it.
#[inline]
pub fn contact_switch_angles(nominal: f64, depth: f64, width: f64) -> Option<(f64, f64)> {
    if !(nominal > 0.0 && nominal < depth) {
        return None;
    }
    let lost = width / std::f64::consts::PI * (nominal / depth).asin();
    Some((lost, width - lost))
}

/// The relative motion of ball 0 against one defect over a step:
/// u(τ) = `angle` + `rate` τ + `acceleration` τ²/2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeMotion {
    /// u_0 in [0, 2π).
    pub angle: f64,
    pub rate: f64,
    pub acceleration: f64,
}

/// The first τ in (0, `horizon`] at which a ball reaches an edge of a defect
/// of angular `width`, for balls `spacing` apart moving as `motion`. An edge
/// within `eps` of the present angle is the one a ball sits on already and
/// is not reported again.
pub fn next_edge(
    motion: &RelativeMotion,
    width: f64,
    spacing: f64,
    eps: f64,
    horizon: f64,
) -> Option<(f64, EdgeCrossing)> {
    let modulo = |x: f64| {
        let r = x - spacing * super::angle::floor(x / spacing);
        r.clamp(0.0, spacing)
    };
    // Distances to the leading-edge (0) and trailing-edge (φ) lattices.
    let past_leading = modulo(motion.angle);
    let past_trailing = modulo(motion.angle - width);
    let ahead = |past: f64| {
        if spacing - past < eps {
            2.0 * spacing - past
        } else {
            spacing - past
        }
    };
    let behind = |past: f64| if past < eps { past + spacing } else { past };
    let candidates = [
        (ahead(past_leading), true),
        (-behind(past_leading), true),
        (ahead(past_trailing), false),
        (-behind(past_trailing), false),
    ];
    let mut best: Option<(f64, EdgeCrossing)> = None;
    for (distance, leading) in candidates {
        if let Some(tau) = first_crossing_time(motion.rate, motion.acceleration, distance) {
            if tau <= horizon && best.is_none_or(|(b, _)| tau < b) {
                let forward = motion.rate + motion.acceleration * tau > 0.0;
                let kind = if forward == leading {
                    EdgeCrossing::Entry
                } else {
                    EdgeCrossing::Exit
                };
                best = Some((tau, kind));
            }
        }
    }
    best
}

/// The first τ > 0 with w τ + a τ²/2 = s, if any.
#[inline]
pub fn first_crossing_time(w: f64, a: f64, s: f64) -> Option<f64> {
    if a == 0.0 {
        let tau = s / w;
        return (tau.is_finite() && tau > 0.0).then_some(tau);
    }
    // a τ²/2 + w τ − s = 0.
    let discriminant = w * w + 2.0 * a * s;
    if discriminant < 0.0 {
        return None;
    }
    let root = discriminant.sqrt();
    // Stable pair of roots: q = −(w + sign(w) √D)/2 gives τ1 = q/(a/2), τ2 = −s/q.
    let q = -0.5 * (w + w.signum() * root);
    let candidates = if q != 0.0 {
        [q / (0.5 * a), -s / q]
    } else {
        [(2.0 * s / a).abs().sqrt(), f64::NAN]
    };
    candidates
        .into_iter()
        .filter(|tau| tau.is_finite() && *tau > 0.0)
        .reduce(f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn contact_switches_where_the_dip_equals_the_deformation() {
        let (depth, width) = (1e-3, 1e-3);
        let (lost, regained) = contact_switch_angles(1.2e-6, depth, width).unwrap();
        let dip = |u: f64| depth * (std::f64::consts::PI * u / width).sin();
        assert!((dip(lost) - 1.2e-6).abs() < 1e-18 && (dip(regained) - 1.2e-6).abs() < 1e-15);
        assert!((lost + regained - width).abs() < 1e-18 && lost < 1e-3 * width);
        assert_eq!(
            contact_switch_angles(-1e-7, depth, width),
            None,
            "an unloaded ball never touches"
        );
        assert_eq!(
            contact_switch_angles(2e-3, depth, width),
            None,
            "too shallow to unload the ball"
        );
    }

    #[test]
    fn first_crossing_of_linear_and_accelerated_motion() {
        assert_eq!(first_crossing_time(2.0, 0.0, 1.0), Some(0.5));
        assert_eq!(first_crossing_time(2.0, 0.0, -1.0), None);
        let tau = first_crossing_time(0.0, 1.0, 2.0).unwrap();
        assert!((tau - 2.0).abs() < 1e-15);
        // Decelerating motion that turns back before reaching s.
        assert_eq!(first_crossing_time(1.0, -1.0, 1.0), None);
        // ... and hits an edge behind it: τ − τ²/2 = −1.5 → τ = 3.
        let tau = first_crossing_time(1.0, -1.0, -1.5).unwrap();
        assert!((tau - 3.0).abs() < 1e-12);
        let tau = first_crossing_time(3.0, 2.0, 4.0).unwrap();
        assert!((tau - 1.0).abs() < 1e-15);
    }

    /// Brute force: step every ball's angle finely and find the first edge.
    fn brute_force(motion: &RelativeMotion, width: f64, balls: usize, horizon: f64) -> Option<f64> {
        let n = 200_000;
        let inside = |tau: f64| -> Vec<bool> {
            let u0 = motion.angle + motion.rate * tau + 0.5 * motion.acceleration * tau * tau;
            (0..balls)
                .map(|j| (u0 + TAU * j as f64 / balls as f64).rem_euclid(TAU) < width)
                .collect()
        };
        let mut previous = inside(0.0);
        for k in 1..=n {
            let tau = horizon * k as f64 / n as f64;
            let now = inside(tau);
            if now != previous {
                return Some(tau);
            }
            previous = now;
        }
        None
    }

    #[test]
    fn lattice_matches_ball_by_ball_search() {
        let spacing = TAU / 8.0;
        for k in 0..300 {
            let motion = RelativeMotion {
                angle: (0.0131 + k as f64 * 0.0917).rem_euclid(TAU),
                rate: if k % 3 == 0 { -1.3 } else { 0.9 },
                acceleration: if k % 5 == 0 { 0.7 } else { 0.0 },
            };
            for width in [1e-2, 0.3, 1.1] {
                let horizon = 0.6;
                let fast = next_edge(&motion, width, spacing, 1e-12, horizon).map(|e| e.0);
                let slow = brute_force(&motion, width, 8, horizon);
                match (fast, slow) {
                    (Some(a), Some(b)) => assert!(
                        (a - b).abs() <= horizon / 200_000.0 + 1e-12,
                        "{motion:?} {width}: {a} vs {b}"
                    ),
                    (None, None) => {}
                    other => panic!("{motion:?} {width}: {other:?}"),
                }
            }
        }
    }
}
