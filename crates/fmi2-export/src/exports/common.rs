//! The functions common to Model Exchange and Co-Simulation that manage an
//! instance's life (FMI 2.0 sections 2.1.4 to 2.1.6), generic over the
//! model; `export_fmi2!` exports them under the standard's names.

use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;

use crate::c_args::{category_names, optional_string};
use crate::call_result::Completed;
use crate::guard::{panic_message, with_instance};
use crate::guarded_macro::guarded;
use crate::instance::{Instance, Interface};
use crate::log_category::LogCategory;
use crate::logger::Logger;
use crate::model::Fmi2Model;
use crate::state_machine as allowed;
use crate::types::*;

/// `fmi2GetTypesPlatform`: the standard's default type definitions.
pub const fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub const fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Why `fmi2Instantiate` refuses its arguments, checked in the order of
/// the standard's parameter list once a logger is known.
fn refuse_instantiation(
    fmu_type: fmi2Type,
    guid: Option<&str>,
    own: &str,
    model_exchange: bool,
) -> Option<String> {
    if fmu_type == fmi2ModelExchange && !model_exchange {
        return Some("this FMU provides Co-Simulation only; Model Exchange is not offered".into());
    }
    if fmu_type != fmi2CoSimulation && fmu_type != fmi2ModelExchange {
        return Some(format!(
            "fmuType {fmu_type} is neither fmi2ModelExchange nor fmi2CoSimulation"
        ));
    }
    match guid {
        None => Some(format!("fmuGUID is NULL; this FMU has GUID {own}")),
        Some(g) if g != own => Some(format!(
            "fmuGUID {g} does not match this FMU's modelDescription.xml ({own})"
        )),
        Some(_) => None,
    }
}

/// `fmi2Instantiate` (section 2.1.5). Returns NULL, with a logged reason
/// where a logger was given, for NULL or incomplete callbacks, a missing
/// instance name, Model Exchange, or a GUID of another modelDescription.xml.
///
/// # Safety
/// Every non-NULL pointer points to what the standard says.
pub unsafe fn fmi2Instantiate<M: Fmi2Model>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return null_mut();
        }
        // SAFETY: non-null, and the master passes a valid callback struct.
        let callbacks = unsafe { *functions };
        if callbacks.logger.is_none() {
            // Nobody to tell why.
            return null_mut();
        }
        // SAFETY: NULL or NUL-terminated strings, per the standard.
        let name = unsafe { optional_string(instanceName) };
        // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
        let guid = unsafe { optional_string(fmuGUID) };
        let logger = Logger::new(
            callbacks.logger,
            callbacks.componentEnvironment,
            name.as_deref().unwrap_or("(NULL instance name)"),
            loggingOn != fmi2False,
        );
        let refusal = if callbacks.allocateMemory.is_none() || callbacks.freeMemory.is_none() {
            Some(
                "the callback functions allocateMemory and freeMemory must not be NULL".to_string(),
            )
        } else if name.as_deref().is_none_or(|n| n.trim().is_empty()) {
            // Section 2.1.5: "at least one character that is no white space".
            Some("instanceName must be a string with a non-blank character".to_string())
        } else {
            refuse_instantiation(fmuType, guid.as_deref(), M::GUID, M::MODEL_EXCHANGE)
        };
        if let Some(reason) = refusal {
            logger.log(
                fmi2Error,
                LogCategory::StatusError,
                &format!("fmi2Instantiate: {reason}"),
            );
            return null_mut();
        }
        let interface = if fmuType == fmi2ModelExchange {
            Interface::ModelExchange
        } else {
            Interface::CoSimulation
        };
        let instance = Box::new(Instance::<M>::new(logger, interface));
        instance.log_call(|| format!("fmi2Instantiate({interface:?})"));
        Box::into_raw(instance) as fmi2Component
    }));
    outcome.unwrap_or_else(|payload| {
        // There is no instance to log through; stderr is all that is left.
        eprintln!(
            "fmi2Instantiate: internal error: {}",
            panic_message(payload.as_ref())
        );
        null_mut()
    })
}

/// `fmi2FreeInstance`. NULL is ignored (section 2.1.5).
///
/// # Safety
/// `c` is NULL or a live instance, not used again afterwards.
pub unsafe fn fmi2FreeInstance<M: Fmi2Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` is a live instance (the caller's guarantee).
    let status = unsafe {
        with_instance::<M>(
            c,
            "fmi2FreeInstance",
            allowed::ANY_STATE,
            String::new,
            |_| Ok(Completed::Ok),
        )
    };
    if status == fmi2OK {
        // SAFETY: `c` came from Box::into_raw in fmi2Instantiate and is
        // not used after this call.
        let instance = unsafe { Box::from_raw(c as *mut Instance<M>) };
        let _ = catch_unwind(AssertUnwindSafe(|| drop(instance)));
    }
}

guarded! {
    [c: fmi2Component] -> fmi2Status;

    /// `fmi2SetDebugLogging` (section 2.1.5): no categories means all.
    ///
    /// # Safety
    /// `c` as for every function; `categories` NULL or `nCategories` strings.
    fn fmi2SetDebugLogging(
        loggingOn: fmi2Boolean,
        nCategories: usize,
        categories: *const fmi2String,
    ) in allowed::SET_DEBUG_LOGGING,
        logs format!("loggingOn = {loggingOn}, nCategories = {nCategories}"),
        |instance| {
            let names = category_names(categories, nCategories)?;
            instance
                .logger
                .set_debug_logging(loggingOn != fmi2False, &names)?;
            Ok(Completed::Ok)
        };

    /// `fmi2SetupExperiment` (section 2.1.6).
    ///
    /// # Safety
    /// `c` is NULL or a live instance.
    fn fmi2SetupExperiment(
        toleranceDefined: fmi2Boolean,
        tolerance: fmi2Real,
        startTime: fmi2Real,
        stopTimeDefined: fmi2Boolean,
        stopTime: fmi2Real,
    ) in allowed::BEFORE_INITIALIZATION,
        logs format!("toleranceDefined = {toleranceDefined}, tolerance = {tolerance}, startTime = {startTime}, stopTimeDefined = {stopTimeDefined}, stopTime = {stopTime}"),
        |instance| {
            instance.setup_experiment(
                (toleranceDefined != fmi2False).then_some(tolerance),
                startTime,
                (stopTimeDefined != fmi2False).then_some(stopTime),
            )
        };

    /// `fmi2EnterInitializationMode` (section 2.1.6).
    ///
    /// # Safety
    /// `c` is NULL or a live instance.
    fn fmi2EnterInitializationMode() in allowed::BEFORE_INITIALIZATION,
        |i| i.enter_initialization_mode();

    /// `fmi2ExitInitializationMode` (section 2.1.6): the parameters are
    /// checked together here; an inconsistent set is an fmi2Error naming
    /// them.
    ///
    /// # Safety
    /// `c` is NULL or a live instance.
    fn fmi2ExitInitializationMode() in allowed::EXIT_INITIALIZATION,
        |i| i.exit_initialization_mode();

    /// `fmi2Terminate` (section 2.1.6).
    ///
    /// # Safety
    /// `c` is NULL or a live instance.
    fn fmi2Terminate() in allowed::TERMINATE, |i| i.terminate();

    /// `fmi2Reset` (section 2.1.6): back to just instantiated, start values.
    ///
    /// # Safety
    /// `c` is NULL or a live instance.
    fn fmi2Reset() in allowed::ANY_STATE, |i| i.reset();
}
