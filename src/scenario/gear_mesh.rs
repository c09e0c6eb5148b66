//! A gear-mesh force on the rotor, emulating the drivetrain a bearing FMU
//! is coupled to: a pinion with z teeth on the shaft pushes the rotor with
//! a mean mesh force and a ripple at the mesh order, z times the shaft
//! angle, F = mean + ripple cos(z φ_s).
//!
//! The scenario runner does what a co-simulation master coupling a gear
//! FMU does: at each step it reads the bearing FMU's tachometer
//! (`shaft.angle`), sets `load.Fx`/`load.Fy` to the mesh force there and
//! their derivatives (`fmi2SetRealInputDerivatives`) to reach the force at
//! the angle predicted for the step's end. The bearing model itself has no
//! gear in it.

use serde_json::Value;

/// `"gear_mesh": {"teeth": 23, "mean": [0, -50], "ripple": [0, 20]}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearMesh {
    /// z, the number of teeth of the pinion on the shaft (the mesh order).
    pub teeth: u32,
    /// Mean mesh force (x, y) [N].
    pub mean_n: [f64; 2],
    /// Amplitude (x, y) of the mesh-order ripple [N].
    pub ripple_n: [f64; 2],
}

impl GearMesh {
    /// The mesh force (x, y) at shaft angle `phi` [N].
    pub fn force(&self, phi: f64) -> [f64; 2] {
        let c = (self.teeth as f64 * phi).cos();
        [0, 1].map(|i| self.mean_n[i] + self.ripple_n[i] * c)
    }

    /// Parses the scenario's `gear_mesh` object, naming a bad field.
    pub fn parse(value: &Value) -> Result<GearMesh, String> {
        let object = value
            .as_object()
            .ok_or("gear_mesh: must be an object {teeth, mean, ripple}")?;
        for key in object.keys() {
            if !["teeth", "mean", "ripple"].contains(&key.as_str()) {
                return Err(format!(
                    "gear_mesh.{key}: unknown field (expected teeth, mean, ripple)"
                ));
            }
        }
        let teeth = object
            .get("teeth")
            .ok_or("gear_mesh.teeth: missing")?
            .as_u64()
            .filter(|&z| (1..=1000).contains(&z))
            .ok_or("gear_mesh.teeth: must be an integer from 1 to 1000")?;
        let pair = |name: &str| -> Result<[f64; 2], String> {
            let field = format!("gear_mesh.{name}");
            let Some(v) = object.get(name) else {
                return Ok([0.0; 2]);
            };
            let array = v
                .as_array()
                .filter(|a| a.len() == 2)
                .ok_or_else(|| format!("{field}: must be [Fx, Fy] in newtons"))?;
            let mut out = [0.0; 2];
            for (slot, x) in out.iter_mut().zip(array) {
                *slot = x
                    .as_f64()
                    .filter(|f| f.is_finite())
                    .ok_or_else(|| format!("{field}: must be two finite numbers, got {v}"))?;
            }
            Ok(out)
        };
        Ok(GearMesh {
            teeth: teeth as u32,
            mean_n: pair("mean")?,
            ripple_n: pair("ripple")?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn force_turns_at_the_mesh_order() {
        let g = GearMesh {
            teeth: 20,
            mean_n: [0.0, -50.0],
            ripple_n: [5.0, 10.0],
        };
        assert_eq!(g.force(0.0), [5.0, -40.0]);
        let half_tooth = std::f64::consts::PI / 20.0;
        let f = g.force(half_tooth);
        assert!((f[0] + 5.0).abs() < 1e-12 && (f[1] + 60.0).abs() < 1e-12);
    }

    #[test]
    fn bad_fields_are_named() {
        for (text, field) in [
            (r#"{"teeth": 0}"#, "gear_mesh.teeth"),
            (r#"{"teeth": 2.5}"#, "gear_mesh.teeth"),
            (r#"{"mean": [0, 1]}"#, "gear_mesh.teeth"),
            (r#"{"teeth": 20, "mean": [0]}"#, "gear_mesh.mean"),
            (r#"{"teeth": 20, "ripple": [0, "a"]}"#, "gear_mesh.ripple"),
            (r#"{"teeth": 20, "phase": 1}"#, "gear_mesh.phase"),
        ] {
            let e = GearMesh::parse(&serde_json::from_str(text).unwrap()).unwrap_err();
            assert!(e.contains(field), "{text}: {e}");
        }
    }
}
