//! The Model Exchange functions (FMI 2.0 section 3.2) and
//! `fmi2GetDirectionalDerivative`, generic over the model; `export_fmi2!`
//! exports them under the standard's names. Every one checks the Model
//! Exchange state machine (section 3.2.3), its pointers and the `nx`/`ni`
//! sizes before the model sees anything; the model checks the values.

use crate::c_args::{input_slice, output_slice};
use crate::call_result::Completed;
use crate::guarded_macro::{guarded, integrator_step_functions, vector_getters};
use crate::instance::Instance;
use crate::state_machine as allowed;
use crate::types::*;

guarded! {
    [c: fmi2Component] -> fmi2Status;

    /// `fmi2EnterEventMode`.
    ///
    /// # Safety
    /// `c` is NULL or a live instance.
    fn fmi2EnterEventMode() in allowed::ENTER_EVENT_MODE, |i| i.enter_event_mode();

    /// `fmi2EnterContinuousTimeMode`.
    ///
    /// # Safety
    /// `c` is NULL or a live instance.
    fn fmi2EnterContinuousTimeMode() in allowed::ENTER_CONTINUOUS_TIME_MODE,
        |i| i.enter_continuous_time_mode();

    /// `fmi2NewDiscreteStates`: the model has no discrete states and no
    /// time events, so one call completes the event iteration.
    ///
    /// # Safety
    /// `c` is NULL or a live instance; `eventInfo` NULL or writable.
    fn fmi2NewDiscreteStates(eventInfo: *mut fmi2EventInfo) in allowed::NEW_DISCRETE_STATES,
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
        };

    /// `fmi2SetContinuousStates`.
    ///
    /// # Safety
    /// `c` is NULL or a live instance; `x` NULL or `nx` readable values.
    fn fmi2SetContinuousStates(x: *const fmi2Real, nx: usize) in allowed::SET_CONTINUOUS_STATES,
        logs match input_slice(x, nx, "x") {
            Ok(x) => format!("x = {x:?}"),
            Err(_) => format!("x = NULL, nx = {nx}"),
        },
        |i| {
            Instance::<M>::check_count("nx", nx, M::CONTINUOUS_STATES)?;
            i.set_continuous_states(input_slice(x, nx, "x")?)
        };
}

integrator_step_functions! {
    [c: fmi2Component] -> fmi2Status; fmi2Boolean = fmi2False;
    fmi2SetTime, fmi2CompletedIntegratorStep;
}

vector_getters! {
    [c: fmi2Component] -> fmi2Status; [];
    fmi2GetDerivatives in allowed::GET_DERIVATIVES,
        derivatives, (nx, CONTINUOUS_STATES), get_derivatives;
    fmi2GetEventIndicators in allowed::GET_DERIVATIVES,
        eventIndicators, (ni, EVENT_INDICATORS), get_event_indicators;
    fmi2GetContinuousStates in allowed::GET_DERIVATIVES,
        x, (nx, CONTINUOUS_STATES), get_continuous_states;
    fmi2GetNominalsOfContinuousStates in allowed::GET_NOMINALS,
        x_nominal, (nx, CONTINUOUS_STATES), get_nominals;
}

guarded! {
    [c: fmi2Component] -> fmi2Status;

    /// `fmi2GetDirectionalDerivative` (FMI 2.0 section 2.1.9): for a Model
    /// Exchange instance, the unknowns are derivatives or outputs and the
    /// knowns continuous states or inputs, all by value reference.
    ///
    /// # Safety
    /// `c` is NULL or a live instance; the arrays NULL or of the given
    /// sizes.
    fn fmi2GetDirectionalDerivative(
        vUnknown_ref: *const fmi2ValueReference,
        nUnknown: usize,
        vKnown_ref: *const fmi2ValueReference,
        nKnown: usize,
        dvKnown: *const fmi2Real,
        dvUnknown: *mut fmi2Real,
    ) in allowed::GET_DIRECTIONAL_DERIVATIVE,
        logs format!("nUnknown = {nUnknown}, nKnown = {nKnown}"),
        |i| {
            let unknowns = input_slice(vUnknown_ref, nUnknown, "vUnknown_ref")?;
            let knowns = input_slice(vKnown_ref, nKnown, "vKnown_ref")?;
            let seed = input_slice(dvKnown, nKnown, "dvKnown")?;
            let result = output_slice(dvUnknown, nUnknown, "dvUnknown")?;
            i.directional_derivative(unknowns, knowns, seed, result)
        };
}
