//! [`export_fmi2!`]: the exported symbols of an FMU.

/// Defines, in the invoking crate (its cdylib is the FMU's library), the
/// `#[no_mangle] extern "C"` functions of FMI 2.0 (common, Model Exchange
/// and Co-Simulation) for the model type `$model` (an
/// [`Fmi2Model`](crate::Fmi2Model)). Each is one call of the generic
/// function in [`exports`](crate::exports) that does the work; the symbols
/// must be defined in the model's crate because only there the model type
/// is known.
///
/// The functions are listed by what they call, each with its C signature
/// once, as in [`export_fmi3!`](crate::export_fmi3): the ones that call
/// the generic function of their own name (`@forward`; `@forward_with` for
/// a group that shares its leading arguments), and the getters and setters
/// of the four types through their [`ValueKind`](crate::values::ValueKind)
/// (`@values`).
///
/// Invoke it once per cdylib: two invocations would define every symbol
/// twice. Nor may two crates that invoke it be linked into one binary
/// (their symbols clash); keep the invocation in a cdylib-only crate when
/// the model crate is also used as a library elsewhere.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        /// `fmi2GetTypesPlatform`.
        #[no_mangle]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::os::raw::c_char {
            $crate::exports::fmi2GetTypesPlatform()
        }

        /// `fmi2GetVersion`.
        #[no_mangle]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::os::raw::c_char {
            $crate::exports::fmi2GetVersion()
        }

        $crate::forward_exports!(@forward [$crate::exports] $model:
            /// `fmi2Instantiate`.
            fn fmi2Instantiate(
                instanceName: $crate::types::fmi2String,
                fmuType: $crate::types::fmi2Type,
                fmuGUID: $crate::types::fmi2String,
                fmuResourceLocation: $crate::types::fmi2String,
                functions: *const $crate::types::fmi2CallbackFunctions,
                visible: $crate::types::fmi2Boolean,
                loggingOn: $crate::types::fmi2Boolean,
            ) -> $crate::types::fmi2Component;
            /// `fmi2FreeInstance`.
            fn fmi2FreeInstance(c: $crate::types::fmi2Component);
        );

        $crate::forward_exports!(@forward_with [$crate::exports] $model,
            [c: $crate::types::fmi2Component,] -> $crate::types::fmi2Status;
            /// `fmi2SetDebugLogging`.
            fn fmi2SetDebugLogging(
                loggingOn: $crate::types::fmi2Boolean,
                nCategories: usize,
                categories: *const $crate::types::fmi2String,
            );
            /// `fmi2SetupExperiment`.
            fn fmi2SetupExperiment(
                toleranceDefined: $crate::types::fmi2Boolean,
                tolerance: $crate::types::fmi2Real,
                startTime: $crate::types::fmi2Real,
                stopTimeDefined: $crate::types::fmi2Boolean,
                stopTime: $crate::types::fmi2Real,
            );
            /// `fmi2EnterInitializationMode`.
            fn fmi2EnterInitializationMode();
            /// `fmi2ExitInitializationMode`.
            fn fmi2ExitInitializationMode();
            /// `fmi2Terminate`.
            fn fmi2Terminate();
            /// `fmi2Reset`.
            fn fmi2Reset();
            /// `fmi2GetFMUstate`.
            fn fmi2GetFMUstate(FMUstate: *mut $crate::types::fmi2FMUstate);
            /// `fmi2SetFMUstate`.
            fn fmi2SetFMUstate(FMUstate: $crate::types::fmi2FMUstate);
            /// `fmi2FreeFMUstate`.
            fn fmi2FreeFMUstate(FMUstate: *mut $crate::types::fmi2FMUstate);
            /// `fmi2SerializedFMUstateSize`.
            fn fmi2SerializedFMUstateSize(FMUstate: $crate::types::fmi2FMUstate, size: *mut usize);
            /// `fmi2SerializeFMUstate`.
            fn fmi2SerializeFMUstate(
                FMUstate: $crate::types::fmi2FMUstate,
                serializedState: *mut $crate::types::fmi2Byte,
                size: usize,
            );
            /// `fmi2DeSerializeFMUstate`.
            fn fmi2DeSerializeFMUstate(
                serializedState: *const $crate::types::fmi2Byte,
                size: usize,
                FMUstate: *mut $crate::types::fmi2FMUstate,
            );
            /// `fmi2GetDirectionalDerivative`.
            fn fmi2GetDirectionalDerivative(
                vUnknown_ref: *const $crate::types::fmi2ValueReference,
                nUnknown: usize,
                vKnown_ref: *const $crate::types::fmi2ValueReference,
                nKnown: usize,
                dvKnown: *const $crate::types::fmi2Real,
                dvUnknown: *mut $crate::types::fmi2Real,
            );
            /// `fmi2EnterEventMode`.
            fn fmi2EnterEventMode();
            /// `fmi2NewDiscreteStates`.
            fn fmi2NewDiscreteStates(fmi2eventInfo: *mut $crate::types::fmi2EventInfo);
            /// `fmi2EnterContinuousTimeMode`.
            fn fmi2EnterContinuousTimeMode();
            /// `fmi2CompletedIntegratorStep`.
            fn fmi2CompletedIntegratorStep(
                noSetFMUStatePriorToCurrentPoint: $crate::types::fmi2Boolean,
                enterEventMode: *mut $crate::types::fmi2Boolean,
                terminateSimulation: *mut $crate::types::fmi2Boolean,
            );
            /// `fmi2SetTime`.
            fn fmi2SetTime(time: $crate::types::fmi2Real);
            /// `fmi2SetContinuousStates`.
            fn fmi2SetContinuousStates(x: *const $crate::types::fmi2Real, nx: usize);
            /// `fmi2GetDerivatives`.
            fn fmi2GetDerivatives(derivatives: *mut $crate::types::fmi2Real, nx: usize);
            /// `fmi2GetEventIndicators`.
            fn fmi2GetEventIndicators(eventIndicators: *mut $crate::types::fmi2Real, ni: usize);
            /// `fmi2GetContinuousStates`.
            fn fmi2GetContinuousStates(x: *mut $crate::types::fmi2Real, nx: usize);
            /// `fmi2GetNominalsOfContinuousStates`.
            fn fmi2GetNominalsOfContinuousStates(x_nominal: *mut $crate::types::fmi2Real, nx: usize);
            /// `fmi2SetRealInputDerivatives`.
            fn fmi2SetRealInputDerivatives(
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                order: *const $crate::types::fmi2Integer,
                value: *const $crate::types::fmi2Real,
            );
            /// `fmi2GetRealOutputDerivatives`.
            fn fmi2GetRealOutputDerivatives(
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                order: *const $crate::types::fmi2Integer,
                value: *mut $crate::types::fmi2Real,
            );
            /// `fmi2DoStep`.
            fn fmi2DoStep(
                currentCommunicationPoint: $crate::types::fmi2Real,
                communicationStepSize: $crate::types::fmi2Real,
                noSetFMUStatePriorToCurrentPoint: $crate::types::fmi2Boolean,
            );
            /// `fmi2CancelStep`.
            fn fmi2CancelStep();
            /// `fmi2GetStatus`.
            fn fmi2GetStatus(s: $crate::types::fmi2StatusKind, value: *mut $crate::types::fmi2Status);
            /// `fmi2GetRealStatus`.
            fn fmi2GetRealStatus(s: $crate::types::fmi2StatusKind, value: *mut $crate::types::fmi2Real);
            /// `fmi2GetIntegerStatus`.
            fn fmi2GetIntegerStatus(
                s: $crate::types::fmi2StatusKind,
                value: *mut $crate::types::fmi2Integer,
            );
            /// `fmi2GetBooleanStatus`.
            fn fmi2GetBooleanStatus(
                s: $crate::types::fmi2StatusKind,
                value: *mut $crate::types::fmi2Boolean,
            );
            /// `fmi2GetStringStatus`.
            fn fmi2GetStringStatus(
                s: $crate::types::fmi2StatusKind,
                value: *mut $crate::types::fmi2String,
            );
        );

        $crate::export_fmi2!(@values $model:
            fmi2GetReal, fmi2SetReal, $crate::values::Real, $crate::types::fmi2Real;
            fmi2GetInteger, fmi2SetInteger, $crate::values::Integer, $crate::types::fmi2Integer;
            fmi2GetBoolean, fmi2SetBoolean, $crate::values::Boolean, $crate::types::fmi2Boolean;
            fmi2GetString, fmi2SetString, $crate::values::Str, $crate::types::fmi2String;
        );
    };

    // The getter and setter of each value type, from one generic pair.
    (@values $model:ty: $($get:ident, $set:ident, $kind:ty, $c:ty);* $(;)?) => {
        $(
            $crate::export_fmi2!(@value_array $get(*mut $c)
                => $crate::exports::get_values::<$model, $kind>);
            $crate::export_fmi2!(@value_array $set(*const $c)
                => $crate::exports::set_values::<$model, $kind>);
        )*
    };

    // A getter or setter of the values of `vr` through `$function`.
    (@value_array $name:ident($value:ty) => $($function:tt)*) => {
        $crate::forward_exports!(@export
            #[doc = concat!("`", stringify!($name), "`.")]
            fn $name(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                value: $value,
            ) -> $crate::types::fmi2Status
            => $($function)*(c, vr, nvr, value)
        );
    };
}
