//! # fmi2-export: the FMI 2.0 and 3.0 boundary, written once
//!
//! A model crate implements the safe trait [`Fmi2Model`] and invokes
//! [`export_fmi2!`] once in its cdylib; the macro defines the exported
//! `fmi2…` functions of the standard (common, Model Exchange and
//! Co-Simulation functions, sections 2.1, 3.2 and 4.2), each a one-line
//! call of the generic function of the same name in [`exports`].
//! [`export_fmi3!`] does the same for every function of FMI 3.0 ([`fmi3`]),
//! on the same instance logic, so one library can serve an FMU of each
//! version. Every `unsafe` of an FMU lives in this
//! crate: turning C arguments into slices and strings ([`c_args`]),
//! the instance behind the `fmi2Component` ([`guard`]), the master's logger
//! ([`logger`]).
//!
//! * [`types`]: the C types (no bindgen);
//! * [`state_machine`]: which call is allowed in which state;
//! * [`variable_access`]: which variable may be set when;
//! * [`logger`]: messages to the master;
//! * [`instance`]: the safe logic of one instance, generic over the model;
//! * [`fmu_states`]: saved FMU states and their handles, in the
//!   self-checking byte format of [`snapshot`];
//! * [`values`]: the four value types, so that get/set exist once;
//! * the generic functions are rows of one macro that runs each body
//!   through the guard (`guarded!`), and what both versions do alike is
//!   written once for both, under each version's names: the FMU-state
//!   functions, set-time and completed-integrator-step, the vector
//!   getters, and the forwarding of every exported symbol
//!   (`forward_exports!`);
//! * [`error`]: the typed errors: what a model reports
//!   ([`error::ModelError`]), what the C boundary finds wrong with a call's
//!   arguments ([`error::ArgumentError`]), which variable may not be set
//!   ([`error::NotSettable`]); [`guard`] phrases the log message from them;
//! * [`variables`], [`log_category`], [`snapshot`]: re-exported from
//!   `fmu-model-types`, which the model library uses without this crate.
//!
//! No panic crosses into C (every entry point runs under `catch_unwind`),
//! and there is no global mutable state: everything lives in the instance,
//! so instances in different threads are independent.
//!
//! Model Exchange (section 3): a model that sets `Fmi2Model::MODEL_EXCHANGE`
//! and implements its continuous-state methods is instantiated with
//! `fmi2ModelExchange` too; the macro always exports the ten Model
//! Exchange functions (masters resolve every function when they load the
//! library), which refuse a co-simulation instance by its state.
// The standard's C names are kept as they are.
#![allow(non_snake_case, non_upper_case_globals)]

pub mod c_args;
pub mod call_result;
pub mod error;
pub mod fmi3;
mod fmu_state_macro;
pub mod fmu_states;
pub mod function_names;
pub mod guard;
mod guarded_macro;
pub mod instance;
pub mod logger;
pub mod model;
pub mod state_machine;
pub mod types;
pub mod values;
pub mod variable_access;

/// The generic functions behind the exported symbols, grouped as in the
/// standard.
pub mod exports {
    mod co_simulation;
    mod common;
    mod fmu_state;
    mod model_exchange;
    mod unsupported;
    mod values;

    pub use co_simulation::*;
    pub use common::*;
    pub use fmu_state::*;
    pub use model_exchange::*;
    pub use unsupported::*;
    pub use values::*;
}

mod export_macro;
mod forward_macro;

pub use model::Fmi2Model;

// The FFI-free vocabulary shared with the model library and the generator,
// under the paths this crate's modules and its users name.
pub use fmu_model_types::{log_category, snapshot, variable_table, variables};

#[cfg(test)]
mod test_model;

#[cfg(test)]
mod signature_tests;
