//! Stepping and the status queries of Co-Simulation (FMI 2.0 sections
//! 4.2.2 and 4.2.3).

use crate::c_args::{input_slice, output_slice};
use crate::call_result::{CallResult, Completed, Discarded};
use crate::guard::with_instance;
use crate::model::Fmi2Model;
use crate::state_machine as allowed;
use crate::types::*;

/// `fmi2DoStep`: advances [currentCommunicationPoint, + h] synchronously.
/// Any step size is accepted (`canHandleVariableCommunicationStepSize`); a
/// numerical failure returns fmi2Error with the reason and time in the log,
/// and the outputs keep their last finite values.
///
/// # Safety
/// `c` is NULL or a live instance.
pub unsafe fn fmi2DoStep<M: Fmi2Model>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2DoStep",
            allowed::DO_STEP,
            || {
                format!("currentCommunicationPoint = {currentCommunicationPoint}, communicationStepSize = {communicationStepSize}, noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}")
            },
            |instance| instance.do_step(currentCommunicationPoint, communicationStepSize),
        )
    }
}

/// `fmi2SetRealInputDerivatives`: derivatives of Real inputs up to the
/// model's `MAX_INPUT_DERIVATIVE_ORDER`; other orders and variables are
/// refused with the reason.
///
/// # Safety
/// `c` is NULL or a live instance; `vr`, `order` and `value` hold `nvr`
/// elements.
pub unsafe fn fmi2SetRealInputDerivatives<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2SetRealInputDerivatives",
            allowed::SET_INPUT_DERIVATIVES,
            || match (
                input_slice(vr, nvr, "vr"),
                input_slice(order, nvr, "order"),
                input_slice(value, nvr, "value"),
            ) {
                (Ok(vrs), Ok(orders), Ok(values)) => {
                    format!("vr = {vrs:?}, order = {orders:?}, value = {values:?}")
                }
                _ => format!("nvr = {nvr}, a NULL array"),
            },
            |instance| {
                instance.require_co_simulation()?;
                let vrs = input_slice(vr, nvr, "vr")?;
                let orders = input_slice(order, nvr, "order")?;
                let values = input_slice(value, nvr, "value")?;
                instance.set_real_input_derivatives(vrs, orders, values)
            },
        )
    }
}

/// `fmi2CancelStep`: allowed only while an asynchronous step is pending,
/// which never happens here (`canRunAsynchronuously="false"`).
///
/// # Safety
/// `c` is NULL or a live instance.
pub unsafe fn fmi2CancelStep<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2CancelStep",
            allowed::CANCEL_STEP,
            String::new,
            |_| unreachable!(),
        )
    }
}

/// Writes `answer` to the single output `value`.
///
/// # Safety
/// `value` is NULL or writable.
unsafe fn answer<T>(value: *mut T, answer: T) -> CallResult {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    let out = unsafe { output_slice(value, 1, "value") }?;
    out[0] = answer;
    Ok(Completed::Ok)
}

/// `fmi2GetStatus`: `fmi2DoStepStatus` is fmi2OK, since a step returns
/// only when it is done; other kinds do not apply (fmi2Discard).
///
/// # Safety
/// `c` is NULL or a live instance; `value` writable.
pub unsafe fn fmi2GetStatus<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetStatus",
            allowed::GET_STATUS,
            || format!("s = {s}"),
            |instance| {
                instance.require_co_simulation()?;
                match s {
                    fmi2DoStepStatus => answer(value, fmi2OK),
                    _ => instance.discard(Discarded::NoValueOfType {
                        kind: s,
                        value_type: "fmi2Status",
                    }),
                }
            },
        )
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the instance time.
///
/// # Safety
/// `c` is NULL or a live instance; `value` writable.
pub unsafe fn fmi2GetRealStatus<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetRealStatus",
            allowed::GET_STATUS,
            || format!("s = {s}"),
            |instance| {
                instance.require_co_simulation()?;
                match s {
                    fmi2LastSuccessfulTime => answer(value, instance.time()),
                    _ => instance.discard(Discarded::NoValueOfType {
                        kind: s,
                        value_type: "Real",
                    }),
                }
            },
        )
    }
}

/// `fmi2GetIntegerStatus`: no status kind has an Integer value in FMI 2.0.
///
/// # Safety
/// `c` is NULL or a live instance; `value` writable.
pub unsafe fn fmi2GetIntegerStatus<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetIntegerStatus",
            allowed::GET_STATUS,
            || format!("s = {s}"),
            |instance| {
                instance.require_co_simulation()?;
                instance.discard(Discarded::NoValueOfType {
                    kind: s,
                    value_type: "Integer",
                })
            },
        )
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is false, the FMU never asks
/// to end the simulation.
///
/// # Safety
/// `c` is NULL or a live instance; `value` writable.
pub unsafe fn fmi2GetBooleanStatus<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetBooleanStatus",
            allowed::GET_STATUS,
            || format!("s = {s}"),
            |instance| {
                instance.require_co_simulation()?;
                match s {
                    fmi2Terminated => answer(value, fmi2False),
                    _ => instance.discard(Discarded::NoValueOfType {
                        kind: s,
                        value_type: "Boolean",
                    }),
                }
            },
        )
    }
}

/// `fmi2GetStringStatus`: `fmi2PendingStatus` applies only to a pending
/// asynchronous step, which never exists here.
///
/// # Safety
/// `c` is NULL or a live instance; `value` writable.
pub unsafe fn fmi2GetStringStatus<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetStringStatus",
            allowed::GET_STATUS,
            || format!("s = {s}"),
            |instance| {
                instance.require_co_simulation()?;
                instance.discard(Discarded::NoPendingStep { kind: s })
            },
        )
    }
}
