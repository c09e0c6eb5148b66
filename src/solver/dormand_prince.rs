//! Dormand–Prince 5(4) with FSAL and a PI step-size controller
//! (Hairer, Nørsett & Wanner, Solving ODEs I, II.4–II.5), extended so that
//! steps end exactly at communication points and at defect edges.

use crate::model::State;

use super::dense_output::{DenseOutput, Stages};
use super::error_scale::ErrorScale;
use super::step_planner::{self, AdaptiveMethod, Landing, PlannedStep, StepperCore};
use super::system::OdeSystem;

/// User-facing solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// Relative tolerance on the scaled states.
    pub tolerance: f64,
    /// Largest internal step [s]; 0 or infinity for none.
    pub max_step: f64,
}

/// Work counters, cumulative since construction or [`DormandPrince::reset`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SolverStats {
    pub accepted_steps: u64,
    pub rejected_steps: u64,
    pub derivative_evaluations: u64,
    /// Accepted steps that ended on the edge where a ball enters a defect.
    pub defect_entries: u64,
    /// Accepted steps that ended on the edge where a ball leaves a defect.
    pub defect_exits: u64,
    /// Accepted steps that ended where a loaded ball over a defect lost or
    /// regained contact.
    pub contact_switches: u64,
}

/// Why an integration could not continue.
#[derive(Debug, Clone, PartialEq)]
pub enum SolverError {
    /// The error control drove the step below what the time resolution allows.
    StepSizeTooSmall { time: f64, step: f64 },
    /// The right-hand side produced a non-finite value that no smaller step removes.
    NonFiniteState { time: f64 },
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolverError::StepSizeTooSmall { time, step } => {
                write!(f, "step size {step:e} s too small at t = {time} s (the solution is not resolvable)")
            }
            SolverError::NonFiniteState { time } => {
                write!(f, "the state became non-finite at t = {time} s")
            }
        }
    }
}

impl std::error::Error for SolverError {}

// Butcher tableau of Dormand–Prince 5(4).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error weights: 5th-order minus embedded 4th-order solution.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

// Step-size control (PI controller, Hairer II.4 eq. 4.13 and IV.2).
const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 5.0;
/// The error estimate is of order h⁵.
const SHRINK_EXPONENT: f64 = 0.2;
const ALPHA: f64 = 0.7 / 5.0;
const BETA: f64 = 0.4 / 5.0;
/// First step when nothing is known yet [s]: well below the resonator period.
const INITIAL_STEP: f64 = 1e-7;

/// Everything a [`DormandPrince`] carries from one step to the next, as
/// plain fields: what a saved state must hold for the continuation to be
/// bit for bit the same (see `crate::sim::snapshot`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverMemory {
    pub settings: SolverSettings,
    /// Step size to try next [s].
    pub step: f64,
    /// Error norm of the last accepted step (PI controller memory).
    pub previous_error: f64,
    /// f(t, y) at the current point (FSAL), meaningful when `first_stage_valid`.
    pub first_stage: State,
    pub first_stage_valid: bool,
    /// The continuous extension of the last accepted step.
    pub dense: DenseOutput,
    pub stats: SolverStats,
}

/// The integrator and its workspace. Holds no heap memory; one per instance.
#[derive(Debug, Clone)]
pub struct DormandPrince {
    core: StepperCore,
    /// Error norm of the last accepted step (PI controller memory).
    previous_error: f64,
    /// The continuous extension of the last accepted step
    /// (`dense[accepted]`) and of the attempt in progress (the other one):
    /// an attempt builds its extension in place, and accepting it flips
    /// the index instead of copying five states.
    dense: [DenseOutput; 2],
    accepted: usize,
}

impl DormandPrince {
    pub fn new(settings: SolverSettings) -> Self {
        DormandPrince {
            core: StepperCore::new(settings, INITIAL_STEP),
            previous_error: 1e-4,
            dense: [DenseOutput::none(); 2],
            accepted: 0,
        }
    }

    /// The solver as it was when `memory` was taken.
    pub fn from_memory(memory: SolverMemory) -> Self {
        DormandPrince {
            core: StepperCore {
                settings: memory.settings,
                step: memory.step,
                first_stage: memory.first_stage,
                first_stage_valid: memory.first_stage_valid,
                stats: memory.stats,
            },
            previous_error: memory.previous_error,
            dense: [memory.dense, DenseOutput::none()],
            accepted: 0,
        }
    }

    /// What the next steps depend on.
    pub fn memory(&self) -> SolverMemory {
        SolverMemory {
            settings: self.core.settings,
            step: self.core.step,
            previous_error: self.previous_error,
            first_stage: self.core.first_stage,
            first_stage_valid: self.core.first_stage_valid,
            dense: self.dense[self.accepted],
            stats: self.core.stats,
        }
    }

    /// Forgets the step history and the counters.
    pub fn reset(&mut self) {
        *self = DormandPrince::new(self.core.settings);
    }

    pub fn settings(&self) -> SolverSettings {
        self.core.settings
    }

    pub fn set_settings(&mut self, settings: SolverSettings) {
        self.core.settings = settings;
    }

    pub fn stats(&self) -> SolverStats {
        self.core.stats
    }

    /// The step size the controller will try next.
    pub fn next_step(&self) -> f64 {
        self.core.step
    }

    /// f(t, y) at the current point when the last step left it (FSAL).
    pub fn current_derivative(&self) -> Option<&State> {
        self.core
            .first_stage_valid
            .then_some(&self.core.first_stage)
    }

    /// The continuous extension of the last accepted step.
    pub fn dense_output(&self) -> &DenseOutput {
        &self.dense[self.accepted]
    }

    /// Tells the solver that the system or the state changed outside it
    /// (new inputs or parameters), so f(t, y) must be evaluated afresh.
    pub fn invalidate(&mut self) {
        self.core.first_stage_valid = false;
    }

    /// Integrates from `*t` to `t_end` (exactly, or to the first step end
    /// past it, as `landing` says), updating `*t` and `*y`. On error, `*t`
    /// and `*y` hold the last accepted point.
    pub fn advance<S: OdeSystem>(
        &mut self,
        system: &S,
        t: &mut f64,
        y: &mut State,
        t_end: f64,
        landing: Landing,
    ) -> Result<(), SolverError> {
        step_planner::advance(self, system, t, y, t_end, landing)
    }

    /// One Dormand–Prince step of size h from (t, y): the 5th-order solution,
    /// f at its end (the next step's first stage, FSAL) and the error norm;
    /// the step's continuous extension goes to the attempt's slot.
    #[inline]
    fn dormand_prince_step<S: OdeSystem>(
        &mut self,
        system: &S,
        t: f64,
        y: &State,
        h: f64,
        scale: &ErrorScale,
        tolerance: f64,
    ) -> (State, State, f64) {
        let k1 = self.core.first_stage;
        let mut k2 = State::zeros();
        let mut k3 = State::zeros();
        let mut k4 = State::zeros();
        let mut k5 = State::zeros();
        let mut k6 = State::zeros();
        let mut k7 = State::zeros();
        system.derivatives(t + C2 * h, &(y + (h * A21) * k1), &mut k2);
        system.derivatives(t + C3 * h, &(y + h * (A31 * k1 + A32 * k2)), &mut k3);
        system.derivatives(
            t + C4 * h,
            &(y + h * (A41 * k1 + A42 * k2 + A43 * k3)),
            &mut k4,
        );
        system.derivatives(
            t + C5 * h,
            &(y + h * (A51 * k1 + A52 * k2 + A53 * k3 + A54 * k4)),
            &mut k5,
        );
        system.derivatives(
            t + h,
            &(y + h * (A61 * k1 + A62 * k2 + A63 * k3 + A64 * k4 + A65 * k5)),
            &mut k6,
        );
        let y_new = y + h * (A71 * k1 + A73 * k3 + A74 * k4 + A75 * k5 + A76 * k6);
        system.derivatives(t + h, &y_new, &mut k7);
        self.core.stats.derivative_evaluations += 6;
        let error_vector = h * (E1 * k1 + E3 * k3 + E4 * k4 + E5 * k5 + E6 * k6 + E7 * k7);
        let error = scale.norm(&error_vector, y, &y_new, tolerance);
        let stages = Stages {
            k1: &k1,
            k3: &k3,
            k4: &k4,
            k5: &k5,
            k6: &k6,
            k7: &k7,
        };
        self.dense[1 - self.accepted] = DenseOutput::dormand_prince(t, h, y, &y_new, stages);
        (y_new, k7, error)
    }
}

impl<S: OdeSystem> AdaptiveMethod<S> for DormandPrince {
    /// f at the candidate (the next step's first stage, FSAL) and the
    /// step's continuous extension.
    type Pending = State;

    fn core(&mut self) -> &mut StepperCore {
        &mut self.core
    }

    fn attempt(
        &mut self,
        system: &S,
        t: f64,
        y: &State,
        step: &PlannedStep,
        scale: &ErrorScale,
    ) -> (State, f64, State) {
        let tolerance = self.core.settings.tolerance;
        let (y_new, k7, error) = self.dormand_prince_step(system, t, y, step.h, scale, tolerance);
        (y_new, error, k7)
    }

    fn accept(&mut self, _: &S, _: f64, _: &State, last_stage: State) {
        self.core.first_stage = last_stage;
        self.accepted = 1 - self.accepted;
    }

    fn growth(&mut self, error: f64) -> f64 {
        let error = error.max(1e-10);
        // e^(−α ln err + β ln prev): two logarithms and one exponential
        // cost about half of two general powers, on every step.
        let factor = SAFETY * (BETA * self.previous_error.ln() - ALPHA * error.ln()).exp();
        self.previous_error = error;
        factor.clamp(MIN_FACTOR, MAX_FACTOR)
    }

    fn shrink(&self, error: f64) -> f64 {
        SAFETY * error.powf(-SHRINK_EXPONENT)
    }
}
