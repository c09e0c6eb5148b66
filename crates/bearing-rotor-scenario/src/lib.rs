//! # bearing-rotor-scenario
//!
//! What drives a [`bearing_rotor::Simulation`] from outside: a scenario
//! file (which parameters to set, how long to simulate, how often to
//! record, an optional time table for the inputs and an optional gear mesh
//! on the shaft), the run loop that steps the simulation through it, and
//! the result files it writes and the diagnosis reads.
//!
//! ```json
//! { "parameters": { "gravity.y": 0, "bearing1.outer.angle": 0.1 },
//!   "stop_time": 1.0, "output_interval": 2e-5,
//!   "inputs": { "time": [0, 5], "shaft.speed": [20, 300] } }
//! ```
//!
//! * [`file_format`]: the JSON schema, read with serde; [`error`]: why a
//!   scenario is refused;
//! * [`scenario`]: the checked [`Scenario`] (every value checked against
//!   the variable table before anything runs, errors naming the field);
//! * [`input_table`], [`gear_mesh`]: the time-varying inputs;
//! * [`run`]: the loop that simulates a scenario, as an FMI master would;
//! * [`results`]: result files, CSV and Parquet.

pub mod error;
pub mod file_format;
pub mod gear_mesh;
pub mod input_table;
pub mod results;
pub mod run;
pub mod scenario;

pub use error::{ScenarioError, ScenarioErrorKind};
pub use gear_mesh::GearMesh;
pub use input_table::InputTable;
pub use run::RunError;
pub use scenario::Scenario;
