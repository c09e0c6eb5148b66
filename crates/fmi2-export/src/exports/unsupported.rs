//! Functions of capabilities this FMU does not offer (yet): output
//! derivatives (`maxOutputDerivativeOrder="0"`). They are exported all the same, as
//! masters resolve every function of the interface when they load the
//! library (fmpy and the `fmi` crate do); each one checks the state like any
//! other and returns fmi2Error with the reason.

use crate::error::{FmiError, Unsupported};
use crate::guarded_macro::guarded;
use crate::state_machine as allowed;
use crate::types::*;

guarded! {
    [c: fmi2Component] -> fmi2Status;

    /// `fmi2GetRealOutputDerivatives`.
    ///
    /// # Safety
    /// `c` is NULL or a live instance.
    fn fmi2GetRealOutputDerivatives(
        _vr: *const fmi2ValueReference,
        _nvr: usize,
        _order: *const fmi2Integer,
        _value: *mut fmi2Real,
    ) in allowed::GET_OUTPUT_DERIVATIVES,
        |_| {
            let missing = Unsupported::declared("maxOutputDerivativeOrder", "0");
            Err(FmiError::NotSupported(missing).into())
        };
}
