//! The Drivetrain as an FMI model: [`Drivetrain`] behind the generic
//! instance of `fmi2-export`, which checks the call sequence, types and
//! causality and owns every `unsafe`. The exported symbols are defined by
//! the crate `drivetrain-fmu` (`crates/drivetrain-fmu`).

use fmi2_export::snapshot::{Reader, SnapshotError, Writer};
use fmi2_export::Fmi2Model;

use crate::generated::{GUID, INSTANTIATION_TOKEN};
use crate::variables::{self as var, Causality, ValueType, Variable};
use crate::Drivetrain;

/// The layout version of the serialized state: the parameters in table
/// order, then start time and time.
const STATE_VERSION: u32 = 1;

/// The parameters, in table order (the order of the serialized state).
fn parameters() -> impl Iterator<Item = &'static Variable> {
    var::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
}

fn invalid(message: String) -> SnapshotError {
    SnapshotError::InvalidField(message)
}

impl Fmi2Model for Drivetrain {
    const GUID: &'static str = GUID;
    const INSTANTIATION_TOKEN: &'static str = INSTANTIATION_TOKEN;
    const VARIABLES: &'static [Variable] = var::VARIABLES;
    const VALUE_REFERENCE_INDEX: &'static [u16] = var::VALUE_REFERENCE_INDEX;
    const STATE_MAGIC: &'static [u8; 8] = b"DTFMU2ST";
    const STATE_VERSION: u32 = STATE_VERSION;

    fn instantiate() -> Drivetrain {
        Drivetrain::new()
    }

    fn time(&self) -> f64 {
        Drivetrain::time(self)
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        Drivetrain::initialize(self, start_time)
    }

    fn do_step(&mut self, step_size: f64) -> Result<(), String> {
        Drivetrain::do_step(self, step_size)
    }

    // The drivetrain's getters match on the value reference without a table
    // lookup; its setters look the variable up again for its range, off the
    // step path.
    fn get_real(&self, v: &'static Variable) -> Result<f64, String> {
        Drivetrain::get_real(self, v.value_reference)
    }

    fn set_real(&mut self, v: &'static Variable, value: f64) -> Result<(), String> {
        Drivetrain::set_real(self, v.value_reference, value)
    }

    fn get_integer(&self, v: &'static Variable) -> Result<i32, String> {
        Drivetrain::get_integer(self, v.value_reference)
    }

    fn set_integer(&mut self, v: &'static Variable, value: i32) -> Result<(), String> {
        Drivetrain::set_integer(self, v.value_reference, value)
    }

    fn write_state(&self, w: &mut Writer) {
        for v in parameters() {
            let value = match v.value_type {
                ValueType::Integer => self.get_integer(v.value_reference).map(f64::from),
                _ => self.get_real(v.value_reference),
            };
            w.f64(value.expect("every parameter can be read"));
        }
        w.f64(self.start_time());
        w.f64(self.time());
    }

    /// Every parameter goes through its setter, so a state cannot hold
    /// what `fmi2SetReal` would refuse.
    fn read_state(r: &mut Reader) -> Result<Drivetrain, SnapshotError> {
        let mut d = Drivetrain::new();
        for v in parameters() {
            let value = r.f64()?;
            match v.value_type {
                ValueType::Integer => {
                    if value.fract() != 0.0 || value.abs() > f64::from(i32::MAX) {
                        return Err(invalid(format!("{} = {value}", v.name)));
                    }
                    d.set_integer(v.value_reference, value as i32)
                }
                _ => d.set_real(v.value_reference, value),
            }
            .map_err(invalid)?;
        }
        let start_time = r.f64()?;
        let time = r.f64()?;
        if !(start_time.is_finite() && time.is_finite() && time >= start_time) {
            return Err(invalid(format!("start time {start_time}, time {time}")));
        }
        d.start_time = start_time;
        d.time = time;
        Ok(d)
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
        d.write_state(&mut w);
        let body = w.into_bytes();
        let back = Drivetrain::read_state(&mut Reader::new(&body)).unwrap();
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
        let e = Drivetrain::read_state(&mut Reader::new(&body)).unwrap_err();
        assert!(e.to_string().contains("motor.rampTime"), "{e}");
    }
}
