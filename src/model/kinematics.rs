//! Rolling kinematics and the characteristic fault frequencies.
//!
//! The cage (ball set) turns at ω_bc = ω_s (1 − d_b/D_b) / 2 (Section 2.1);
//! ball j sits at θ_j = θ_c + 2π (j − 1)/N_b with θ_c = ∫ω_bc dt. The model
//! has radial contacts (contact angle 0); the fault frequencies also take a
//! contact angle α, for diagnosing measured angular-contact and spherical
//! roller bearings: every d_b/D_b becomes d_b cos α / D_b.

use std::f64::consts::PI;

use super::parameters::BearingGeometry;

/// ω_bc / ω_s: the cage speed per unit shaft speed under pure rolling.
pub fn cage_speed_ratio(bearing: &BearingGeometry) -> f64 {
    0.5 * (1.0 - bearing.ball_diameter_m / bearing.pitch_diameter_m)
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
    /// contact angle 0.
    pub fn new(bearing: &BearingGeometry, shaft_speed_rad_s: f64) -> Self {
        Self::with_contact_angle(bearing, shaft_speed_rad_s, 0.0)
    }

    /// The frequencies at shaft speed `shaft_speed_rad_s` (its magnitude)
    /// with contact angle `contact_angle_rad` α:
    /// FTF = f_s/2 (1 − d/D cos α), BPFO = N_b FTF, BPFI = N_b (f_s − FTF),
    /// BSF = D/(2d) f_s (1 − (d/D)² cos² α).
    pub fn with_contact_angle(
        bearing: &BearingGeometry,
        shaft_speed_rad_s: f64,
        contact_angle_rad: f64,
    ) -> Self {
        let shaft_hz = shaft_speed_rad_s.abs() / (2.0 * PI);
        let ratio = bearing.ball_diameter_m / bearing.pitch_diameter_m;
        let projected = ratio * contact_angle_rad.cos();
        let cage_hz = 0.5 * (1.0 - projected) * shaft_hz;
        let n = bearing.ball_count as f64;
        FaultFrequencies {
            shaft_hz,
            cage_hz,
            outer_race_hz: n * cage_hz,
            inner_race_hz: n * (shaft_hz - cage_hz),
            ball_spin_hz: shaft_hz / (2.0 * ratio) * (1.0 - projected * projected),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        // docs/MODEL.md#characteristic-frequencies: f_s = 3.183, f_o = 10.691,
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
}
