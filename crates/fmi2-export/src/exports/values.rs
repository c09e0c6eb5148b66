//! Getting and setting variable values (FMI 2.0 section 2.1.7), once for
//! all four types: `K` is [`crate::values::Real`], `Integer`, `Boolean` or
//! `Str`. Which variable may be set when is decided in `variable_access`.

use crate::c_args::{input_slice, output_slice};
use crate::guard::with_instance;
use crate::model::Fmi2Model;
use crate::state_machine as allowed;
use crate::types::*;
use crate::values::ValueKind;

fn describe(vr: *const fmi2ValueReference, nvr: usize) -> String {
    // SAFETY: called only from the functions below, whose callers pass
    // `nvr` valid references or NULL; a NULL is reported by the body
    // instead.
    match unsafe { input_slice(vr, nvr, "vr") } {
        Ok(vrs) => format!("vr = {vrs:?}"),
        Err(_) => format!("vr = NULL, nvr = {nvr}"),
    }
}

/// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`, `fmi2GetString`.
///
/// # Safety
/// `c` is NULL or a live instance of `M`; `vr` and `value` hold `nvr`
/// elements.
pub unsafe fn get_values<M: Fmi2Model, K: ValueKind>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut K::C,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            K::GET,
            allowed::GET_VALUES,
            || describe(vr, nvr),
            |instance| {
                let vrs = input_slice(vr, nvr, "vr")?;
                let values = output_slice(value, nvr, "value")?;
                instance.get_values::<K>(vrs, values)
            },
        )
    }
}

/// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`, `fmi2SetString`.
///
/// # Safety
/// `c` is NULL or a live instance of `M`; `vr` and `value` hold `nvr`
/// elements (strings NULL or NUL-terminated).
pub unsafe fn set_values<M: Fmi2Model, K: ValueKind>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const K::C,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            K::SET,
            allowed::SET_VALUES,
            || describe(vr, nvr),
            |instance| {
                let vrs = input_slice(vr, nvr, "vr")?;
                let values = input_slice(value, nvr, "value")?;
                // SAFETY (of the enclosing block): the elements are what
                // the caller guarantees.
                let converted = values.iter().map(|&v| K::from_c(v));
                instance.set_values::<K>(vrs, converted)
            },
        )
    }
}
