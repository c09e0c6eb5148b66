//! Rolling kinematics and the characteristic fault frequencies (the
//! model's bearings have contact angle 0; measured bearings may give one).
//!
//! The cage (ball set) turns at ω_bc = ω_s (1 − d_b/D_b) / 2 (Section 2.1);
//! ball j sits at θ_j = θ_c + 2π (j − 1)/N_b with θ_c = ∫ω_bc dt.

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
    /// contact angle 0 (the model's bearings, Section 2.1).
    pub fn new(bearing: &BearingGeometry, shaft_speed_rad_s: f64) -> Self {
        Self::with_contact_angle(bearing, shaft_speed_rad_s, 0.0)
    }

    /// The frequencies at shaft speed `shaft_speed_rad_s` (its magnitude)
    /// for a contact angle α [rad]: the rolling contact points sit at
    /// d_b cos α / 2 from the ball's centre towards the races, so every
    /// frequency uses r = (d_b / D_b) cos α: f_c = f_s (1 − r) / 2,
    /// f_o = N_b f_c, f_i = N_b (f_s − f_c), BSF = (D_b / 2 d_b) f_s (1 − r²).
    pub fn with_contact_angle(
        bearing: &BearingGeometry,
        shaft_speed_rad_s: f64,
        contact_angle_rad: f64,
    ) -> Self {
        let shaft_hz = shaft_speed_rad_s.abs() / (2.0 * PI);
        let diameter_ratio = bearing.ball_diameter_m / bearing.pitch_diameter_m;
        let r = diameter_ratio * contact_angle_rad.cos();
        let cage_hz = 0.5 * (1.0 - r) * shaft_hz;
        let n = bearing.ball_count as f64;
        FaultFrequencies {
            shaft_hz,
            cage_hz,
            outer_race_hz: n * cage_hz,
            inner_race_hz: n * (shaft_hz - cage_hz),
            ball_spin_hz: shaft_hz / (2.0 * diameter_ratio) * (1.0 - r * r),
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
    }

    #[test]
    fn deep_groove_6205_orders_and_a_contact_angle() {
        // SKF 6205 (9 balls of 7.94 mm on 39.04 mm): the orders the bearing
        // tables give, BPFO 3.585, BPFI 5.415, FTF 0.398, 2 BSF 4.714.
        let bearing = BearingGeometry {
            pitch_diameter_m: 0.03904,
            ball_diameter_m: 0.00794,
            ball_count: 9,
            contact_stiffness: f64::NAN,
            clearance_m: f64::NAN,
        };
        let f = FaultFrequencies::new(&bearing, 2.0 * PI);
        assert!((f.outer_race_hz - 3.585).abs() < 1e-3, "{f:?}");
        assert!((f.inner_race_hz - 5.415).abs() < 1e-3);
        assert!((f.cage_hz - 0.398).abs() < 1e-3);
        assert!((2.0 * f.ball_spin_hz - 4.714).abs() < 2e-3);
        // A contact angle moves the contact points towards the axis: BPFO
        // rises, BPFI falls, their sum stays N_b f_s.
        let angled = FaultFrequencies::with_contact_angle(&bearing, 2.0 * PI, 40f64.to_radians());
        let r = 0.00794 / 0.03904 * 40f64.to_radians().cos();
        assert!((angled.outer_race_hz - 4.5 * (1.0 - r)).abs() < 1e-12);
        assert!(angled.outer_race_hz > f.outer_race_hz && angled.inner_race_hz < f.inner_race_hz);
        assert!((angled.outer_race_hz + angled.inner_race_hz - 9.0).abs() < 1e-12);
    }
}
