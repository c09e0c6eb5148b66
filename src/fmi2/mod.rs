//! # The FMI 2.0 co-simulation boundary of BearingRotor
//!
//! The FMI layer itself (C types, state machine, logging, FMU states, the
//! exported functions and every `unsafe`) is the workspace crate
//! `fmi2-export`; this module only says what BearingRotor is to it
//! ([`model`]: the [`crate::Simulation`] as an [`fmi2_export::Fmi2Model`])
//! and invokes [`fmi2_export::export_fmi2!`], which defines the exported
//! `fmi2…` symbols of the cdylib here. modelDescription.xml comes from
//! `build.rs`.
// The standard's C names are kept as they are.
#![allow(non_snake_case)]

pub mod model;

pub use fmi2_export::{log_category, types};

fmi2_export::export_fmi2!(crate::Simulation);
