//! The co-simulation state machine of FMI 2.0 (section 4.2.4, figure and
//! table "Calling sequence of Co-Simulation C functions"): which function may
//! be called in which state. Every exported function names its [`Allowed`]
//! set, as the Modelica Reference FMUs do with their masks.
//!
//! Only the states this FMU can reach exist: `fmi2DoStep` is synchronous
//! (`canRunAsynchronuously="false"`), so there is no *stepInProgress* or
//! *stepCanceled*, and the FMU never returns fmi2Discard from a step, so
//! there is no *stepFailed*. Every fmi2Error moves the instance to
//! [`FmiState::Error`] (section 2.1.3: "the simulation cannot be continued
//! with this FMU instance"); `fmi2Reset` or `fmi2FreeInstance` leave it.

/// The interface an instance was made for (`fmi2Type` of fmi2Instantiate).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

/// The version of the standard an instance was made through: the calls
/// and their states are the same where the versions agree, the messages
/// name the version's own functions and sections.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    /// The function that sets start and stop time.
    pub const fn setup_function(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2SetupExperiment",
            Standard::Fmi3 => "fmi3EnterInitializationMode",
        }
    }

    /// The function that ends initialization mode.
    pub const fn exit_initialization_function(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2ExitInitializationMode",
            Standard::Fmi3 => "fmi3ExitInitializationMode",
        }
    }

    /// The setter of real numbers.
    pub const fn set_real_function(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2SetReal",
            Standard::Fmi3 => "fmi3SetFloat64",
        }
    }
}

/// The state of one instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiState {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi2DoStep` (the standard's *stepComplete*).
    StepComplete,
    /// After `fmi2Terminate`.
    Terminated,
    /// After any call that returned fmi2Error.
    Error,
    /// Model Exchange: after `fmi2ExitInitializationMode` and
    /// `fmi2EnterEventMode` (section 3.2.3).
    EventMode,
    /// Model Exchange: after `fmi2EnterContinuousTimeMode`, where the
    /// master integrates.
    ContinuousTimeMode,
}

impl FmiState {
    const ALL: [FmiState; 7] = [
        FmiState::Instantiated,
        FmiState::InitializationMode,
        FmiState::StepComplete,
        FmiState::Terminated,
        FmiState::Error,
        FmiState::EventMode,
        FmiState::ContinuousTimeMode,
    ];

    /// Whether the state belongs to Model Exchange only.
    pub const fn is_model_exchange(self) -> bool {
        matches!(self, FmiState::EventMode | FmiState::ContinuousTimeMode)
    }

    const fn bit(self) -> u8 {
        1 << (self as u8)
    }

    /// A stable number for the state, as a serialized FMU state stores it.
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// The state of [`FmiState::code`], if the number is one.
    pub fn from_code(code: u8) -> Option<FmiState> {
        FmiState::ALL.into_iter().find(|s| s.code() == code)
    }
}

/// A set of states in which a function may be called.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Allowed(u8);

impl Allowed {
    pub const fn of(states: &[FmiState]) -> Allowed {
        let mut mask = 0;
        let mut i = 0;
        while i < states.len() {
            mask |= states[i].bit();
            i += 1;
        }
        Allowed(mask)
    }

    /// This set without `states`.
    pub const fn except(self, states: &[FmiState]) -> Allowed {
        Allowed(self.0 & !Allowed::of(states).0)
    }

    pub const fn contains(self, state: FmiState) -> bool {
        self.0 & state.bit() != 0
    }
}

use FmiState::*;

/// `fmi2FreeInstance`, `fmi2Reset`, and the FMU-state functions (section
/// 2.1.3: after fmi2Error a master may restore a state with
/// `fmi2SetFMUstate`).
pub const ANY_STATE: Allowed = Allowed::of(&FmiState::ALL);
/// `fmi2SetDebugLogging`.
pub const SET_DEBUG_LOGGING: Allowed = ANY_STATE;
/// `fmi2SetupExperiment`, `fmi2EnterInitializationMode`.
pub const BEFORE_INITIALIZATION: Allowed = Allowed::of(&[Instantiated]);
/// `fmi2ExitInitializationMode`.
pub const EXIT_INITIALIZATION: Allowed = Allowed::of(&[InitializationMode]);
/// `fmi2Terminate`.
pub const TERMINATE: Allowed = Allowed::of(&[StepComplete, EventMode, ContinuousTimeMode]);
/// `fmi2GetReal`, `…Integer`, `…Boolean`, `…String`: from initialization
/// mode on, in every state.
pub const GET_VALUES: Allowed = ANY_STATE.except(&[Instantiated]);
/// `fmi2SetReal`, `…Integer`, `…Boolean`, `…String`; which variables may be
/// set depends on the state too (see `variable_access`).
pub const SET_VALUES: Allowed = Allowed::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
]);
/// `fmi2SetRealInputDerivatives`.
pub const SET_INPUT_DERIVATIVES: Allowed =
    Allowed::of(&[Instantiated, InitializationMode, StepComplete]);
/// `fmi2GetRealOutputDerivatives`.
pub const GET_OUTPUT_DERIVATIVES: Allowed = Allowed::of(&[StepComplete, Terminated, Error]);
/// `fmi2GetDirectionalDerivative`: wherever values can be read (the
/// standard's tables list the same states for both).
pub const GET_DIRECTIONAL_DERIVATIVE: Allowed = GET_VALUES;
/// `fmi2DoStep`.
pub const DO_STEP: Allowed = Allowed::of(&[StepComplete]);
/// `fmi2CancelStep`: only in *stepInProgress*, which this FMU never enters.
pub const CANCEL_STEP: Allowed = Allowed::of(&[]);
/// `fmi2GetStatus`, `fmi2Get{Real,Integer,Boolean,String}Status`.
pub const GET_STATUS: Allowed = Allowed::of(&[StepComplete, Terminated]);

// Model Exchange (FMI 2.0 section 3.2.3, table "Calling sequence of
// Model Exchange C functions"). A co-simulation instance never enters
// EventMode or ContinuousTimeMode, so these refuse it.

/// `fmi2SetTime`.
pub const SET_TIME: Allowed = Allowed::of(&[EventMode, ContinuousTimeMode]);
/// `fmi2SetContinuousStates`.
pub const SET_CONTINUOUS_STATES: Allowed = Allowed::of(&[ContinuousTimeMode]);
/// `fmi2EnterEventMode` (also accepted in event mode, as the Modelica
/// Reference FMUs do: it changes nothing there).
pub const ENTER_EVENT_MODE: Allowed = Allowed::of(&[EventMode, ContinuousTimeMode]);
/// `fmi2NewDiscreteStates`.
pub const NEW_DISCRETE_STATES: Allowed = Allowed::of(&[EventMode]);
/// `fmi2EnterContinuousTimeMode`.
pub const ENTER_CONTINUOUS_TIME_MODE: Allowed = Allowed::of(&[EventMode]);
/// `fmi2CompletedIntegratorStep`.
pub const COMPLETED_INTEGRATOR_STEP: Allowed = Allowed::of(&[ContinuousTimeMode]);
/// `fmi2GetDerivatives`, `fmi2GetEventIndicators`, `fmi2GetContinuousStates`.
pub const GET_DERIVATIVES: Allowed = Allowed::of(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);
/// `fmi2GetNominalsOfContinuousStates`.
pub const GET_NOMINALS: Allowed = Allowed::of(&[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_follow_the_standard_table() {
        assert!(DO_STEP.contains(StepComplete));
        assert!(!DO_STEP.contains(InitializationMode));
        assert!(SET_VALUES.contains(Instantiated) && !SET_VALUES.contains(Terminated));
        assert!(GET_VALUES.contains(Error) && !GET_VALUES.contains(Instantiated));
        assert!(ANY_STATE.contains(Error) && ANY_STATE.contains(Terminated));
        for state in FmiState::ALL {
            assert!(!CANCEL_STEP.contains(state));
            assert_eq!(FmiState::from_code(state.code()), Some(state));
            assert_eq!(GET_VALUES.contains(state), state != Instantiated);
        }
        assert_eq!(FmiState::from_code(7), None);
        assert!(SET_CONTINUOUS_STATES.contains(ContinuousTimeMode));
        assert!(!SET_CONTINUOUS_STATES.contains(EventMode));
        assert!(!GET_DERIVATIVES.contains(StepComplete) && !GET_DERIVATIVES.contains(Instantiated));
        assert!(GET_NOMINALS.contains(Instantiated));
        assert!(!DO_STEP.contains(EventMode) && !DO_STEP.contains(ContinuousTimeMode));
    }
}
