//! Why a call on a [`Simulation`](super::Simulation) was refused or failed.

use std::fmt;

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
    /// The value is outside what the variable accepts; the message says why.
    InvalidValue {
        name: &'static str,
        value: f64,
        reason: String,
    },
    /// The parameters do not describe a physical system together.
    InvalidParameters(String),
    /// A communication step size that is not a positive finite number.
    InvalidStepSize(f64),
    /// The integration failed; the instance holds the last good point.
    NumericalFailure { time: f64, reason: String },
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
            SimError::InvalidValue { reason, .. } => write!(f, "{reason}"),
            SimError::InvalidParameters(reason) => write!(f, "invalid parameters: {reason}"),
            SimError::InvalidStepSize(h) => write!(
                f,
                "communication step size must be a positive finite number, got {h}"
            ),
            SimError::NumericalFailure { time, reason } => {
                write!(f, "integration failed at t = {time} s: {reason}")
            }
        }
    }
}

impl std::error::Error for SimError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SimError::OutOfRange(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ValueError> for SimError {
    fn from(e: ValueError) -> SimError {
        SimError::OutOfRange(e)
    }
}
