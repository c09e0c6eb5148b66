//! Which FMI 3.0 function may be called in which state (FMI 3.0 sections
//! 3.2 and 4.2, the state machines of Model Exchange and Co-Simulation).
//! The states are those of FMI 2.0 ([`FmiState`]); *Step Mode* of 3.0 is
//! [`FmiState::StepComplete`]. Where a 3.0 function is the 2.0 function of
//! another name, its set is the one of `crate::state_machine`.
//!
//! Only the states this FMU can reach exist: it has no structural
//! parameters (no *Configuration Mode*), no clocks, no event mode in
//! Co-Simulation (`hasEventMode="false"`) and no intermediate update.

use crate::state_machine::{self, Allowed, FmiState::*};

pub use crate::state_machine::{
    ANY_STATE, COMPLETED_INTEGRATOR_STEP, DO_STEP, ENTER_CONTINUOUS_TIME_MODE, ENTER_EVENT_MODE,
    EXIT_INITIALIZATION, GET_DERIVATIVES, GET_DIRECTIONAL_DERIVATIVE, GET_NOMINALS,
    GET_OUTPUT_DERIVATIVES, GET_VALUES, SET_CONTINUOUS_STATES, SET_TIME, SET_VALUES, TERMINATE,
};

/// `fmi3EnterInitializationMode`, which takes the arguments of 2.0's
/// `fmi2SetupExperiment`: where both 2.0 functions are allowed.
pub const ENTER_INITIALIZATION: Allowed = state_machine::BEFORE_INITIALIZATION;
/// `fmi3UpdateDiscreteStates`, 2.0's `fmi2NewDiscreteStates`.
pub const UPDATE_DISCRETE_STATES: Allowed = state_machine::NEW_DISCRETE_STATES;
/// `fmi3GetNumberOfContinuousStates`, `…EventIndicators`: like the
/// nominals, known from instantiation on.
pub const GET_NUMBERS: Allowed = GET_NOMINALS;
/// `fmi3EnterStepMode`: only from a Co-Simulation event mode, which this
/// FMU does not have.
pub const ENTER_STEP_MODE: Allowed = Allowed::of(&[]);
/// `fmi3EnterConfigurationMode`: the states it may be called in; the FMU
/// has no structural parameter and refuses it there with the reason.
pub const ENTER_CONFIGURATION_MODE: Allowed = Allowed::of(&[Instantiated, StepComplete, EventMode]);
/// `fmi3ExitConfigurationMode`: only in (re)configuration mode, which is
/// never entered.
pub const EXIT_CONFIGURATION_MODE: Allowed = Allowed::of(&[]);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sets_follow_the_state_machines_of_fmi3() {
        assert!(ENTER_INITIALIZATION.contains(Instantiated));
        assert!(!ENTER_INITIALIZATION.contains(InitializationMode));
        assert!(DO_STEP.contains(StepComplete) && !DO_STEP.contains(EventMode));
        assert!(UPDATE_DISCRETE_STATES.contains(EventMode));
        assert!(!UPDATE_DISCRETE_STATES.contains(ContinuousTimeMode));
        assert!(GET_NUMBERS.contains(Instantiated) && !GET_NUMBERS.contains(StepComplete));
        for state in [
            Instantiated,
            InitializationMode,
            StepComplete,
            EventMode,
            Error,
        ] {
            assert!(!ENTER_STEP_MODE.contains(state));
            assert!(!EXIT_CONFIGURATION_MODE.contains(state));
        }
    }
}
