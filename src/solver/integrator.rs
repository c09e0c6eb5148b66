//! The integrator an instance uses, chosen by the `solver.method` parameter.

use crate::model::State;

use super::dense_output::DenseOutput;
use super::dormand_prince::DormandPrince;
use super::exponential::Exponential;
use super::step_planner::Landing;
use super::system::RotorBearingSystem;
use super::types::{SolverError, SolverMemory, SolverSettings, SolverStats};

/// The values of `solver.method`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolverMethod {
    /// 0: Dormand–Prince 5(4), explicit.
    DormandPrince = 0,
    /// 1: ETDRK4, the supports integrated exactly.
    Exponential = 1,
    /// 2: one of the two for each communication step, by its size
    /// ([`super::selection`]).
    Auto = 2,
}

impl SolverMethod {
    /// The method of a `solver.method` value; None for an unknown one.
    pub fn from_code(code: i32) -> Option<SolverMethod> {
        match code {
            0 => Some(SolverMethod::DormandPrince),
            1 => Some(SolverMethod::Exponential),
            2 => Some(SolverMethod::Auto),
            _ => None,
        }
    }
}

/// One of the integrators, with the same calls.
// Dormand–Prince (about 1.7 kB with its two extension slots) stays inline
// as it was before this enum.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Integrator {
    DormandPrince(DormandPrince),
    /// Boxed: its cache of φ-operators is ~60 kB (allocated when the
    /// integrator is built, never while stepping).
    Exponential(Box<Exponential>),
}

impl Integrator {
    /// The integrator of `method`, Dormand–Prince or ETDRK4 (the choice of
    /// `Auto` is [`super::selection::SelectedIntegrator`]'s).
    pub fn new(method: SolverMethod, settings: SolverSettings) -> Self {
        match method {
            SolverMethod::DormandPrince | SolverMethod::Auto => {
                Integrator::DormandPrince(DormandPrince::new(settings))
            }
            SolverMethod::Exponential => {
                Integrator::Exponential(Box::new(Exponential::new(settings)))
            }
        }
    }

    /// What the next steps depend on (for FMU states).
    pub fn memory(&self) -> SolverMemory {
        match self {
            Integrator::DormandPrince(s) => s.memory(),
            Integrator::Exponential(s) => s.memory(),
        }
    }

    /// The integrator of `method` continuing from `memory`.
    pub fn from_memory(method: SolverMethod, memory: SolverMemory) -> Self {
        match method {
            SolverMethod::DormandPrince | SolverMethod::Auto => {
                Integrator::DormandPrince(DormandPrince::from_memory(memory))
            }
            SolverMethod::Exponential => {
                Integrator::Exponential(Box::new(Exponential::from_memory(memory)))
            }
        }
    }

    pub fn method(&self) -> SolverMethod {
        match self {
            Integrator::DormandPrince(_) => SolverMethod::DormandPrince,
            Integrator::Exponential(_) => SolverMethod::Exponential,
        }
    }

    pub fn reset(&mut self) {
        match self {
            Integrator::DormandPrince(s) => s.reset(),
            Integrator::Exponential(s) => s.reset(),
        }
    }

    pub fn set_settings(&mut self, settings: SolverSettings) {
        match self {
            Integrator::DormandPrince(s) => s.set_settings(settings),
            Integrator::Exponential(s) => s.set_settings(settings),
        }
    }

    pub fn stats(&self) -> SolverStats {
        match self {
            Integrator::DormandPrince(s) => s.stats(),
            Integrator::Exponential(s) => s.stats(),
        }
    }

    pub fn current_derivative(&self) -> Option<&State> {
        match self {
            Integrator::DormandPrince(s) => s.current_derivative(),
            Integrator::Exponential(s) => s.current_derivative(),
        }
    }

    pub fn invalidate(&mut self) {
        match self {
            Integrator::DormandPrince(s) => s.invalidate(),
            Integrator::Exponential(s) => s.invalidate(),
        }
    }

    /// The parameters changed (the system was rebuilt).
    pub fn system_changed(&mut self) {
        match self {
            Integrator::DormandPrince(s) => s.invalidate(),
            Integrator::Exponential(s) => s.system_changed(),
        }
    }

    /// Integrates from `*t` to `t_end`: exactly, or, with `Landing::Past`
    /// and an integrator that has a continuous extension, to the first
    /// step end at or past it (see [`Integrator::dense_output`]).
    pub fn advance(
        &mut self,
        system: &RotorBearingSystem,
        t: &mut f64,
        y: &mut State,
        t_end: f64,
        landing: Landing,
    ) -> Result<(), SolverError> {
        match self {
            Integrator::DormandPrince(s) => s.advance(system, t, y, t_end, landing),
            Integrator::Exponential(s) => s.advance(system, t, y, t_end),
        }
    }

    /// Whether steps may pass a communication point: the integrator has a
    /// continuous extension to read the state there from.
    pub fn has_dense_output(&self) -> bool {
        matches!(self, Integrator::DormandPrince(_))
    }

    /// The continuous extension of the last accepted step, if the
    /// integrator has one.
    pub fn dense_output(&self) -> Option<&DenseOutput> {
        match self {
            Integrator::DormandPrince(s) => Some(s.dense_output()),
            Integrator::Exponential(_) => None,
        }
    }
}
