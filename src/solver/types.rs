//! The types every integrator of this module shares: its settings, its
//! work counters, why it stopped, and what it carries from one step to the
//! next.

use crate::model::State;

use super::dense_output::DenseOutput;

/// User-facing solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// Relative tolerance on the scaled states.
    pub tolerance: f64,
    /// Largest internal step [s]; 0 or infinity for none.
    pub max_step: f64,
}

/// Work counters, cumulative since construction or the integrator's `reset`.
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

/// Everything an integrator ([`super::DormandPrince`], [`super::Exponential`]) carries from one step to the next, as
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
