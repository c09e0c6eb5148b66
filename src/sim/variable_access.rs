//! Reading and writing the simulation's variables by value reference or
//! name, checked against the variable table: the look-ups of the Real
//! parameters, inputs and outputs are generated from the table's `field`s
//! ([`super::settable`]); the four Integer variables, which the model keeps
//! in other types, are mapped here.

use crate::solver::SolverMethod;
use crate::variables::{self as var, Causality, ValueReference, ValueType, Variable};

use super::settable::{output_real, settable_real, settable_real_mut};
use super::{Quantity, SimError, Simulation};

impl Simulation {
    /// Sets a Real variable (parameter or input) by value reference.
    pub fn set_real(&mut self, vr: ValueReference, value: f64) -> Result<(), SimError> {
        let v = lookup(vr)?;
        if v.value_type != ValueType::Real {
            return Err(SimError::WrongType {
                name: v.name,
                expected: v.value_type,
            });
        }
        self.set_value(v, value)
    }

    /// Sets an Integer variable by value reference.
    pub fn set_integer(&mut self, vr: ValueReference, value: i32) -> Result<(), SimError> {
        let v = lookup(vr)?;
        if v.value_type != ValueType::Integer {
            return Err(SimError::WrongType {
                name: v.name,
                expected: v.value_type,
            });
        }
        self.set_value(v, value as f64)
    }

    /// Sets a variable by name; Integer variables take an integral number.
    pub fn set_by_name(&mut self, name: &str, value: f64) -> Result<(), SimError> {
        let v = var::by_name(name).ok_or_else(|| SimError::UnknownName(name.to_string()))?;
        self.set_value(v, value)
    }

    /// Reads a Real variable by value reference.
    pub fn get_real(&self, vr: ValueReference) -> Result<f64, SimError> {
        let v = lookup(vr)?;
        if v.value_type != ValueType::Real {
            return Err(SimError::WrongType {
                name: v.name,
                expected: v.value_type,
            });
        }
        Ok(self.value(v))
    }

    /// Reads an Integer variable by value reference.
    pub fn get_integer(&self, vr: ValueReference) -> Result<i32, SimError> {
        let v = lookup(vr)?;
        if v.value_type != ValueType::Integer {
            return Err(SimError::WrongType {
                name: v.name,
                expected: v.value_type,
            });
        }
        Ok(self.value(v) as i32)
    }

    /// Reads any variable by name, as a number.
    pub fn get_by_name(&self, name: &str) -> Result<f64, SimError> {
        let v = var::by_name(name).ok_or_else(|| SimError::UnknownName(name.to_string()))?;
        Ok(self.value(v))
    }

    /// dω_s/dt applied over the following steps (the α term of the unbalance
    /// force, `docs/design/MODEL.md#unbalance-force-under-varying-speed`); 0 holds the speed constant over each step.
    pub fn set_speed_rate(&mut self, rate_rad_s2: f64) -> Result<(), SimError> {
        if !rate_rad_s2.is_finite() {
            return Err(SimError::NotFinite {
                quantity: Quantity::InputRate(var::names::SHAFT_SPEED),
                value: rate_rad_s2,
            });
        }
        if self.values.inputs.speed_rate != rate_rad_s2 {
            self.values.inputs.speed_rate = rate_rad_s2;
            self.restart_solver_here();
        }
        Ok(())
    }

    /// dF/dt of the external load (x, y) applied over the following steps,
    /// from the load set at each step's start; 0 holds the load.
    pub fn set_force_rate(&mut self, rate_n_s: [f64; 2]) -> Result<(), SimError> {
        for (rate, name) in rate_n_s
            .iter()
            .zip([var::names::LOAD_FX, var::names::LOAD_FY])
        {
            if !rate.is_finite() {
                return Err(SimError::NotFinite {
                    quantity: Quantity::InputRate(name),
                    value: *rate,
                });
            }
        }
        if self.values.inputs.force_rate != rate_n_s {
            self.values.inputs.force_rate = rate_n_s;
            self.restart_solver_here();
        }
        Ok(())
    }

    /// The input ramps in effect: (dω/dt [rad/s²], dF/dt (x, y) [N/s]).
    pub fn input_rates(&self) -> (f64, [f64; 2]) {
        (self.values.inputs.speed_rate, self.values.inputs.force_rate)
    }

    /// Sets `v`, a variable of the table, to `value` (an Integer variable
    /// takes an integral number): what `set_real`, `set_integer` and
    /// `set_by_name` do once they have the variable. Outputs, states and
    /// values outside the variable's range are refused.
    pub fn set_value(&mut self, v: &'static Variable, value: f64) -> Result<(), SimError> {
        if v.causality == Causality::Output {
            return Err(SimError::NotSettable { name: v.name });
        }
        if v.causality == Causality::Local {
            return Err(SimError::LocalNotSettable { name: v.name });
        }
        v.check_value(value)?;
        let vr = v.value_reference;
        match v.value_type {
            ValueType::Integer => self.set_integer_value(vr, value),
            _ if v.causality == Causality::Input => {
                let slot =
                    settable_real_mut(&mut self.values, vr).expect("every input has a field");
                if *slot != value {
                    *slot = value;
                    // A step past this point and the derivative saved from
                    // the last step (FSAL) were taken with the old input.
                    // The outputs depend on the state only, not on the inputs.
                    self.restart_solver_here();
                }
                return Ok(());
            }
            _ => {
                *settable_real_mut(&mut self.values, vr)
                    .expect("every Real parameter has a field") = value
            }
        }
        if vr == var::NOISE_ACCELERATION || vr == var::NOISE_SEED {
            // Measurement only: the model and the solver are untouched.
            self.noise_changed = true;
        } else {
            self.parameters_changed = true;
        }
        Ok(())
    }

    /// The Integer variables, which the model keeps as counts, seeds and a
    /// method (checked integral and in range by the caller).
    fn set_integer_value(&mut self, vr: ValueReference, value: f64) {
        let values = &mut self.values;
        match vr {
            var::BEARING_BALL_COUNT => values.parameters.bearing.ball_count = value as usize,
            var::BEARING_SLIP_SEED => values.parameters.slip.seed = value as u64,
            var::NOISE_SEED => values.noise.seed = value as u64,
            var::SOLVER_METHOD => {
                values.method =
                    SolverMethod::from_code(value as i32).expect("checked against min and max")
            }
            _ => unreachable!("the table has these four Integer variables"),
        }
    }

    /// The value of an Integer variable, as a number.
    fn integer_value(&self, vr: ValueReference) -> f64 {
        let values = &self.values;
        match vr {
            var::BEARING_BALL_COUNT => values.parameters.bearing.ball_count as f64,
            var::BEARING_SLIP_SEED => values.parameters.slip.seed as f64,
            var::NOISE_SEED => values.noise.seed as f64,
            var::SOLVER_METHOD => values.method as i32 as f64,
            _ => unreachable!("the table has these four Integer variables"),
        }
    }

    /// The value of `v`, a variable of the table, as a number: what
    /// `get_real`, `get_integer` and `get_by_name` return once they have
    /// the variable.
    pub fn value(&self, v: &'static Variable) -> f64 {
        let vr = v.value_reference;
        if let Some(k) = v.state {
            return self.state[k];
        }
        if let Some(k) = v.derivative_of {
            return self.state_derivative(k);
        }
        match (v.causality, v.value_type) {
            (Causality::Local, _) => unreachable!("the local variables are states and derivatives"),
            (_, ValueType::Integer) => self.integer_value(vr),
            (Causality::Output, _) => {
                output_real(&self.outputs, vr).expect("every output has a field")
            }
            _ => {
                settable_real(&self.values, vr).expect("every Real parameter and input has a field")
            }
        }
    }
}

fn lookup(vr: ValueReference) -> Result<&'static Variable, SimError> {
    var::by_value_reference(vr).ok_or(SimError::UnknownValueReference(vr))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variable_is_readable_and_parameters_round_trip() {
        let mut sim = Simulation::new();
        for v in var::VARIABLES {
            let value = sim.get_by_name(v.name).unwrap();
            if let Some(start) = v.start {
                assert_eq!(value, start, "{}", v.name);
            }
            if matches!(v.causality, Causality::Parameter | Causality::Input) {
                let probe = match v.value_type {
                    ValueType::Integer => start_or(v, 9.0),
                    _ => v
                        .max
                        .unwrap_or(start_or(v, 1.0).abs() + 1e-3)
                        .min(start_or(v, 1.0).abs() * 1.5 + 1e-3),
                };
                sim.set_by_name(v.name, probe)
                    .unwrap_or_else(|e| panic!("{}: {e}", v.name));
                assert_eq!(sim.get_by_name(v.name).unwrap(), probe, "{}", v.name);
            }
        }
    }

    fn start_or(v: &Variable, default: f64) -> f64 {
        v.start.unwrap_or(default)
    }

    #[test]
    fn bad_values_are_refused_with_the_name() {
        let mut sim = Simulation::new();
        let e = sim.set_by_name("rotor.mass", -1.0).unwrap_err();
        assert!(e.to_string().contains("rotor.mass"), "{e}");
        let e = sim.set_by_name("bearing.ballCount", 2.0).unwrap_err();
        assert!(e.to_string().contains("bearing.ballCount"), "{e}");
        let e = sim.set_by_name("bearing1.outer.width", 0.0).unwrap_err();
        assert!(e.to_string().contains("bearing1.outer.width"), "{e}");
        assert!(sim.set_by_name("load.Fx", f64::NAN).is_err());
        assert!(matches!(
            sim.set_by_name("resonator1.ay", 1.0),
            Err(SimError::NotSettable { .. })
        ));
        assert!(matches!(
            sim.set_by_name("nope", 1.0),
            Err(SimError::UnknownName(_))
        ));
        sim.set_by_name("bearing.ballDiameter", 0.05).unwrap();
        let e = sim.initialize(0.0).unwrap_err();
        assert!(e.to_string().contains("bearing.ballDiameter"), "{e}");
    }
}
