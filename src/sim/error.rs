//! Why a call on a [`Simulation`](super::Simulation) was refused or failed.

use std::fmt;

use crate::model::{Overload, ParameterError, STATE_COUNT};
use crate::solver::SolverError;
use crate::variables::{ValueError, ValueReference, ValueType};

/// Why a call on a [`Simulation`] was refused or failed.
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// No variable has this value reference.
    UnknownValueReference(ValueReference),
    /// No variable has this name.
    UnknownName(String),
    /// The variable exists but is of another type than the call.
    WrongType {
        name: &'static str,
        expected: ValueType,
    },
    /// The variable cannot be set (an output).
    NotSettable { name: &'static str },
    /// A continuous state or state derivative: set only through the
    /// Model Exchange state vector.
    LocalNotSettable { name: &'static str },
    /// The value is outside the bounds of the variable's table row.
    OutOfRange(ValueError),
    /// A number the call needs finite is not.
    NotFinite { quantity: Quantity, value: f64 },
    /// Model Exchange: a state vector of another length than the model's.
    StateCount { given: usize },
    /// A directional derivative's known that is neither a continuous state
    /// nor an input.
    NotAKnown { name: &'static str },
    /// A directional derivative's unknown that is neither a state
    /// derivative nor an output.
    NotAnUnknown { name: &'static str },
    /// The parameters do not describe a physical system together.
    InvalidParameters(ParameterError),
    /// A communication step size that is not a positive finite number.
    InvalidStepSize(f64),
    /// The integration failed; the instance holds the last good point.
    NumericalFailure { time: f64, cause: NumericalFailure },
}

/// The number a [`SimError::NotFinite`] concerns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Quantity {
    /// The time derivative of an input (shaft.speed, load.Fx, load.Fy).
    InputRate(&'static str),
    /// The time of `fmi2SetTime`.
    Time,
    /// The start time of the initialization.
    StartTime,
    /// One entry of the Model Exchange state vector.
    ContinuousState { index: usize, name: &'static str },
    /// A directional derivative's seed for this known.
    Seed(&'static str),
    /// A state vector set as a whole (a restart from a known point).
    State,
}

/// Why the integration stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum NumericalFailure {
    /// The integrator gave up; an overloaded bearing, if found at that
    /// point, is the likely cause.
    Solver {
        error: SolverError,
        overload: Option<Overload>,
    },
    /// The model's derivative of this state is not finite.
    NonFiniteDerivative { state: &'static str, value: f64 },
    /// A step ended with a non-finite state or output.
    NonFiniteResult,
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Quantity::InputRate(name) => write!(f, "the derivative of {name}"),
            Quantity::Time => f.write_str("time"),
            Quantity::StartTime => f.write_str("start time"),
            Quantity::ContinuousState { index, name } => {
                write!(f, "continuous state {index} ({name})")
            }
            Quantity::Seed(name) => write!(f, "the seed for {name}"),
            Quantity::State => f.write_str("every state"),
        }
    }
}

impl fmt::Display for NumericalFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NumericalFailure::Solver {
                error,
                overload: Some(overload),
            } => write!(f, "{error}; {overload}"),
            NumericalFailure::Solver {
                error,
                overload: None,
            } => write!(f, "{error}"),
            NumericalFailure::NonFiniteDerivative { state, value } => write!(
                f,
                "the derivative of {state} is {value} at these states (a master's step too large for the contact or resonator stiffness?)"
            ),
            NumericalFailure::NonFiniteResult => {
                f.write_str("the state or the outputs became non-finite")
            }
        }
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::UnknownValueReference(vr) => write!(f, "unknown value reference {vr}"),
            SimError::UnknownName(name) => write!(f, "unknown variable name '{name}'"),
            SimError::WrongType { name, expected } => write!(f, "{name} is of type {expected:?}"),
            SimError::NotSettable { name } => write!(f, "{name} is an output and cannot be set"),
            SimError::LocalNotSettable { name } => write!(
                f,
                "{name} is a continuous state or state derivative and cannot be set as a variable (Model Exchange sets the states with fmi2SetContinuousStates)"
            ),
            SimError::OutOfRange(e) => write!(f, "{e}"),
            SimError::NotFinite { quantity, value } => {
                write!(f, "{quantity} must be finite, got {value}")
            }
            SimError::StateCount { given } => write!(
                f,
                "the model has {STATE_COUNT} continuous states, got {given}"
            ),
            SimError::NotAKnown { name } => write!(
                f,
                "{name} is not a known of the directional derivative: the knowns are the continuous states and the inputs"
            ),
            SimError::NotAnUnknown { name } => write!(
                f,
                "{name} is not an unknown of the directional derivative: the unknowns are the state derivatives and the outputs"
            ),
            SimError::InvalidParameters(e) => write!(f, "invalid parameters: {e}"),
            SimError::InvalidStepSize(h) => write!(
                f,
                "communication step size must be a positive finite number, got {h}"
            ),
            SimError::NumericalFailure { time, cause } => {
                write!(f, "integration failed at t = {time} s: {cause}")
            }
        }
    }
}

impl std::error::Error for SimError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SimError::OutOfRange(e) => Some(e),
            SimError::InvalidParameters(e) => Some(e),
            SimError::NumericalFailure {
                cause: NumericalFailure::Solver { error, .. },
                ..
            } => Some(error),
            _ => None,
        }
    }
}

impl From<ValueError> for SimError {
    fn from(e: ValueError) -> SimError {
        SimError::OutOfRange(e)
    }
}
