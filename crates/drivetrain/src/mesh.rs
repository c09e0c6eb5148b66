//! The gear mesh: a force on the driven rotor along the line of action,
//! with a mean part and a part at the gear-mesh frequency, which passes a
//! tooth per 2π/z of shaft angle (the tooth-passing excitation of a gear
//! stage in its simplest form).

/// A gear stage's mesh force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearMesh {
    /// Tooth count z of the gear on the shaft, ≥ 1.
    pub teeth: u32,
    /// Mean force along the line of action [N].
    pub mean_force: f64,
    /// Amplitude of the part at the gear-mesh frequency [N].
    pub force_variation: f64,
    /// Direction of the line of action, from +x towards +y [rad].
    pub force_angle: f64,
}

impl GearMesh {
    /// The force along the line of action at shaft angle `angle`:
    /// F = F_mean + F_var sin(z angle).
    pub fn force(&self, angle: f64) -> f64 {
        self.mean_force + self.force_variation * (f64::from(self.teeth) * angle).sin()
    }

    /// The force components [Fx, Fy] at shaft angle `angle`.
    pub fn components(&self, angle: f64) -> [f64; 2] {
        let force = self.force(angle);
        let (sin, cos) = self.force_angle.sin_cos();
        [force * cos, force * sin]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const MESH: GearMesh = GearMesh {
        teeth: 4,
        mean_force: 50.0,
        force_variation: 10.0,
        force_angle: -PI / 2.0,
    };

    #[test]
    fn the_force_varies_once_per_tooth() {
        assert_eq!(MESH.force(0.0), 50.0);
        // A quarter of a tooth pitch (2π/4) later the sine is at its peak.
        assert!((MESH.force(PI / 8.0) - 60.0).abs() < 1e-12);
        assert!((MESH.force(3.0 * PI / 8.0) - 40.0).abs() < 1e-12);
        // One tooth pitch later everything repeats.
        assert!((MESH.force(0.3 + PI / 2.0) - MESH.force(0.3)).abs() < 1e-12);
    }

    #[test]
    fn components_lie_on_the_line_of_action() {
        let [fx, fy] = MESH.components(PI / 8.0);
        assert!(fx.abs() < 1e-12 && (fy + 60.0).abs() < 1e-12);
        let tilted = GearMesh {
            force_angle: 0.3,
            ..MESH
        };
        let [fx, fy] = tilted.components(1.0);
        assert!((fx.hypot(fy) - tilted.force(1.0).abs()).abs() < 1e-12);
        assert!((fy.atan2(fx) - 0.3).abs() < 1e-12);
    }
}
