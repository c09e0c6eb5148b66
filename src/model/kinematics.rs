//! Rolling kinematics and the characteristic fault frequencies.
//!
//! The cage (ball set) turns at ω_bc = ω_s (1 − d_b/D_b) / 2 (Section 2.1,
//! pure rolling at contact angle 0); ball j sits at θ_j = θ_c + 2π (j − 1)/N_b
//! with θ_c = ∫ω_bc dt. A contact angle α puts d_b cos α / D_b in place of
//! d_b/D_b, and a cage lag λ scales the cage (and with it the balls'
//! spin) by 1 − λ (`docs/design/MODEL.md#cage-lag-and-contact-angle`).

use std::f64::consts::PI;

use super::parameters::{BearingGeometry, RollingKinematics};

/// ω_bc / ω_s: the cage speed per unit shaft speed under pure rolling at
/// contact angle 0 (the paper).
pub fn cage_speed_ratio(bearing: &BearingGeometry) -> f64 {
    0.5 * (1.0 - bearing.ball_diameter_m / bearing.pitch_diameter_m)
}

/// ω_bc / ω_s with a cage lag and a contact angle:
/// (1 − λ)(1 − (d_b/D_b) cos α)/2. Bit for bit [`cage_speed_ratio`] for
/// [`RollingKinematics::PURE_ROLLING`].
pub fn cage_speed_ratio_with(bearing: &BearingGeometry, kinematics: &RollingKinematics) -> f64 {
    if *kinematics == RollingKinematics::PURE_ROLLING {
        return cage_speed_ratio(bearing);
    }
    let ratio =
        bearing.ball_diameter_m / bearing.pitch_diameter_m * kinematics.contact_angle_rad.cos();
    (1.0 - kinematics.cage_lag) * 0.5 * (1.0 - ratio)
}

/// The characteristic frequencies of a bearing at one shaft speed [Hz].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaultFrequencies {
    /// f_s = ω_s / 2π.
    pub shaft_hz: f64,
    /// Cage frequency (FTF) f_c = ω_bc / 2π.
    pub cage_hz: f64,
    /// Ball pass frequency, outer race (BPFO) f_o = N_b f_c.
    pub outer_race_hz: f64,
    /// Ball pass frequency, inner race (BPFI) f_i = N_b (f_s − f_c).
    pub inner_race_hz: f64,
    /// Ball spin frequency (BSF) f_b = (D_b / 2 d_b) f_s (1 − (d_b/D_b)²).
    pub ball_spin_hz: f64,
}

impl FaultFrequencies {
    /// The frequencies at shaft speed `shaft_speed_rad_s` (its magnitude),
    /// under pure rolling at contact angle 0.
    pub fn new(bearing: &BearingGeometry, shaft_speed_rad_s: f64) -> Self {
        Self::with_kinematics(bearing, &RollingKinematics::PURE_ROLLING, shaft_speed_rad_s)
    }

    /// The frequencies under pure rolling at contact angle `contact_angle_rad`
    /// (a measured bearing's geometry, where the cage lag is unknown).
    pub fn with_contact_angle(
        bearing: &BearingGeometry,
        shaft_speed_rad_s: f64,
        contact_angle_rad: f64,
    ) -> Self {
        let kinematics = RollingKinematics {
            cage_lag: 0.0,
            contact_angle_rad,
        };
        Self::with_kinematics(bearing, &kinematics, shaft_speed_rad_s)
    }

    /// The frequencies with a cage lag λ and a contact angle α: with
    /// r = d_b cos α / D_b, f_c = (1 − λ) f_s (1 − r)/2, f_o = N_b f_c,
    /// f_i = N_b (f_s − f_c) and f_b = (1 − λ) f_s (1 − r²) D_b/(2 d_b),
    /// the balls' spin relative to the cage, which keeps the ratio
    /// f_b/f_c = (1 + r) D_b/d_b of rolling on the outer race.
    pub fn with_kinematics(
        bearing: &BearingGeometry,
        kinematics: &RollingKinematics,
        shaft_speed_rad_s: f64,
    ) -> Self {
        let shaft_hz = shaft_speed_rad_s.abs() / (2.0 * PI);
        let cage_hz = cage_speed_ratio_with(bearing, kinematics) * shaft_hz;
        let n = bearing.ball_count as f64;
        let diameters = bearing.ball_diameter_m / bearing.pitch_diameter_m;
        let ratio = diameters * kinematics.contact_angle_rad.cos();
        FaultFrequencies {
            shaft_hz,
            cage_hz,
            outer_race_hz: n * cage_hz,
            inner_race_hz: n * (shaft_hz - cage_hz),
            ball_spin_hz: (1.0 - kinematics.cage_lag) * shaft_hz / (2.0 * diameters)
                * (1.0 - ratio * ratio),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    fn table1() -> BearingGeometry {
        BearingGeometry {
            pitch_diameter_m: 0.0449,
            ball_diameter_m: 0.0072,
            ball_count: 8,
            contact_stiffness: 8e9,
            clearance_m: 1e-5,
        }
    }

    #[test]
    fn frequencies_at_20_rad_s_match_notes() {
        // docs/design/MODEL.md#characteristic-frequencies: f_s = 3.183, f_o = 10.691,
        // f_i = 14.774 Hz at 20 rad/s.
        let f = FaultFrequencies::new(&table1(), 20.0);
        assert!((f.shaft_hz - 3.183).abs() < 5e-4);
        assert!((f.outer_race_hz - 10.691).abs() < 5e-4);
        assert!((f.inner_race_hz - 14.774).abs() < 5e-4);
        // f_o + f_i = N_b f_s exactly.
        assert!((f.outer_race_hz + f.inner_race_hz - 8.0 * f.shaft_hz).abs() < 1e-12);
        assert_eq!(
            f,
            FaultFrequencies::with_contact_angle(&table1(), 20.0, 0.0)
        );
    }

    #[test]
    fn a_contact_angle_shortens_the_projected_ball_diameter() {
        // 40°: d/D cos α = 0.16036 · 0.76604 = 0.12284.
        let alpha = 40f64.to_radians();
        let f = FaultFrequencies::with_contact_angle(&table1(), 20.0, alpha);
        let f_s = 20.0 / (2.0 * PI);
        let projected = 0.0072 / 0.0449 * alpha.cos();
        assert!((f.cage_hz - 0.5 * f_s * (1.0 - projected)).abs() < 1e-12);
        assert!((f.outer_race_hz - 8.0 * f.cage_hz).abs() < 1e-12);
        assert!((f.inner_race_hz - 8.0 * (f_s - f.cage_hz)).abs() < 1e-12);
        let bsf = 0.0449 / (2.0 * 0.0072) * f_s * (1.0 - projected * projected);
        assert!((f.ball_spin_hz - bsf).abs() < 1e-12);
        // Outer-race passes come faster, inner-race ones slower, than at 0.
        let radial = FaultFrequencies::new(&table1(), 20.0);
        assert!(f.outer_race_hz > radial.outer_race_hz && f.inner_race_hz < radial.inner_race_hz);
    }

    /// The SKF 6205 of the CWRU rig: 9 balls of 7.94 mm on 39.04 mm.
    fn skf_6205() -> BearingGeometry {
        BearingGeometry {
            pitch_diameter_m: 0.03904,
            ball_diameter_m: 0.00794,
            ball_count: 9,
            contact_stiffness: 8e9,
            clearance_m: 1e-5,
        }
    }

    #[test]
    fn cage_lag_lowers_the_cage_and_raises_bpfi() {
        let nominal = FaultFrequencies::new(&skf_6205(), TAU);
        // The data set's published multiples of f_s.
        assert!((nominal.outer_race_hz - 3.5848).abs() < 5e-4);
        assert!((nominal.inner_race_hz - 5.4152).abs() < 5e-4);
        assert!((nominal.ball_spin_hz - 2.3568).abs() < 5e-4);
        let lag = RollingKinematics {
            cage_lag: 0.01,
            contact_angle_rad: 0.0,
        };
        let lagging = FaultFrequencies::with_kinematics(&skf_6205(), &lag, TAU);
        assert!((lagging.cage_hz - 0.99 * nominal.cage_hz).abs() < 1e-12);
        assert!((lagging.ball_spin_hz - 0.99 * nominal.ball_spin_hz).abs() < 1e-12);
        assert!(lagging.inner_race_hz > nominal.inner_race_hz);
        assert!((lagging.outer_race_hz + lagging.inner_race_hz - 9.0).abs() < 1e-12);
        let pure =
            FaultFrequencies::with_kinematics(&skf_6205(), &RollingKinematics::PURE_ROLLING, 3.7);
        assert_eq!(pure, FaultFrequencies::new(&skf_6205(), 3.7));
    }

    #[test]
    fn a_contact_angle_speeds_the_cage_up() {
        // About 9.4° gives the cage speed the CWRU records show
        // (BPFO/f_s = 3.597, BPFI/f_s = 5.403).
        let angle = RollingKinematics {
            cage_lag: 0.0,
            contact_angle_rad: 9.37f64.to_radians(),
        };
        let f = FaultFrequencies::with_kinematics(&skf_6205(), &angle, TAU);
        assert!((f.outer_race_hz - 3.597).abs() < 1e-3, "{f:?}");
        assert!((f.inner_race_hz - 5.403).abs() < 1e-3, "{f:?}");
    }
}
