//! The Model Exchange functions (FMI 2.0 section 3.2) and
//! `fmi2GetDirectionalDerivative`, generic over the model; `export_fmi2!`
//! exports them under the standard's names. Every one checks the Model
//! Exchange state machine (section 3.2.3), its pointers and the `nx`/`ni`
//! sizes before the model sees anything; the model checks the values.

use crate::c_args::{input_slice, output_slice};
use crate::call_result::Completed;
use crate::guard::with_instance;
use crate::instance::Instance;
use crate::model::Fmi2Model;
use crate::state_machine as allowed;
use crate::types::*;

/// `fmi2EnterEventMode`.
///
/// # Safety
/// `c` is NULL or a live instance.
pub unsafe fn fmi2EnterEventMode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2EnterEventMode",
            allowed::ENTER_EVENT_MODE,
            String::new,
            |i| i.enter_event_mode(),
        )
    }
}

/// `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// `c` is NULL or a live instance.
pub unsafe fn fmi2EnterContinuousTimeMode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2EnterContinuousTimeMode",
            allowed::ENTER_CONTINUOUS_TIME_MODE,
            String::new,
            |i| i.enter_continuous_time_mode(),
        )
    }
}

/// `fmi2NewDiscreteStates`: the model has no discrete states and no time
/// events, so one call completes the event iteration.
///
/// # Safety
/// `c` is NULL or a live instance; `eventInfo` NULL or writable.
pub unsafe fn fmi2NewDiscreteStates<M: Fmi2Model>(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2NewDiscreteStates",
            allowed::NEW_DISCRETE_STATES,
            String::new,
            |_| {
                let info = output_slice(eventInfo, 1, "fmi2eventInfo")?;
                info[0] = fmi2EventInfo {
                    newDiscreteStatesNeeded: fmi2False,
                    terminateSimulation: fmi2False,
                    nominalsOfContinuousStatesChanged: fmi2False,
                    valuesOfContinuousStatesChanged: fmi2False,
                    nextEventTimeDefined: fmi2False,
                    nextEventTime: 0.0,
                };
                Ok(Completed::Ok)
            },
        )
    }
}

/// `fmi2CompletedIntegratorStep`: never asks for event mode or to stop.
///
/// # Safety
/// `c` is NULL or a live instance; the two flags NULL or writable.
pub unsafe fn fmi2CompletedIntegratorStep<M: Fmi2Model>(
    c: fmi2Component,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2CompletedIntegratorStep",
            allowed::COMPLETED_INTEGRATOR_STEP,
            || format!("noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}"),
            |_| {
                output_slice(enterEventMode, 1, "enterEventMode")?[0] = fmi2False;
                output_slice(terminateSimulation, 1, "terminateSimulation")?[0] = fmi2False;
                Ok(Completed::Ok)
            },
        )
    }
}

/// `fmi2SetTime`.
///
/// # Safety
/// `c` is NULL or a live instance.
pub unsafe fn fmi2SetTime<M: Fmi2Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2SetTime",
            allowed::SET_TIME,
            || format!("time = {time}"),
            |i| i.set_time(time),
        )
    }
}

/// `fmi2SetContinuousStates`.
///
/// # Safety
/// `c` is NULL or a live instance; `x` NULL or `nx` readable values.
pub unsafe fn fmi2SetContinuousStates<M: Fmi2Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2SetContinuousStates",
            allowed::SET_CONTINUOUS_STATES,
            || match input_slice(x, nx, "x") {
                Ok(x) => format!("x = {x:?}"),
                Err(_) => format!("x = NULL, nx = {nx}"),
            },
            |i| {
                Instance::<M>::check_count("nx", nx, M::CONTINUOUS_STATES)?;
                let x = input_slice(x, nx, "x")?;
                i.set_continuous_states(x)
            },
        )
    }
}

/// One of the getters of a vector of `n` reals: `fmi2GetDerivatives`,
/// `fmi2GetEventIndicators`, `fmi2GetContinuousStates`,
/// `fmi2GetNominalsOfContinuousStates`.
///
/// # Safety
/// `c` is NULL or a live instance; `values` NULL or `n` writable values.
unsafe fn get_vector<M: Fmi2Model>(
    c: fmi2Component,
    function: &'static str,
    allowed: allowed::Allowed,
    (what, expected): (&'static str, usize),
    values: *mut fmi2Real,
    n: usize,
    get: impl FnOnce(&mut Instance<M>, &mut [f64]) -> crate::call_result::CallResult,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            function,
            allowed,
            || format!("{what} = {n}"),
            |i| {
                Instance::<M>::check_count(what, n, expected)?;
                let out = output_slice(values, n, function_argument(function))?;
                get(i, out)
            },
        )
    }
}

/// The name of the array argument of each vector getter, for messages.
fn function_argument(function: &str) -> &'static str {
    match function {
        "fmi2GetDerivatives" => "derivatives",
        "fmi2GetEventIndicators" => "eventIndicators",
        "fmi2GetNominalsOfContinuousStates" => "x_nominal",
        _ => "x",
    }
}

/// `fmi2GetDerivatives`.
///
/// # Safety
/// `c` is NULL or a live instance; `derivatives` NULL or `nx` writable.
pub unsafe fn fmi2GetDerivatives<M: Fmi2Model>(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        get_vector::<M>(
            c,
            "fmi2GetDerivatives",
            allowed::GET_DERIVATIVES,
            ("nx", M::CONTINUOUS_STATES),
            derivatives,
            nx,
            |i, out| i.get_derivatives(out),
        )
    }
}

/// `fmi2GetEventIndicators`.
///
/// # Safety
/// `c` is NULL or a live instance; `eventIndicators` NULL or `ni` writable.
pub unsafe fn fmi2GetEventIndicators<M: Fmi2Model>(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        get_vector::<M>(
            c,
            "fmi2GetEventIndicators",
            allowed::GET_DERIVATIVES,
            ("ni", M::EVENT_INDICATORS),
            eventIndicators,
            ni,
            |i, out| i.get_event_indicators(out),
        )
    }
}

/// `fmi2GetContinuousStates`.
///
/// # Safety
/// `c` is NULL or a live instance; `x` NULL or `nx` writable.
pub unsafe fn fmi2GetContinuousStates<M: Fmi2Model>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        get_vector::<M>(
            c,
            "fmi2GetContinuousStates",
            allowed::GET_DERIVATIVES,
            ("nx", M::CONTINUOUS_STATES),
            x,
            nx,
            |i, out| i.get_continuous_states(out),
        )
    }
}

/// `fmi2GetNominalsOfContinuousStates`.
///
/// # Safety
/// `c` is NULL or a live instance; `x_nominal` NULL or `nx` writable.
pub unsafe fn fmi2GetNominalsOfContinuousStates<M: Fmi2Model>(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        get_vector::<M>(
            c,
            "fmi2GetNominalsOfContinuousStates",
            allowed::GET_NOMINALS,
            ("nx", M::CONTINUOUS_STATES),
            x_nominal,
            nx,
            |i, out| i.get_nominals(out),
        )
    }
}

/// `fmi2GetDirectionalDerivative` (FMI 2.0 section 2.1.9): for a Model
/// Exchange instance, the unknowns are derivatives or outputs and the
/// knowns continuous states or inputs, all by value reference.
///
/// # Safety
/// `c` is NULL or a live instance; the arrays NULL or of the given sizes.
pub unsafe fn fmi2GetDirectionalDerivative<M: Fmi2Model>(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetDirectionalDerivative",
            allowed::GET_DIRECTIONAL_DERIVATIVE,
            || format!("nUnknown = {nUnknown}, nKnown = {nKnown}"),
            |i| {
                let unknowns = input_slice(vUnknown_ref, nUnknown, "vUnknown_ref")?;
                let knowns = input_slice(vKnown_ref, nKnown, "vKnown_ref")?;
                let seed = input_slice(dvKnown, nKnown, "dvKnown")?;
                let result = output_slice(dvUnknown, nUnknown, "dvUnknown")?;
                i.directional_derivative(unknowns, knowns, seed, result)
            },
        )
    }
}
