//! Every value a master sets on a simulation, in the types the model and
//! the solver read, and the look-ups by value reference generated from the
//! variable table (each Real row's `field` names its place here or in
//! [`Outputs`]).

use crate::model::{Inputs, Outputs, Parameters};
use crate::solver::{SolverMethod, SolverSettings};
use crate::variables::ValueReference;

use super::noise::MeasurementNoise;

/// The parameters, solver settings, inputs (with their ramps) and output
/// noise of a simulation.
#[derive(Debug, Clone, Copy)]
pub struct Settable {
    pub parameters: Parameters,
    pub solver: SolverSettings,
    /// The `solver.method` set; the solver follows at the next rebuild.
    pub method: SolverMethod,
    pub inputs: Inputs,
    /// Noise added to the acceleration outputs (not to the states).
    pub noise: MeasurementNoise,
}

include!(concat!(env!("OUT_DIR"), "/fields.rs"));
