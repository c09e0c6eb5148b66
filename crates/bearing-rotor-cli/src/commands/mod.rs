//! The commands of `bearing-rotor`, one module each: its arguments (clap
//! derive, so that `--help` describes every option) and what it does.

pub mod bearing_options;
pub mod diagnose;
pub mod frequencies;
pub mod paper;
pub mod record_files;
pub mod simulate;
