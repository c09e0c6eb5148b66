//! [`export_fmi3!`]: the exported symbols of an FMI 3.0 FMU.

/// Defines, in the invoking crate, every `#[no_mangle] extern "C"`
/// function of the FMI 3.0 API (common, Model Exchange, Co-Simulation and
/// Scheduled Execution functions) for the model type `$model` (an
/// [`Fmi2Model`](crate::Fmi2Model)). Each is one call of the generic
/// function in [`fmi3::exports`](crate::fmi3::exports). The names differ
/// from those of FMI 2.0, so one library may export both versions.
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

        /// `fmi3SetDebugLogging`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetDebugLogging(
            instance: $crate::fmi3::types::fmi3Instance,
            loggingOn: $crate::fmi3::types::fmi3Boolean,
            nCategories: usize,
            categories: *const $crate::fmi3::types::fmi3String,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3SetDebugLogging::<$model>(
                    instance, loggingOn, nCategories, categories,
                )
            }
        }

        /// `fmi3InstantiateModelExchange`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            instanceName: $crate::fmi3::types::fmi3String,
            instantiationToken: $crate::fmi3::types::fmi3String,
            resourcePath: $crate::fmi3::types::fmi3String,
            visible: $crate::fmi3::types::fmi3Boolean,
            loggingOn: $crate::fmi3::types::fmi3Boolean,
            instanceEnvironment: $crate::fmi3::types::fmi3InstanceEnvironment,
            logMessage: $crate::fmi3::types::fmi3LogMessageCallback,
        ) -> $crate::fmi3::types::fmi3Instance {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3InstantiateModelExchange::<$model>(
                    instanceName,
                    instantiationToken,
                    resourcePath,
                    visible,
                    loggingOn,
                    instanceEnvironment,
                    logMessage,
                )
            }
        }

        /// `fmi3InstantiateCoSimulation`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
            instanceName: $crate::fmi3::types::fmi3String,
            instantiationToken: $crate::fmi3::types::fmi3String,
            resourcePath: $crate::fmi3::types::fmi3String,
            visible: $crate::fmi3::types::fmi3Boolean,
            loggingOn: $crate::fmi3::types::fmi3Boolean,
            eventModeUsed: $crate::fmi3::types::fmi3Boolean,
            earlyReturnAllowed: $crate::fmi3::types::fmi3Boolean,
            requiredIntermediateVariables: *const $crate::fmi3::types::fmi3ValueReference,
            nRequiredIntermediateVariables: usize,
            instanceEnvironment: $crate::fmi3::types::fmi3InstanceEnvironment,
            logMessage: $crate::fmi3::types::fmi3LogMessageCallback,
            intermediateUpdate: $crate::fmi3::types::fmi3IntermediateUpdateCallback,
        ) -> $crate::fmi3::types::fmi3Instance {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3InstantiateCoSimulation::<$model>(
                    instanceName,
                    instantiationToken,
                    resourcePath,
                    visible,
                    loggingOn,
                    eventModeUsed,
                    earlyReturnAllowed,
                    requiredIntermediateVariables,
                    nRequiredIntermediateVariables,
                    instanceEnvironment,
                    logMessage,
                    intermediateUpdate,
                )
            }
        }

        /// `fmi3InstantiateScheduledExecution`: not offered, NULL.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
            instanceName: $crate::fmi3::types::fmi3String,
            instantiationToken: $crate::fmi3::types::fmi3String,
            resourcePath: $crate::fmi3::types::fmi3String,
            visible: $crate::fmi3::types::fmi3Boolean,
            loggingOn: $crate::fmi3::types::fmi3Boolean,
            instanceEnvironment: $crate::fmi3::types::fmi3InstanceEnvironment,
            logMessage: $crate::fmi3::types::fmi3LogMessageCallback,
            clockUpdate: $crate::fmi3::types::fmi3ClockUpdateCallback,
            lockPreemption: $crate::fmi3::types::fmi3LockPreemptionCallback,
            unlockPreemption: $crate::fmi3::types::fmi3UnlockPreemptionCallback,
        ) -> $crate::fmi3::types::fmi3Instance {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3InstantiateScheduledExecution::<$model>(
                    instanceName,
                    instantiationToken,
                    resourcePath,
                    visible,
                    loggingOn,
                    instanceEnvironment,
                    logMessage,
                    clockUpdate,
                    lockPreemption,
                    unlockPreemption,
                )
            }
        }

        /// `fmi3FreeInstance`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3FreeInstance(instance: $crate::fmi3::types::fmi3Instance) {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe { $crate::fmi3::exports::fmi3FreeInstance::<$model>(instance) }
        }

        /// `fmi3EnterInitializationMode`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterInitializationMode(
            instance: $crate::fmi3::types::fmi3Instance,
            toleranceDefined: $crate::fmi3::types::fmi3Boolean,
            tolerance: f64,
            startTime: f64,
            stopTimeDefined: $crate::fmi3::types::fmi3Boolean,
            stopTime: f64,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3EnterInitializationMode::<$model>(
                    instance,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
        }

        $crate::export_fmi3!(@instance_calls $model:
            fmi3ExitInitializationMode,
            fmi3EnterEventMode,
            fmi3Terminate,
            fmi3Reset,
            fmi3EnterContinuousTimeMode,
            fmi3EnterStepMode,
            fmi3EnterConfigurationMode,
            fmi3ExitConfigurationMode,
            fmi3EvaluateDiscreteStates,
        );

        /// `fmi3GetFloat64`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetFloat64(
            instance: $crate::fmi3::types::fmi3Instance,
            valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
            nValueReferences: usize,
            values: *mut f64,
            nValues: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3GetFloat64::<$model>(
                    instance, valueReferences, nValueReferences, values, nValues,
                )
            }
        }

        /// `fmi3SetFloat64`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetFloat64(
            instance: $crate::fmi3::types::fmi3Instance,
            valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
            nValueReferences: usize,
            values: *const f64,
            nValues: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3SetFloat64::<$model>(
                    instance, valueReferences, nValueReferences, values, nValues,
                )
            }
        }

        $crate::export_fmi3!(@scalars $model:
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

        /// `fmi3GetBinary`: the FMU has no Binary variable.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetBinary(
            instance: $crate::fmi3::types::fmi3Instance,
            valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
            nValueReferences: usize,
            _valueSizes: *mut usize,
            _values: *mut $crate::fmi3::types::fmi3Binary,
            _nValues: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::no_variable_of_type::<$model>(
                    instance, "fmi3GetBinary", $crate::fmi3::exports::GET_VALUES, "Binary",
                    valueReferences, nValueReferences,
                )
            }
        }

        /// `fmi3SetBinary`: the FMU has no Binary variable.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetBinary(
            instance: $crate::fmi3::types::fmi3Instance,
            valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
            nValueReferences: usize,
            _valueSizes: *const usize,
            _values: *const $crate::fmi3::types::fmi3Binary,
            _nValues: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::no_variable_of_type::<$model>(
                    instance, "fmi3SetBinary", $crate::fmi3::exports::SET_VALUES, "Binary",
                    valueReferences, nValueReferences,
                )
            }
        }

        /// `fmi3GetClock`: the FMU has no clock.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetClock(
            instance: $crate::fmi3::types::fmi3Instance,
            valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
            nValueReferences: usize,
            _values: *mut $crate::fmi3::types::fmi3Clock,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::no_variable_of_type::<$model>(
                    instance, "fmi3GetClock", $crate::fmi3::exports::GET_VALUES, "Clock",
                    valueReferences, nValueReferences,
                )
            }
        }

        /// `fmi3SetClock`: the FMU has no clock.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetClock(
            instance: $crate::fmi3::types::fmi3Instance,
            valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
            nValueReferences: usize,
            _values: *const $crate::fmi3::types::fmi3Clock,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::no_variable_of_type::<$model>(
                    instance, "fmi3SetClock", $crate::fmi3::exports::SET_VALUES, "Clock",
                    valueReferences, nValueReferences,
                )
            }
        }

        $crate::export_fmi3!(@clock_timing $model:
            fmi3GetIntervalDecimal(intervals: *mut f64, qualifiers: *mut $crate::fmi3::types::fmi3IntervalQualifier),
            fmi3GetIntervalFraction(counters: *mut u64, resolutions: *mut u64, qualifiers: *mut $crate::fmi3::types::fmi3IntervalQualifier),
            fmi3GetShiftDecimal(shifts: *mut f64),
            fmi3GetShiftFraction(counters: *mut u64, resolutions: *mut u64),
            fmi3SetIntervalDecimal(intervals: *const f64),
            fmi3SetIntervalFraction(counters: *const u64, resolutions: *const u64),
            fmi3SetShiftDecimal(shifts: *const f64),
            fmi3SetShiftFraction(counters: *const u64, resolutions: *const u64),
        );

        /// `fmi3GetNumberOfVariableDependencies`: not offered.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
            instance: $crate::fmi3::types::fmi3Instance,
            _valueReference: $crate::fmi3::types::fmi3ValueReference,
            _nDependencies: *mut usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::not_offered::<$model>(
                    instance, "fmi3GetNumberOfVariableDependencies", $crate::state_machine::ANY_STATE,
                    $crate::error::Unsupported::PerElementDependencies,
                )
            }
        }

        /// `fmi3GetVariableDependencies`: not offered.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetVariableDependencies(
            instance: $crate::fmi3::types::fmi3Instance,
            _dependent: $crate::fmi3::types::fmi3ValueReference,
            _elementIndicesOfDependent: *mut usize,
            _independents: *mut $crate::fmi3::types::fmi3ValueReference,
            _elementIndicesOfIndependents: *mut usize,
            _dependencyKinds: *mut $crate::fmi3::types::fmi3DependencyKind,
            _nDependencies: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::not_offered::<$model>(
                    instance, "fmi3GetVariableDependencies", $crate::state_machine::ANY_STATE,
                    $crate::error::Unsupported::PerElementDependencies,
                )
            }
        }

        /// `fmi3GetFMUState`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetFMUState(
            instance: $crate::fmi3::types::fmi3Instance,
            FMUState: *mut $crate::fmi3::types::fmi3FMUState,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe { $crate::fmi3::exports::fmi3GetFMUState::<$model>(instance, FMUState) }
        }

        /// `fmi3SetFMUState`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetFMUState(
            instance: $crate::fmi3::types::fmi3Instance,
            FMUState: $crate::fmi3::types::fmi3FMUState,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe { $crate::fmi3::exports::fmi3SetFMUState::<$model>(instance, FMUState) }
        }

        /// `fmi3FreeFMUState`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3FreeFMUState(
            instance: $crate::fmi3::types::fmi3Instance,
            FMUState: *mut $crate::fmi3::types::fmi3FMUState,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe { $crate::fmi3::exports::fmi3FreeFMUState::<$model>(instance, FMUState) }
        }

        /// `fmi3SerializedFMUStateSize`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
            instance: $crate::fmi3::types::fmi3Instance,
            FMUState: $crate::fmi3::types::fmi3FMUState,
            size: *mut usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe { $crate::fmi3::exports::fmi3SerializedFMUStateSize::<$model>(instance, FMUState, size) }
        }

        /// `fmi3SerializeFMUState`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SerializeFMUState(
            instance: $crate::fmi3::types::fmi3Instance,
            FMUState: $crate::fmi3::types::fmi3FMUState,
            serializedState: *mut $crate::fmi3::types::fmi3Byte,
            size: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3SerializeFMUState::<$model>(instance, FMUState, serializedState, size)
            }
        }

        /// `fmi3DeserializeFMUState`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3DeserializeFMUState(
            instance: $crate::fmi3::types::fmi3Instance,
            serializedState: *const $crate::fmi3::types::fmi3Byte,
            size: usize,
            FMUState: *mut $crate::fmi3::types::fmi3FMUState,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3DeserializeFMUState::<$model>(instance, serializedState, size, FMUState)
            }
        }

        /// `fmi3GetDirectionalDerivative`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
            instance: $crate::fmi3::types::fmi3Instance,
            unknowns: *const $crate::fmi3::types::fmi3ValueReference,
            nUnknowns: usize,
            knowns: *const $crate::fmi3::types::fmi3ValueReference,
            nKnowns: usize,
            seed: *const f64,
            nSeed: usize,
            sensitivity: *mut f64,
            nSensitivity: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3GetDirectionalDerivative::<$model>(
                    instance, unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity, nSensitivity,
                )
            }
        }

        /// `fmi3GetAdjointDerivative`: not offered.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetAdjointDerivative(
            instance: $crate::fmi3::types::fmi3Instance,
            _unknowns: *const $crate::fmi3::types::fmi3ValueReference,
            _nUnknowns: usize,
            _knowns: *const $crate::fmi3::types::fmi3ValueReference,
            _nKnowns: usize,
            _seed: *const f64,
            _nSeed: usize,
            _sensitivity: *mut f64,
            _nSensitivity: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::not_offered::<$model>(
                    instance, "fmi3GetAdjointDerivative", $crate::fmi3::allowed::GET_DIRECTIONAL_DERIVATIVE,
                    $crate::error::Unsupported::Declared { attribute: "providesAdjointDerivatives", value: "false" },
                )
            }
        }

        /// `fmi3UpdateDiscreteStates`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
            instance: $crate::fmi3::types::fmi3Instance,
            discreteStatesNeedUpdate: *mut bool,
            terminateSimulation: *mut bool,
            nominalsOfContinuousStatesChanged: *mut bool,
            valuesOfContinuousStatesChanged: *mut bool,
            nextEventTimeDefined: *mut bool,
            nextEventTime: *mut f64,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3UpdateDiscreteStates::<$model>(
                    instance,
                    discreteStatesNeedUpdate,
                    terminateSimulation,
                    nominalsOfContinuousStatesChanged,
                    valuesOfContinuousStatesChanged,
                    nextEventTimeDefined,
                    nextEventTime,
                )
            }
        }

        /// `fmi3CompletedIntegratorStep`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
            instance: $crate::fmi3::types::fmi3Instance,
            noSetFMUStatePriorToCurrentPoint: bool,
            enterEventMode: *mut bool,
            terminateSimulation: *mut bool,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3CompletedIntegratorStep::<$model>(
                    instance, noSetFMUStatePriorToCurrentPoint, enterEventMode, terminateSimulation,
                )
            }
        }

        /// `fmi3SetTime`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetTime(
            instance: $crate::fmi3::types::fmi3Instance,
            time: f64,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe { $crate::fmi3::exports::fmi3SetTime::<$model>(instance, time) }
        }

        /// `fmi3SetContinuousStates`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetContinuousStates(
            instance: $crate::fmi3::types::fmi3Instance,
            continuousStates: *const f64,
            nContinuousStates: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3SetContinuousStates::<$model>(instance, continuousStates, nContinuousStates)
            }
        }

        $crate::export_fmi3!(@vectors $model:
            fmi3GetContinuousStateDerivatives,
            fmi3GetEventIndicators,
            fmi3GetContinuousStates,
            fmi3GetNominalsOfContinuousStates,
        );

        /// `fmi3GetNumberOfEventIndicators`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
            instance: $crate::fmi3::types::fmi3Instance,
            nEventIndicators: *mut usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe { $crate::fmi3::exports::fmi3GetNumberOfEventIndicators::<$model>(instance, nEventIndicators) }
        }

        /// `fmi3GetNumberOfContinuousStates`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
            instance: $crate::fmi3::types::fmi3Instance,
            nContinuousStates: *mut usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe { $crate::fmi3::exports::fmi3GetNumberOfContinuousStates::<$model>(instance, nContinuousStates) }
        }

        /// `fmi3GetOutputDerivatives`: not offered.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetOutputDerivatives(
            instance: $crate::fmi3::types::fmi3Instance,
            _valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
            _nValueReferences: usize,
            _orders: *const i32,
            _values: *mut f64,
            _nValues: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::not_offered::<$model>(
                    instance, "fmi3GetOutputDerivatives", $crate::fmi3::allowed::GET_OUTPUT_DERIVATIVES,
                    $crate::error::Unsupported::Declared { attribute: "maxOutputDerivativeOrder", value: "0" },
                )
            }
        }

        /// `fmi3DoStep`.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3DoStep(
            instance: $crate::fmi3::types::fmi3Instance,
            currentCommunicationPoint: f64,
            communicationStepSize: f64,
            noSetFMUStatePriorToCurrentPoint: bool,
            eventHandlingNeeded: *mut bool,
            terminateSimulation: *mut bool,
            earlyReturn: *mut bool,
            lastSuccessfulTime: *mut f64,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::fmi3DoStep::<$model>(
                    instance,
                    currentCommunicationPoint,
                    communicationStepSize,
                    noSetFMUStatePriorToCurrentPoint,
                    eventHandlingNeeded,
                    terminateSimulation,
                    earlyReturn,
                    lastSuccessfulTime,
                )
            }
        }

        /// `fmi3ActivateModelPartition`: Scheduled Execution is not offered.
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3ActivateModelPartition(
            instance: $crate::fmi3::types::fmi3Instance,
            _clockReference: $crate::fmi3::types::fmi3ValueReference,
            _activationTime: f64,
        ) -> $crate::fmi3::types::fmi3Status {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe {
                $crate::fmi3::exports::not_offered::<$model>(
                    instance, "fmi3ActivateModelPartition", $crate::state_machine::ANY_STATE,
                    $crate::error::Unsupported::ScheduledExecution,
                )
            }
        }
    };

    // Functions that take only the instance.
    (@instance_calls $model:ty: $($name:ident),* $(,)?) => {
        $(
            #[doc = concat!("`", stringify!($name), "`.")]
            ///
            /// # Safety
            /// See the standard.
            #[no_mangle]
            pub unsafe extern "C" fn $name(
                instance: $crate::fmi3::types::fmi3Instance,
            ) -> $crate::fmi3::types::fmi3Status {
                // SAFETY: the master's guarantees are those of the callee.
                unsafe { $crate::fmi3::exports::$name::<$model>(instance) }
            }
        )*
    };

    // The getters and setters of the table's scalar types besides Float64.
    (@scalars $model:ty: $($get:ident, $set:ident, $kind:ty, $c:ty);* $(;)?) => {
        $(
            #[doc = concat!("`", stringify!($get), "`.")]
            ///
            /// # Safety
            /// See the standard.
            #[no_mangle]
            #[allow(non_snake_case, clippy::too_many_arguments)]
            pub unsafe extern "C" fn $get(
                instance: $crate::fmi3::types::fmi3Instance,
                valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
                nValueReferences: usize,
                values: *mut $c,
                nValues: usize,
            ) -> $crate::fmi3::types::fmi3Status {
                // SAFETY: the master's guarantees are those of the callee.
                unsafe {
                    $crate::fmi3::exports::get_scalars::<$model, $kind>(
                        instance, valueReferences, nValueReferences, values, nValues,
                    )
                }
            }

            #[doc = concat!("`", stringify!($set), "`.")]
            ///
            /// # Safety
            /// See the standard.
            #[no_mangle]
            #[allow(non_snake_case, clippy::too_many_arguments)]
            pub unsafe extern "C" fn $set(
                instance: $crate::fmi3::types::fmi3Instance,
                valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
                nValueReferences: usize,
                values: *const $c,
                nValues: usize,
            ) -> $crate::fmi3::types::fmi3Status {
                // SAFETY: the master's guarantees are those of the callee.
                unsafe {
                    $crate::fmi3::exports::set_scalars::<$model, $kind>(
                        instance, valueReferences, nValueReferences, values, nValues,
                    )
                }
            }
        )*
    };

    // The getters and setters of types no variable of the FMU has.
    (@no_variables $model:ty: $($get:ident, $set:ident, $type_name:literal, $c:ty);* $(;)?) => {
        $(
            #[doc = concat!("`", stringify!($get), "`: no variable has this type.")]
            ///
            /// # Safety
            /// See the standard.
            #[no_mangle]
            #[allow(non_snake_case, clippy::too_many_arguments)]
            pub unsafe extern "C" fn $get(
                instance: $crate::fmi3::types::fmi3Instance,
                valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
                nValueReferences: usize,
                _values: *mut $c,
                _nValues: usize,
            ) -> $crate::fmi3::types::fmi3Status {
                // SAFETY: the master's guarantees are those of the callee.
                unsafe {
                    $crate::fmi3::exports::no_variable_of_type::<$model>(
                        instance, stringify!($get), $crate::fmi3::exports::GET_VALUES, $type_name,
                        valueReferences, nValueReferences,
                    )
                }
            }

            #[doc = concat!("`", stringify!($set), "`: no variable has this type.")]
            ///
            /// # Safety
            /// See the standard.
            #[no_mangle]
            #[allow(non_snake_case, clippy::too_many_arguments)]
            pub unsafe extern "C" fn $set(
                instance: $crate::fmi3::types::fmi3Instance,
                valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
                nValueReferences: usize,
                _values: *const $c,
                _nValues: usize,
            ) -> $crate::fmi3::types::fmi3Status {
                // SAFETY: the master's guarantees are those of the callee.
                unsafe {
                    $crate::fmi3::exports::no_variable_of_type::<$model>(
                        instance, stringify!($set), $crate::fmi3::exports::SET_VALUES, $type_name,
                        valueReferences, nValueReferences,
                    )
                }
            }
        )*
    };

    // The clock timing functions: the FMU has no clock.
    (@clock_timing $model:ty: $($name:ident($($arg:ident: $t:ty),*)),* $(,)?) => {
        $(
            #[doc = concat!("`", stringify!($name), "`: the FMU has no clock.")]
            ///
            /// # Safety
            /// See the standard.
            #[no_mangle]
            #[allow(non_snake_case, unused_variables)]
            pub unsafe extern "C" fn $name(
                instance: $crate::fmi3::types::fmi3Instance,
                valueReferences: *const $crate::fmi3::types::fmi3ValueReference,
                nValueReferences: usize,
                $($arg: $t),*
            ) -> $crate::fmi3::types::fmi3Status {
                // SAFETY: the master's guarantees are those of the callee.
                unsafe {
                    $crate::fmi3::exports::no_variable_of_type::<$model>(
                        instance, stringify!($name), $crate::state_machine::ANY_STATE, "Clock",
                        valueReferences, nValueReferences,
                    )
                }
            }
        )*
    };

    // The Model Exchange getters of a vector of reals.
    (@vectors $model:ty: $($name:ident),* $(,)?) => {
        $(
            #[doc = concat!("`", stringify!($name), "`.")]
            ///
            /// # Safety
            /// See the standard.
            #[no_mangle]
            pub unsafe extern "C" fn $name(
                instance: $crate::fmi3::types::fmi3Instance,
                values: *mut f64,
                n: usize,
            ) -> $crate::fmi3::types::fmi3Status {
                // SAFETY: the master's guarantees are those of the callee.
                unsafe { $crate::fmi3::exports::$name::<$model>(instance, values, n) }
            }
        )*
    };
}
