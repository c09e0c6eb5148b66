//! Time integration of the model: an adaptive embedded Runge–Kutta method
//! (Dormand–Prince) or an exponential Runge–Kutta method (ETDRK4) that
//! integrates the linear supports exactly, chosen by `solver.method`
//! ([`selection`]: by default, for each communication step by its size);
//! the steps of both end exactly at defect edges.

pub mod dense_output;
pub mod dormand_prince;
pub mod error_scale;
pub mod exponential;
pub mod integrator;
pub mod linear_part;
pub mod phi_functions;
pub mod selection;
pub mod step_planner;
pub mod system;
pub mod types;

pub use dense_output::DenseOutput;
pub use dormand_prince::DormandPrince;
pub use error_scale::ErrorScale;
pub use exponential::Exponential;
pub use integrator::{Integrator, SolverMethod};
pub use linear_part::LinearPart;
pub use selection::SelectedIntegrator;
pub use step_planner::Landing;
pub use system::{OdeSystem, RotorBearingSystem, SplitSystem};
pub use types::{SolverError, SolverMemory, SolverSettings, SolverStats};
