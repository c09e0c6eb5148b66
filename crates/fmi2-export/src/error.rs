//! The layer's errors, typed by who finds them: [`ModelError`] is what a
//! model reports through [`Fmi2Model`](crate::Fmi2Model); [`ArgumentError`]
//! is what the C boundary finds wrong with a call's arguments;
//! [`NotSettable`] says why a variable may not be set in the instance's
//! state. [`FmiError`] is any of them, as an fmi2Error call returns it.
//! Each carries the variable, value reference, argument or value
//! concerned; the message for the master's log is phrased once, from
//! `Display`, where [`crate::guard`] logs it.

use std::error::Error;
use std::fmt;

use crate::log_category::LogCategory;
use crate::snapshot::SnapshotError;
use crate::state_machine::{FmiState, Interface, Standard};
use crate::variables::{ValueError, ValueReference, ValueType};

/// What a model reports to the layer.
#[derive(Debug)]
pub enum ModelError {
    /// A value outside the bounds of the variable's table row.
    InvalidValue(ValueError),
    /// The model does not let this variable be set now.
    NotSettable(NotSettable),
    /// The model has no variable of this type under this value reference
    /// (what the trait's provided getters and setters say).
    NotOfType {
        name: &'static str,
        value_reference: ValueReference,
        value_type: ValueType,
    },
    /// The model does not offer this function; the text says which
    /// capability is missing.
    Unsupported(&'static str),
    /// The simulation refused or failed: the model's own error, kept as
    /// its type (its `Display` is the message).
    Simulation(Box<dyn Error + Send + Sync>),
}

impl ModelError {
    /// The model's own error as a simulation failure.
    pub fn simulation(e: impl Into<Box<dyn Error + Send + Sync>>) -> ModelError {
        ModelError::Simulation(e.into())
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::InvalidValue(e) => write!(f, "{e}"),
            ModelError::NotSettable(e) => write!(f, "{e}"),
            ModelError::NotOfType {
                name,
                value_reference,
                value_type,
            } => write!(
                f,
                "{name} (value reference {value_reference}) is not a variable of type {value_type:?} in this model"
            ),
            ModelError::Unsupported(what) => f.write_str(what),
            ModelError::Simulation(e) => write!(f, "{e}"),
        }
    }
}

impl Error for ModelError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            ModelError::InvalidValue(e) => Some(e),
            ModelError::NotSettable(e) => Some(e),
            ModelError::Simulation(e) => Some(e.as_ref()),
            ModelError::NotOfType { .. } | ModelError::Unsupported(_) => None,
        }
    }
}

impl From<ValueError> for ModelError {
    fn from(e: ValueError) -> ModelError {
        ModelError::InvalidValue(e)
    }
}

impl From<NotSettable> for ModelError {
    fn from(e: NotSettable) -> ModelError {
        ModelError::NotSettable(e)
    }
}

/// Why a variable may not be set (FMI 2.0 sections 2.2.7 and 4.2.4). The
/// function names are those of the instance's version of the standard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NotSettable {
    /// An output: never.
    Output { name: &'static str },
    /// A continuous state or state derivative: only through the state
    /// vector.
    Local {
        name: &'static str,
        setter: &'static str,
    },
    /// A fixed parameter after initialization.
    FixedParameter {
        name: &'static str,
        exit_initialization: &'static str,
    },
    /// A parameter in continuous-time mode.
    ParameterInContinuousTime { name: &'static str },
    /// FMI 3.0's `time`, the independent variable, which is not in the
    /// table.
    IndependentVariable { value_reference: ValueReference },
    /// FMI 3.0's `eventIndicators` array, which the FMU calculates.
    Calculated {
        name: &'static str,
        value_reference: ValueReference,
    },
    /// Any variable in a state where nothing is set.
    InState { name: &'static str, state: FmiState },
}

impl fmt::Display for NotSettable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NotSettable::Output { name } => write!(f, "{name} is an output and cannot be set"),
            NotSettable::Local { name, setter } => write!(
                f,
                "{name} is a continuous state or state derivative and cannot be set with {setter}"
            ),
            NotSettable::FixedParameter {
                name,
                exit_initialization,
            } => write!(
                f,
                "{name} is a fixed parameter and can only be set before {exit_initialization}"
            ),
            NotSettable::ParameterInContinuousTime { name } => write!(
                f,
                "{name} is a parameter and cannot be set in continuous-time mode; tunable parameters can be set in event mode"
            ),
            NotSettable::IndependentVariable { value_reference } => write!(
                f,
                "time (value reference {value_reference}) is the independent variable and cannot be set; Model Exchange sets it with fmi3SetTime"
            ),
            NotSettable::Calculated {
                name,
                value_reference,
            } => write!(
                f,
                "{name} (value reference {value_reference}) is calculated by the FMU and cannot be set"
            ),
            NotSettable::InState { name, state } => {
                write!(f, "{name} cannot be set in state {state:?}")
            }
        }
    }
}

impl Error for NotSettable {}

/// What the C boundary finds wrong with a call's arguments.
#[derive(Debug, Clone, PartialEq)]
pub enum ArgumentError {
    /// An array argument is NULL while its length is not 0.
    NullArray {
        argument: &'static str,
        length: usize,
    },
    /// A string argument or element is NULL.
    NullString(StringArgument),
    /// A string value for the master holds a NUL byte, which C cannot
    /// carry.
    StringHoldsNul,
    /// No variable has this value reference.
    UnknownValueReference(ValueReference),
    /// The variable is of another type than the call (the type names are
    /// FMI 2.0's or 3.0's, as the call's version has them).
    WrongType {
        name: &'static str,
        value_reference: ValueReference,
        actual: &'static str,
        expected: &'static str,
    },
    /// A count argument (`nx`, `ni`) that is not the model's.
    CountMismatch {
        argument: &'static str,
        given: usize,
        expected: usize,
    },
    /// Two length arguments that must agree and do not (`nSeed` and
    /// `nKnowns`).
    LengthMismatch {
        argument: &'static str,
        given: usize,
        other: &'static str,
        expected: usize,
    },
    /// FMI 3.0's `nValues` that is not what the value references hold.
    ValueCountMismatch {
        given: usize,
        value_references: usize,
        expected: usize,
    },
    /// The buffer size given for a serialized FMU state is not its size.
    SerializedSizeMismatch {
        given: usize,
        actual: usize,
        size_function: &'static str,
    },
    /// A log category that the model description does not declare.
    UnknownLogCategory { name: String },
    /// A number that must be finite is not (`startTime`, `time`).
    NotFinite { argument: &'static str, value: f64 },
    /// The FMU state argument is NULL.
    NullFmuState,
    /// An FMU state that this instance did not hand out or already freed
    /// (its handle: the `fmi2FMUstate` as a number).
    UnknownFmuState(usize),
    /// Serialized FMU-state bytes that are corrupted, truncated or foreign.
    InvalidFmuState(SnapshotError),
}

impl fmt::Display for ArgumentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ArgumentError::NullArray { argument, length } => {
                write!(f, "{argument} is NULL while its length is {length}")
            }
            ArgumentError::NullString(argument) => write!(f, "{argument} is NULL"),
            ArgumentError::StringHoldsNul => f.write_str("a string value holds a NUL byte"),
            ArgumentError::UnknownValueReference(vr) => write!(f, "unknown value reference {vr}"),
            ArgumentError::WrongType {
                name,
                value_reference,
                actual,
                expected,
            } => write!(
                f,
                "{name} (value reference {value_reference}) is of type {actual}, not {expected}"
            ),
            ArgumentError::CountMismatch {
                argument,
                given,
                expected,
            } => write!(f, "{argument} = {given}, but this FMU has {expected}"),
            ArgumentError::LengthMismatch {
                argument,
                given,
                other,
                expected,
            } => write!(f, "{argument} = {given}, but {other} = {expected}"),
            ArgumentError::ValueCountMismatch {
                given,
                value_references,
                expected,
            } => write!(
                f,
                "nValues = {given}, but the {value_references} value references hold {expected} values"
            ),
            ArgumentError::SerializedSizeMismatch {
                given,
                actual,
                size_function,
            } => write!(
                f,
                "size is {given}, but the serialized state has {actual} bytes ({size_function})"
            ),
            ArgumentError::UnknownLogCategory { name } => {
                let known: Vec<&str> = LogCategory::ALL.iter().map(|c| c.name()).collect();
                write!(
                    f,
                    "unknown log category '{name}' (known: {})",
                    known.join(", ")
                )
            }
            ArgumentError::NotFinite { argument, value } => {
                write!(f, "{argument} must be finite, got {value}")
            }
            ArgumentError::NullFmuState => f.write_str("FMUstate is NULL"),
            ArgumentError::UnknownFmuState(handle) => write!(
                f,
                "FMUstate {handle:#x} is not a state of this instance (never returned by its fmi2GetFMUstate or fmi2DeSerializeFMUstate, or already freed)"
            ),
            ArgumentError::InvalidFmuState(e) => write!(f, "{e}"),
        }
    }
}

impl Error for ArgumentError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            ArgumentError::InvalidFmuState(e) => Some(e),
            _ => None,
        }
    }
}

/// Which string argument is NULL.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StringArgument {
    /// A value of `fmi2SetString` or `fmi3SetString`.
    Value,
    /// An element of `fmi2SetDebugLogging`'s or `fmi3SetDebugLogging`'s
    /// `categories`.
    Category { index: usize },
}

impl fmt::Display for StringArgument {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StringArgument::Value => f.write_str("a string value"),
            StringArgument::Category { index } => write!(f, "categories[{index}]"),
        }
    }
}

/// A call the instance refuses in its calling sequence or experiment,
/// with the arguments and values concerned. The function names are those
/// of the instance's version of the standard (`standard`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Refusal {
    /// A defined stop time that is not finite or before the start time.
    StopTime { start_time: f64, stop_time: f64 },
    /// An input derivative set for a variable that is not an input.
    DerivativeOfNonInput { name: &'static str },
    /// An input derivative of an order this FMU does not accept; it
    /// accepts 1 to `max_order` (0: it does not interpolate inputs).
    DerivativeOrder {
        name: &'static str,
        order: i32,
        max_order: i32,
    },
    /// An input derivative that is not a finite number.
    DerivativeNotFinite { name: &'static str, value: f64 },
    /// A step from a communication point that is not the instance time.
    CommunicationPoint {
        current_communication_point: f64,
        time: f64,
    },
    /// A step that would end past the defined stop time.
    StepPastStopTime {
        step_end: f64,
        stop_time: f64,
        standard: Standard,
    },
    /// A time set before the start time.
    TimeBeforeStart {
        time: f64,
        start_time: f64,
        standard: Standard,
    },
    /// An FMU state saved in a state of the other interface.
    FmuStateOfOtherInterface {
        saved_interface: Interface,
        saved_state: FmiState,
        interface: Interface,
    },
    /// A function of the `required` interface called on an instance of
    /// the other one.
    WrongInterface { required: Interface },
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Refusal::StopTime {
                start_time,
                stop_time,
            } => write!(
                f,
                "stopTime must be finite and not before startTime {start_time}, got {stop_time}"
            ),
            Refusal::DerivativeOfNonInput { name } => write!(
                f,
                "{name} is not an input: only inputs have derivatives to set"
            ),
            Refusal::DerivativeOrder {
                name,
                order,
                max_order,
            } => match max_order {
                0 => write!(
                    f,
                    "order {order} for {name}: this FMU does not interpolate its inputs (canInterpolateInputs=\"false\")"
                ),
                1 => write!(
                    f,
                    "order {order} for {name}: this FMU interpolates inputs linearly and accepts first derivatives (order 1) only"
                ),
                max => write!(
                    f,
                    "order {order} for {name}: this FMU accepts derivatives of order 1 to {max}"
                ),
            },
            Refusal::DerivativeNotFinite { name, value } => write!(
                f,
                "the derivative of {name} must be a finite number, got {value}"
            ),
            Refusal::CommunicationPoint {
                current_communication_point,
                time,
            } => write!(
                f,
                "currentCommunicationPoint {current_communication_point} is not the time of the FMU, {time}"
            ),
            Refusal::StepPastStopTime {
                step_end,
                stop_time,
                standard,
            } => write!(
                f,
                "the step to {step_end} would pass the stopTime {stop_time} of {}",
                standard.setup_function()
            ),
            Refusal::TimeBeforeStart {
                time,
                start_time,
                standard,
            } => write!(
                f,
                "time {time} is before the startTime {start_time} of {}",
                standard.setup_function()
            ),
            Refusal::FmuStateOfOtherInterface {
                saved_interface,
                saved_state,
                interface,
            } => write!(
                f,
                "the FMU state was saved by a {saved_interface:?} instance in state {saved_state:?}; this instance is {interface:?}"
            ),
            Refusal::WrongInterface { required } => match required {
                Interface::CoSimulation => f.write_str(
                    "a Co-Simulation function, and this is a Model Exchange instance",
                ),
                Interface::ModelExchange => f.write_str(
                    "a Model Exchange function, and this is a Co-Simulation instance",
                ),
            },
        }
    }
}

/// Something this FMU does not offer, as its model description declares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unsupported {
    /// A capability the modelDescription.xml declares absent: the
    /// attribute and its value (`maxOutputDerivativeOrder`, `0`).
    Declared {
        attribute: &'static str,
        value: &'static str,
    },
    /// The per-element dependencies of FMI 3.0
    /// (`providesPerElementDependencies="false"`).
    PerElementDependencies,
    /// Directional derivatives of a co-simulation instance.
    DirectionalDerivativeInCoSimulation,
    /// Configuration mode, which needs structural parameters.
    StructuralParameters,
    /// FMI 3.0's Scheduled Execution interface.
    ScheduledExecution,
}

impl Unsupported {
    /// The capability the modelDescription.xml declares absent with
    /// `attribute="value"`.
    pub const fn declared(attribute: &'static str, value: &'static str) -> Unsupported {
        Unsupported::Declared { attribute, value }
    }
}

impl fmt::Display for Unsupported {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Unsupported::Declared { attribute, value } => {
                write!(f, "the modelDescription.xml declares {attribute}=\"{value}\"")
            }
            Unsupported::PerElementDependencies => f.write_str(
                "the modelDescription.xml declares providesPerElementDependencies=\"false\"; the dependencies are in its ModelStructure",
            ),
            Unsupported::DirectionalDerivativeInCoSimulation => f.write_str(
                "for Co-Simulation, the CoSimulation element declares providesDirectionalDerivative=\"false\"",
            ),
            Unsupported::StructuralParameters => f.write_str(
                "this FMU has no structural parameters (causality=\"structuralParameter\")",
            ),
            Unsupported::ScheduledExecution => {
                f.write_str("Scheduled Execution is not offered by this FMU")
            }
        }
    }
}

/// Why a call returns fmi2Error: the model's report, a wrong argument, a
/// variable that may not be set now, or a call the calling sequence or
/// the experiment does not allow.
#[derive(Debug)]
pub enum FmiError {
    Model(ModelError),
    Argument(ArgumentError),
    /// The call is not allowed in the instance's state; `section` is the
    /// standard's state-machine section.
    NotAllowedInState {
        state: FmiState,
        section: &'static str,
    },
    /// `fmi2SetupExperiment`'s tolerance, refused by the model.
    Tolerance(ModelError),
    /// The call asks for something this FMU does not offer.
    NotSupported(Unsupported),
    /// A call the instance refuses in its calling sequence or experiment.
    Refused(Refusal),
}

impl fmt::Display for FmiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FmiError::Model(e) => write!(f, "{e}"),
            FmiError::Argument(e) => write!(f, "{e}"),
            FmiError::NotAllowedInState { state, section } => {
                write!(f, "not allowed in state {state:?} ({section})")
            }
            FmiError::Tolerance(e) => write!(f, "tolerance: {e}"),
            FmiError::NotSupported(what) => write!(f, "not supported: {what}"),
            FmiError::Refused(refusal) => write!(f, "{refusal}"),
        }
    }
}

impl Error for FmiError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            FmiError::Model(e) | FmiError::Tolerance(e) => Some(e),
            FmiError::Argument(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ModelError> for FmiError {
    fn from(e: ModelError) -> FmiError {
        FmiError::Model(e)
    }
}

impl From<ArgumentError> for FmiError {
    fn from(e: ArgumentError) -> FmiError {
        FmiError::Argument(e)
    }
}

impl From<NotSettable> for FmiError {
    fn from(e: NotSettable) -> FmiError {
        FmiError::Model(ModelError::NotSettable(e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The wording the master's log shows (and masters' scripts match on)
    /// is phrased from the typed refusals.
    #[test]
    fn refusals_and_missing_capabilities_keep_their_wording() {
        let cases: [(FmiError, &str); 8] = [
            (
                FmiError::Refused(Refusal::StopTime {
                    start_time: 1.0,
                    stop_time: 0.5,
                }),
                "stopTime must be finite and not before startTime 1, got 0.5",
            ),
            (
                FmiError::Refused(Refusal::DerivativeOrder {
                    name: "omega_ref",
                    order: 2,
                    max_order: 1,
                }),
                "order 2 for omega_ref: this FMU interpolates inputs linearly and accepts first derivatives (order 1) only",
            ),
            (
                FmiError::Refused(Refusal::DerivativeOrder {
                    name: "u",
                    order: 0,
                    max_order: 3,
                }),
                "order 0 for u: this FMU accepts derivatives of order 1 to 3",
            ),
            (
                FmiError::Refused(Refusal::StepPastStopTime {
                    step_end: 2.5,
                    stop_time: 2.0,
                    standard: Standard::Fmi3,
                }),
                "the step to 2.5 would pass the stopTime 2 of fmi3EnterInitializationMode",
            ),
            (
                FmiError::Refused(Refusal::FmuStateOfOtherInterface {
                    saved_interface: Interface::ModelExchange,
                    saved_state: FmiState::EventMode,
                    interface: Interface::CoSimulation,
                }),
                "the FMU state was saved by a ModelExchange instance in state EventMode; this instance is CoSimulation",
            ),
            (
                FmiError::Refused(Refusal::WrongInterface {
                    required: Interface::ModelExchange,
                }),
                "a Model Exchange function, and this is a Co-Simulation instance",
            ),
            (
                FmiError::NotSupported(Unsupported::Declared {
                    attribute: "maxOutputDerivativeOrder",
                    value: "0",
                }),
                "not supported: the modelDescription.xml declares maxOutputDerivativeOrder=\"0\"",
            ),
            (
                ArgumentError::NullString(StringArgument::Category { index: 2 }).into(),
                "categories[2] is NULL",
            ),
        ];
        for (error, message) in cases {
            assert_eq!(error.to_string(), message);
        }
    }
}
