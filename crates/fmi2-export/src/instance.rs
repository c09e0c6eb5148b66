//! One FMU instance: the safe logic behind the exported functions, generic
//! over the model. Nothing here touches a raw pointer; the exports hand it
//! slices and strings. Everything an instance needs hangs off it, so
//! instances in different threads share nothing.

use std::ffi::CString;

use crate::call_result::{CallError, CallResult, Completed, Discarded};
use crate::error::{ArgumentError, FmiError, ModelError, Refusal, Unsupported};
use crate::fmu_states::{FmuStates, Handle, SavedInstance};
use crate::log_category::LogCategory;
use crate::logger::Logger;
use crate::model::Fmi2Model;
use crate::state_machine::FmiState;
use crate::types::{fmi2Error, fmi2OK};
use crate::values::ValueKind;
use crate::variable_access::{check_settable, lookup_typed};
use crate::variables::{Causality, ValueReference, ValueType};

pub use crate::state_machine::{Interface, Standard};

/// The instance behind an `fmi2Component` or an `fmi3Instance`.
pub struct Instance<M: Fmi2Model> {
    pub state: FmiState,
    pub interface: Interface,
    pub standard: Standard,
    pub logger: Logger,
    model: M,
    start_time: f64,
    /// The stop time `fmi2SetupExperiment` defined, if any.
    stop_time: Option<f64>,
    /// Parameters or inputs were set in initialization mode since the
    /// model was last initialized, so outputs must be recomputed.
    initialization_outdated: bool,
    /// The FMU states handed out and not yet freed.
    fmu_states: FmuStates<M>,
    /// The strings of the last `fmi2GetString`: the standard lets the
    /// master read them until the next call into the instance.
    strings: Vec<CString>,
}

/// How far `currentCommunicationPoint` may be from the instance time:
/// masters compute communication points as `start + n * h` while the FMU
/// adds step sizes, so the two drift apart by rounding only.
fn communication_point_tolerance(time: f64) -> f64 {
    1e-9 * time.abs().max(1.0)
}

impl<M: Fmi2Model> Instance<M> {
    pub fn new(logger: Logger, interface: Interface) -> Instance<M> {
        Instance::of_standard(logger, interface, Standard::Fmi2)
    }

    /// An instance made by `fmi3InstantiateCoSimulation` or
    /// `fmi3InstantiateModelExchange`.
    pub fn new_fmi3(logger: Logger, interface: Interface) -> Instance<M> {
        Instance::of_standard(logger, interface, Standard::Fmi3)
    }

    fn of_standard(logger: Logger, interface: Interface, standard: Standard) -> Instance<M> {
        Instance {
            state: FmiState::Instantiated,
            interface,
            standard,
            logger,
            model: M::instantiate(),
            start_time: 0.0,
            stop_time: None,
            initialization_outdated: true,
            fmu_states: FmuStates::default(),
            strings: Vec::new(),
        }
    }

    /// Logs why a call failed and enters the error state.
    pub fn fail(&mut self, function: &str, message: &str) {
        self.state = FmiState::Error;
        self.logger.log(
            fmi2Error,
            LogCategory::StatusError,
            &format!("{function}: {message}"),
        );
    }

    /// Logs a call (category `logCalls`).
    pub fn log_call(&self, call: impl FnOnce() -> String) {
        if self.logger.is_enabled(LogCategory::Calls) {
            self.logger.log(fmi2OK, LogCategory::Calls, &call());
        }
    }

    /// `fmi2SetupExperiment`: the start time, the stop time if defined, and
    /// the tolerance if defined, which goes to the model (FMI 2.0 section
    /// 2.1.6 suggests using it as the relative tolerance of a
    /// co-simulation FMU's internal integrator).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        if !start_time.is_finite() {
            return Err(ArgumentError::NotFinite {
                argument: "startTime",
                value: start_time,
            }
            .into());
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return Err(FmiError::Refused(Refusal::StopTime {
                    start_time,
                    stop_time: stop,
                })
                .into());
            }
        }
        if let Some(tolerance) = tolerance {
            self.model
                .set_tolerance(tolerance)
                .map_err(FmiError::Tolerance)?;
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        Ok(Completed::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.state = FmiState::InitializationMode;
        self.initialization_outdated = true;
        Ok(Completed::Ok)
    }

    /// Checks the parameters together and initializes the model at the
    /// start time.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.model.initialize(self.start_time)?;
        self.initialization_outdated = false;
        // Model Exchange starts in event mode (FMI 2.0 section 3.2.3).
        self.state = match self.interface {
            Interface::CoSimulation => FmiState::StepComplete,
            Interface::ModelExchange => FmiState::EventMode,
        };
        Ok(Completed::Ok)
    }

    pub fn terminate(&mut self) -> CallResult {
        self.state = FmiState::Terminated;
        Ok(Completed::Ok)
    }

    /// `fmi2Reset`: back to the just-instantiated state with the start
    /// values; the logging settings are the master's and stay.
    pub fn reset(&mut self) -> CallResult {
        self.model.reset();
        self.start_time = 0.0;
        self.stop_time = None;
        self.initialization_outdated = true;
        self.state = FmiState::Instantiated;
        Ok(Completed::Ok)
    }

    /// In initialization mode the outputs follow the values set so far.
    fn bring_outputs_up_to_date(&mut self) -> Result<(), ModelError> {
        if self.state == FmiState::InitializationMode && self.initialization_outdated {
            self.model.initialize(self.start_time)?;
            self.initialization_outdated = false;
        }
        Ok(())
    }

    /// `fmi2Get{Real,Integer,Boolean,String}`: every reference must be a
    /// variable of the call's type.
    pub fn get_values<K: ValueKind>(
        &mut self,
        vrs: &[ValueReference],
        values: &mut [K::C],
    ) -> CallResult {
        self.bring_outputs_up_to_date()?;
        if K::TYPE == ValueType::String {
            self.strings.clear();
        }
        for (&vr, slot) in vrs.iter().zip(values.iter_mut()) {
            let v = lookup_typed::<M>(vr, K::TYPE)?;
            let value = K::read(&self.model, v)?;
            *slot = K::to_c(value, &mut self.strings)?;
        }
        Ok(Completed::Ok)
    }

    /// `fmi2Set{Real,Integer,Boolean,String}` with the values already
    /// converted from C (a conversion error stops the call at that entry).
    /// Between steps a changed tunable parameter is applied at once, so
    /// that an invalid combination is reported by this call.
    pub fn set_values<K: ValueKind>(
        &mut self,
        vrs: &[ValueReference],
        values: impl Iterator<Item = Result<K::Value, ArgumentError>>,
    ) -> CallResult {
        let mut parameters_changed = false;
        for (&vr, value) in vrs.iter().zip(values) {
            let v = lookup_typed::<M>(vr, K::TYPE)?;
            check_settable(v, self.state, self.standard)?;
            K::write(&mut self.model, v, value?)?;
            parameters_changed |= v.causality == Causality::Parameter;
        }
        match self.state {
            FmiState::InitializationMode => self.initialization_outdated = true,
            FmiState::StepComplete | FmiState::EventMode if parameters_changed => {
                self.model.apply_parameters()?
            }
            _ => {}
        }
        Ok(Completed::Ok)
    }

    /// `fmi2SetRealInputDerivatives` (FMI 2.0 section 4.2.1): derivatives
    /// of inputs, with which each following step interpolates the input
    /// from the value it has at the step's start. Like a value, a
    /// derivative may be set wherever `fmi2SetReal` may set the input.
    /// Every entry is checked before any is applied.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[ValueReference],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        let mut derivatives = Vec::with_capacity(vrs.len());
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let v = lookup_typed::<M>(vr, ValueType::Real)?;
            if v.causality != Causality::Input {
                return Err(
                    FmiError::Refused(Refusal::DerivativeOfNonInput { name: v.name }).into(),
                );
            }
            check_settable(v, self.state, self.standard)?;
            if !(1..=M::MAX_INPUT_DERIVATIVE_ORDER).contains(&order) {
                return Err(FmiError::Refused(Refusal::DerivativeOrder {
                    name: v.name,
                    order,
                    max_order: M::MAX_INPUT_DERIVATIVE_ORDER,
                })
                .into());
            }
            if !value.is_finite() {
                return Err(FmiError::Refused(Refusal::DerivativeNotFinite {
                    name: v.name,
                    value,
                })
                .into());
            }
            derivatives.push((vr, order, value));
        }
        self.model.set_input_derivatives(&derivatives)?;
        Ok(Completed::Ok)
    }

    /// `fmi2DoStep`: advances exactly [t, t + h] from the instance time t,
    /// which must be `current_communication_point` (FMI 2.0 section 4.2.2),
    /// and not past the stop time.
    pub fn do_step(&mut self, current_communication_point: f64, step_size: f64) -> CallResult {
        let time = self.model.time();
        if !current_communication_point.is_finite()
            || (current_communication_point - time).abs() > communication_point_tolerance(time)
        {
            return Err(FmiError::Refused(Refusal::CommunicationPoint {
                current_communication_point,
                time,
            })
            .into());
        }
        if let Some(stop) = self.stop_time {
            // Section 2.1.6: computing past a defined stopTime is an error.
            if time + step_size > stop + communication_point_tolerance(stop) {
                return Err(FmiError::Refused(Refusal::StepPastStopTime {
                    step_end: time + step_size,
                    stop_time: stop,
                    standard: self.standard,
                })
                .into());
            }
        }
        self.model.do_step(step_size)?;
        if self.logger.is_enabled(LogCategory::Solver) {
            if let Some(report) = self.model.step_report() {
                self.logger.log(fmi2OK, LogCategory::Solver, &report);
            }
        }
        if let Some(warning) = self.model.take_warning() {
            return Ok(Completed::Warning(warning));
        }
        Ok(Completed::Ok)
    }

    fn saved(&self) -> SavedInstance<M> {
        SavedInstance {
            model: self.model.clone(),
            fmi_state: self.state,
            start_time: self.start_time,
            stop_time: self.stop_time,
            initialization_outdated: self.initialization_outdated,
        }
    }

    fn restore(&mut self, saved: SavedInstance<M>) {
        self.model = saved.model;
        self.state = saved.fmi_state;
        self.start_time = saved.start_time;
        self.stop_time = saved.stop_time;
        self.initialization_outdated = saved.initialization_outdated;
    }

    /// `fmi2GetFMUstate`: saves the instance into `existing` (one of its
    /// states) or, for 0, into a new state; returns the state's handle.
    pub fn get_fmu_state(&mut self, existing: Handle) -> Result<Handle, ArgumentError> {
        let saved = self.saved();
        self.fmu_states.store(existing, saved)
    }

    /// `fmi2SetFMUstate`: the instance becomes what it was when the state
    /// was saved, state-machine state included.
    pub fn set_fmu_state(&mut self, handle: Handle) -> CallResult {
        let saved = self.fmu_states.get(handle)?.clone();
        let saved_interface = match saved.fmi_state {
            FmiState::StepComplete => Some(Interface::CoSimulation),
            s if s.is_model_exchange() => Some(Interface::ModelExchange),
            _ => None,
        };
        if let Some(saved_interface) = saved_interface.filter(|&i| i != self.interface) {
            return Err(FmiError::Refused(Refusal::FmuStateOfOtherInterface {
                saved_interface,
                saved_state: saved.fmi_state,
                interface: self.interface,
            })
            .into());
        }
        self.restore(saved);
        Ok(Completed::Ok)
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_fmu_state(&mut self, handle: Handle) -> CallResult {
        self.fmu_states.free(handle)?;
        Ok(Completed::Ok)
    }

    /// The bytes of `fmi2SerializeFMUstate` for a state of this instance.
    pub fn serialize_fmu_state(&self, handle: Handle) -> Result<Vec<u8>, ArgumentError> {
        Ok(self.fmu_states.get(handle)?.to_bytes())
    }

    /// `fmi2DeSerializeFMUstate`: checks `bytes` and stores them as a state
    /// of this instance (in `existing`, or in a new one for 0).
    pub fn deserialize_fmu_state(
        &mut self,
        bytes: &[u8],
        existing: Handle,
    ) -> Result<Handle, ArgumentError> {
        let saved = SavedInstance::from_bytes(bytes).map_err(ArgumentError::InvalidFmuState)?;
        self.fmu_states.store(existing, saved)
    }

    /// How many FMU states this instance holds.
    pub fn fmu_state_count(&self) -> usize {
        self.fmu_states.len()
    }

    /// Refuses a co-simulation function on a Model Exchange instance.
    pub fn require_co_simulation(&self) -> Result<(), FmiError> {
        match self.interface {
            Interface::CoSimulation => Ok(()),
            Interface::ModelExchange => Err(FmiError::Refused(Refusal::WrongInterface {
                required: Interface::CoSimulation,
            })),
        }
    }

    /// Refuses a Model Exchange function on a co-simulation instance.
    pub fn require_model_exchange(&self) -> Result<(), FmiError> {
        match self.interface {
            Interface::ModelExchange => Ok(()),
            Interface::CoSimulation => Err(FmiError::Refused(Refusal::WrongInterface {
                required: Interface::ModelExchange,
            })),
        }
    }

    /// `fmi2EnterEventMode`.
    pub fn enter_event_mode(&mut self) -> CallResult {
        self.state = FmiState::EventMode;
        Ok(Completed::Ok)
    }

    /// `fmi2EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.state = FmiState::ContinuousTimeMode;
        Ok(Completed::Ok)
    }

    /// `fmi2SetTime`: time may not run backwards past the start time.
    pub fn set_time(&mut self, time: f64) -> CallResult {
        if !time.is_finite() {
            return Err(ArgumentError::NotFinite {
                argument: "time",
                value: time,
            }
            .into());
        }
        if time < self.start_time {
            return Err(FmiError::Refused(Refusal::TimeBeforeStart {
                time,
                start_time: self.start_time,
                standard: self.standard,
            })
            .into());
        }
        self.model.set_time(time)?;
        Ok(Completed::Ok)
    }

    /// Checks the `nx` or `ni` argument of a call against the model's count.
    pub fn check_count(
        argument: &'static str,
        given: usize,
        expected: usize,
    ) -> Result<(), ArgumentError> {
        if given != expected {
            return Err(ArgumentError::CountMismatch {
                argument,
                given,
                expected,
            });
        }
        Ok(())
    }

    /// `fmi2SetContinuousStates`.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        Self::check_count("nx", x.len(), M::CONTINUOUS_STATES)?;
        self.model.set_continuous_states(x)?;
        Ok(Completed::Ok)
    }

    /// `fmi2GetContinuousStates`.
    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        Self::check_count("nx", x.len(), M::CONTINUOUS_STATES)?;
        self.bring_outputs_up_to_date()?;
        self.model.get_continuous_states(x)?;
        Ok(Completed::Ok)
    }

    /// `fmi2GetDerivatives`.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> CallResult {
        Self::check_count("nx", dx.len(), M::CONTINUOUS_STATES)?;
        self.bring_outputs_up_to_date()?;
        self.model.get_derivatives(dx)?;
        Ok(Completed::Ok)
    }

    /// `fmi2GetEventIndicators`.
    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> CallResult {
        Self::check_count("ni", z.len(), M::EVENT_INDICATORS)?;
        self.bring_outputs_up_to_date()?;
        self.model.get_event_indicators(z)?;
        Ok(Completed::Ok)
    }

    /// `fmi2GetNominalsOfContinuousStates`.
    pub fn get_nominals(&mut self, nominals: &mut [f64]) -> CallResult {
        Self::check_count("nx", nominals.len(), M::CONTINUOUS_STATES)?;
        self.model.get_nominals(nominals)?;
        Ok(Completed::Ok)
    }

    /// `fmi2GetDirectionalDerivative`.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        result: &mut [f64],
    ) -> CallResult {
        if self.interface == Interface::CoSimulation {
            return Err(
                FmiError::NotSupported(Unsupported::DirectionalDerivativeInCoSimulation).into(),
            );
        }
        self.bring_outputs_up_to_date()?;
        self.model
            .directional_derivative(unknowns, knowns, seed, result)?;
        Ok(Completed::Ok)
    }

    /// The instance time (`fmi2LastSuccessfulTime`).
    pub fn time(&self) -> f64 {
        self.model.time()
    }

    /// The model, for a model-specific addition to the layer.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// A status query with no answer here (FMI 2.0 section 4.2.3: such
    /// calls return fmi2Discard).
    pub fn discard(&self, reason: Discarded) -> CallResult {
        Err(CallError::Discard(reason))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_model::{Counter, GAIN, N, RATE, U, Y};
    use crate::values::{Boolean, Integer, Real, Str};
    use crate::variables::ValueError;

    fn instance() -> Instance<Counter> {
        Instance::new(
            Logger::new(None, std::ptr::null_mut(), "test", false),
            Interface::CoSimulation,
        )
    }

    fn real(i: &mut Instance<Counter>, vr: ValueReference) -> f64 {
        let mut out = [f64::NAN];
        i.get_values::<Real>(&[vr], &mut out).unwrap();
        out[0]
    }

    fn set_real(i: &mut Instance<Counter>, vr: ValueReference, value: f64) -> CallResult {
        i.set_values::<Real>(&[vr], [Ok(value)].into_iter())
    }

    #[test]
    fn values_reach_the_model_and_steps_advance_it() {
        let mut i = instance();
        set_real(&mut i, RATE, 2.0).unwrap();
        i.set_values::<Integer>(&[N], [Ok(7)].into_iter()).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        set_real(&mut i, U, 1.0).unwrap();
        i.do_step(0.0, 0.5).unwrap();
        assert_eq!(real(&mut i, Y), (2.0 + 1.0) * 0.5);
        let mut n = [0];
        i.get_values::<Integer>(&[N], &mut n).unwrap();
        assert_eq!(n, [7]);
        let e = i.do_step(0.25, 0.5).unwrap_err().to_string();
        assert!(e.contains("0.25") && e.contains("0.5"), "{e}");
    }

    #[test]
    fn wrong_types_and_states_are_refused_with_the_name() {
        let mut i = instance();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let e = set_real(&mut i, RATE, 3.0).unwrap_err().to_string();
        assert!(e.contains("rate is a fixed parameter"), "{e}");
        set_real(&mut i, GAIN, 3.0).unwrap();
        let e = set_real(&mut i, Y, 3.0).unwrap_err().to_string();
        assert!(e.contains("y is an output"), "{e}");
        // The model's refusal arrives as its type, phrased only when logged.
        let e = set_real(&mut i, U, f64::NAN).unwrap_err();
        assert!(
            matches!(
                e,
                CallError::Error(FmiError::Model(ModelError::InvalidValue(
                    ValueError::NotFinite { name: "u", .. }
                )))
            ),
            "{e:?}"
        );
        assert_eq!(e.to_string(), "u must be a finite number, got NaN");
        let mut flags = [0];
        let e = i
            .get_values::<Boolean>(&[U], &mut flags)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("u (value reference 3) is of type Real, not Boolean"),
            "{e}"
        );
        let mut strings = [std::ptr::null()];
        let e = i
            .get_values::<Str>(&[77], &mut strings)
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown value reference 77"), "{e}");
        // A model that does not interpolate refuses input derivatives.
        let e = i
            .set_real_input_derivatives(&[U], &[1], &[1.0])
            .unwrap_err()
            .to_string();
        assert!(e.contains("u") && e.contains("canInterpolateInputs"), "{e}");
        let e = i
            .set_real_input_derivatives(&[GAIN], &[1], &[1.0])
            .unwrap_err()
            .to_string();
        assert!(e.contains("gain is not an input"), "{e}");
    }

    #[test]
    fn a_saved_state_brings_back_model_and_instance() {
        let mut i = instance();
        i.setup_experiment(None, 1.0, Some(3.0)).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i.do_step(1.0, 0.5).unwrap();
        let handle = i.get_fmu_state(0).unwrap();
        let bytes = i.serialize_fmu_state(handle).unwrap();
        i.do_step(1.5, 0.5).unwrap();
        i.terminate().unwrap();
        let copy = i.deserialize_fmu_state(&bytes, 0).unwrap();
        assert_eq!(i.fmu_state_count(), 2);
        i.set_fmu_state(copy).unwrap();
        assert_eq!(i.state, FmiState::StepComplete);
        assert_eq!(i.time(), 1.5);
        assert_eq!(real(&mut i, Y), 0.5);
        let e = i.do_step(1.5, 2.0).unwrap_err().to_string();
        assert!(e.contains("stopTime 3"), "{e}");
        i.free_fmu_state(handle).unwrap();
        i.free_fmu_state(copy).unwrap();
        assert_eq!(i.fmu_state_count(), 0);
    }
}
