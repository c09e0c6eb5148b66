//! The one way into an instance from C: null check, call logging, state
//! check, panic containment and error reporting, in that order, for every
//! exported function that takes an `fmi2Component`.

use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::call_result::{CallError, CallResult, Completed};
use crate::error::FmiError;
use crate::instance::Instance;
use crate::log_category::LogCategory;
use crate::model::Fmi2Model;
use crate::state_machine::Allowed;
use crate::types::{fmi2Component, fmi2Discard, fmi2Error, fmi2Status, fmi2Warning};

/// The text of a panic payload.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".to_string()
    }
}

/// Runs `body` on the instance behind `c` if `function` is allowed in its
/// state, and returns its status. A warning or a discard is logged in its
/// category; an error or a panic is logged, puts the instance in the error
/// state and returns fmi2Error; no panic crosses into C.
///
/// # Safety
/// `c` is NULL or a pointer returned by the `fmi2Instantiate` of model
/// `M` and not yet freed, used by one thread at a time (FMI 2.0 section
/// 2.1.4).
pub unsafe fn with_instance<M: Fmi2Model>(
    c: fmi2Component,
    function: &'static str,
    allowed: Allowed,
    describe_call: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> fmi2Status {
    if c.is_null() {
        // No instance, so no logger to say it to.
        return fmi2Error;
    }
    // SAFETY: by the contract above, `c` came from `Box::into_raw` in
    // fmi2Instantiate and nobody else uses it during this call.
    let instance = unsafe { &mut *(c as *mut Instance<M>) };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        instance.log_call(|| format!("{function}({})", describe_call()));
        if !allowed.contains(instance.state) {
            use crate::instance::{Interface, Standard};
            let section = match (instance.standard, instance.interface) {
                (Standard::Fmi2, Interface::ModelExchange) => "FMI 2.0 section 3.2.3",
                (Standard::Fmi2, Interface::CoSimulation) => "FMI 2.0 section 4.2.4",
                (Standard::Fmi3, Interface::ModelExchange) => "FMI 3.0 section 3.2",
                (Standard::Fmi3, Interface::CoSimulation) => "FMI 3.0 section 4.2",
            };
            return Err(CallError::Error(FmiError::NotAllowedInState {
                state: instance.state,
                section,
            }));
        }
        body(instance)
    }));
    let failure = match outcome {
        Ok(Ok(Completed::Ok)) => return crate::types::fmi2OK,
        Ok(Ok(Completed::Warning(finding))) => {
            report(
                instance,
                fmi2Warning,
                LogCategory::StatusWarning,
                function,
                &finding.to_string(),
            );
            return fmi2Warning;
        }
        Ok(Err(CallError::Discard(reason))) => {
            report(
                instance,
                fmi2Discard,
                LogCategory::StatusDiscard,
                function,
                &reason.to_string(),
            );
            return fmi2Discard;
        }
        // The message is phrased here, at the boundary, from the error.
        Ok(Err(CallError::Error(e))) => e.to_string(),
        Err(payload) => format!("internal error: {}", panic_message(payload.as_ref())),
    };
    // Reporting must not unwind either.
    let _ = catch_unwind(AssertUnwindSafe(|| instance.fail(function, &failure)));
    fmi2Error
}

/// Logs `message` of `function` with `status` in `category`, without
/// unwinding.
fn report<M: Fmi2Model>(
    instance: &Instance<M>,
    status: fmi2Status,
    category: LogCategory,
    function: &str,
    message: &str,
) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        instance
            .logger
            .log(status, category, &format!("{function}: {message}"))
    }));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::logger::Logger;
    use crate::state_machine::{FmiState, ANY_STATE, DO_STEP};
    use crate::test_model::Counter;

    /// An instance behind a raw pointer, as fmi2Instantiate makes it.
    fn raw_instance() -> fmi2Component {
        let logger = Logger::new(None, std::ptr::null_mut(), "test", true);
        Box::into_raw(Box::new(Instance::<Counter>::new(
            logger,
            crate::instance::Interface::CoSimulation,
        ))) as fmi2Component
    }

    fn free(c: fmi2Component) -> FmiState {
        // SAFETY: `c` came from raw_instance and is not used afterwards.
        unsafe { Box::from_raw(c as *mut Instance<Counter>) }.state
    }

    #[test]
    fn a_panic_becomes_fmi2_error_and_the_error_state() {
        let c = raw_instance();
        // SAFETY: a live instance, one thread.
        let status = unsafe {
            with_instance::<Counter>(c, "fmi2Test", ANY_STATE, String::new, |_| {
                panic!("boom 100%")
            })
        };
        assert_eq!(status, fmi2Error);
        assert_eq!(free(c), FmiState::Error);
    }

    #[test]
    fn a_call_in_the_wrong_state_does_not_run() {
        let c = raw_instance();
        let mut ran = false;
        // SAFETY: a live instance, one thread.
        let status = unsafe {
            with_instance::<Counter>(c, "fmi2DoStep", DO_STEP, String::new, |_| {
                ran = true;
                Ok(Completed::Ok)
            })
        };
        assert_eq!(status, fmi2Error);
        assert!(!ran);
        assert_eq!(free(c), FmiState::Error);
    }

    #[test]
    fn a_null_instance_is_an_error() {
        // SAFETY: NULL is allowed by the contract.
        let status = unsafe {
            with_instance::<Counter>(
                std::ptr::null_mut(),
                "fmi2Reset",
                ANY_STATE,
                String::new,
                |_| Ok(Completed::Ok),
            )
        };
        assert_eq!(status, fmi2Error);
    }
}
