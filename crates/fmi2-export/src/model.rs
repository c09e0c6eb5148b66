//! What a model provides to the FMI layer: the one trait an FMU's safe
//! code implements. Everything FMI-generic (state machine, which variable
//! may be set when, logging, FMU-state handles and framing, C pointers) is
//! done by the layer before a method is called, so a model only ever sees
//! variables of its own table with the right type, in a state where the
//! call is allowed. The getters and setters receive the table entry the
//! layer looked up, so that a value is looked up once per call.
//!
//! Model Exchange (continuous states, derivatives, event indicators,
//! directional derivatives) is a set of provided methods that refuse the
//! call, switched on by `MODEL_EXCHANGE`: a co-simulation-only model
//! implements nothing more.

use crate::call_result::Finding;
use crate::error::ModelError;
use crate::snapshot::{Reader, SnapshotError, Writer};
use crate::variables::{ValueReference, ValueType, Variable};

/// Why a Model Exchange method of a co-simulation-only model fails.
const NO_MODEL_EXCHANGE: &str = "this FMU provides Co-Simulation only";

/// The refusal for a type of variable the model does not have.
fn no_variable(v: &Variable, value_type: ValueType) -> ModelError {
    ModelError::NotOfType {
        name: v.name,
        value_reference: v.value_reference,
        value_type,
    }
}

/// A model behind an FMI 2.0 or FMI 3.0 instance. Errors are
/// [`ModelError`]s that name the variable and the value; the layer phrases
/// the master's log message from them.
pub trait Fmi2Model: Clone + Sized + 'static {
    /// The `guid` of the generated modelDescription.xml, checked by
    /// `fmi2Instantiate` and written into every serialized FMU state.
    const GUID: &'static str;
    /// The `instantiationToken` of the generated FMI 3.0
    /// modelDescription.xml, checked by `fmi3Instantiate…`. A serialized
    /// FMU state names the model by [`Fmi2Model::GUID`] in both versions,
    /// so a state saved through one version restores through the other.
    const INSTANTIATION_TOKEN: &'static str = Self::GUID;
    /// The variable table, generated from the model's `variables.json`.
    const VARIABLES: &'static [Variable];
    /// The position in `VARIABLES` of each value reference (u16::MAX for
    /// none), as `fmu-build` generates it; empty (the default) to search.
    const VALUE_REFERENCE_INDEX: &'static [u16] = &[];
    /// The magic of this model's serialized FMU states.
    const STATE_MAGIC: &'static [u8; 8];
    /// The layout version of [`Fmi2Model::write_state`]'s fields.
    const STATE_VERSION: u32;
    /// The highest order `fmi2SetRealInputDerivatives` accepts: 0 for a
    /// model that does not interpolate its inputs
    /// (`canInterpolateInputs="false"`), 1 for linear interpolation.
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 0;

    /// A model with the start values of the table (`fmi2Instantiate`).
    fn instantiate() -> Self;

    /// `fmi2Reset`: the start values again.
    fn reset(&mut self) {
        *self = Self::instantiate();
    }

    /// The model time.
    fn time(&self) -> f64;

    /// The tolerance of `fmi2SetupExperiment`, when defined. A model with no
    /// error-controlled integrator may ignore it (FMI 2.0 section 2.1.6).
    fn set_tolerance(&mut self, _tolerance: f64) -> Result<(), ModelError> {
        Ok(())
    }

    /// Checks the parameters together and computes the initial state and
    /// outputs at `start_time` (also called in initialization mode, so that
    /// outputs follow the values set so far).
    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError>;

    /// Tunable parameters were set between steps: apply them now, so that
    /// an invalid combination is reported by the `fmi2Set…` call.
    fn apply_parameters(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Advances the model by `step_size` from [`Fmi2Model::time`].
    fn do_step(&mut self, step_size: f64) -> Result<(), ModelError>;

    /// What to log in category `logSolver` after a step, if anything.
    fn step_report(&self) -> Option<String> {
        None
    }

    /// Something the steps since the last call found that the master must
    /// know although the step succeeded (the model left the range where it
    /// describes the system, say): `fmi2DoStep` then returns fmi2Warning
    /// and logs it in category `logStatusWarning`. Each finding is returned
    /// once, as the model's own type (its `Display` is the message).
    fn take_warning(&mut self) -> Option<Finding> {
        None
    }

    /// The value of `v`, a Real variable of [`Fmi2Model::VARIABLES`] (the
    /// layer looked it up and checked its type).
    fn get_real(&self, v: &'static Variable) -> Result<f64, ModelError>;

    /// Sets `v`, a Real variable of the table that may be set in the
    /// present state (checked by the layer); the model checks the value.
    fn set_real(&mut self, v: &'static Variable, value: f64) -> Result<(), ModelError>;

    fn get_integer(&self, v: &'static Variable) -> Result<i32, ModelError> {
        Err(no_variable(v, ValueType::Integer))
    }

    fn set_integer(&mut self, v: &'static Variable, _value: i32) -> Result<(), ModelError> {
        Err(no_variable(v, ValueType::Integer))
    }

    fn get_boolean(&self, v: &'static Variable) -> Result<bool, ModelError> {
        Err(no_variable(v, ValueType::Boolean))
    }

    fn set_boolean(&mut self, v: &'static Variable, _value: bool) -> Result<(), ModelError> {
        Err(no_variable(v, ValueType::Boolean))
    }

    fn get_string(&self, v: &'static Variable) -> Result<String, ModelError> {
        Err(no_variable(v, ValueType::String))
    }

    fn set_string(&mut self, v: &'static Variable, _value: &str) -> Result<(), ModelError> {
        Err(no_variable(v, ValueType::String))
    }

    /// `fmi2SetRealInputDerivatives` after the layer checked every entry
    /// (a Real input, settable now, order 1 to
    /// [`Fmi2Model::MAX_INPUT_DERIVATIVE_ORDER`], finite value): the
    /// `(value reference, order, derivative)` entries in call order, a later
    /// entry for the same input and order winning.
    fn set_input_derivatives(
        &mut self,
        _derivatives: &[(ValueReference, i32, f64)],
    ) -> Result<(), ModelError> {
        Err(ModelError::Unsupported(
            "this FMU does not interpolate its inputs",
        ))
    }

    /// Whether the model offers Model Exchange (FMI 2.0 section 3):
    /// `fmi2Instantiate` accepts `fmi2ModelExchange` and the methods below
    /// are implemented. A co-simulation-only model implements none of them.
    const MODEL_EXCHANGE: bool = false;
    /// The number of continuous states (`nx`).
    const CONTINUOUS_STATES: usize = 0;
    /// The number of event indicators (`ni`, `numberOfEventIndicators`).
    const EVENT_INDICATORS: usize = 0;

    /// `fmi2SetTime`.
    fn set_time(&mut self, _time: f64) -> Result<(), ModelError> {
        Err(ModelError::Unsupported(NO_MODEL_EXCHANGE))
    }

    /// `fmi2GetContinuousStates` into `x` (length checked by the layer).
    fn get_continuous_states(&self, _x: &mut [f64]) -> Result<(), ModelError> {
        Err(ModelError::Unsupported(NO_MODEL_EXCHANGE))
    }

    /// `fmi2SetContinuousStates` (length checked; the model checks values).
    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), ModelError> {
        Err(ModelError::Unsupported(NO_MODEL_EXCHANGE))
    }

    /// `fmi2GetDerivatives` into `dx` at the current time, states and inputs.
    fn get_derivatives(&mut self, _dx: &mut [f64]) -> Result<(), ModelError> {
        Err(ModelError::Unsupported(NO_MODEL_EXCHANGE))
    }

    /// `fmi2GetEventIndicators` into `z`.
    fn get_event_indicators(&mut self, _z: &mut [f64]) -> Result<(), ModelError> {
        Err(ModelError::Unsupported(NO_MODEL_EXCHANGE))
    }

    /// `fmi2GetNominalsOfContinuousStates` into `nominals`.
    fn get_nominals(&mut self, _nominals: &mut [f64]) -> Result<(), ModelError> {
        Err(ModelError::Unsupported(NO_MODEL_EXCHANGE))
    }

    /// `fmi2GetDirectionalDerivative`: `result[i]` = Σ_k ∂unknown_i/∂known_k ·
    /// `seed[k]` (the slices have matching lengths).
    fn directional_derivative(
        &mut self,
        _unknowns: &[ValueReference],
        _knowns: &[ValueReference],
        _seed: &[f64],
        _result: &mut [f64],
    ) -> Result<(), ModelError> {
        Err(ModelError::Unsupported(
            "not supported: the modelDescription.xml declares providesDirectionalDerivative=\"false\"",
        ))
    }

    /// Appends the model's part of a serialized FMU state.
    fn write_state(&self, w: &mut Writer);

    /// Reads [`Fmi2Model::write_state`]'s fields, checking every value as
    /// if a master had set it.
    fn read_state(r: &mut Reader) -> Result<Self, SnapshotError>;
}
