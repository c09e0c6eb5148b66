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

use crate::error::{ScenarioError, ScenarioErrorKind};
use crate::file_format::{GearMeshFile, Number};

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

/// The largest pinion the emulation accepts.
const MAX_TEETH: i64 = 1000;

impl GearMesh {
    /// The mesh force (x, y) at shaft angle `phi` [N].
    pub fn force(&self, phi: f64) -> [f64; 2] {
        let c = (self.teeth as f64 * phi).cos();
        [0, 1].map(|i| self.mean_n[i] + self.ripple_n[i] * c)
    }

    /// Checks the scenario file's `gear_mesh` object, naming a bad field.
    /// Missing `mean` or `ripple` are zero.
    pub fn from_file(file: &GearMeshFile) -> Result<GearMesh, ScenarioError> {
        let teeth = match file.teeth {
            None => {
                return Err(ScenarioError::at(
                    ScenarioErrorKind::MissingField,
                    "gear_mesh.teeth",
                    "missing",
                ))
            }
            Some(Number::Integer(z)) if (1..=MAX_TEETH).contains(&z) => z as u32,
            Some(_) => {
                return Err(ScenarioError::at(
                    ScenarioErrorKind::InvalidValue,
                    "gear_mesh.teeth",
                    format!("must be an integer from 1 to {MAX_TEETH}"),
                ))
            }
        };
        Ok(GearMesh {
            teeth,
            mean_n: file.mean.unwrap_or([0.0; 2]),
            ripple_n: file.ripple.unwrap_or([0.0; 2]),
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
            let scenario = format!(r#"{{"gear_mesh": {text}}}"#);
            let e = crate::file_format::read(&scenario)
                .and_then(|file| GearMesh::from_file(file.gear_mesh.as_ref().unwrap()))
                .unwrap_err()
                .to_string();
            assert!(e.contains(field), "{text}: {e}");
        }
    }
}
