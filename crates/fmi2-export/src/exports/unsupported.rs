//! Functions of capabilities this FMU does not offer (yet): output
//! derivatives (`maxOutputDerivativeOrder="0"`). They are exported all the same, as
//! masters resolve every function of the interface when they load the
//! library (fmpy and the `fmi` crate do); each one checks the state like any
//! other and returns fmi2Error with the reason.

use crate::error::{FmiError, Unsupported};
use crate::guard::with_instance;
use crate::model::Fmi2Model;
use crate::state_machine::{self as allowed, Allowed};
use crate::types::*;

/// Refuses a call of a capability the modelDescription does not declare.
///
/// # Safety
/// `c` is NULL or a live instance.
unsafe fn not_offered<M: Fmi2Model>(
    c: fmi2Component,
    function: &'static str,
    allowed: Allowed,
    attribute: &'static str,
    value: &'static str,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(c, function, allowed, String::new, |_| {
            Err(FmiError::NotSupported(Unsupported::Declared { attribute, value }).into())
        })
    }
}

/// `fmi2GetRealOutputDerivatives`.
///
/// # Safety
/// `c` is NULL or a live instance.
pub unsafe fn fmi2GetRealOutputDerivatives<M: Fmi2Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        not_offered::<M>(
            c,
            "fmi2GetRealOutputDerivatives",
            allowed::GET_OUTPUT_DERIVATIVES,
            "maxOutputDerivativeOrder",
            "0",
        )
    }
}
