//! # drivetrain
//!
//! The drive of the bearing rotor as a second FMU, `Drivetrain.fmu`: a
//! motor speed profile (a linear ramp from a start to an end speed) and a
//! gear stage whose mesh pushes on the rotor with a force that has a mean
//! part and a part varying at the gear-mesh frequency.
//!
//! The code flows one way, as in bearing-rotor: [`profile`] and [`mesh`]
//! (pure, closed-form physics) → [`drivetrain`] (the model with its
//! parameters, set and read by value reference, refusing with a typed
//! [`error`]); the crate
//! `drivetrain-fmu` makes it an FMU, so this one links no FMI code. The
//! variables are defined once, in `modelDescription/variables.json`.

pub mod drivetrain;
pub mod error;
pub mod generated;
pub mod mesh;
pub mod profile;
pub mod variables;

pub use drivetrain::Drivetrain;
pub use error::DrivetrainError;
