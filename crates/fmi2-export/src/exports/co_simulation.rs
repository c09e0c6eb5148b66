//! Stepping and the status queries of Co-Simulation (FMI 2.0 sections
//! 4.2.2 and 4.2.3).

use crate::c_args::{input_slice, output_slice};
use crate::call_result::{CallResult, Completed, Discarded};
use crate::guarded_macro::guarded;
use crate::state_machine as allowed;
use crate::types::*;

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

guarded! {
    [c: fmi2Component] -> fmi2Status;

    /// `fmi2DoStep`: advances [currentCommunicationPoint, + h]
    /// synchronously. Any step size is accepted
    /// (`canHandleVariableCommunicationStepSize`); a numerical failure
    /// returns fmi2Error with the reason and time in the log, and the
    /// outputs keep their last finite values.
    ///
    /// # Safety
    /// `c` is NULL or a live instance.
    fn fmi2DoStep(
        currentCommunicationPoint: fmi2Real,
        communicationStepSize: fmi2Real,
        noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    ) in allowed::DO_STEP,
        logs format!("currentCommunicationPoint = {currentCommunicationPoint}, communicationStepSize = {communicationStepSize}, noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}"),
        |instance| instance.do_step(currentCommunicationPoint, communicationStepSize);

    /// `fmi2SetRealInputDerivatives`: derivatives of Real inputs up to the
    /// model's `MAX_INPUT_DERIVATIVE_ORDER`; other orders and variables
    /// are refused with the reason.
    ///
    /// # Safety
    /// `c` is NULL or a live instance; `vr`, `order` and `value` hold
    /// `nvr` elements.
    fn fmi2SetRealInputDerivatives(
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *const fmi2Real,
    ) in allowed::SET_INPUT_DERIVATIVES,
        logs match (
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
        };

    /// `fmi2CancelStep`: allowed only while an asynchronous step is
    /// pending, which never happens here (`canRunAsynchronuously="false"`).
    ///
    /// # Safety
    /// `c` is NULL or a live instance.
    fn fmi2CancelStep() in allowed::CANCEL_STEP, |_| unreachable!();

    /// `fmi2GetIntegerStatus`: no status kind has an Integer value in FMI
    /// 2.0.
    ///
    /// # Safety
    /// `c` is NULL or a live instance; `value` writable.
    fn fmi2GetIntegerStatus(s: fmi2StatusKind, _value: *mut fmi2Integer) in allowed::GET_STATUS,
        logs format!("s = {s}"),
        |instance| {
            instance.require_co_simulation()?;
            instance.discard(Discarded::NoValueOfType {
                kind: s,
                value_type: "Integer",
            })
        };

    /// `fmi2GetStringStatus`: `fmi2PendingStatus` applies only to a
    /// pending asynchronous step, which never exists here.
    ///
    /// # Safety
    /// `c` is NULL or a live instance; `value` writable.
    fn fmi2GetStringStatus(s: fmi2StatusKind, _value: *mut fmi2String) in allowed::GET_STATUS,
        logs format!("s = {s}"),
        |instance| {
            instance.require_co_simulation()?;
            instance.discard(Discarded::NoPendingStep { kind: s })
        };
}

/// Defines the status queries whose value type has a value for one
/// status kind: the C type and its name for the discard of every other
/// kind, the kind, and its value on the instance.
macro_rules! status_queries {
    ($(
        $(#[$doc:meta])*
        $name:ident($c:ty, $value_type:literal): $kind:ident => |$i:pat_param| $answer:expr;
    )*) => {
        guarded! {
            [c: fmi2Component] -> fmi2Status;
            $(
                $(#[$doc])*
                ///
                /// # Safety
                /// `c` is NULL or a live instance; `value` writable.
                fn $name(s: fmi2StatusKind, value: *mut $c) in allowed::GET_STATUS,
                    logs format!("s = {s}"),
                    |instance| {
                        instance.require_co_simulation()?;
                        match s {
                            $kind => {
                                let $i = &*instance;
                                answer(value, $answer)
                            }
                            _ => instance.discard(Discarded::NoValueOfType {
                                kind: s,
                                value_type: $value_type,
                            }),
                        }
                    };
            )*
        }
    };
}

status_queries! {
    /// `fmi2GetStatus`: `fmi2DoStepStatus` is fmi2OK, since a step returns
    /// only when it is done; other kinds do not apply (fmi2Discard).
    fmi2GetStatus(fmi2Status, "fmi2Status"): fmi2DoStepStatus => |_| fmi2OK;
    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the instance time.
    fmi2GetRealStatus(fmi2Real, "Real"): fmi2LastSuccessfulTime => |i| i.time();
    /// `fmi2GetBooleanStatus`: `fmi2Terminated` is false, the FMU never
    /// asks to end the simulation.
    fmi2GetBooleanStatus(fmi2Boolean, "Boolean"): fmi2Terminated => |_| fmi2False;
}
