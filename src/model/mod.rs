//! Pure physics of the paper's 8-DOF rotor-bearing model (Eqs. 1-4), as
//! settled in `docs/design/MODEL.md`. No I/O, no FFI, no allocation.

pub mod angle;
pub mod ball_defect;
pub mod ball_set;
pub mod contact;
pub mod defect_edges;
pub mod equations;
pub mod event_indicators;
pub mod jacobian;
pub mod kinematics;
pub mod parameters;
pub mod slip;
pub mod state;
pub mod state_layout;
pub mod structure;
pub mod validity;

pub use ball_defect::Face;
pub use contact::BallLoads;
pub use defect_edges::EdgeCrossing;
pub use equations::{ActiveDefect, BearingForces, Inputs, Model, Outputs, Race};
pub use event_indicators::{IndicatorKind, EVENT_INDICATOR_COUNT};
pub use jacobian::Jacobian;
pub use kinematics::{cage_speed_ratio, cage_speed_ratio_with, FaultFrequencies};
pub use parameters::{
    BearingGeometry, Defect, ParameterError, Parameters, RaceDefects, RollingKinematics, Rotor,
    Slip, Support, MAX_BALLS, MAX_CAGE_LAG,
};
pub use state::{initial_state, State, STATE_COUNT};
pub use validity::Overload;
