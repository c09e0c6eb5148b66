//! The simulation instance: parameters, inputs, state and solver behind one
//! safe API, addressed by the variable table's value references. Everything
//! that drives the model (the FMI boundary, scenario runs, the Python
//! package) goes through [`Simulation`].
//!
//! One file per concern: [`error`] (why a call fails), [`settable`] (what a
//! master sets, and the generated look-ups), [`variable_access`] (get and
//! set by value reference or name), [`stepping`] (initialization and
//! communication steps), [`validity_checks`] (bearings past the model's
//! range), [`model_exchange`] (states, derivatives, event indicators and
//! the Jacobian for Model Exchange), [`snapshot`] (exact save and restore)
//! and [`noise`] (measurement noise on the outputs).

mod error;
mod model_exchange;
mod noise;
mod settable;
mod snapshot;
mod snapshot_refusal;
mod stepping;
mod validity_checks;
mod variable_access;

pub use error::{NumericalFailure, Quantity, SimError};
pub use noise::MeasurementNoise;
pub use settable::Settable;
pub use snapshot_refusal::SnapshotRefusal;
pub use validity_checks::VALIDITY_CHECK_INTERVAL_S;

use crate::model::parameters::Parameters;
use crate::model::{
    initial_state, BallLoads, BearingGeometry, Defect, Inputs, Model, Outputs, Overload,
    RaceDefects, RollingKinematics, Rotor, Slip, State, Support,
};
use crate::solver::{
    RotorBearingSystem, SelectedIntegrator, SolverMethod, SolverSettings, SolverStats,
};
use crate::variables as var;

/// One simulated rotor-bearing system.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// What the master set (the variable table's parameters and inputs).
    values: Settable,
    /// The validated model and the inputs the solver integrates with.
    system: RotorBearingSystem,
    solver: SelectedIntegrator,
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
            ball_defects: [blank_defect; 2],
            slip: Slip {
                relative_rms: 0.0,
                seed: 0,
            },
            kinematics: RollingKinematics::PURE_ROLLING,
        };
        let model = Model::new(parameters).expect("placeholder parameters are valid");
        let inputs = Inputs::held(0.0, [0.0; 2]);
        // Placeholders: every value is overwritten by the table's start values below.
        let settings = SolverSettings {
            tolerance: 1e-3,
            max_step: 0.0,
        };
        let mut sim = Simulation {
            values: Settable {
                parameters,
                solver: settings,
                method: SolverMethod::DormandPrince,
                inputs,
                noise: MeasurementNoise { rms: 0.0, seed: 0 },
            },
            system: RotorBearingSystem::new(model, inputs),
            solver: SelectedIntegrator::new(SolverMethod::DormandPrince, settings),
            time: 0.0,
            state: initial_state(),
            solver_time: 0.0,
            solver_state: initial_state(),
            ahead: false,
            exact_landing: false,
            outputs: Outputs::default(),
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

    /// The current outputs.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// The state vector at the current time (see [`crate::model::state`]
    /// for its layout).
    pub fn state(&self) -> &State {
        &self.state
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
}

/// Simulations the unit tests of this module start from.
#[cfg(test)]
mod test_cases {
    use super::Simulation;

    /// The paper's weight-dominant case with an outer-race defect.
    pub fn weight_outer() -> Simulation {
        let mut sim = Simulation::new();
        sim.set_by_name("unbalance.mass", 0.0).unwrap();
        sim.set_by_name("bearing1.outer.depth", 0.001).unwrap();
        sim.initialize(0.0).unwrap();
        sim
    }
}
