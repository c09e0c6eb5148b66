//! The simulation instance: parameters, inputs, state and solver behind one
//! safe API, addressed by the variable table's value references. The CLI and
//! the FMI boundary both drive the model only through [`Simulation`].

use std::fmt;

mod model_exchange;
mod noise;
mod snapshot;

pub use noise::MeasurementNoise;

use crate::model::parameters::Parameters;
use crate::model::{
    BallLoads, BearingGeometry, Defect, Inputs, Model, Outputs, Overload, RaceDefects, Rotor, Slip,
    State, Support,
};
use crate::solver::{
    Integrator, Landing, RotorBearingSystem, SolverMethod, SolverSettings, SolverStats,
};
use crate::variables::{self as var, Causality, ValueReference, ValueType, Variable};
#[cfg(test)]
use crate::{model::STATE_COUNT, solver::OdeSystem};

/// Why a call on a [`Simulation`] was refused or failed.
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// No variable has this value reference.
    UnknownValueReference(ValueReference),
    /// No variable has this name.
    UnknownName(String),
    /// The variable exists but is of another type than the call.
    WrongType {
        name: &'static str,
        expected: ValueType,
    },
    /// The variable cannot be set (an output).
    NotSettable { name: &'static str },
    /// A continuous state or state derivative: set only through the
    /// Model Exchange state vector.
    LocalNotSettable { name: &'static str },
    /// The value is outside what the variable accepts; the message says why.
    InvalidValue {
        name: &'static str,
        value: f64,
        reason: String,
    },
    /// The parameters do not describe a physical system together.
    InvalidParameters(String),
    /// A communication step size that is not a positive finite number.
    InvalidStepSize(f64),
    /// The integration failed; the instance holds the last good point.
    NumericalFailure { time: f64, reason: String },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::UnknownValueReference(vr) => write!(f, "unknown value reference {vr}"),
            SimError::UnknownName(name) => write!(f, "unknown variable name '{name}'"),
            SimError::WrongType { name, expected } => write!(f, "{name} is of type {expected:?}"),
            SimError::NotSettable { name } => write!(f, "{name} is an output and cannot be set"),
            SimError::LocalNotSettable { name } => write!(
                f,
                "{name} is a continuous state or state derivative and cannot be set as a variable (Model Exchange sets the states with fmi2SetContinuousStates)"
            ),
            SimError::InvalidValue { reason, .. } => write!(f, "{reason}"),
            SimError::InvalidParameters(reason) => write!(f, "invalid parameters: {reason}"),
            SimError::InvalidStepSize(h) => write!(
                f,
                "communication step size must be a positive finite number, got {h}"
            ),
            SimError::NumericalFailure { time, reason } => {
                write!(f, "integration failed at t = {time} s: {reason}")
            }
        }
    }
}

impl std::error::Error for SimError {}

/// One simulated rotor-bearing system.
#[derive(Debug, Clone)]
pub struct Simulation {
    parameters: Parameters,
    settings: SolverSettings,
    inputs: Inputs,
    system: RotorBearingSystem,
    solver: Integrator,
    /// The `solver.method` set; the solver follows at the next rebuild.
    method: SolverMethod,
    /// The reported point: the last communication point and the state there.
    time: f64,
    state: State,
    /// Where the integrator is: the reported point, or, when `ahead`, the
    /// end of a step that passed it; the reported state was then read from
    /// that step's continuous extension. While the inputs stay as they are,
    /// the next communication points inside that step cost no step at all.
    solver_time: f64,
    solver_state: State,
    ahead: bool,
    /// Steps always end on the communication points (see
    /// [`Simulation::land_on_communication_points`]).
    exact_landing: bool,
    outputs: Outputs,
    /// Noise added to the acceleration outputs (not to the states).
    noise: MeasurementNoise,
    /// Parameters changed since `system` was built.
    parameters_changed: bool,
    /// The noise settings changed since the outputs were computed.
    noise_changed: bool,
    /// When the bearings are next checked against the model's range
    /// ([`crate::model::validity`]), the first overload found since the
    /// start, and whether it still has to be reported. Not saved in FMU
    /// states: a restored instance checks afresh.
    next_validity_check: f64,
    first_overload: Option<Overload>,
    overload_unreported: bool,
}

/// How often the bearings are checked against the model's range [s of
/// simulated time]. A check computes every ball's load: 200–240 ns
/// (measured on the weight-dominant case), which at every 50 kHz sample
/// would add about a fifth to the run time; every 10 ms it adds 0.05 %
/// there and 0.3 % to ETDRK4 at 1 kHz. An overload the inputs cause lasts
/// longer than this.
const VALIDITY_CHECK_INTERVAL_S: f64 = 0.01;

impl Default for Simulation {
    fn default() -> Self {
        Self::new()
    }
}

impl Simulation {
    /// A simulation with every variable at its start value, at rest at t = 0.
    pub fn new() -> Self {
        let blank_defect = Defect {
            depth_m: 0.0,
            width_rad: 1.0,
            angle_rad: 0.0,
        };
        let blank_support = Support {
            pedestal_mass_kg: 1.0,
            pedestal_stiffness: 1.0,
            pedestal_damping: 0.0,
            resonator_mass_kg: 1.0,
            resonator_stiffness: 1.0,
            resonator_damping: 0.0,
        };
        let parameters = Parameters {
            rotor: Rotor {
                mass_kg: 1.0,
                damping: 0.0,
                stiffness: 0.0,
                unbalance_mass_kg: 0.0,
                unbalance_eccentricity_m: 0.0,
                gravity: [0.0; 2],
            },
            bearing: BearingGeometry {
                pitch_diameter_m: 1.0,
                ball_diameter_m: 0.1,
                ball_count: 8,
                contact_stiffness: 1.0,
                clearance_m: 0.0,
            },
            supports: [blank_support; 2],
            defects: [RaceDefects {
                outer: blank_defect,
                inner: blank_defect,
            }; 2],
            slip: Slip {
                relative_rms: 0.0,
                seed: 0,
            },
        };
        let model = Model::new(parameters).expect("placeholder parameters are valid");
        let inputs = Inputs::held(0.0, [0.0; 2]);
        // Placeholders: every value is overwritten by the table's start values below.
        let settings = SolverSettings {
            tolerance: 1e-3,
            max_step: 0.0,
        };
        let mut sim = Simulation {
            parameters,
            settings,
            inputs,
            system: RotorBearingSystem::new(model, inputs),
            solver: Integrator::new(SolverMethod::DormandPrince, settings),
            method: SolverMethod::DormandPrince,
            time: 0.0,
            state: crate::model::initial_state(),
            solver_time: 0.0,
            solver_state: crate::model::initial_state(),
            ahead: false,
            exact_landing: false,
            outputs: Outputs::default(),
            noise: MeasurementNoise { rms: 0.0, seed: 0 },
            parameters_changed: true,
            noise_changed: false,
            next_validity_check: 0.0,
            first_overload: None,
            overload_unreported: false,
        };
        for v in var::VARIABLES {
            if let Some(start) = v.start {
                sim.set_value(v, start)
                    .expect("start values of the variable table are valid");
            }
        }
        sim.rebuild()
            .expect("start values of the variable table form a valid model");
        sim
    }

    /// Returns to the state of [`Simulation::new`].
    pub fn reset(&mut self) {
        *self = Simulation::new();
    }

    /// The current time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Sets the start time and puts the system at rest, concentric (NOTES.md),
    /// after checking that the parameters form a physical system.
    pub fn initialize(&mut self, start_time: f64) -> Result<(), SimError> {
        if !start_time.is_finite() {
            return Err(SimError::InvalidValue {
                name: "startTime",
                value: start_time,
                reason: format!("start time must be finite, got {start_time}"),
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
        let ramped = self.inputs.speed_rate != 0.0 || self.inputs.force_rate != [0.0; 2];
        if ramped {
            // A ramp restarts from the set value at this step's start, so
            // neither a step past it nor the derivative at the end of the
            // last step applies.
            self.restart_solver_here();
        }
        self.inputs.reference_time = self.time;
        self.system.inputs = self.inputs;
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
                let reason = match self.system.model.overload(self.time, &self.state) {
                    Some(overload) => format!("{e}; {overload}"),
                    None => e.to_string(),
                };
                return Err(SimError::NumericalFailure {
                    time: self.time,
                    reason,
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
                reason: "the state or the outputs became non-finite".to_string(),
            });
        }
        self.check_validity();
        Ok(())
    }

    /// Checks the bearings against the model's range every
    /// [`VALIDITY_CHECK_INTERVAL_S`] until the first overload.
    fn check_validity(&mut self) {
        if self.first_overload.is_some() || self.time < self.next_validity_check {
            return;
        }
        self.next_validity_check = self.time + VALIDITY_CHECK_INTERVAL_S;
        if let Some(overload) = self.system.model.overload(self.time, &self.state) {
            self.first_overload = Some(overload);
            self.overload_unreported = true;
        }
    }

    /// The first time since the start that a bearing was found past the
    /// model's range (a ball deformed by more than 1 % of its diameter, see
    /// [`crate::model::validity`]); the bearings are checked every 10 ms of
    /// simulated time.
    pub fn first_overload(&self) -> Option<Overload> {
        self.first_overload
    }

    /// [`Simulation::first_overload`] once, at the first call after it was
    /// found: what the FMU reports with fmi2Warning.
    pub fn take_overload(&mut self) -> Option<Overload> {
        if !self.overload_unreported {
            return None;
        }
        self.overload_unreported = false;
        self.first_overload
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
    fn restart_solver_here(&mut self) {
        self.solver_time = self.time;
        self.solver_state = self.state;
        self.ahead = false;
        self.solver.invalidate();
    }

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
    /// force, NOTES.md); 0 holds the speed constant over each step.
    pub fn set_speed_rate(&mut self, rate_rad_s2: f64) -> Result<(), SimError> {
        if !rate_rad_s2.is_finite() {
            return Err(SimError::InvalidValue {
                name: "shaft.speed",
                value: rate_rad_s2,
                reason: format!("the derivative of shaft.speed must be finite, got {rate_rad_s2}"),
            });
        }
        if self.inputs.speed_rate != rate_rad_s2 {
            self.inputs.speed_rate = rate_rad_s2;
            self.restart_solver_here();
        }
        Ok(())
    }

    /// dF/dt of the external load (x, y) applied over the following steps,
    /// from the load set at each step's start; 0 holds the load.
    pub fn set_force_rate(&mut self, rate_n_s: [f64; 2]) -> Result<(), SimError> {
        for (rate, name) in rate_n_s.iter().zip(["load.Fx", "load.Fy"]) {
            if !rate.is_finite() {
                return Err(SimError::InvalidValue {
                    name,
                    value: *rate,
                    reason: format!("the derivative of {name} must be finite, got {rate}"),
                });
            }
        }
        if self.inputs.force_rate != rate_n_s {
            self.inputs.force_rate = rate_n_s;
            self.restart_solver_here();
        }
        Ok(())
    }

    /// The input ramps in effect: (dω/dt [rad/s²], dF/dt (x, y) [N/s]).
    pub fn input_rates(&self) -> (f64, [f64; 2]) {
        (self.inputs.speed_rate, self.inputs.force_rate)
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

    /// The current outputs.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// The state vector at the current time (see [`crate::model::state`]
    /// for its layout).
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Replaces the state vector (a restart from a known point).
    pub fn set_state(&mut self, state: State) -> Result<(), SimError> {
        if !state.iter().all(|x| x.is_finite()) {
            return Err(SimError::InvalidValue {
                name: "state",
                value: f64::NAN,
                reason: "every state must be finite".to_string(),
            });
        }
        self.rebuild()?;
        self.state = state;
        self.restart_solver_here();
        self.refresh_outputs();
        Ok(())
    }

    /// The validated model the solver integrates.
    pub fn model(&mut self) -> Result<&Model, SimError> {
        self.rebuild()?;
        Ok(&self.system.model)
    }

    /// The contact force of each ball of bearing 0 or 1 at the current state.
    pub fn ball_loads(&mut self, bearing: usize) -> Result<BallLoads, SimError> {
        let state = self.state;
        Ok(self.model()?.ball_loads(&state, bearing.min(1)))
    }

    /// Work counters of the integrator.
    pub fn solver_stats(&self) -> SolverStats {
        self.solver.stats()
    }

    fn outputs_are_finite(&self) -> bool {
        let o = &self.outputs;
        o.pedestal_acceleration
            .iter()
            .flatten()
            .all(|x| x.is_finite())
            && o.resonator_acceleration.iter().all(|x| x.is_finite())
            && o.bearing_force.iter().flatten().all(|x| x.is_finite())
    }

    fn refresh_outputs(&mut self) {
        let model = &self.system.model;
        self.outputs = match (self.solver.current_derivative(), self.solver.dense_output()) {
            // After a step that ended here the solver holds f(t, y) (FSAL).
            (Some(dy), _) if !self.ahead => model.outputs_from_derivative(&self.state, dy),
            // Inside a step that passed this point, the derivative of its
            // continuous extension stands in for f(t, y): it saves a model
            // evaluation per point (about 15 % of the work at 50–100 kHz
            // output); against the converged run the pedestals' 8–20 kHz
            // error is 0.26–0.39 % instead of 0.08–0.09 % (docs/BENCHMARKS.md).
            (_, Some(dense)) if self.ahead => {
                model.outputs_from_derivative(&self.state, &dense.derivative_at(self.time))
            }
            _ => model.outputs(self.time, &self.state, &self.inputs),
        };
        self.noise.apply(&mut self.outputs, self.time);
        self.noise_changed = false;
    }

    /// Rebuilds the model after parameter changes, checking them together.
    fn rebuild(&mut self) -> Result<(), SimError> {
        if self.parameters_changed {
            // A step taken with the old parameters does not continue.
            self.restart_solver_here();
            let model = Model::new(self.parameters)
                .map_err(|e| SimError::InvalidParameters(e.to_string()))?;
            self.system = RotorBearingSystem::new(model, self.inputs);
            if self.solver.method() != self.method {
                self.solver = Integrator::new(self.method, self.settings);
            }
            self.solver.set_settings(self.settings);
            self.solver.system_changed();
            self.parameters_changed = false;
        }
        Ok(())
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
        v.check_value(value)
            .map_err(|reason| SimError::InvalidValue {
                name: v.name,
                value,
                reason,
            })?;
        if v.causality == Causality::Input {
            let slot = self
                .input_slot(v.value_reference)
                .expect("every input has a slot");
            if *slot != value {
                *slot = value;
                // A step past this point and the derivative saved from the
                // last step (FSAL) were taken with the old input. The
                // outputs depend on the state only, not on the inputs.
                self.restart_solver_here();
            }
            return Ok(());
        }
        if v.value_reference == var::NOISE_ACCELERATION {
            // Measurement only: the model and the solver are untouched.
            self.noise.rms = value;
            self.noise_changed = true;
            return Ok(());
        } else if v.value_reference == var::NOISE_SEED {
            self.noise.seed = value as u64;
            self.noise_changed = true;
            return Ok(());
        } else if v.value_reference == var::BEARING_BALL_COUNT {
            self.parameters.bearing.ball_count = value as usize;
        } else if v.value_reference == var::BEARING_SLIP_SEED {
            self.parameters.slip.seed = value as u64;
        } else if v.value_reference == var::SOLVER_METHOD {
            self.method = SolverMethod::from_code(value as i32).expect("checked against min/max");
        } else {
            *self
                .parameter_slot(v.value_reference)
                .expect("every Real parameter has a slot") = value;
        }
        self.parameters_changed = true;
        Ok(())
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
        match v.causality {
            Causality::Output => output_value(&self.outputs, vr),
            Causality::Local => unreachable!("the local variables are states and derivatives"),
            Causality::Input => match vr {
                var::SHAFT_SPEED => self.inputs.speed_rad_s,
                var::LOAD_FX => self.inputs.force_n[0],
                var::LOAD_FY => self.inputs.force_n[1],
                _ => unreachable!("inputs are speed and load"),
            },
            _ if vr == var::BEARING_BALL_COUNT => self.parameters.bearing.ball_count as f64,
            _ if vr == var::BEARING_SLIP_SEED => self.parameters.slip.seed as f64,
            _ if vr == var::NOISE_ACCELERATION => self.noise.rms,
            _ if vr == var::NOISE_SEED => self.noise.seed as f64,
            _ if vr == var::SOLVER_METHOD => self.method as i32 as f64,
            _ => {
                // One mapping serves reading and writing: look the slot up
                // in a copy (a few hundred bytes) rather than write it twice.
                let (mut parameters, mut settings) = (self.parameters, self.settings);
                *slot_of(&mut parameters, &mut settings, vr)
                    .expect("every Real parameter has a slot")
            }
        }
    }

    fn input_slot(&mut self, vr: ValueReference) -> Option<&mut f64> {
        match vr {
            var::SHAFT_SPEED => Some(&mut self.inputs.speed_rad_s),
            var::LOAD_FX => Some(&mut self.inputs.force_n[0]),
            var::LOAD_FY => Some(&mut self.inputs.force_n[1]),
            _ => None,
        }
    }

    fn parameter_slot(&mut self, vr: ValueReference) -> Option<&mut f64> {
        slot_of(&mut self.parameters, &mut self.settings, vr)
    }
}

fn lookup(vr: ValueReference) -> Result<&'static Variable, SimError> {
    var::by_value_reference(vr).ok_or(SimError::UnknownValueReference(vr))
}

/// Where each Real parameter of the variable table lives.
fn slot_of<'a>(
    p: &'a mut Parameters,
    s: &'a mut SolverSettings,
    vr: ValueReference,
) -> Option<&'a mut f64> {
    let [b1, b2] = &mut p.defects;
    let [s1, s2] = &mut p.supports;
    Some(match vr {
        var::ROTOR_MASS => &mut p.rotor.mass_kg,
        var::ROTOR_DAMPING => &mut p.rotor.damping,
        var::ROTOR_STIFFNESS => &mut p.rotor.stiffness,
        var::UNBALANCE_MASS => &mut p.rotor.unbalance_mass_kg,
        var::UNBALANCE_ECCENTRICITY => &mut p.rotor.unbalance_eccentricity_m,
        var::GRAVITY_X => &mut p.rotor.gravity[0],
        var::GRAVITY_Y => &mut p.rotor.gravity[1],
        var::BEARING_PITCH_DIAMETER => &mut p.bearing.pitch_diameter_m,
        var::BEARING_BALL_DIAMETER => &mut p.bearing.ball_diameter_m,
        var::BEARING_CONTACT_STIFFNESS => &mut p.bearing.contact_stiffness,
        var::BEARING_CLEARANCE => &mut p.bearing.clearance_m,
        var::BEARING_SLIP => &mut p.slip.relative_rms,
        var::PEDESTAL1_MASS => &mut s1.pedestal_mass_kg,
        var::PEDESTAL1_STIFFNESS => &mut s1.pedestal_stiffness,
        var::PEDESTAL1_DAMPING => &mut s1.pedestal_damping,
        var::PEDESTAL2_MASS => &mut s2.pedestal_mass_kg,
        var::PEDESTAL2_STIFFNESS => &mut s2.pedestal_stiffness,
        var::PEDESTAL2_DAMPING => &mut s2.pedestal_damping,
        var::RESONATOR1_MASS => &mut s1.resonator_mass_kg,
        var::RESONATOR1_STIFFNESS => &mut s1.resonator_stiffness,
        var::RESONATOR1_DAMPING => &mut s1.resonator_damping,
        var::RESONATOR2_MASS => &mut s2.resonator_mass_kg,
        var::RESONATOR2_STIFFNESS => &mut s2.resonator_stiffness,
        var::RESONATOR2_DAMPING => &mut s2.resonator_damping,
        var::BEARING1_OUTER_DEPTH => &mut b1.outer.depth_m,
        var::BEARING1_OUTER_WIDTH => &mut b1.outer.width_rad,
        var::BEARING1_OUTER_ANGLE => &mut b1.outer.angle_rad,
        var::BEARING1_INNER_DEPTH => &mut b1.inner.depth_m,
        var::BEARING1_INNER_WIDTH => &mut b1.inner.width_rad,
        var::BEARING1_INNER_ANGLE => &mut b1.inner.angle_rad,
        var::BEARING2_OUTER_DEPTH => &mut b2.outer.depth_m,
        var::BEARING2_OUTER_WIDTH => &mut b2.outer.width_rad,
        var::BEARING2_OUTER_ANGLE => &mut b2.outer.angle_rad,
        var::BEARING2_INNER_DEPTH => &mut b2.inner.depth_m,
        var::BEARING2_INNER_WIDTH => &mut b2.inner.width_rad,
        var::BEARING2_INNER_ANGLE => &mut b2.inner.angle_rad,
        var::SOLVER_TOLERANCE => &mut s.tolerance,
        var::SOLVER_MAX_STEP => &mut s.max_step,
        _ => return None,
    })
}

/// The value of an output variable.
fn output_value(o: &Outputs, vr: ValueReference) -> f64 {
    match vr {
        var::PEDESTAL1_AX => o.pedestal_acceleration[0][0],
        var::PEDESTAL1_AY => o.pedestal_acceleration[0][1],
        var::PEDESTAL2_AX => o.pedestal_acceleration[1][0],
        var::PEDESTAL2_AY => o.pedestal_acceleration[1][1],
        var::RESONATOR1_AY => o.resonator_acceleration[0],
        var::RESONATOR2_AY => o.resonator_acceleration[1],
        var::BEARING1_FX => o.bearing_force[0][0],
        var::BEARING1_FY => o.bearing_force[0][1],
        var::BEARING2_FX => o.bearing_force[1][0],
        var::BEARING2_FY => o.bearing_force[1][1],
        var::ROTOR_X => o.rotor_position[0],
        var::ROTOR_Y => o.rotor_position[1],
        var::SHAFT_ANGLE => o.shaft_angle,
        _ => unreachable!("every output of the variable table has a value"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's weight-dominant case with an outer-race defect.
    fn weight_outer() -> Simulation {
        let mut sim = Simulation::new();
        sim.set_by_name("unbalance.mass", 0.0).unwrap();
        sim.set_by_name("bearing1.outer.depth", 0.001).unwrap();
        sim.initialize(0.0).unwrap();
        sim
    }

    #[test]
    fn the_trajectory_does_not_depend_on_the_communication_grid() {
        // Steps are not cut at communication points, so a fine and a coarse
        // grid share the integrator's steps; the states they report at a
        // common point differ only by the rounding of the point itself.
        let (mut fine, mut coarse) = (weight_outer(), weight_outer());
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
            let fresh = sim.system.model.outputs(sim.time, &sim.state, &sim.inputs);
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
        // errors in docs/BENCHMARKS.md.
        for k in 0..8 {
            let relative = (squared_error[k] / squared_signal[k]).sqrt();
            assert!(
                relative < 1e-5,
                "signal {k}: relative rms difference {relative:e}"
            );
        }
    }

    #[test]
    fn an_overloaded_bearing_is_found_within_the_check_interval_and_reported_once() {
        let mut sim = weight_outer();
        for _ in 0..50 {
            sim.do_step(1e-3).unwrap();
        }
        assert_eq!(sim.first_overload(), None);
        assert_eq!(sim.take_overload(), None);
        sim.set_by_name("load.Fy", -1e7).unwrap();
        let mut reported = Vec::new();
        for _ in 0..30 {
            sim.do_step(1e-3).unwrap();
            reported.extend(sim.take_overload());
        }
        let [overload] = reported[..] else {
            panic!("reported once, not {reported:?}");
        };
        assert!(
            overload.time > 0.05 && overload.time <= 0.05 + VALIDITY_CHECK_INTERVAL_S + 1e-3 + 1e-9,
            "{overload:?}"
        );
        assert_eq!(overload.bearing, 0);
        assert!(overload.deformation_m > overload.limit_m);
        assert_eq!(sim.first_overload(), Some(overload));
        sim.initialize(0.0).unwrap();
        assert_eq!(sim.first_overload(), None);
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
