//! The Drivetrain as an FMI model: [`DrivetrainFmu`] behind the generic
//! instance of `fmi2-export`, which checks the call sequence, types and
//! causality and owns every `unsafe`.

use drivetrain::generated::{GUID, INSTANTIATION_TOKEN};
use drivetrain::variables::{self as var, Causality, ValueType, Variable};
use drivetrain::{Drivetrain, DrivetrainError};
use fmi2_export::error::{ModelError, NotSettable};
use fmi2_export::snapshot::{Reader, SnapshotError, Writer};
use fmi2_export::Fmi2Model;

/// The drivetrain as the FMI layer instantiates it: a type of this crate,
/// so that the model crate needs no FMI layer (a trait of one crate is
/// implemented for a type of another only in one of the two).
#[derive(Debug, Clone)]
pub struct DrivetrainFmu(pub Drivetrain);

/// The layout version of the serialized state: the parameters in table
/// order, then start time and time.
const STATE_VERSION: u32 = 1;

/// The parameters, in table order (the order of the serialized state).
fn parameters() -> impl Iterator<Item = &'static Variable> {
    var::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
}

/// The drivetrain's error as the layer's: a value out of its table row's
/// bounds and an output set are the layer's own kinds; every other
/// refusal is kept as the drivetrain's type.
fn model_error(e: DrivetrainError) -> ModelError {
    match e {
        DrivetrainError::OutOfRange(e) => ModelError::InvalidValue(e),
        DrivetrainError::NotSettable { name } => {
            ModelError::NotSettable(NotSettable::Output { name })
        }
        other => ModelError::simulation(other),
    }
}

impl Fmi2Model for DrivetrainFmu {
    const GUID: &'static str = GUID;
    const INSTANTIATION_TOKEN: &'static str = INSTANTIATION_TOKEN;
    const VARIABLES: &'static [Variable] = var::VARIABLES;
    const VALUE_REFERENCE_INDEX: &'static [u16] = var::VALUE_REFERENCE_INDEX;
    const STATE_MAGIC: &'static [u8; 8] = b"DTFMU2ST";
    const STATE_VERSION: u32 = STATE_VERSION;

    fn instantiate() -> DrivetrainFmu {
        DrivetrainFmu(Drivetrain::new())
    }

    fn time(&self) -> f64 {
        self.0.time()
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.0.initialize(start_time).map_err(model_error)
    }

    fn do_step(&mut self, step_size: f64) -> Result<(), ModelError> {
        self.0.do_step(step_size).map_err(model_error)
    }

    // The drivetrain's getters match on the value reference without a table
    // lookup; its setters look the variable up again for its range, off the
    // step path.
    fn get_real(&self, v: &'static Variable) -> Result<f64, ModelError> {
        self.0.get_real(v.value_reference).map_err(model_error)
    }

    fn set_real(&mut self, v: &'static Variable, value: f64) -> Result<(), ModelError> {
        self.0
            .set_real(v.value_reference, value)
            .map_err(model_error)
    }

    fn get_integer(&self, v: &'static Variable) -> Result<i32, ModelError> {
        self.0.get_integer(v.value_reference).map_err(model_error)
    }

    fn set_integer(&mut self, v: &'static Variable, value: i32) -> Result<(), ModelError> {
        self.0
            .set_integer(v.value_reference, value)
            .map_err(model_error)
    }

    fn write_state(&self, w: &mut Writer) {
        for v in parameters() {
            let value = match v.value_type {
                ValueType::Integer => self.0.get_integer(v.value_reference).map(f64::from),
                _ => self.0.get_real(v.value_reference),
            };
            w.f64(value.expect("every parameter can be read"));
        }
        w.f64(self.0.start_time());
        w.f64(self.0.time());
    }

    /// Every parameter goes through its setter, so a state cannot hold
    /// what `fmi2SetReal` would refuse.
    fn read_state(r: &mut Reader) -> Result<DrivetrainFmu, SnapshotError> {
        let mut d = Drivetrain::new();
        for v in parameters() {
            let value = r.f64()?;
            match v.value_type {
                ValueType::Integer => {
                    if value.fract() != 0.0 || value.abs() > f64::from(i32::MAX) {
                        return Err(SnapshotError::NotAnInteger {
                            name: v.name,
                            value,
                        });
                    }
                    d.set_integer(v.value_reference, value as i32)
                }
                _ => d.set_real(v.value_reference, value),
            }
            .map_err(SnapshotError::refused)?;
        }
        let start_time = r.f64()?;
        let time = r.f64()?;
        d.restore_clock(start_time, time)
            .map_err(SnapshotError::refused)?;
        Ok(DrivetrainFmu(d))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_comes_back_bit_for_bit() {
        let mut d = Drivetrain::new();
        d.set_integer(var::GEAR_TEETH, 31).unwrap();
        d.set_real(var::MOTOR_RAMP_START, 0.5).unwrap();
        d.initialize(0.25).unwrap();
        for _ in 0..777 {
            d.do_step(1.3e-3).unwrap();
        }
        let mut w = Writer::new();
        DrivetrainFmu(d.clone()).write_state(&mut w);
        let body = w.into_bytes();
        let back = DrivetrainFmu::read_state(&mut Reader::new(&body))
            .unwrap()
            .0;
        assert_eq!(back, d);
        assert_eq!(back.get_real(var::MESH_FY), d.get_real(var::MESH_FY));
    }

    #[test]
    fn a_state_with_a_bad_parameter_is_refused_with_its_name() {
        let mut w = Writer::new();
        for v in parameters() {
            let value = if v.value_reference == var::MOTOR_RAMP_TIME {
                -2.0
            } else {
                v.start.unwrap()
            };
            w.f64(value);
        }
        w.f64(0.0);
        w.f64(1.0);
        let body = w.into_bytes();
        let e = DrivetrainFmu::read_state(&mut Reader::new(&body)).unwrap_err();
        assert!(e.to_string().contains("motor.rampTime"), "{e}");
    }
}

#[cfg(test)]
mod error_tests {
    use super::*;

    #[test]
    fn the_drivetrain_error_reaches_the_layer_as_its_type() {
        let mut model = DrivetrainFmu::instantiate();
        let ramp_time = var::by_name("motor.rampTime").unwrap();
        let e = model.set_real(ramp_time, 0.0).unwrap_err();
        assert!(
            matches!(&e, ModelError::InvalidValue(v) if v.name() == "motor.rampTime"),
            "{e:?}"
        );
        let e = model.do_step(0.0).unwrap_err();
        let ModelError::Simulation(source) = &e else {
            panic!("{e:?}")
        };
        assert_eq!(
            source.downcast_ref::<DrivetrainError>(),
            Some(&DrivetrainError::InvalidStepSize(0.0))
        );
    }
}
