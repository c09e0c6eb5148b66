//! # bearing-rotor
//!
//! A rigid rotor on two deep-groove ball bearings with localized raceway
//! defects: the 8-DOF model of "A theoretical model for fault diagnosis of
//! localized bearing defects under non-weight-dominant conditions" (Eqs. 1-4),
//! with the modelling decisions of `docs/design/MODEL.md`.
//!
//! The code flows one way:
//! [`model`] (pure physics) → [`solver`] (time integration) → [`sim`] (the
//! safe simulation instance, [`Simulation`]). Everything that drives a
//! simulation sits on top of this crate, which links no FFI: its FMI
//! shared library (`bearing-rotor-fmu`, where the simulation meets the FMI
//! layer), scenario and result files (`bearing-rotor-scenario`), the envelope
//! diagnosis (`bearing-rotor-diagnosis`) and the command line
//! (`bearing-rotor-cli`). The variables are defined once, in
//! `modelDescription/variables.json`; [`variables`] and [`generated`] come
//! from it.

pub mod generated;
pub mod model;
pub mod sim;
pub mod snapshot;
pub mod solver;
pub mod variables;

pub use sim::{SimError, Simulation};
