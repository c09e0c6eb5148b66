//! The FMI 3.0 functions, generic over the model; `export_fmi3!` exports
//! them under the standard's names. Each one turns its C arguments into
//! slices and calls the instance logic that FMI 2.0 uses too, through the
//! same guard (`crate::guard::with_instance`: NULL check, call logging,
//! state check, panic containment, error state). What differs from 2.0 is
//! here: the instantiation functions, the array sizes `nValues`, the
//! independent variable and the event-indicator array of the 3.0
//! modelDescription.xml, the results of `fmi3DoStep` and
//! `fmi3UpdateDiscreteStates`, and the functions 3.0 adds, each of which
//! works or returns fmi3Error with the reason.

// The functions take the arguments of the standard's C signatures.
#![allow(clippy::too_many_arguments)]

use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;

use super::allowed;
use super::types::*;
use super::values::{Boolean, Float64, Int32, Str};
use crate::c_args::{category_names, input_slice, optional_string, output_slice};
use crate::call_result::{CallError, CallResult, Completed};
use crate::error::{ArgumentError, FmiError, NotSettable, Unsupported};
use crate::fmu_state_macro::fmu_state_functions;
use crate::guard::{panic_message, with_instance};
use crate::guarded_macro::{guarded, integrator_step_functions, vector_getters};
use crate::instance::{Instance, Interface};
use crate::log_category::LogCategory;
use crate::logger::Logger;
use crate::model::Fmi2Model;
use crate::state_machine::Allowed;
use crate::types::fmi2Error;
use crate::values::ValueKind;
use crate::variable_access::lookup;
use crate::variables::{
    fmi3_event_indicators_value_reference, ValueReference, ValueType, FMI3_TIME_VALUE_REFERENCE,
};

/// Runs `body` on the instance behind `instance`, as `with_instance` does
/// for FMI 2.0; the status values of the two versions are the same.
///
/// # Safety
/// `instance` is NULL or a live instance of `M` made by this module, used
/// by one thread at a time.
unsafe fn call<M: Fmi2Model>(
    instance: fmi3Instance,
    function: &'static str,
    allowed: Allowed,
    describe_call: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> fmi3Status {
    // SAFETY: the caller's guarantee is with_instance's contract.
    unsafe { with_instance::<M>(instance, function, allowed, describe_call, body) }
}

/// The value reference of the `eventIndicators` array of model `M`.
fn event_indicators_vr<M: Fmi2Model>() -> ValueReference {
    fmi3_event_indicators_value_reference(M::VARIABLES.iter().map(|v| v.value_reference))
}

/// How many values the variable of `vr` holds, for the `nValues` checks:
/// 1 for a scalar, the event-indicator count for `eventIndicators`.
fn value_count<M: Fmi2Model>(vr: ValueReference) -> usize {
    if vr == event_indicators_vr::<M>() && M::EVENT_INDICATORS > 0 {
        M::EVENT_INDICATORS
    } else {
        1
    }
}

/// Checks `nValues` against the sizes of the variables `vrs` name.
fn check_value_count<M: Fmi2Model>(
    vrs: &[ValueReference],
    n_values: usize,
) -> Result<(), ArgumentError> {
    let expected: usize = vrs.iter().map(|&vr| value_count::<M>(vr)).sum();
    if n_values != expected {
        return Err(ArgumentError::ValueCountMismatch {
            given: n_values,
            value_references: vrs.len(),
            expected,
        });
    }
    Ok(())
}

/// The error for a value reference that is not a variable of the type
/// the call is for.
fn not_of_type<M: Fmi2Model>(vr: ValueReference, type_name: &'static str) -> ArgumentError {
    let wrong_type = |name, actual| ArgumentError::WrongType {
        name,
        value_reference: vr,
        actual,
        expected: type_name,
    };
    if vr == FMI3_TIME_VALUE_REFERENCE {
        return wrong_type("time", "Float64");
    }
    if vr == event_indicators_vr::<M>() && M::EVENT_INDICATORS > 0 {
        return wrong_type("eventIndicators", "Float64");
    }
    match lookup::<M>(vr) {
        Ok(v) => wrong_type(v.name, fmi3_type_name(v.value_type)),
        Err(e) => e,
    }
}

/// The variable of `vr` is in the table and of the call's type: the
/// message otherwise names its 3.0 type (the instance's own check would
/// name the 2.0 one).
fn check_type<M: Fmi2Model>(vr: ValueReference, kind: ValueType) -> Result<(), ArgumentError> {
    match lookup::<M>(vr) {
        Ok(v) if v.value_type == kind => Ok(()),
        _ => Err(not_of_type::<M>(vr, fmi3_type_name(kind))),
    }
}

/// The FMI 3.0 name of a table type.
fn fmi3_type_name(t: ValueType) -> &'static str {
    match t {
        ValueType::Real => "Float64",
        ValueType::Integer => "Int32",
        ValueType::Boolean => "Boolean",
        ValueType::String => "String",
    }
}

fn describe(vr: *const fmi3ValueReference, nvr: usize) -> String {
    // SAFETY: called only from the functions below, whose callers pass
    // `nvr` valid references or NULL; a NULL is reported by the body.
    match unsafe { input_slice(vr, nvr, "valueReferences") } {
        Ok(vrs) => format!("valueReferences = {vrs:?}"),
        Err(_) => format!("valueReferences = NULL, nValueReferences = {nvr}"),
    }
}

// ---------------------------------------------------------------------
// Inquire version, logging (section 2.3.1)

/// `fmi3GetVersion`.
pub const fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

guarded! {
    [instance: fmi3Instance] -> fmi3Status;

    /// `fmi3SetDebugLogging`: no categories means all.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance; `categories` NULL or
    /// `nCategories` strings.
    fn fmi3SetDebugLogging(
        loggingOn: fmi3Boolean,
        nCategories: usize,
        categories: *const fmi3String,
    ) in allowed::ANY_STATE, logs format!("loggingOn = {loggingOn}, nCategories = {nCategories}"),
        |i| {
            i.logger.set_debug_logging(loggingOn, &category_names(categories, nCategories)?)?;
            Ok(Completed::Ok)
        };
}

// ---------------------------------------------------------------------
// Creation and destruction (section 2.3.1)

/// The arguments every instantiation function takes: the instance's name
/// and the token of the modelDescription.xml it is made for.
type Names = (fmi3String, fmi3String);

/// The master's logger of an instantiation: callback, environment, and
/// whether debug logging starts on.
type Logging = (fmi3LogMessageCallback, fmi3InstanceEnvironment, fmi3Boolean);

/// The common part of the instantiation functions: NULL with a logged
/// reason (where a logger was given) for a missing instance name, a token
/// of another modelDescription.xml, or `refusal`.
///
/// # Safety
/// The strings are NULL or NUL-terminated.
unsafe fn instantiate<M: Fmi2Model>(
    (function, interface): (&'static str, Interface),
    (instanceName, instantiationToken): Names,
    (logMessage, instanceEnvironment, loggingOn): Logging,
    refusal: Option<String>,
) -> fmi3Instance {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: NULL or NUL-terminated strings, per the standard.
        let name = unsafe { optional_string(instanceName) };
        // SAFETY: as above.
        let token = unsafe { optional_string(instantiationToken) };
        let logger = Logger::new_fmi3(
            logMessage,
            instanceEnvironment,
            name.as_deref().unwrap_or("(NULL instance name)"),
            loggingOn,
        );
        let refusal = refusal.or_else(|| {
            if name.as_deref().is_none_or(|n| n.trim().is_empty()) {
                return Some(
                    "instanceName must be a string with a non-blank character".to_string(),
                );
            }
            match token.as_deref() {
                None => Some(format!(
                    "instantiationToken is NULL; this FMU has {}",
                    M::INSTANTIATION_TOKEN
                )),
                Some(t) if t != M::INSTANTIATION_TOKEN => Some(format!(
                    "instantiationToken {t} does not match this FMU's modelDescription.xml ({})",
                    M::INSTANTIATION_TOKEN
                )),
                Some(_) => None,
            }
        });
        if let Some(reason) = refusal {
            logger.log(
                fmi2Error,
                LogCategory::StatusError,
                &format!("{function}: {reason}"),
            );
            return null_mut();
        }
        let instance = Box::new(Instance::<M>::new_fmi3(logger, interface));
        instance.log_call(|| format!("{function}({interface:?})"));
        Box::into_raw(instance) as fmi3Instance
    }));
    outcome.unwrap_or_else(|payload| {
        // There is no instance to log through; stderr is all that is left.
        eprintln!(
            "{function}: internal error: {}",
            panic_message(payload.as_ref())
        );
        null_mut()
    })
}

/// `fmi3InstantiateModelExchange`.
///
/// # Safety
/// The strings are NULL or NUL-terminated; `logMessage` NULL or a valid
/// callback.
pub unsafe fn fmi3InstantiateModelExchange<M: Fmi2Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let function = ("fmi3InstantiateModelExchange", Interface::ModelExchange);
    let refusal = (!M::MODEL_EXCHANGE)
        .then(|| "this FMU provides Co-Simulation only; Model Exchange is not offered".to_string());
    let names = (instanceName, instantiationToken);
    let logging = (logMessage, instanceEnvironment, loggingOn);
    // SAFETY: the caller's guarantees.
    unsafe { instantiate::<M>(function, names, logging, refusal) }
}

/// `fmi3InstantiateCoSimulation`: event mode and intermediate variables
/// are refused, as the modelDescription.xml declares `hasEventMode="false"`
/// and `providesIntermediateUpdate="false"`; early return is never used.
///
/// # Safety
/// The strings are NULL or NUL-terminated; `logMessage` NULL or a valid
/// callback.
pub unsafe fn fmi3InstantiateCoSimulation<M: Fmi2Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let function = ("fmi3InstantiateCoSimulation", Interface::CoSimulation);
    let refusal = if eventModeUsed {
        Some("eventModeUsed is true, but this FMU declares hasEventMode=\"false\"".to_string())
    } else if nRequiredIntermediateVariables != 0 {
        Some(format!(
            "nRequiredIntermediateVariables = {nRequiredIntermediateVariables}, but this FMU declares providesIntermediateUpdate=\"false\""
        ))
    } else {
        None
    };
    let names = (instanceName, instantiationToken);
    let logging = (logMessage, instanceEnvironment, loggingOn);
    // SAFETY: the caller's guarantees.
    unsafe { instantiate::<M>(function, names, logging, refusal) }
}

/// `fmi3InstantiateScheduledExecution`: not offered (the
/// modelDescription.xml has no `ScheduledExecution` element); NULL with
/// the reason.
///
/// # Safety
/// The strings are NULL or NUL-terminated; `logMessage` NULL or a valid
/// callback.
pub unsafe fn fmi3InstantiateScheduledExecution<M: Fmi2Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let function = ("fmi3InstantiateScheduledExecution", Interface::CoSimulation);
    let refusal = Some("Scheduled Execution is not offered by this FMU".to_string());
    let names = (instanceName, instantiationToken);
    let logging = (logMessage, instanceEnvironment, loggingOn);
    // SAFETY: the caller's guarantees.
    unsafe { instantiate::<M>(function, names, logging, refusal) }
}

/// `fmi3FreeInstance`. NULL is ignored.
///
/// # Safety
/// `instance` is NULL or a live instance, not used again afterwards.
pub unsafe fn fmi3FreeInstance<M: Fmi2Model>(instance: fmi3Instance) {
    // SAFETY: the same instance pointers as FMI 2.0's, made by Box::into_raw.
    unsafe { crate::exports::fmi2FreeInstance::<M>(instance) }
}

// ---------------------------------------------------------------------
// Initialization, termination, reset (section 2.3.2 to 2.3.4)

guarded! {
    [instance: fmi3Instance] -> fmi3Status;

    /// `fmi3EnterInitializationMode`: the arguments of 2.0's
    /// `fmi2SetupExperiment`, then initialization mode.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance.
    fn fmi3EnterInitializationMode(
        toleranceDefined: fmi3Boolean,
        tolerance: fmi3Float64,
        startTime: fmi3Float64,
        stopTimeDefined: fmi3Boolean,
        stopTime: fmi3Float64,
    ) in allowed::ENTER_INITIALIZATION,
        logs format!("toleranceDefined = {toleranceDefined}, tolerance = {tolerance}, startTime = {startTime}, stopTimeDefined = {stopTimeDefined}, stopTime = {stopTime}"),
        |i| {
            i.setup_experiment(
                toleranceDefined.then_some(tolerance),
                startTime,
                stopTimeDefined.then_some(stopTime),
            )?;
            i.enter_initialization_mode()
        };

    /// `fmi3ExitInitializationMode`: the parameters are checked together.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance.
    fn fmi3ExitInitializationMode() in allowed::EXIT_INITIALIZATION,
        |i| i.exit_initialization_mode();

    /// `fmi3EnterEventMode` (Model Exchange).
    ///
    /// # Safety
    /// `instance` is NULL or a live instance.
    fn fmi3EnterEventMode() in allowed::ENTER_EVENT_MODE, |i| i.enter_event_mode();

    /// `fmi3Terminate`.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance.
    fn fmi3Terminate() in allowed::TERMINATE, |i| i.terminate();

    /// `fmi3Reset`: back to just instantiated, start values.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance.
    fn fmi3Reset() in allowed::ANY_STATE, |i| i.reset();

    /// `fmi3EnterContinuousTimeMode`.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance.
    fn fmi3EnterContinuousTimeMode() in allowed::ENTER_CONTINUOUS_TIME_MODE,
        |i| i.enter_continuous_time_mode();

    /// `fmi3EnterStepMode`: only after event mode, which a co-simulation
    /// instance of this FMU never enters.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance.
    fn fmi3EnterStepMode() in allowed::ENTER_STEP_MODE, |_| unreachable!();

    /// `fmi3EnterConfigurationMode`: the FMU has no structural parameter.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance.
    fn fmi3EnterConfigurationMode() in allowed::ENTER_CONFIGURATION_MODE,
        |_| Err(FmiError::NotSupported(Unsupported::StructuralParameters).into());

    /// `fmi3ExitConfigurationMode`: configuration mode is never entered.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance.
    fn fmi3ExitConfigurationMode() in allowed::EXIT_CONFIGURATION_MODE, |_| unreachable!();

    /// `fmi3EvaluateDiscreteStates`: not offered
    /// (`providesEvaluateDiscreteStates="false"`; the model has no
    /// discrete states).
    ///
    /// # Safety
    /// `instance` is NULL or a live instance.
    fn fmi3EvaluateDiscreteStates() in allowed::ANY_STATE,
        |_| {
            let missing = Unsupported::declared("providesEvaluateDiscreteStates", "false");
            Err(FmiError::NotSupported(missing).into())
        };
}

// ---------------------------------------------------------------------
// Getting and setting values (section 2.3.5)

/// How `fmi3Get…` and `fmi3Set…` of a value type of the table read and
/// write its value references once their count of values is checked: the
/// table's scalar variables of the type by default; Float64 adds `time`
/// and the `eventIndicators` array.
pub trait TableValues: ValueKind + Sized {
    /// Reads the values of `vrs` into `values`, which holds as many as
    /// they have.
    fn get<M: Fmi2Model>(
        i: &mut Instance<M>,
        vrs: &[ValueReference],
        values: &mut [Self::C],
    ) -> CallResult {
        for &vr in vrs {
            check_type::<M>(vr, Self::TYPE)?;
        }
        i.get_values::<Self>(vrs, values)
    }

    /// Refuses a value reference the setter of this type cannot set.
    fn check_settable<M: Fmi2Model>(vr: ValueReference) -> Result<(), CallError> {
        Ok(check_type::<M>(vr, Self::TYPE)?)
    }
}

impl TableValues for Int32 {}
impl TableValues for Boolean {}
impl TableValues for Str {}

impl TableValues for Float64 {
    fn get<M: Fmi2Model>(
        i: &mut Instance<M>,
        vrs: &[ValueReference],
        values: &mut [f64],
    ) -> CallResult {
        let indicators = event_indicators_vr::<M>();
        let mut at = 0;
        for &vr in vrs {
            if vr == FMI3_TIME_VALUE_REFERENCE {
                values[at] = i.time();
                at += 1;
            } else if vr == indicators && M::EVENT_INDICATORS > 0 {
                let n = M::EVENT_INDICATORS;
                i.get_event_indicators(&mut values[at..at + n])?;
                at += n;
            } else {
                check_type::<M>(vr, ValueType::Real)?;
                i.get_values::<Float64>(&[vr], &mut values[at..at + 1])?;
                at += 1;
            }
        }
        Ok(Completed::Ok)
    }

    /// `time` and `eventIndicators` are not settable (the time of Model
    /// Exchange is set with `fmi3SetTime`).
    fn check_settable<M: Fmi2Model>(vr: ValueReference) -> Result<(), CallError> {
        if vr == FMI3_TIME_VALUE_REFERENCE {
            return Err(NotSettable::IndependentVariable {
                value_reference: vr,
            }
            .into());
        }
        if vr == event_indicators_vr::<M>() && M::EVENT_INDICATORS > 0 {
            return Err(NotSettable::Calculated {
                name: "eventIndicators",
                value_reference: vr,
            }
            .into());
        }
        Ok(check_type::<M>(vr, ValueType::Real)?)
    }
}

/// The value references of a call and their count, `valueReferences` and
/// `nValueReferences`.
pub type References = (*const fmi3ValueReference, usize);

/// Runs a function on value references: the call logged with them, the
/// references read, then `body`.
///
/// # Safety
/// `instance` is NULL or a live instance; `references` NULL or holding
/// its count of elements.
unsafe fn with_references<M: Fmi2Model>(
    instance: fmi3Instance,
    (function, allowed): (&'static str, Allowed),
    (valueReferences, nValueReferences): References,
    body: impl FnOnce(&mut Instance<M>, &[ValueReference]) -> CallResult,
) -> fmi3Status {
    // SAFETY: the caller's guarantees.
    unsafe {
        call::<M>(
            instance,
            function,
            allowed,
            || describe(valueReferences, nValueReferences),
            |i| {
                let vrs = input_slice(valueReferences, nValueReferences, "valueReferences")?;
                body(i, vrs)
            },
        )
    }
}

/// `fmi3GetFloat64`, `fmi3GetInt32`, `fmi3GetBoolean`, `fmi3GetString`:
/// the `nValues` `values` of the references.
///
/// # Safety
/// `instance` is NULL or a live instance; `references` NULL or holding
/// its count of elements, `values` NULL or `nValues` writable.
pub unsafe fn get_values<M: Fmi2Model, K: TableValues>(
    instance: fmi3Instance,
    references: References,
    (values, nValues): (*mut K::C, usize),
) -> fmi3Status {
    let function = (K::GET, allowed::GET_VALUES);
    // SAFETY: the caller's guarantees.
    unsafe {
        with_references::<M>(instance, function, references, |i, vrs| {
            check_value_count::<M>(vrs, nValues)?;
            K::get(i, vrs, output_slice(values, nValues, "values")?)
        })
    }
}

/// `fmi3SetFloat64`, `fmi3SetInt32`, `fmi3SetBoolean`, `fmi3SetString`:
/// the references set to the `nValues` `values`.
///
/// # Safety
/// `instance` is NULL or a live instance; `references` NULL or holding
/// its count of elements, `values` NULL or `nValues` (strings NULL or
/// NUL-terminated).
pub unsafe fn set_values<M: Fmi2Model, K: TableValues>(
    instance: fmi3Instance,
    references: References,
    (values, nValues): (*const K::C, usize),
) -> fmi3Status {
    let function = (K::SET, allowed::SET_VALUES);
    // SAFETY: the caller's guarantees.
    unsafe {
        with_references::<M>(instance, function, references, |i, vrs| {
            check_value_count::<M>(vrs, nValues)?;
            let values = input_slice(values, nValues, "values")?;
            for &vr in vrs {
                K::check_settable::<M>(vr)?;
            }
            // SAFETY (of the enclosing block): the elements are what the
            // caller guarantees.
            let converted = values.iter().map(|&v| K::from_c(v));
            i.set_values::<K>(vrs, converted)
        })
    }
}

/// A getter or setter of a type no variable of this FMU has (`Float32`,
/// `Int8` … `UInt64`, `Binary`, `Clock`): with no value reference it does
/// nothing, otherwise it names the first reference and its real type.
///
/// # Safety
/// `instance` is NULL or a live instance; `references` NULL or holding
/// its count of elements.
pub unsafe fn no_variable_of_type<M: Fmi2Model>(
    instance: fmi3Instance,
    function: (&'static str, Allowed),
    type_name: &'static str,
    references: References,
) -> fmi3Status {
    // SAFETY: the caller's guarantees.
    unsafe {
        with_references::<M>(instance, function, references, |_, vrs| match vrs.first() {
            None => Ok(Completed::Ok),
            Some(&vr) => Err(not_of_type::<M>(vr, type_name).into()),
        })
    }
}

/// The getters of the types a variable of this FMU does not have.
pub const GET_VALUES: Allowed = allowed::GET_VALUES;
/// The setters of the types a variable of this FMU does not have.
pub const SET_VALUES: Allowed = allowed::SET_VALUES;

/// A function of a capability the modelDescription.xml does not declare:
/// checks the state like any other and returns fmi3Error with the reason.
///
/// # Safety
/// `instance` is NULL or a live instance.
pub unsafe fn not_offered<M: Fmi2Model>(
    instance: fmi3Instance,
    function: &'static str,
    allowed: Allowed,
    capability: Unsupported,
) -> fmi3Status {
    // SAFETY: the caller's guarantee.
    unsafe {
        call::<M>(instance, function, allowed, String::new, |_| {
            Err(FmiError::NotSupported(capability).into())
        })
    }
}

// ---------------------------------------------------------------------
// FMU state (section 2.3.6)

fmu_state_functions! {
    [instance: fmi3Instance] -> fmi3Status;
    FMUState: fmi3FMUState, fmi3Byte;
    fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState,
    fmi3SerializedFMUStateSize, fmi3SerializeFMUState, fmi3DeserializeFMUState;
}

// ---------------------------------------------------------------------
// Partial derivatives (section 2.3.7)

/// Two length arguments that must agree, each with its name.
fn same_length(
    (argument, given): (&'static str, usize),
    (other, expected): (&'static str, usize),
) -> Result<(), ArgumentError> {
    let mismatch = ArgumentError::LengthMismatch {
        argument,
        given,
        other,
        expected,
    };
    (given == expected).then_some(()).ok_or(mismatch)
}

guarded! {
    [instance: fmi3Instance] -> fmi3Status;

    /// `fmi3GetDirectionalDerivative`: Model Exchange only, as the
    /// modelDescription.xml declares; the arrays' sizes must match.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance; the arrays NULL or of the
    /// sizes given.
    fn fmi3GetDirectionalDerivative(
        unknowns: *const fmi3ValueReference,
        nUnknowns: usize,
        knowns: *const fmi3ValueReference,
        nKnowns: usize,
        seed: *const fmi3Float64,
        nSeed: usize,
        sensitivity: *mut fmi3Float64,
        nSensitivity: usize,
    ) in allowed::GET_DIRECTIONAL_DERIVATIVE,
        logs format!("nUnknowns = {nUnknowns}, nKnowns = {nKnowns}"),
        |i| {
            same_length(("nSeed", nSeed), ("nKnowns", nKnowns))?;
            same_length(("nSensitivity", nSensitivity), ("nUnknowns", nUnknowns))?;
            let unknowns = input_slice(unknowns, nUnknowns, "unknowns")?;
            let knowns = input_slice(knowns, nKnowns, "knowns")?;
            let seed = input_slice(seed, nSeed, "seed")?;
            let result = output_slice(sensitivity, nSensitivity, "sensitivity")?;
            i.directional_derivative(unknowns, knowns, seed, result)
        };
}

// ---------------------------------------------------------------------
// Model Exchange (section 3.2)

guarded! {
    [instance: fmi3Instance] -> fmi3Status;

    /// `fmi3UpdateDiscreteStates`: the model has no discrete states and no
    /// time events, so one call completes the event iteration.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance; every pointer NULL or
    /// writable.
    fn fmi3UpdateDiscreteStates(
        discreteStatesNeedUpdate: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
        nextEventTimeDefined: *mut fmi3Boolean,
        nextEventTime: *mut fmi3Float64,
    ) in allowed::UPDATE_DISCRETE_STATES,
        |_| {
            for (flag, name) in [
                (discreteStatesNeedUpdate, "discreteStatesNeedUpdate"),
                (terminateSimulation, "terminateSimulation"),
                (nominalsOfContinuousStatesChanged, "nominalsOfContinuousStatesChanged"),
                (valuesOfContinuousStatesChanged, "valuesOfContinuousStatesChanged"),
                (nextEventTimeDefined, "nextEventTimeDefined"),
            ] {
                output_slice(flag, 1, name)?[0] = false;
            }
            output_slice(nextEventTime, 1, "nextEventTime")?[0] = 0.0;
            Ok(Completed::Ok)
        };

    /// `fmi3SetContinuousStates`.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance; `continuousStates` NULL or
    /// `nContinuousStates` values.
    fn fmi3SetContinuousStates(continuousStates: *const fmi3Float64, nContinuousStates: usize)
        in allowed::SET_CONTINUOUS_STATES, logs format!("nContinuousStates = {nContinuousStates}"),
        |i| {
            let expected = M::CONTINUOUS_STATES;
            Instance::<M>::check_count("nContinuousStates", nContinuousStates, expected)?;
            let x = input_slice(continuousStates, nContinuousStates, "continuousStates")?;
            i.set_continuous_states(x)
        };
}

integrator_step_functions! {
    [instance: fmi3Instance] -> fmi3Status; fmi3Boolean = false;
    fmi3SetTime, fmi3CompletedIntegratorStep;
}

vector_getters! {
    [instance: fmi3Instance] -> fmi3Status; [require_model_exchange];
    fmi3GetContinuousStateDerivatives in allowed::GET_DERIVATIVES,
        derivatives, (nContinuousStates, CONTINUOUS_STATES), get_derivatives;
    fmi3GetEventIndicators in allowed::GET_DERIVATIVES,
        eventIndicators, (nEventIndicators, EVENT_INDICATORS), get_event_indicators;
    fmi3GetContinuousStates in allowed::GET_DERIVATIVES,
        continuousStates, (nContinuousStates, CONTINUOUS_STATES), get_continuous_states;
    fmi3GetNominalsOfContinuousStates in allowed::GET_NOMINALS,
        nominals, (nContinuousStates, CONTINUOUS_STATES), get_nominals;
}

/// Defines the getter `$name` of one of the model's counts: its output
/// argument and the count.
macro_rules! number_getter {
    ($($name:ident, $count:ident, $number:ident;)*) => {
        guarded! {
            [instance: fmi3Instance] -> fmi3Status;
            $(
                #[doc = concat!("`", stringify!($name), "`.")]
                ///
                /// # Safety
                #[doc = concat!(
                    "`instance` is NULL or a live instance; `", stringify!($count),
                    "` NULL or writable."
                )]
                fn $name($count: *mut usize) in allowed::GET_NUMBERS,
                    |i| {
                        i.require_model_exchange()?;
                        output_slice($count, 1, stringify!($count))?[0] = M::$number;
                        Ok(Completed::Ok)
                    };
            )*
        }
    };
}

number_getter! {
    fmi3GetNumberOfEventIndicators, nEventIndicators, EVENT_INDICATORS;
    fmi3GetNumberOfContinuousStates, nContinuousStates, CONTINUOUS_STATES;
}

// ---------------------------------------------------------------------
// Co-Simulation (section 4.2)

guarded! {
    [instance: fmi3Instance] -> fmi3Status;

    /// `fmi3DoStep`: advances [currentCommunicationPoint, + h] as
    /// `fmi2DoStep` does. The FMU has no event mode and never returns
    /// early, so `eventHandlingNeeded`, `terminateSimulation` and
    /// `earlyReturn` are false; `lastSuccessfulTime` is the instance time,
    /// also after a failed step.
    ///
    /// # Safety
    /// `instance` is NULL or a live instance; the four results NULL or
    /// writable.
    fn fmi3DoStep(
        currentCommunicationPoint: fmi3Float64,
        communicationStepSize: fmi3Float64,
        noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        eventHandlingNeeded: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        earlyReturn: *mut fmi3Boolean,
        lastSuccessfulTime: *mut fmi3Float64,
    ) in allowed::DO_STEP,
        logs format!("currentCommunicationPoint = {currentCommunicationPoint}, communicationStepSize = {communicationStepSize}, noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}"),
        |i| {
            i.require_co_simulation()?;
            let event = output_slice(eventHandlingNeeded, 1, "eventHandlingNeeded")?;
            let terminate = output_slice(terminateSimulation, 1, "terminateSimulation")?;
            let early = output_slice(earlyReturn, 1, "earlyReturn")?;
            let last = output_slice(lastSuccessfulTime, 1, "lastSuccessfulTime")?;
            let outcome = i.do_step(currentCommunicationPoint, communicationStepSize);
            event[0] = false;
            terminate[0] = false;
            early[0] = false;
            last[0] = i.time();
            outcome
        };
}

#[cfg(test)]
mod tests {
    use std::ffi::CStr;
    use std::sync::Mutex;

    use super::*;
    use crate::test_model::{Counter, N, RATE, U, Y};

    /// The messages of every instance of these tests, by environment.
    static MESSAGES: Mutex<Vec<(usize, String)>> = Mutex::new(Vec::new());

    unsafe extern "C" fn keep(
        environment: fmi3InstanceEnvironment,
        _status: fmi3Status,
        _category: fmi3String,
        message: fmi3String,
    ) {
        // SAFETY: the layer passes a NUL-terminated message.
        let text = unsafe { CStr::from_ptr(message) }
            .to_string_lossy()
            .into_owned();
        MESSAGES.lock().unwrap().push((environment as usize, text));
    }

    fn logged(environment: usize, needle: &str) -> bool {
        MESSAGES
            .lock()
            .unwrap()
            .iter()
            .any(|(e, m)| *e == environment && m.contains(needle))
    }

    /// A co-simulation instance of `name` for `token`, logging to `keep`
    /// under `environment`.
    fn co_simulation(
        name: &CStr,
        token: &CStr,
        event_mode_used: bool,
        environment: usize,
    ) -> fmi3Instance {
        // SAFETY: valid strings and callback.
        unsafe {
            fmi3InstantiateCoSimulation::<Counter>(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                event_mode_used,
                false,
                std::ptr::null(),
                0,
                environment as fmi3InstanceEnvironment,
                Some(keep),
                None,
            )
        }
    }

    fn instantiate(environment: usize) -> fmi3Instance {
        co_simulation(c"counter", c"{counter}", false, environment)
    }

    #[test]
    fn a_co_simulation_instance_steps_and_reports_its_results() {
        let c = instantiate(1);
        assert!(!c.is_null());
        // SAFETY: a live instance, valid arrays, one thread.
        unsafe {
            assert_eq!(
                set_values::<Counter, Float64>(c, ([RATE].as_ptr(), 1), ([2.0].as_ptr(), 1)),
                fmi3OK
            );
            assert_eq!(
                fmi3EnterInitializationMode::<Counter>(c, false, 0.0, 0.0, false, 0.0),
                fmi3OK
            );
            assert_eq!(fmi3ExitInitializationMode::<Counter>(c), fmi3OK);
            assert_eq!(
                set_values::<Counter, Float64>(c, ([U].as_ptr(), 1), ([1.0].as_ptr(), 1)),
                fmi3OK
            );
            let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
            let status = fmi3DoStep::<Counter>(
                c,
                0.0,
                0.5,
                false,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            );
            assert_eq!(status, fmi3OK);
            assert_eq!((event, terminate, early, last), (false, false, false, 0.5));
            let mut values = [f64::NAN; 2];
            let vrs = [FMI3_TIME_VALUE_REFERENCE, Y];
            assert_eq!(
                get_values::<Counter, Float64>(c, (vrs.as_ptr(), 2), (values.as_mut_ptr(), 2)),
                fmi3OK
            );
            assert_eq!(values, [0.5, 1.5]);
            let mut n = [0];
            assert_eq!(
                get_values::<Counter, Int32>(c, ([N].as_ptr(), 1), (n.as_mut_ptr(), 1)),
                fmi3OK
            );
            assert_eq!(n, [1]);
            fmi3FreeInstance::<Counter>(c);
        }
    }

    #[test]
    fn wrong_sizes_types_and_states_are_errors_with_a_message() {
        let c = instantiate(2);
        // SAFETY: a live instance, valid arrays, one thread.
        unsafe {
            let mut values = [0.0; 3];
            assert_eq!(
                get_values::<Counter, Float64>(c, ([Y].as_ptr(), 1), (values.as_mut_ptr(), 1)),
                fmi3Error
            );
            assert!(logged(
                2,
                "fmi3GetFloat64: not allowed in state Instantiated"
            ));
            assert_eq!(fmi3Reset::<Counter>(c), fmi3OK);
            assert_eq!(
                set_values::<Counter, Float64>(c, ([RATE, U].as_ptr(), 2), ([1.0; 3].as_ptr(), 3)),
                fmi3Error
            );
            assert!(logged(
                2,
                "nValues = 3, but the 2 value references hold 2 values"
            ));
            assert_eq!(fmi3Reset::<Counter>(c), fmi3OK);
            assert_eq!(
                no_variable_of_type::<Counter>(
                    c,
                    ("fmi3SetInt8", SET_VALUES),
                    "Int8",
                    ([N].as_ptr(), 1)
                ),
                fmi3Error
            );
            assert!(logged(
                2,
                "n (value reference 5) is of type Int32, not Int8"
            ));
            assert_eq!(fmi3Reset::<Counter>(c), fmi3OK);
            assert_eq!(
                set_values::<Counter, Float64>(c, ([77].as_ptr(), 1), ([1.0].as_ptr(), 1)),
                fmi3Error
            );
            assert!(logged(2, "unknown value reference 77"));
            assert_eq!(fmi3Reset::<Counter>(c), fmi3OK);
            let mut count = 0;
            assert_eq!(
                fmi3GetNumberOfContinuousStates::<Counter>(c, &mut count),
                fmi3Error
            );
            assert!(logged(
                2,
                "a Model Exchange function, and this is a Co-Simulation instance"
            ));
            // A NULL instance has nobody to log to: the status says it.
            assert_eq!(fmi3Terminate::<Counter>(std::ptr::null_mut()), fmi3Error);
            fmi3FreeInstance::<Counter>(c);
        }
    }

    #[test]
    fn instantiation_refuses_what_the_fmu_does_not_offer() {
        let refused = [
            // SAFETY: valid strings and callback.
            unsafe {
                fmi3InstantiateModelExchange::<Counter>(
                    c"me".as_ptr(),
                    c"{counter}".as_ptr(),
                    std::ptr::null(),
                    false,
                    false,
                    3 as fmi3InstanceEnvironment,
                    Some(keep),
                )
            },
            co_simulation(c"token", c"{other}", false, 3),
            co_simulation(c"event", c"{counter}", true, 3),
        ];
        assert!(refused.iter().all(|c| c.is_null()));
        assert!(logged(3, "Model Exchange is not offered"));
        assert!(logged(3, "instantiationToken {other} does not match"));
        assert!(logged(3, "hasEventMode=\"false\""));
    }
}
