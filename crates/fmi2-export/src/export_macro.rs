//! [`export_fmi2!`]: the exported symbols of an FMU.

/// Defines, in the invoking crate (its cdylib is the FMU's library), the
/// 44 `#[no_mangle] extern "C"` functions of FMI 2.0 (common, Model Exchange
/// and Co-Simulation) for the
/// model type `$model` (an [`Fmi2Model`](crate::Fmi2Model)). Each is one
/// call of the generic function in [`exports`](crate::exports) that does
/// the work; the symbols must be defined in the model's crate because only
/// there the model type is known.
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
        #[allow(non_snake_case)]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::os::raw::c_char {
            $crate::exports::fmi2GetTypesPlatform()
        }

        /// `fmi2GetVersion`.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::os::raw::c_char {
            $crate::exports::fmi2GetVersion()
        }

        /// `fmi2Instantiate`.
        ///
        /// # Safety
        /// Every non-NULL pointer points to what the standard says.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instanceName: $crate::types::fmi2String,
            fmuType: $crate::types::fmi2Type,
            fmuGUID: $crate::types::fmi2String,
            fmuResourceLocation: $crate::types::fmi2String,
            functions: *const $crate::types::fmi2CallbackFunctions,
            visible: $crate::types::fmi2Boolean,
            loggingOn: $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Component {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe {
                $crate::exports::fmi2Instantiate::<$model>(
                    instanceName,
                    fmuType,
                    fmuGUID,
                    fmuResourceLocation,
                    functions,
                    visible,
                    loggingOn,
                )
            }
        }

        /// `fmi2FreeInstance`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance, not used again afterwards.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::types::fmi2Component) {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe { $crate::exports::fmi2FreeInstance::<$model>(c) }
        }

        /// `fmi2SetDebugLogging`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `categories` NULL or
        /// `nCategories` strings.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::types::fmi2Component,
            loggingOn: $crate::types::fmi2Boolean,
            nCategories: usize,
            categories: *const $crate::types::fmi2String,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe {
                $crate::exports::fmi2SetDebugLogging::<$model>(c, loggingOn, nCategories, categories)
            }
        }

        /// `fmi2SetupExperiment`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::types::fmi2Component,
            toleranceDefined: $crate::types::fmi2Boolean,
            tolerance: $crate::types::fmi2Real,
            startTime: $crate::types::fmi2Real,
            stopTimeDefined: $crate::types::fmi2Boolean,
            stopTime: $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe {
                $crate::exports::fmi2SetupExperiment::<$model>(
                    c,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
        }

        $crate::export_fmi2!(@instance_calls $model:
            fmi2EnterInitializationMode,
            fmi2ExitInitializationMode,
            fmi2Terminate,
            fmi2Reset,
            fmi2CancelStep,
            fmi2EnterEventMode,
            fmi2EnterContinuousTimeMode,
        );

        $crate::export_fmi2!(@values $model:
            fmi2GetReal, fmi2SetReal, $crate::values::Real, $crate::types::fmi2Real;
            fmi2GetInteger, fmi2SetInteger, $crate::values::Integer, $crate::types::fmi2Integer;
            fmi2GetBoolean, fmi2SetBoolean, $crate::values::Boolean, $crate::types::fmi2Boolean;
            fmi2GetString, fmi2SetString, $crate::values::Str, $crate::types::fmi2String;
        );

        $crate::export_fmi2!(@status $model:
            fmi2GetStatus, $crate::types::fmi2Status;
            fmi2GetRealStatus, $crate::types::fmi2Real;
            fmi2GetIntegerStatus, $crate::types::fmi2Integer;
            fmi2GetBooleanStatus, $crate::types::fmi2Boolean;
            fmi2GetStringStatus, $crate::types::fmi2String;
        );

        /// `fmi2GetFMUstate`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `FMUstate` NULL or valid.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::types::fmi2Component,
            FMUstate: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe { $crate::exports::fmi2GetFMUstate::<$model>(c, FMUstate) }
        }

        /// `fmi2SetFMUstate`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::types::fmi2Component,
            FMUstate: $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe { $crate::exports::fmi2SetFMUstate::<$model>(c, FMUstate) }
        }

        /// `fmi2FreeFMUstate`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `FMUstate` NULL or valid.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::types::fmi2Component,
            FMUstate: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe { $crate::exports::fmi2FreeFMUstate::<$model>(c, FMUstate) }
        }

        /// `fmi2SerializedFMUstateSize`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `size` NULL or writable.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::types::fmi2Component,
            FMUstate: $crate::types::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe { $crate::exports::fmi2SerializedFMUstateSize::<$model>(c, FMUstate, size) }
        }

        /// `fmi2SerializeFMUstate`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `serializedState` NULL or `size`
        /// writable bytes.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::types::fmi2Component,
            FMUstate: $crate::types::fmi2FMUstate,
            serializedState: *mut $crate::types::fmi2Byte,
            size: usize,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe {
                $crate::exports::fmi2SerializeFMUstate::<$model>(c, FMUstate, serializedState, size)
            }
        }

        /// `fmi2DeSerializeFMUstate`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `serializedState` NULL or `size`
        /// readable bytes; `FMUstate` NULL or valid.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::types::fmi2Component,
            serializedState: *const $crate::types::fmi2Byte,
            size: usize,
            FMUstate: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe {
                $crate::exports::fmi2DeSerializeFMUstate::<$model>(c, serializedState, size, FMUstate)
            }
        }

        /// `fmi2GetDirectionalDerivative`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::types::fmi2Component,
            vUnknown_ref: *const $crate::types::fmi2ValueReference,
            nUnknown: usize,
            vKnown_ref: *const $crate::types::fmi2ValueReference,
            nKnown: usize,
            dvKnown: *const $crate::types::fmi2Real,
            dvUnknown: *mut $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe {
                $crate::exports::fmi2GetDirectionalDerivative::<$model>(
                    c, vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown, dvUnknown,
                )
            }
        }

        /// `fmi2NewDiscreteStates`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `fmi2eventInfo` NULL or writable.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(
            c: $crate::types::fmi2Component,
            fmi2eventInfo: *mut $crate::types::fmi2EventInfo,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe { $crate::exports::fmi2NewDiscreteStates::<$model>(c, fmi2eventInfo) }
        }

        /// `fmi2CompletedIntegratorStep`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance; the flags NULL or writable.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: $crate::types::fmi2Component,
            noSetFMUStatePriorToCurrentPoint: $crate::types::fmi2Boolean,
            enterEventMode: *mut $crate::types::fmi2Boolean,
            terminateSimulation: *mut $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe {
                $crate::exports::fmi2CompletedIntegratorStep::<$model>(
                    c,
                    noSetFMUStatePriorToCurrentPoint,
                    enterEventMode,
                    terminateSimulation,
                )
            }
        }

        /// `fmi2SetTime`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetTime(
            c: $crate::types::fmi2Component,
            time: $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe { $crate::exports::fmi2SetTime::<$model>(c, time) }
        }

        /// `fmi2SetContinuousStates`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `x` NULL or `nx` values.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetContinuousStates(
            c: $crate::types::fmi2Component,
            x: *const $crate::types::fmi2Real,
            nx: usize,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe { $crate::exports::fmi2SetContinuousStates::<$model>(c, x, nx) }
        }

        $crate::export_fmi2!(@vectors $model:
            fmi2GetDerivatives,
            fmi2GetEventIndicators,
            fmi2GetContinuousStates,
            fmi2GetNominalsOfContinuousStates,
        );

        /// `fmi2SetRealInputDerivatives`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `vr`, `order` and `value` hold
        /// `nvr` elements.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::types::fmi2Integer,
            value: *const $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe { $crate::exports::fmi2SetRealInputDerivatives::<$model>(c, vr, nvr, order, value) }
        }

        /// `fmi2GetRealOutputDerivatives`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::types::fmi2Component,
            vr: *const $crate::types::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::types::fmi2Integer,
            value: *mut $crate::types::fmi2Real,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe { $crate::exports::fmi2GetRealOutputDerivatives::<$model>(c, vr, nvr, order, value) }
        }

        /// `fmi2DoStep`.
        ///
        /// # Safety
        /// `c` is NULL or a live instance.
        #[no_mangle]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::types::fmi2Component,
            currentCommunicationPoint: $crate::types::fmi2Real,
            communicationStepSize: $crate::types::fmi2Real,
            noSetFMUStatePriorToCurrentPoint: $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Status {
            // SAFETY: the generic function has this function's contract (its
            // `# Safety` section), which the caller keeps.
            unsafe {
                $crate::exports::fmi2DoStep::<$model>(
                    c,
                    currentCommunicationPoint,
                    communicationStepSize,
                    noSetFMUStatePriorToCurrentPoint,
                )
            }
        }
    };

    // The Model Exchange getters of a vector of reals.
    (@vectors $model:ty: $($name:ident),* $(,)?) => {
        $(
            #[doc = concat!("`", stringify!($name), "`.")]
            ///
            /// # Safety
            /// `c` is NULL or a live instance; the array NULL or of `n` writable values.
            #[no_mangle]
            pub unsafe extern "C" fn $name(
                c: $crate::types::fmi2Component,
                values: *mut $crate::types::fmi2Real,
                n: usize,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the generic function has this function's contract (its
                // `# Safety` section), which the caller keeps.
                unsafe { $crate::exports::$name::<$model>(c, values, n) }
            }
        )*
    };

    // Functions that take only the instance.
    (@instance_calls $model:ty: $($name:ident),* $(,)?) => {
        $(
            #[doc = concat!("`", stringify!($name), "`.")]
            ///
            /// # Safety
            /// `c` is NULL or a live instance.
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn $name(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status {
                // SAFETY: the generic function has this function's contract (its
                // `# Safety` section), which the caller keeps.
                unsafe { $crate::exports::$name::<$model>(c) }
            }
        )*
    };

    // The getter and setter of each value type, from one generic pair.
    (@values $model:ty: $($get:ident, $set:ident, $kind:ty, $c:ty);* $(;)?) => {
        $(
            #[doc = concat!("`", stringify!($get), "`.")]
            ///
            /// # Safety
            /// `c` is NULL or a live instance; `vr` and `value` hold `nvr`
            /// elements.
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn $get(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                value: *mut $c,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the generic function has this function's contract (its
                // `# Safety` section), which the caller keeps.
                unsafe { $crate::exports::get_values::<$model, $kind>(c, vr, nvr, value) }
            }

            #[doc = concat!("`", stringify!($set), "`.")]
            ///
            /// # Safety
            /// `c` is NULL or a live instance; `vr` and `value` hold `nvr`
            /// elements.
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn $set(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                value: *const $c,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the generic function has this function's contract (its
                // `# Safety` section), which the caller keeps.
                unsafe { $crate::exports::set_values::<$model, $kind>(c, vr, nvr, value) }
            }
        )*
    };

    // The status queries of Co-Simulation.
    (@status $model:ty: $($name:ident, $c:ty);* $(;)?) => {
        $(
            #[doc = concat!("`", stringify!($name), "`.")]
            ///
            /// # Safety
            /// `c` is NULL or a live instance; `value` writable.
            #[no_mangle]
            #[allow(non_snake_case)]
            pub unsafe extern "C" fn $name(
                c: $crate::types::fmi2Component,
                s: $crate::types::fmi2StatusKind,
                value: *mut $c,
            ) -> $crate::types::fmi2Status {
                // SAFETY: the generic function has this function's contract (its
                // `# Safety` section), which the caller keeps.
                unsafe { $crate::exports::$name::<$model>(c, s, value) }
            }
        )*
    };
}
