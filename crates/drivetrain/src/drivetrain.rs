//! The Drivetrain model: its parameters, set and read by value reference
//! and checked against the variable table, and its outputs at the model
//! time, computed in closed form (no state is integrated, so any step
//! sequence gives the same outputs at the same time).

use crate::error::DrivetrainError;
use crate::mesh::GearMesh;
use crate::profile::SpeedRamp;
use crate::variables::{self as var, Causality, ValueReference, Variable};

/// The drive: speed ramp and gear mesh, at a time.
#[derive(Debug, Clone, PartialEq)]
pub struct Drivetrain {
    pub ramp: SpeedRamp,
    pub mesh: GearMesh,
    /// Where the shaft angle is 0.
    pub(crate) start_time: f64,
    pub(crate) time: f64,
}

impl Default for Drivetrain {
    fn default() -> Self {
        Drivetrain::new()
    }
}

/// The start value of a parameter in the table.
fn start(vr: ValueReference) -> f64 {
    var::by_value_reference(vr)
        .and_then(|v| v.start)
        .expect("every parameter of the table has a start value")
}

/// The variable of `vr`, or the error naming the unknown reference.
fn variable(vr: ValueReference) -> Result<&'static Variable, DrivetrainError> {
    var::by_value_reference(vr).ok_or(DrivetrainError::UnknownValueReference(vr))
}

/// The refusal of `vr` for a call on another kind of variable.
fn wrong_kind(vr: ValueReference, kind: &'static str) -> DrivetrainError {
    match variable(vr) {
        Ok(v) => DrivetrainError::WrongKind { name: v.name, kind },
        Err(e) => e,
    }
}

impl Drivetrain {
    /// The drive with the table's start values, at time 0.
    pub fn new() -> Drivetrain {
        Drivetrain {
            ramp: SpeedRamp {
                start: start(var::MOTOR_START_SPEED),
                end: start(var::MOTOR_END_SPEED),
                ramp_start: start(var::MOTOR_RAMP_START),
                ramp_time: start(var::MOTOR_RAMP_TIME),
            },
            mesh: GearMesh {
                teeth: start(var::GEAR_TEETH) as u32,
                mean_force: start(var::GEAR_MEAN_FORCE),
                force_variation: start(var::GEAR_FORCE_VARIATION),
                force_angle: start(var::GEAR_FORCE_ANGLE),
            },
            start_time: 0.0,
            time: 0.0,
        }
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The start time, where the shaft angle is 0.
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// Starts at `start_time` with the shaft angle 0.
    pub fn initialize(&mut self, start_time: f64) -> Result<(), DrivetrainError> {
        if !start_time.is_finite() {
            return Err(DrivetrainError::StartTimeNotFinite(start_time));
        }
        self.start_time = start_time;
        self.time = start_time;
        Ok(())
    }

    /// Puts the clock where a saved state had it: both times finite, `time`
    /// not before `start_time`.
    pub fn restore_clock(&mut self, start_time: f64, time: f64) -> Result<(), DrivetrainError> {
        if !(start_time.is_finite() && time.is_finite() && time >= start_time) {
            return Err(DrivetrainError::InvalidClock { start_time, time });
        }
        self.start_time = start_time;
        self.time = time;
        Ok(())
    }

    /// Advances the time by `h`; the outputs follow in closed form.
    pub fn do_step(&mut self, h: f64) -> Result<(), DrivetrainError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(DrivetrainError::InvalidStepSize(h));
        }
        self.time += h;
        Ok(())
    }

    pub fn speed(&self) -> f64 {
        self.ramp.speed(self.time)
    }

    pub fn angle(&self) -> f64 {
        self.ramp.angle(self.start_time, self.time)
    }

    /// The mesh force components [Fx, Fy].
    pub fn force(&self) -> [f64; 2] {
        self.mesh.components(self.angle())
    }

    /// Sets a Real parameter after checking it against the table (finite,
    /// within its bounds, > 0 where required); the error names it.
    pub fn set_real(&mut self, vr: ValueReference, value: f64) -> Result<(), DrivetrainError> {
        let v = variable(vr)?;
        if v.causality != Causality::Parameter {
            return Err(DrivetrainError::NotSettable { name: v.name });
        }
        v.check_value(value)?;
        match vr {
            var::MOTOR_START_SPEED => self.ramp.start = value,
            var::MOTOR_END_SPEED => self.ramp.end = value,
            var::MOTOR_RAMP_START => self.ramp.ramp_start = value,
            var::MOTOR_RAMP_TIME => self.ramp.ramp_time = value,
            var::GEAR_MEAN_FORCE => self.mesh.mean_force = value,
            var::GEAR_FORCE_VARIATION => self.mesh.force_variation = value,
            var::GEAR_FORCE_ANGLE => self.mesh.force_angle = value,
            _ => return Err(wrong_kind(vr, "a Real parameter")),
        }
        Ok(())
    }

    /// Sets the Integer parameter `gear.teeth` (1 to 1000).
    pub fn set_integer(&mut self, vr: ValueReference, value: i32) -> Result<(), DrivetrainError> {
        let v = variable(vr)?;
        if vr != var::GEAR_TEETH {
            return Err(DrivetrainError::WrongKind {
                name: v.name,
                kind: "an Integer parameter",
            });
        }
        v.check_value(f64::from(value))?;
        self.mesh.teeth = value as u32;
        Ok(())
    }

    pub fn get_real(&self, vr: ValueReference) -> Result<f64, DrivetrainError> {
        Ok(match vr {
            var::SHAFT_SPEED => self.speed(),
            var::SHAFT_ANGLE => self.angle(),
            var::MESH_FX => self.force()[0],
            var::MESH_FY => self.force()[1],
            var::MOTOR_START_SPEED => self.ramp.start,
            var::MOTOR_END_SPEED => self.ramp.end,
            var::MOTOR_RAMP_START => self.ramp.ramp_start,
            var::MOTOR_RAMP_TIME => self.ramp.ramp_time,
            var::GEAR_MEAN_FORCE => self.mesh.mean_force,
            var::GEAR_FORCE_VARIATION => self.mesh.force_variation,
            var::GEAR_FORCE_ANGLE => self.mesh.force_angle,
            _ => return Err(wrong_kind(vr, "a Real variable")),
        })
    }

    pub fn get_integer(&self, vr: ValueReference) -> Result<i32, DrivetrainError> {
        match vr {
            var::GEAR_TEETH => Ok(self.mesh.teeth as i32),
            _ => Err(wrong_kind(vr, "an Integer variable")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::ValueError;

    #[test]
    fn start_values_are_the_run_up_of_the_example() {
        let mut d = Drivetrain::new();
        d.initialize(0.0).unwrap();
        assert_eq!(d.speed(), 20.0);
        assert_eq!(d.angle(), 0.0);
        let [fx, fy] = d.force();
        // 50 N along the default line of action, 20 degrees off downward.
        assert!((fx.hypot(fy) - 50.0).abs() < 1e-12);
        assert!(fy < 0.0 && fx > 0.0);
        for _ in 0..5000 {
            d.do_step(1e-3).unwrap();
        }
        assert!((d.speed() - 300.0).abs() < 1e-9);
        assert!((d.angle() - 800.0).abs() < 1e-9);
    }

    #[test]
    fn bad_values_are_refused_with_the_name_and_change_nothing() {
        let mut d = Drivetrain::new();
        let before = d.clone();
        let e = d.set_real(var::MOTOR_RAMP_TIME, 0.0).unwrap_err();
        assert_eq!(
            e,
            DrivetrainError::OutOfRange(ValueError::NotPositive {
                name: "motor.rampTime",
                value: 0.0
            })
        );
        let e = e.to_string();
        assert!(e.contains("motor.rampTime must be > 0, got 0"), "{e}");
        let e = d
            .set_real(var::MOTOR_END_SPEED, f64::NAN)
            .unwrap_err()
            .to_string();
        assert!(e.contains("motor.endSpeed must be a finite number"), "{e}");
        let e = d.set_integer(var::GEAR_TEETH, 0).unwrap_err().to_string();
        assert!(e.contains("gear.teeth must be >= 1, got 0"), "{e}");
        let e = d
            .set_real(var::GEAR_FORCE_VARIATION, -1.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("gear.forceVariation must be >= 0"), "{e}");
        let e = d.set_real(var::SHAFT_SPEED, 1.0).unwrap_err().to_string();
        assert!(e.contains("shaft.speed is an output"), "{e}");
        let e = d.set_real(999, 1.0).unwrap_err();
        assert_eq!(e, DrivetrainError::UnknownValueReference(999));
        assert_eq!(e.to_string(), "unknown value reference 999");
        let e = d.do_step(-1e-3).unwrap_err().to_string();
        assert!(e.contains("-0.001"), "{e}");
        assert_eq!(d, before);
    }
}
