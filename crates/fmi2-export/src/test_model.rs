//! A tiny model for the crate's own tests: `y` counts up at `rate * gain`
//! per second plus the input `u`, so every kind of variable is there.

use crate::error::ModelError;
use crate::model::Fmi2Model;
use crate::snapshot::{Reader, SnapshotError, Writer};
use crate::variables::{Causality, ValueReference, ValueType, Variability, Variable};

pub const RATE: ValueReference = 1;
pub const GAIN: ValueReference = 2;
pub const U: ValueReference = 3;
pub const Y: ValueReference = 4;
pub const N: ValueReference = 5;

const fn row(
    name: &'static str,
    value_reference: ValueReference,
    value_type: ValueType,
    causality: Causality,
    variability: Variability,
) -> Variable {
    Variable {
        name,
        value_reference,
        value_type,
        causality,
        variability,
        start: None,
        min: None,
        max: None,
        strictly_positive: false,
        unit: "",
        description: "",
        state: None,
        derivative_of: None,
    }
}

static TABLE: [Variable; 5] = [
    row(
        "rate",
        RATE,
        ValueType::Real,
        Causality::Parameter,
        Variability::Fixed,
    ),
    row(
        "gain",
        GAIN,
        ValueType::Real,
        Causality::Parameter,
        Variability::Tunable,
    ),
    row(
        "u",
        U,
        ValueType::Real,
        Causality::Input,
        Variability::Continuous,
    ),
    row(
        "y",
        Y,
        ValueType::Real,
        Causality::Output,
        Variability::Continuous,
    ),
    row(
        "n",
        N,
        ValueType::Integer,
        Causality::Parameter,
        Variability::Fixed,
    ),
];

#[derive(Debug, Clone, PartialEq)]
pub struct Counter {
    pub time: f64,
    pub rate: f64,
    pub gain: f64,
    pub u: f64,
    pub y: f64,
    pub n: i32,
}

impl Counter {
    pub fn at(time: f64) -> Counter {
        Counter {
            time,
            ..Counter::instantiate()
        }
    }
}

impl Fmi2Model for Counter {
    const GUID: &'static str = "{counter}";
    const VARIABLES: &'static [Variable] = &TABLE;
    const STATE_MAGIC: &'static [u8; 8] = b"COUNTERS";
    const STATE_VERSION: u32 = 1;

    fn instantiate() -> Counter {
        Counter {
            time: 0.0,
            rate: 1.0,
            gain: 1.0,
            u: 0.0,
            y: 0.0,
            n: 1,
        }
    }
    fn time(&self) -> f64 {
        self.time
    }
    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.time = start_time;
        self.y = 0.0;
        Ok(())
    }
    fn do_step(&mut self, step_size: f64) -> Result<(), ModelError> {
        self.y += (self.rate * self.gain + self.u) * step_size;
        self.time += step_size;
        Ok(())
    }
    fn get_real(&self, v: &'static Variable) -> Result<f64, ModelError> {
        Ok(match v.value_reference {
            RATE => self.rate,
            GAIN => self.gain,
            U => self.u,
            _ => self.y,
        })
    }
    fn set_real(&mut self, v: &'static Variable, value: f64) -> Result<(), ModelError> {
        v.check_value(value)?;
        match v.value_reference {
            RATE => self.rate = value,
            GAIN => self.gain = value,
            _ => self.u = value,
        }
        Ok(())
    }
    fn get_integer(&self, _: &'static Variable) -> Result<i32, ModelError> {
        Ok(self.n)
    }
    fn set_integer(&mut self, _: &'static Variable, value: i32) -> Result<(), ModelError> {
        self.n = value;
        Ok(())
    }
    fn write_state(&self, w: &mut Writer) {
        w.f64s(&[self.time, self.rate, self.gain, self.u, self.y]);
        w.u32(self.n as u32);
    }
    fn read_state(r: &mut Reader) -> Result<Counter, SnapshotError> {
        let [time, rate, gain, u, y] = r.f64s()?;
        let n = r.u32()? as i32;
        Ok(Counter {
            time,
            rate,
            gain,
            u,
            y,
            n,
        })
    }
}
