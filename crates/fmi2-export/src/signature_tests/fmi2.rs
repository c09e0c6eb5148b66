//! Every exported function has exactly the type of its FMI 2.0 typedef as
//! bindgen generates it from the standard's headers (fmi-sys). The checks
//! are coercions in constants: a mismatch fails to compile this test.

/// The exports of a model of this crate's tests, expanded by the macro
/// every FMU crate invokes.
mod fmu {
    pub use crate::types;
    crate::export_fmi2!(crate::test_model::Counter);
}
use fmi_sys::fmi2 as standard;

// fmi2Instantiate takes the crate's own `fmi2CallbackFunctions`; it is
// checked field by field below, and the function with everything else
// from fmi-sys in `instantiate_has_the_standard_signature`.
same_type! {
    fmi2GetTypesPlatform => fmi2GetTypesPlatformTYPE,
    fmi2GetVersion => fmi2GetVersionTYPE,
    fmi2SetDebugLogging => fmi2SetDebugLoggingTYPE,
    fmi2FreeInstance => fmi2FreeInstanceTYPE,
    fmi2SetupExperiment => fmi2SetupExperimentTYPE,
    fmi2EnterInitializationMode => fmi2EnterInitializationModeTYPE,
    fmi2ExitInitializationMode => fmi2ExitInitializationModeTYPE,
    fmi2Terminate => fmi2TerminateTYPE,
    fmi2Reset => fmi2ResetTYPE,
    fmi2GetReal => fmi2GetRealTYPE,
    fmi2GetInteger => fmi2GetIntegerTYPE,
    fmi2GetBoolean => fmi2GetBooleanTYPE,
    fmi2GetString => fmi2GetStringTYPE,
    fmi2SetReal => fmi2SetRealTYPE,
    fmi2SetInteger => fmi2SetIntegerTYPE,
    fmi2SetBoolean => fmi2SetBooleanTYPE,
    fmi2SetString => fmi2SetStringTYPE,
    fmi2GetFMUstate => fmi2GetFMUstateTYPE,
    fmi2SetFMUstate => fmi2SetFMUstateTYPE,
    fmi2FreeFMUstate => fmi2FreeFMUstateTYPE,
    fmi2SerializedFMUstateSize => fmi2SerializedFMUstateSizeTYPE,
    fmi2SerializeFMUstate => fmi2SerializeFMUstateTYPE,
    fmi2DeSerializeFMUstate => fmi2DeSerializeFMUstateTYPE,
    fmi2GetDirectionalDerivative => fmi2GetDirectionalDerivativeTYPE,
    fmi2SetRealInputDerivatives => fmi2SetRealInputDerivativesTYPE,
    fmi2GetRealOutputDerivatives => fmi2GetRealOutputDerivativesTYPE,
    fmi2DoStep => fmi2DoStepTYPE,
    fmi2CancelStep => fmi2CancelStepTYPE,
    fmi2GetStatus => fmi2GetStatusTYPE,
    fmi2GetRealStatus => fmi2GetRealStatusTYPE,
    fmi2GetIntegerStatus => fmi2GetIntegerStatusTYPE,
    fmi2GetBooleanStatus => fmi2GetBooleanStatusTYPE,
    fmi2GetStringStatus => fmi2GetStringStatusTYPE,
    fmi2EnterEventMode => fmi2EnterEventModeTYPE,
    fmi2EnterContinuousTimeMode => fmi2EnterContinuousTimeModeTYPE,
    fmi2CompletedIntegratorStep => fmi2CompletedIntegratorStepTYPE,
    fmi2SetTime => fmi2SetTimeTYPE,
    fmi2SetContinuousStates => fmi2SetContinuousStatesTYPE,
    fmi2GetDerivatives => fmi2GetDerivativesTYPE,
    fmi2GetEventIndicators => fmi2GetEventIndicatorsTYPE,
    fmi2GetContinuousStates => fmi2GetContinuousStatesTYPE,
    fmi2GetNominalsOfContinuousStates => fmi2GetNominalsOfContinuousStatesTYPE,
}

/// fmi2NewDiscreteStates takes the crate's own `fmi2EventInfo`: the same
/// layout as the header's, field by field.
#[test]
fn event_info_has_the_standard_layout() {
    same_layout!(fmu::types::fmi2EventInfo, standard::fmi2EventInfo:
        nextEventTime,
        nextEventTimeDefined,
        newDiscreteStatesNeeded,
    );
}

#[test]
fn instantiate_has_the_standard_signature() {
    type Instantiate = unsafe extern "C" fn(
        standard::fmi2String,
        standard::fmi2Type,
        standard::fmi2String,
        standard::fmi2String,
        *const fmu::types::fmi2CallbackFunctions,
        standard::fmi2Boolean,
        standard::fmi2Boolean,
    ) -> standard::fmi2Component;
    let _: Instantiate = fmu::fmi2Instantiate;
}

#[test]
fn callback_functions_have_the_standard_layout() {
    type Ours = fmu::types::fmi2CallbackFunctions;
    type Theirs = standard::fmi2CallbackFunctions;
    same_layout!(Ours, Theirs:
        logger,
        allocateMemory,
        freeMemory,
        stepFinished,
        componentEnvironment,
    );
    assert_eq!(std::mem::align_of::<Ours>(), std::mem::align_of::<Theirs>());
    // Each field has the standard's type, too.
    let theirs = Theirs {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let _ours = Ours {
        logger: theirs.logger,
        allocateMemory: theirs.allocateMemory,
        freeMemory: theirs.freeMemory,
        stepFinished: theirs.stepFinished,
        componentEnvironment: theirs.componentEnvironment,
    };
}

#[test]
fn constants_have_the_standard_values() {
    use fmu::types as ours;
    assert_eq!(ours::fmi2OK, standard::fmi2Status_fmi2OK);
    assert_eq!(ours::fmi2Warning, standard::fmi2Status_fmi2Warning);
    assert_eq!(ours::fmi2Discard, standard::fmi2Status_fmi2Discard);
    assert_eq!(ours::fmi2Error, standard::fmi2Status_fmi2Error);
    assert_eq!(ours::fmi2Fatal, standard::fmi2Status_fmi2Fatal);
    assert_eq!(ours::fmi2Pending, standard::fmi2Status_fmi2Pending);
    assert_eq!(
        ours::fmi2ModelExchange,
        standard::fmi2Type_fmi2ModelExchange
    );
    assert_eq!(ours::fmi2CoSimulation, standard::fmi2Type_fmi2CoSimulation);
    assert_eq!(
        ours::fmi2DoStepStatus,
        standard::fmi2StatusKind_fmi2DoStepStatus
    );
    assert_eq!(
        ours::fmi2PendingStatus,
        standard::fmi2StatusKind_fmi2PendingStatus
    );
    assert_eq!(
        ours::fmi2LastSuccessfulTime,
        standard::fmi2StatusKind_fmi2LastSuccessfulTime
    );
    assert_eq!(
        ours::fmi2Terminated,
        standard::fmi2StatusKind_fmi2Terminated
    );
    assert_eq!(ours::fmi2True as u32, standard::fmi2True);
    assert_eq!(ours::fmi2False as u32, standard::fmi2False);
}

#[test]
fn every_exported_function_is_checked() {
    let mut checked: Vec<&str> = CHECKED.to_vec();
    checked.push("fmi2Instantiate");
    checked.push("fmi2NewDiscreteStates");
    let mut standard = crate::function_names::FMI2_CO_SIMULATION_FUNCTIONS.to_vec();
    standard.extend(crate::function_names::FMI2_MODEL_EXCHANGE_FUNCTIONS);
    super::assert_same_functions(&checked, &standard);
}
