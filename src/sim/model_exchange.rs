//! What a Model Exchange master needs from a [`Simulation`] (FMI 2.0
//! section 3): time and the 18 continuous states set from outside, the
//! derivatives of Eq. 4 at (t, x) with the inputs as set, the nominal
//! values of the states, the event indicators of
//! `model::event_indicators`, and directional derivatives from the exact
//! Jacobian of `model::jacobian`.
//!
//! The inputs are held at the values set: a Model Exchange master sets
//! them at every point where it evaluates the derivatives, and FMI 2.0 has
//! no input derivatives for Model Exchange, so the α term of the unbalance
//! force (`docs/design/MODEL.md#unbalance-force-under-varying-speed`) is 0 here unless a co-simulation ramp was set.

use super::{NumericalFailure, Quantity, SimError, Simulation};
use crate::model::structure::{INPUT_FORCE_X, INPUT_FORCE_Y, INPUT_SPEED};
use crate::model::{Jacobian, State, EVENT_INDICATOR_COUNT, STATE_COUNT};
use crate::solver::OdeSystem;
use crate::variables::{self as var, Causality, ValueReference, Variable, STATE_NAMES};

impl Simulation {
    /// `fmi2SetTime`: the time at which the following evaluations apply.
    pub fn set_time(&mut self, time: f64) -> Result<(), SimError> {
        if !time.is_finite() {
            return Err(SimError::NotFinite {
                quantity: Quantity::Time,
                value: time,
            });
        }
        if time != self.time {
            self.time = time;
            self.restart_solver_here();
            self.refresh_outputs();
        }
        Ok(())
    }

    /// `fmi2SetContinuousStates`: every state must be finite; a refused
    /// vector changes nothing and the message names the first bad state.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), SimError> {
        if x.len() != STATE_COUNT {
            return Err(SimError::StateCount { given: x.len() });
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(SimError::NotFinite {
                quantity: Quantity::ContinuousState {
                    index: k,
                    name: STATE_NAMES[k],
                },
                value: x[k],
            });
        }
        self.rebuild()?;
        self.state = State::from_column_slice(x);
        self.restart_solver_here();
        self.refresh_outputs();
        Ok(())
    }

    /// dx/dt = f(t, x, u) of Eq. 4 at the current time, states and inputs.
    pub fn state_derivatives(&mut self) -> Result<State, SimError> {
        self.rebuild()?;
        let mut dx = State::zeros();
        self.system
            .model
            .derivatives(self.time, &self.state, &self.values.inputs, &mut dx);
        if let Some(k) = dx.iter().position(|v| !v.is_finite()) {
            return Err(SimError::NumericalFailure {
                time: self.time,
                cause: NumericalFailure::NonFiniteDerivative {
                    state: STATE_NAMES[k],
                    value: dx[k],
                },
            });
        }
        Ok(dx)
    }

    /// Row k of [`Simulation::state_derivatives`], for `der(x)` variables
    /// (the model as last built: setters rebuild it).
    pub(super) fn state_derivative(&self, k: usize) -> f64 {
        let mut dx = State::zeros();
        self.system
            .model
            .derivatives(self.time, &self.state, &self.values.inputs, &mut dx);
        dx[k]
    }

    /// The nominal magnitude of each state (`fmi2GetNominalsOfContinuousStates`):
    /// the sizes below which the co-simulation solver measures errors
    /// absolutely (10 nm for displacements, the deflection of a 3e-3 m/s²
    /// band signal for the resonators, 1 rad for the angles), so that a
    /// master using atol = rtol × nominal, as fmpy's CVode does, controls
    /// the error much as the internal solver does.
    pub fn state_nominals(&mut self) -> Result<State, SimError> {
        self.rebuild()?;
        Ok(self.system.error_scale().absolute)
    }

    /// The event indicators at the current state (`fmi2GetEventIndicators`).
    pub fn event_indicators(&mut self) -> Result<[f64; EVENT_INDICATOR_COUNT], SimError> {
        self.rebuild()?;
        let mut z = [0.0; EVENT_INDICATOR_COUNT];
        self.system.model.event_indicators(&self.state, &mut z);
        Ok(z)
    }

    /// The exact Jacobian at the current time, states and inputs.
    pub fn jacobian(&mut self) -> Result<Jacobian, SimError> {
        self.rebuild()?;
        Ok(self
            .system
            .model
            .jacobian(self.time, &self.state, &self.values.inputs))
    }

    /// `fmi2GetDirectionalDerivative`: Σ_k ∂v_unknown/∂v_known,k · seed_k
    /// for each unknown, where the knowns are continuous states or inputs
    /// and the unknowns are state derivatives or outputs, all given by
    /// value reference.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        result: &mut [f64],
    ) -> Result<(), SimError> {
        // The direction in (states, inputs).
        let mut dx = State::zeros();
        let mut du = [0.0; 3];
        for (&vr, &s) in knowns.iter().zip(seed) {
            let v = lookup(vr)?;
            if !s.is_finite() {
                return Err(SimError::NotFinite {
                    quantity: Quantity::Seed(v.name),
                    value: s,
                });
            }
            match (v.state, input_bit(v)) {
                (Some(k), _) => dx[k] += s,
                (None, Some(bit)) => du[bit.trailing_zeros() as usize] += s,
                _ => return Err(SimError::NotAKnown { name: v.name }),
            }
        }
        let j = self.jacobian()?;
        let d_derivative = j.states * dx + j.inputs * nalgebra::Vector3::from(du);
        let d_force = j.bearing_forces * dx;
        for (&vr, out) in unknowns.iter().zip(result.iter_mut()) {
            let v = lookup(vr)?;
            *out = match (v.derivative_of, v.state) {
                (Some(k), _) => d_derivative[k],
                // rotor.x, rotor.y, shaft.angle: outputs that are states.
                (None, Some(k)) if v.causality == Causality::Output => dx[k],
                _ if v.causality == Causality::Output => {
                    self.output_direction(v, &d_derivative, &d_force, &dx)
                }
                _ => return Err(SimError::NotAnUnknown { name: v.name }),
            };
        }
        Ok(())
    }

    /// The directional derivative of an output that is not a state, from
    /// the derivative's and the bearing forces' directions.
    fn output_direction(
        &self,
        v: &Variable,
        d_derivative: &State,
        d_force: &nalgebra::Vector4<f64>,
        dx: &State,
    ) -> f64 {
        use crate::model::state::{PEDESTAL_X, PEDESTAL_Y, RESONATOR_DEFLECTION, VELOCITY};
        let supports = &self.values.parameters.supports;
        let resonator = |i: usize| {
            let s = &supports[i];
            let r = RESONATOR_DEFLECTION[i];
            -(s.resonator_stiffness * dx[r] + s.resonator_damping * dx[r + VELOCITY])
                / s.resonator_mass_kg
        };
        match v.value_reference {
            var::PEDESTAL1_AX => d_derivative[PEDESTAL_X[0] + VELOCITY],
            var::PEDESTAL1_AY => d_derivative[PEDESTAL_Y[0] + VELOCITY],
            var::PEDESTAL2_AX => d_derivative[PEDESTAL_X[1] + VELOCITY],
            var::PEDESTAL2_AY => d_derivative[PEDESTAL_Y[1] + VELOCITY],
            var::RESONATOR1_AY => resonator(0),
            var::RESONATOR2_AY => resonator(1),
            var::BEARING1_FX => d_force[0],
            var::BEARING1_FY => d_force[1],
            var::BEARING2_FX => d_force[2],
            var::BEARING2_FY => d_force[3],
            _ => unreachable!("every output that is not a state is listed"),
        }
    }
}

fn lookup(vr: ValueReference) -> Result<&'static Variable, SimError> {
    var::by_value_reference(vr).ok_or(SimError::UnknownValueReference(vr))
}

/// The input bit of `model::structure` for an input variable.
fn input_bit(v: &Variable) -> Option<u8> {
    match v.value_reference {
        var::SHAFT_SPEED => Some(INPUT_SPEED),
        var::LOAD_FX => Some(INPUT_FORCE_X),
        var::LOAD_FY => Some(INPUT_FORCE_Y),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn states_round_trip_and_derivatives_are_the_models() {
        let mut sim = Simulation::new();
        sim.initialize(0.0).unwrap();
        let mut x = [0.0; STATE_COUNT];
        x[1] = -1.3e-5;
        x[17] = 0.4;
        x[16] = 1.1;
        sim.set_time(0.25).unwrap();
        sim.set_continuous_states(&x).unwrap();
        assert_eq!(sim.state().as_slice(), &x);
        let dx = sim.state_derivatives().unwrap();
        let mut expected = State::zeros();
        let model = sim.model().unwrap().clone();
        let inputs = crate::model::Inputs::held(20.0, [0.0; 2]);
        model.derivatives(0.25, &State::from_column_slice(&x), &inputs, &mut expected);
        assert_eq!(dx, expected);
        for k in 0..STATE_COUNT {
            let v = var::derivative_of_state(k);
            assert_eq!(
                sim.get_real(v.value_reference).unwrap(),
                dx[k],
                "{}",
                v.name
            );
            assert_eq!(
                sim.get_real(var::of_state(k).value_reference).unwrap(),
                x[k]
            );
        }
        // The outputs follow the new states.
        assert_eq!(sim.get_real(var::ROTOR_Y).unwrap(), -1.3e-5);
        assert!(sim.get_real(var::BEARING1_FY).unwrap() < -1.0);
    }

    #[test]
    fn bad_states_and_references_are_refused_with_names() {
        let mut sim = Simulation::new();
        let mut x = [0.0; STATE_COUNT];
        x[12] = f64::NAN;
        let e = sim.set_continuous_states(&x).unwrap_err().to_string();
        assert!(
            e.contains("resonator1.deflectionRate") && e.contains("NaN"),
            "{e}"
        );
        assert!(sim.set_continuous_states(&x[..17]).is_err());
        assert!(sim.set_time(f64::INFINITY).is_err());
        let e = sim.set_real(var::DER_ROTOR_X, 1.0).unwrap_err().to_string();
        assert!(e.contains("der(rotor.x)"), "{e}");
        let mut out = [0.0];
        let e = sim
            .directional_derivative(&[var::DER_ROTOR_VX], &[var::ROTOR_MASS], &[1.0], &mut out)
            .unwrap_err()
            .to_string();
        assert!(e.contains("rotor.mass"), "{e}");
        let e = sim
            .directional_derivative(&[var::SHAFT_SPEED], &[var::ROTOR_Y], &[1.0], &mut out)
            .unwrap_err()
            .to_string();
        assert!(e.contains("shaft.speed"), "{e}");
    }

    /// Directional derivatives of outputs and derivatives against central
    /// differences of the values read by reference.
    #[test]
    fn directional_derivatives_match_differences_of_the_variables() {
        let mut sim = Simulation::new();
        sim.initialize(0.0).unwrap();
        let mut x = [0.0; STATE_COUNT];
        x[0] = 1e-6;
        x[1] = -1.35e-5;
        x[3] = -1e-6;
        x[4] = 1e-10;
        x[12] = 1e-6;
        x[16] = 0.7;
        x[17] = 0.9;
        sim.set_continuous_states(&x).unwrap();
        let unknowns: Vec<ValueReference> = var::VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output || v.derivative_of.is_some())
            .map(|v| v.value_reference)
            .collect();
        for (known, h) in [
            (var::ROTOR_Y, 1e-11),
            (var::CAGE_ANGLE, 1e-7),
            (var::SHAFT_ANGLE, 1e-7),
            (var::RESONATOR1_DEFLECTION_RATE, 1e-6),
            (var::SHAFT_SPEED, 1e-5),
        ] {
            let mut exact = vec![0.0; unknowns.len()];
            sim.directional_derivative(&unknowns, &[known], &[1.0], &mut exact)
                .unwrap();
            let read = |sim: &mut Simulation, delta: f64| -> Vec<f64> {
                let v = var::by_value_reference(known).unwrap();
                if let Some(k) = v.state {
                    let mut shifted = x;
                    shifted[k] += delta;
                    sim.set_continuous_states(&shifted).unwrap();
                } else {
                    sim.set_real(known, 20.0 + delta).unwrap();
                }
                let values = unknowns.iter().map(|&u| sim.get_real(u).unwrap()).collect();
                sim.set_continuous_states(&x).unwrap();
                sim.set_real(var::SHAFT_SPEED, 20.0).unwrap();
                values
            };
            let plus = read(&mut sim, h);
            let minus = read(&mut sim, -h);
            for (i, &u) in unknowns.iter().enumerate() {
                let fd = (plus[i] - minus[i]) / (2.0 * h);
                let noise = 1e4 * f64::EPSILON * plus[i].abs().max(minus[i].abs()) / h;
                assert!(
                    (fd - exact[i]).abs() <= 1e-5 * exact[i].abs() + noise,
                    "d {} / d {}: exact {}, differences {fd}",
                    var::by_value_reference(u).unwrap().name,
                    var::by_value_reference(known).unwrap().name,
                    exact[i]
                );
            }
        }
    }
}
