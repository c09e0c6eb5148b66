//! What a saved simulation state can hold that no simulation is in: the
//! model's own reasons for refusing a blob whose envelope and checksum are
//! sound (the envelope's reasons are [`crate::snapshot::SnapshotError`]'s).

use std::fmt;

use crate::model::ParameterError;
use crate::solver::SolverMethod;

use super::SimError;

/// Why the fields of a saved [`Simulation`](super::Simulation) were refused.
#[derive(Debug, Clone, PartialEq)]
pub enum SnapshotRefusal {
    /// A parameter or input that its setter refuses, as it would refuse
    /// it from a master.
    Variable(SimError),
    /// The integrator is ahead of the reported point, but its last step
    /// does not reach from the reported time to the integrator's.
    AheadStepMissesTime {
        solver_time: f64,
        step_start: f64,
        step_end: f64,
        time: f64,
    },
    /// The integrator is not ahead, yet its point is not the reported one.
    IntegratorPointDiffers,
    /// The active integrator is not one that `solver.method` runs.
    IntegratorNotOfMethod {
        active: SolverMethod,
        method: SolverMethod,
    },
    /// The parameters, saved as built, do not build a model.
    Parameters(ParameterError),
}

impl fmt::Display for SnapshotRefusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SnapshotRefusal::Variable(e) => write!(f, "{e}"),
            SnapshotRefusal::AheadStepMissesTime {
                solver_time,
                step_start,
                step_end,
                time,
            } => write!(
                f,
                "the integrator is ahead at t = {solver_time} s but its last step [{step_start}, {step_end}] s does not cover t = {time} s"
            ),
            SnapshotRefusal::IntegratorPointDiffers => {
                f.write_str("the integrator's point differs from the reported one")
            }
            SnapshotRefusal::IntegratorNotOfMethod { active, method } => write!(
                f,
                "integrator {active:?} cannot be active under solver.method {method:?}"
            ),
            SnapshotRefusal::Parameters(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for SnapshotRefusal {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SnapshotRefusal::Variable(e) => Some(e),
            SnapshotRefusal::Parameters(e) => Some(e),
            _ => None,
        }
    }
}
