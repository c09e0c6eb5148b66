//! # fmu-model-types: the vocabulary of an FMU's model, without FFI
//!
//! A model library (the physics and its simulation instance), the
//! build-time generator of its FMU artefacts (`fmu-build`) and the FMI
//! boundary that exports its C functions (`fmi2-export`) must agree on a
//! few things: what a row of the variable table is, which log categories
//! exist, and how a saved state is laid out as bytes. They live here, in
//! safe Rust with no dependencies, so that the model library, its command
//! line and its Python package can use them without linking the FMI layer.
//!
//! * [`variables`]: the rows of a model's variable table, their bounds
//!   checks, and [`variable_table!`], which brings in a generated table;
//! * [`log_category`]: the log categories of the model description and of
//!   `fmi2SetDebugLogging`;
//! * [`snapshot`]: the envelope (magic, layout version, GUID, body,
//!   checksum) of saved states.

pub mod log_category;
pub mod snapshot;
pub mod variables;
