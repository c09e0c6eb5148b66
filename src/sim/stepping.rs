//! The life of a simulation: initialization, communication steps (with
//! steps that pass communication points and the state read from their
//! continuous extension), parameter changes applied between steps, and
//! the outputs at each reported point.

use crate::model::{Model, State};
use crate::solver::{Landing, RotorBearingSystem, SelectedIntegrator};

use super::{NumericalFailure, Quantity, SimError, Simulation};

impl Simulation {
    /// Sets the start time and puts the system at rest, concentric
    /// (`docs/design/MODEL.md#initial-state-and-start-up-transient`),
    /// after checking that the parameters form a physical system.
    pub fn initialize(&mut self, start_time: f64) -> Result<(), SimError> {
        if !start_time.is_finite() {
            return Err(SimError::NotFinite {
                quantity: Quantity::StartTime,
                value: start_time,
            });
        }
        self.rebuild()?;
        self.time = start_time;
        self.state = crate::model::initial_state();
        self.solver.reset();
        self.restart_solver_here();
        self.refresh_outputs();
        self.next_validity_check = start_time;
        self.first_overload = None;
        self.overload_unreported = false;
        Ok(())
    }

    /// Integrates over [t, t + h] with the inputs held (or ramped at the rates
    /// set by [`Simulation::set_speed_rate`] and [`Simulation::set_force_rate`]
    /// from their values at t), to the state at exactly t + h.
    ///
    /// With held inputs and an integrator that has a continuous extension
    /// (Dormand–Prince), steps are not cut at t + h: the state there is read
    /// from the step that passes it, and the integrator stays ahead until
    /// an input, a parameter or the state is set.
    pub fn do_step(&mut self, h: f64) -> Result<(), SimError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(SimError::InvalidStepSize(h));
        }
        self.rebuild()?;
        let t_end = self.time + h;
        let ramped =
            self.values.inputs.speed_rate != 0.0 || self.values.inputs.force_rate != [0.0; 2];
        // Under solver.method auto the step size picks the integrator; the
        // other one starts from the reported point.
        let switched = self.solver.select_for_step(h);
        if ramped || switched {
            // A ramp restarts from the set value at this step's start, so
            // neither a step past it nor the derivative at the end of the
            // last step applies; a new integrator has neither.
            self.restart_solver_here();
        }
        self.values.inputs.reference_time = self.time;
        self.system.inputs = self.values.inputs;
        let landing = if ramped || self.exact_landing || !self.solver.has_dense_output() {
            Landing::Exact
        } else {
            Landing::Past
        };
        if self.solver_time < t_end {
            let result = self.solver.advance(
                &self.system,
                &mut self.solver_time,
                &mut self.solver_state,
                t_end,
                landing,
            );
            if let Err(e) = result {
                // Report the last good point.
                self.time = self.solver_time;
                self.state = self.solver_state;
                self.ahead = false;
                self.refresh_outputs();
                // An overloaded bearing is the likely cause: say so.
                return Err(SimError::NumericalFailure {
                    time: self.time,
                    cause: NumericalFailure::Solver {
                        error: e,
                        overload: self.system.model.overload(self.time, &self.state),
                    },
                });
            }
        }
        self.ahead = self.solver_time > t_end;
        self.state = match self.solver.dense_output() {
            Some(dense) if self.ahead => dense.at(t_end),
            _ => self.solver_state,
        };
        self.time = t_end;
        // The speed input was applied at the ramp's rate over the step; the
        // input value itself stays what the caller set.
        self.refresh_outputs();
        if !self.state.iter().all(|x| x.is_finite()) || !self.outputs_are_finite() {
            return Err(SimError::NumericalFailure {
                time: self.time,
                cause: NumericalFailure::NonFiniteResult,
            });
        }
        self.check_validity();
        Ok(())
    }

    /// Makes every integrator step end on the communication points (as
    /// under input ramps), or lets steps pass them (the default). For
    /// callers that need the integrator's own step ends, such as tests
    /// that walk its landings; not a variable of the FMU, and not saved in
    /// snapshots (a restored simulation lets steps pass).
    pub fn land_on_communication_points(&mut self, on: bool) {
        if on && self.ahead {
            self.restart_solver_here();
        }
        self.exact_landing = on;
    }

    /// Restarts the integrator from the reported point, dropping a step
    /// that passed it and the saved derivative (FSAL): the inputs, the
    /// parameters or the state changed there.
    pub(super) fn restart_solver_here(&mut self) {
        self.solver_time = self.time;
        self.solver_state = self.state;
        self.ahead = false;
        self.solver.invalidate();
    }

    /// Checks and applies parameter changes now instead of at the next step,
    /// and recomputes the outputs: a master that sets a tunable parameter
    /// between steps learns at once whether the model is still valid, and
    /// reads outputs of the new model before stepping.
    ///
    /// With nothing changed the outputs stay as the last step left them:
    /// inside a step they come from its continuous extension, and a fresh
    /// evaluation would differ from them in the last digits although the
    /// state did not change (an input set since then restarts the
    /// integrator, but the outputs do not depend on the inputs).
    pub fn apply_parameters(&mut self) -> Result<(), SimError> {
        let outputs_stale = self.parameters_changed || self.noise_changed;
        self.rebuild()?;
        if outputs_stale {
            self.refresh_outputs();
        }
        Ok(())
    }

    /// Replaces the state vector (a restart from a known point).
    pub fn set_state(&mut self, state: State) -> Result<(), SimError> {
        if let Some(&value) = state.iter().find(|x| !x.is_finite()) {
            return Err(SimError::NotFinite {
                quantity: Quantity::State,
                value,
            });
        }
        self.rebuild()?;
        self.state = state;
        self.restart_solver_here();
        self.refresh_outputs();
        Ok(())
    }

    pub(super) fn outputs_are_finite(&self) -> bool {
        let o = &self.outputs;
        o.pedestal_acceleration
            .iter()
            .flatten()
            .all(|x| x.is_finite())
            && o.resonator_acceleration.iter().all(|x| x.is_finite())
            && o.bearing_force.iter().flatten().all(|x| x.is_finite())
    }

    pub(super) fn refresh_outputs(&mut self) {
        let model = &self.system.model;
        self.outputs = match (self.solver.current_derivative(), self.solver.dense_output()) {
            // After a step that ended here the solver holds f(t, y) (FSAL).
            (Some(dy), _) if !self.ahead => model.outputs_from_derivative(&self.state, dy),
            // Inside a step that passed this point, the derivative of its
            // continuous extension stands in for f(t, y): it saves a model
            // evaluation per point (about 15 % of the work at 50–100 kHz
            // output); against the converged run the pedestals' 8–20 kHz
            // error is 0.26–0.39 % instead of 0.08–0.09 % (docs/results/BENCHMARKS.md).
            (_, Some(dense)) if self.ahead => {
                model.outputs_from_derivative(&self.state, &dense.derivative_at(self.time))
            }
            _ => model.outputs(self.time, &self.state, &self.values.inputs),
        };
        self.values.noise.apply(&mut self.outputs, self.time);
        self.noise_changed = false;
    }

    /// Rebuilds the model after parameter changes, checking them together.
    pub(super) fn rebuild(&mut self) -> Result<(), SimError> {
        if self.parameters_changed {
            // A step taken with the old parameters does not continue.
            self.restart_solver_here();
            let model = Model::new(self.values.parameters).map_err(SimError::InvalidParameters)?;
            self.system = RotorBearingSystem::new(model, self.values.inputs);
            if self.solver.method() != self.values.method {
                self.solver = SelectedIntegrator::new(self.values.method, self.values.solver);
            }
            self.solver.set_settings(self.values.solver);
            self.solver.system_changed();
            self.parameters_changed = false;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::model::{Outputs, STATE_COUNT};
    use crate::sim::test_cases::weight_outer;
    use crate::sim::{Quantity, SimError};
    use crate::solver::OdeSystem;

    #[test]
    fn a_state_vector_with_a_non_finite_entry_is_refused_with_the_value() {
        let mut sim = weight_outer();
        sim.initialize(0.0).unwrap();
        let before = *sim.state();
        let mut state = before;
        state[3] = f64::INFINITY;
        let e = sim.set_state(state).unwrap_err();
        assert_eq!(
            e,
            SimError::NotFinite {
                quantity: Quantity::State,
                value: f64::INFINITY
            }
        );
        assert_eq!(e.to_string(), "every state must be finite, got inf");
        assert_eq!(*sim.state(), before);
    }

    #[test]
    fn the_trajectory_does_not_depend_on_the_communication_grid() {
        // Dormand–Prince's steps are not cut at communication points, so a
        // fine and a coarse grid share the integrator's steps; the states
        // they report at a common point differ only by the rounding of the
        // point itself. (Under solver.method auto the coarse grid would go
        // to ETDRK4.)
        let dormand_prince = || {
            let mut sim = weight_outer();
            sim.set_by_name("solver.method", 0.0).unwrap();
            sim.initialize(0.0).unwrap();
            sim
        };
        let (mut fine, mut coarse) = (dormand_prince(), dormand_prince());
        for _ in 0..2500 {
            fine.do_step(2e-5).unwrap();
        }
        for _ in 0..50 {
            coarse.do_step(1e-3).unwrap();
        }
        assert!((fine.time() - 0.05).abs() < 1e-12);
        assert_eq!(
            fine.solver_stats().accepted_steps,
            coarse.solver_stats().accepted_steps
        );
        let scale = fine.system.error_scale().absolute;
        for i in 0..STATE_COUNT {
            let difference = (fine.state()[i] - coarse.state()[i]).abs();
            assert!(
                difference <= 1e-6 * scale[i] + 1e-12 * coarse.state()[i].abs(),
                "state {i}: {} vs {}",
                fine.state()[i],
                coarse.state()[i]
            );
        }
        // Once settled, the fine grid costs fewer steps than it has points.
        let before = fine.solver_stats().accepted_steps;
        for _ in 0..2500 {
            fine.do_step(2e-5).unwrap();
        }
        let steps = fine.solver_stats().accepted_steps - before;
        assert!(steps < 2500, "{steps} steps for 2500 points");
    }

    /// Inside a step the pedestal accelerations and the bearing forces come
    /// from the derivative of the continuous extension; they must agree with
    /// a fresh evaluation of the model at the reported state.
    #[test]
    fn outputs_inside_a_step_agree_with_a_fresh_evaluation() {
        let mut sim = weight_outer();
        for _ in 0..2500 {
            sim.do_step(2e-5).unwrap();
        }
        let signals = |o: &Outputs| {
            let [[p1x, p1y], [p2x, p2y]] = o.pedestal_acceleration;
            let [[f1x, f1y], [f2x, f2y]] = o.bearing_force;
            [p1x, p1y, p2x, p2y, f1x, f1y, f2x, f2y]
        };
        let (mut squared_error, mut squared_signal) = ([0.0; 8], [0.0; 8]);
        let mut inside = 0;
        for _ in 0..2500 {
            sim.do_step(2e-5).unwrap();
            if !sim.ahead {
                continue;
            }
            inside += 1;
            let fresh = sim
                .system
                .model
                .outputs(sim.time, &sim.state, &sim.values.inputs);
            for (k, (a, b)) in signals(&sim.outputs)
                .into_iter()
                .zip(signals(&fresh))
                .enumerate()
            {
                squared_error[k] += (a - b) * (a - b);
                squared_signal[k] += b * b;
            }
        }
        assert!(inside > 1000, "{inside} of 2500 points inside a step");
        // Measured: at most 2e-6 (pedestal 1, x); the band signal is about a
        // thousandth of the raw one, so this is the 0.2 % scale of the band
        // errors in docs/results/BENCHMARKS.md.
        for k in 0..8 {
            let relative = (squared_error[k] / squared_signal[k]).sqrt();
            assert!(
                relative < 1e-5,
                "signal {k}: relative rms difference {relative:e}"
            );
        }
    }

    #[test]
    fn a_changed_input_restarts_the_integrator_at_the_reported_point() {
        let mut sim = weight_outer();
        while !sim.ahead {
            sim.do_step(2e-5).unwrap();
        }
        let (time, state) = (sim.time(), *sim.state());
        // The same value changes nothing.
        sim.set_by_name("load.Fx", 0.0).unwrap();
        assert!(sim.ahead);
        sim.set_by_name("load.Fx", 50.0).unwrap();
        assert!(!sim.ahead);
        assert_eq!((sim.solver_time, sim.solver_state), (time, state));
        assert!(sim.solver.current_derivative().is_none());
        sim.do_step(2e-5).unwrap();
        assert!(sim.state().iter().all(|x| x.is_finite()));
    }
}
