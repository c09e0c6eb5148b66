//! [`export_fmi3!`]: the exported symbols of an FMI 3.0 FMU.

/// Defines, in the invoking crate, every `#[no_mangle] extern "C"`
/// function of the FMI 3.0 API (common, Model Exchange, Co-Simulation and
/// Scheduled Execution functions) for the model type `$model` (an
/// [`Fmi2Model`](crate::Fmi2Model)). Each is one call of a generic
/// function in [`fmi3::exports`](crate::fmi3::exports). The names differ
/// from those of FMI 2.0, so one library may export both versions.
///
/// The functions are listed by what they call, each with its C signature
/// once: the ones that call the generic function of their own name
/// (`@forward`; `@forward_with` for a group that shares its leading
/// arguments), the getters and setters of the table's types through
/// their [`ValueKind`](crate::values::ValueKind) (`@table_types`), those of the types
/// no variable of the FMU has (`@no_variables`, `@no_variable`), and the
/// functions of capabilities the FMU does not offer (`@not_offered`).
///
/// Invoke it once per cdylib, like [`export_fmi2!`](crate::export_fmi2).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        /// `fmi3GetVersion`.
        #[no_mangle]
        pub extern "C" fn fmi3GetVersion() -> *const ::std::os::raw::c_char {
            $crate::fmi3::exports::fmi3GetVersion()
        }

        $crate::forward_exports!(@forward_with [$crate::fmi3::exports] $model,
            [
                instanceName: $crate::fmi3::types::fmi3String,
                instantiationToken: $crate::fmi3::types::fmi3String,
                resourcePath: $crate::fmi3::types::fmi3String,
                visible: $crate::fmi3::types::fmi3Boolean,
                loggingOn: $crate::fmi3::types::fmi3Boolean,
            ] -> $crate::fmi3::types::fmi3Instance;
            /// `fmi3InstantiateModelExchange`.
            fn fmi3InstantiateModelExchange(
                instanceEnvironment: $crate::fmi3::types::fmi3InstanceEnvironment,
                logMessage: $crate::fmi3::types::fmi3LogMessageCallback,
            );
            /// `fmi3InstantiateCoSimulation`.
            fn fmi3InstantiateCoSimulation(
                eventModeUsed: $crate::fmi3::types::fmi3Boolean,
                earlyReturnAllowed: $crate::fmi3::types::fmi3Boolean,
                requiredIntermediateVariables: *const $crate::fmi3::types::fmi3ValueReference,
                nRequiredIntermediateVariables: usize,
                instanceEnvironment: $crate::fmi3::types::fmi3InstanceEnvironment,
                logMessage: $crate::fmi3::types::fmi3LogMessageCallback,
                intermediateUpdate: $crate::fmi3::types::fmi3IntermediateUpdateCallback,
            );
            /// `fmi3InstantiateScheduledExecution`: not offered, NULL.
            fn fmi3InstantiateScheduledExecution(
                instanceEnvironment: $crate::fmi3::types::fmi3InstanceEnvironment,
                logMessage: $crate::fmi3::types::fmi3LogMessageCallback,
                clockUpdate: $crate::fmi3::types::fmi3ClockUpdateCallback,
                lockPreemption: $crate::fmi3::types::fmi3LockPreemptionCallback,
                unlockPreemption: $crate::fmi3::types::fmi3UnlockPreemptionCallback,
            );
        );

        $crate::forward_exports!(@forward [$crate::fmi3::exports] $model:
            /// `fmi3FreeInstance`.
            fn fmi3FreeInstance(instance: $crate::fmi3::types::fmi3Instance);
        );

        $crate::forward_exports!(@forward_with [$crate::fmi3::exports] $model,
            [instance: $crate::fmi3::types::fmi3Instance,] -> $crate::fmi3::types::fmi3Status;
            /// `fmi3SetDebugLogging`.
            fn fmi3SetDebugLogging(
                loggingOn: $crate::fmi3::types::fmi3Boolean,
                nCategories: usize,
                categories: *const $crate::fmi3::types::fmi3String,
            );
            /// `fmi3EnterInitializationMode`.
            fn fmi3EnterInitializationMode(
                toleranceDefined: $crate::fmi3::types::fmi3Boolean,
                tolerance: f64,
                startTime: f64,
                stopTimeDefined: $crate::fmi3::types::fmi3Boolean,
                stopTime: f64,
            );
            /// `fmi3ExitInitializationMode`.
            fn fmi3ExitInitializationMode();
            /// `fmi3EnterEventMode`.
            fn fmi3EnterEventMode();
            /// `fmi3Terminate`.
            fn fmi3Terminate();
            /// `fmi3Reset`.
            fn fmi3Reset();
            /// `fmi3EnterContinuousTimeMode`.
            fn fmi3EnterContinuousTimeMode();
            /// `fmi3EnterStepMode`.
            fn fmi3EnterStepMode();
            /// `fmi3EnterConfigurationMode`.
            fn fmi3EnterConfigurationMode();
            /// `fmi3ExitConfigurationMode`.
            fn fmi3ExitConfigurationMode();
            /// `fmi3EvaluateDiscreteStates`.
            fn fmi3EvaluateDiscreteStates();
            /// `fmi3GetFMUState`.
            fn fmi3GetFMUState(FMUState: *mut $crate::fmi3::types::fmi3FMUState);
            /// `fmi3SetFMUState`.
            fn fmi3SetFMUState(FMUState: $crate::fmi3::types::fmi3FMUState);
            /// `fmi3FreeFMUState`.
            fn fmi3FreeFMUState(FMUState: *mut $crate::fmi3::types::fmi3FMUState);
            /// `fmi3SerializedFMUStateSize`.
            fn fmi3SerializedFMUStateSize(
                FMUState: $crate::fmi3::types::fmi3FMUState,
                size: *mut usize,
            );
            /// `fmi3SerializeFMUState`.
            fn fmi3SerializeFMUState(
                FMUState: $crate::fmi3::types::fmi3FMUState,
                serializedState: *mut $crate::fmi3::types::fmi3Byte,
                size: usize,
            );
            /// `fmi3DeserializeFMUState`.
            fn fmi3DeserializeFMUState(
                serializedState: *const $crate::fmi3::types::fmi3Byte,
                size: usize,
                FMUState: *mut $crate::fmi3::types::fmi3FMUState,
            );
            /// `fmi3GetDirectionalDerivative`.
            fn fmi3GetDirectionalDerivative(
                unknowns: *const $crate::fmi3::types::fmi3ValueReference,
                nUnknowns: usize,
                knowns: *const $crate::fmi3::types::fmi3ValueReference,
                nKnowns: usize,
                seed: *const f64,
                nSeed: usize,
                sensitivity: *mut f64,
                nSensitivity: usize,
            );
            /// `fmi3UpdateDiscreteStates`.
            fn fmi3UpdateDiscreteStates(
                discreteStatesNeedUpdate: *mut bool,
                terminateSimulation: *mut bool,
                nominalsOfContinuousStatesChanged: *mut bool,
                valuesOfContinuousStatesChanged: *mut bool,
                nextEventTimeDefined: *mut bool,
                nextEventTime: *mut f64,
            );
            /// `fmi3CompletedIntegratorStep`.
            fn fmi3CompletedIntegratorStep(
                noSetFMUStatePriorToCurrentPoint: bool,
                enterEventMode: *mut bool,
                terminateSimulation: *mut bool,
            );
            /// `fmi3SetTime`.
            fn fmi3SetTime(time: f64);
            /// `fmi3SetContinuousStates`.
            fn fmi3SetContinuousStates(continuousStates: *const f64, nContinuousStates: usize);
            /// `fmi3GetContinuousStateDerivatives`.
            fn fmi3GetContinuousStateDerivatives(derivatives: *mut f64, nContinuousStates: usize);
            /// `fmi3GetEventIndicators`.
            fn fmi3GetEventIndicators(eventIndicators: *mut f64, nEventIndicators: usize);
            /// `fmi3GetContinuousStates`.
            fn fmi3GetContinuousStates(continuousStates: *mut f64, nContinuousStates: usize);
            /// `fmi3GetNominalsOfContinuousStates`.
            fn fmi3GetNominalsOfContinuousStates(nominals: *mut f64, nContinuousStates: usize);
            /// `fmi3GetNumberOfEventIndicators`.
            fn fmi3GetNumberOfEventIndicators(nEventIndicators: *mut usize);
            /// `fmi3GetNumberOfContinuousStates`.
            fn fmi3GetNumberOfContinuousStates(nContinuousStates: *mut usize);
            /// `fmi3DoStep`.
            fn fmi3DoStep(
                currentCommunicationPoint: f64,
                communicationStepSize: f64,
                noSetFMUStatePriorToCurrentPoint: bool,
                eventHandlingNeeded: *mut bool,
                terminateSimulation: *mut bool,
                earlyReturn: *mut bool,
                lastSuccessfulTime: *mut f64,
            );
        );

        $crate::export_fmi3!(@table_types $model:
            fmi3GetFloat64, fmi3SetFloat64, $crate::fmi3::values::Float64, $crate::fmi3::types::fmi3Float64;
            fmi3GetInt32, fmi3SetInt32, $crate::fmi3::values::Int32, $crate::fmi3::types::fmi3Int32;
            fmi3GetBoolean, fmi3SetBoolean, $crate::fmi3::values::Boolean, $crate::fmi3::types::fmi3Boolean;
            fmi3GetString, fmi3SetString, $crate::fmi3::values::Str, $crate::fmi3::types::fmi3String;
        );

        $crate::export_fmi3!(@no_variables $model:
            fmi3GetFloat32, fmi3SetFloat32, "Float32", $crate::fmi3::types::fmi3Float32;
            fmi3GetInt8, fmi3SetInt8, "Int8", $crate::fmi3::types::fmi3Int8;
            fmi3GetUInt8, fmi3SetUInt8, "UInt8", $crate::fmi3::types::fmi3UInt8;
            fmi3GetInt16, fmi3SetInt16, "Int16", $crate::fmi3::types::fmi3Int16;
            fmi3GetUInt16, fmi3SetUInt16, "UInt16", $crate::fmi3::types::fmi3UInt16;
            fmi3GetUInt32, fmi3SetUInt32, "UInt32", $crate::fmi3::types::fmi3UInt32;
            fmi3GetInt64, fmi3SetInt64, "Int64", $crate::fmi3::types::fmi3Int64;
            fmi3GetUInt64, fmi3SetUInt64, "UInt64", $crate::fmi3::types::fmi3UInt64;
        );

        $crate::export_fmi3!(@no_variable $model:
            fmi3GetBinary(
                _valueSizes: *mut usize,
                _values: *mut $crate::fmi3::types::fmi3Binary,
                _nValues: usize,
            ) in $crate::fmi3::exports::GET_VALUES, "Binary";
            fmi3SetBinary(
                _valueSizes: *const usize,
                _values: *const $crate::fmi3::types::fmi3Binary,
                _nValues: usize,
            ) in $crate::fmi3::exports::SET_VALUES, "Binary";
            fmi3GetClock(_values: *mut $crate::fmi3::types::fmi3Clock)
                in $crate::fmi3::exports::GET_VALUES, "Clock";
            fmi3SetClock(_values: *const $crate::fmi3::types::fmi3Clock)
                in $crate::fmi3::exports::SET_VALUES, "Clock";
            fmi3GetIntervalDecimal(
                _intervals: *mut f64,
                _qualifiers: *mut $crate::fmi3::types::fmi3IntervalQualifier,
            ) in $crate::state_machine::ANY_STATE, "Clock";
            fmi3GetIntervalFraction(
                _counters: *mut u64,
                _resolutions: *mut u64,
                _qualifiers: *mut $crate::fmi3::types::fmi3IntervalQualifier,
            ) in $crate::state_machine::ANY_STATE, "Clock";
            fmi3GetShiftDecimal(_shifts: *mut f64) in $crate::state_machine::ANY_STATE, "Clock";
            fmi3GetShiftFraction(_counters: *mut u64, _resolutions: *mut u64)
                in $crate::state_machine::ANY_STATE, "Clock";
            fmi3SetIntervalDecimal(_intervals: *const f64) in $crate::state_machine::ANY_STATE, "Clock";
            fmi3SetIntervalFraction(_counters: *const u64, _resolutions: *const u64)
                in $crate::state_machine::ANY_STATE, "Clock";
            fmi3SetShiftDecimal(_shifts: *const f64) in $crate::state_machine::ANY_STATE, "Clock";
            fmi3SetShiftFraction(_counters: *const u64, _resolutions: *const u64)
                in $crate::state_machine::ANY_STATE, "Clock";
        );

        $crate::export_fmi3!(@not_offered $model:
            fmi3GetNumberOfVariableDependencies(
                _valueReference: $crate::fmi3::types::fmi3ValueReference,
                _nDependencies: *mut usize,
            ) in $crate::state_machine::ANY_STATE,
                $crate::error::Unsupported::PerElementDependencies;
            fmi3GetVariableDependencies(
                _dependent: $crate::fmi3::types::fmi3ValueReference,
                _elementIndicesOfDependent: *mut usize,
                _independents: *mut $crate::fmi3::types::fmi3ValueReference,
                _elementIndicesOfIndependents: *mut usize,
                _dependencyKinds: *mut $crate::fmi3::types::fmi3DependencyKind,
                _nDependencies: usize,
            ) in $crate::state_machine::ANY_STATE,
                $crate::error::Unsupported::PerElementDependencies;
            fmi3GetAdjointDerivative(
                _unknowns: *const $crate::fmi3::types::fmi3ValueReference,
                _nUnknowns: usize,
                _knowns: *const $crate::fmi3::types::fmi3ValueReference,
                _nKnowns: usize,
                _seed: *const f64,
                _nSeed: usize,
                _sensitivity: *mut f64,
                _nSensitivity: usize,
            ) in $crate::fmi3::allowed::GET_DIRECTIONAL_DERIVATIVE,
                $crate::error::Unsupported::declared("providesAdjointDerivatives", "false");
            fmi3GetOutputDerivatives(
                _valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
                _nValueReferences: usize,
                _orders: *const i32,
                _values: *mut f64,
                _nValues: usize,
            ) in $crate::fmi3::allowed::GET_OUTPUT_DERIVATIVES,
                $crate::error::Unsupported::declared("maxOutputDerivativeOrder", "0");
            fmi3ActivateModelPartition(
                _clockReference: $crate::fmi3::types::fmi3ValueReference,
                _activationTime: f64,
            ) in $crate::state_machine::ANY_STATE,
                $crate::error::Unsupported::ScheduledExecution;
        );
    };

    // The getters and setters of the table's types, through their value
    // kind.
    (@table_types $model:ty: $($get:ident, $set:ident, $kind:ty, $c:ty);* $(;)?) => {
        $(
            $crate::export_fmi3!(@values $get(*mut $c)
                => $crate::fmi3::exports::get_values::<$model, $kind>);
            $crate::export_fmi3!(@values $set(*const $c)
                => $crate::fmi3::exports::set_values::<$model, $kind>);
        )*
    };

    // A getter or setter of an array of values through `$function`.
    (@values $name:ident($values:ty) => $($function:tt)*) => {
        $crate::forward_exports!(@export
            #[doc = concat!("`", stringify!($name), "`.")]
            fn $name(
                instance: $crate::fmi3::types::fmi3Instance,
                valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
                nValueReferences: usize,
                values: $values,
                nValues: usize,
            ) -> $crate::fmi3::types::fmi3Status
            => $($function)*(instance, (valueReferences, nValueReferences), (values, nValues))
        );
    };

    // The getter and setter of each array type no variable of the FMU has.
    (@no_variables $model:ty: $($get:ident, $set:ident, $type_name:literal, $c:ty);* $(;)?) => {
        $crate::export_fmi3!(@no_variable $model: $(
            $get(_values: *mut $c, _nValues: usize)
                in $crate::fmi3::exports::GET_VALUES, $type_name;
            $set(_values: *const $c, _nValues: usize)
                in $crate::fmi3::exports::SET_VALUES, $type_name;
        )*);
    };

    // A function on variables of a type no variable of the FMU has: its
    // arguments after the value references, the states it is allowed in
    // and the type's name.
    (@no_variable $model:ty: $(
        $name:ident($($arg:ident: $t:ty),* $(,)?) in $allowed:path, $type_name:literal;
    )*) => {
        $(
            $crate::forward_exports!(@export
                #[doc = concat!("`", stringify!($name), "`: the FMU has no ", $type_name, " variable.")]
                fn $name(
                    instance: $crate::fmi3::types::fmi3Instance,
                    valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
                    nValueReferences: usize,
                    $($arg: $t),*
                ) -> $crate::fmi3::types::fmi3Status
                => $crate::fmi3::exports::no_variable_of_type::<$model>(
                    instance, (stringify!($name), $allowed), $type_name,
                    (valueReferences, nValueReferences),
                )
            );
        )*
    };

    // A function of a capability the FMU does not offer: its arguments
    // after the instance, the states it is allowed in and what is missing.
    (@not_offered $model:ty: $(
        $name:ident($($arg:ident: $t:ty),* $(,)?) in $allowed:path, $capability:expr;
    )*) => {
        $(
            $crate::forward_exports!(@export
                #[doc = concat!("`", stringify!($name), "`: not offered.")]
                fn $name(
                    instance: $crate::fmi3::types::fmi3Instance,
                    $($arg: $t),*
                ) -> $crate::fmi3::types::fmi3Status
                => $crate::fmi3::exports::not_offered::<$model>(
                    instance, stringify!($name), $allowed, $capability,
                )
            );
        )*
    };
}
