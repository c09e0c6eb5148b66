//! Why the drivetrain refused a call: each case names the variable or the
//! quantity and the value concerned; `Display` phrases it for a user.

use std::fmt;

use crate::variables::{ValueError, ValueReference};

/// Why a call on a [`Drivetrain`](crate::Drivetrain) was refused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DrivetrainError {
    /// No variable has this value reference.
    UnknownValueReference(ValueReference),
    /// The value is outside the bounds of the variable's table row.
    OutOfRange(ValueError),
    /// An output: computed, never set.
    NotSettable { name: &'static str },
    /// The variable is not of the kind the call reads or writes; `kind`
    /// says which (`a Real parameter`, `an Integer variable`).
    WrongKind {
        name: &'static str,
        kind: &'static str,
    },
    /// A start time that is not a finite number.
    StartTimeNotFinite(f64),
    /// A saved clock that no run can reach: a time that is not finite or
    /// before its start time.
    InvalidClock { start_time: f64, time: f64 },
    /// A communication step size that is not a positive finite number.
    InvalidStepSize(f64),
}

impl fmt::Display for DrivetrainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DrivetrainError::UnknownValueReference(vr) => write!(f, "unknown value reference {vr}"),
            DrivetrainError::OutOfRange(e) => write!(f, "{e}"),
            DrivetrainError::NotSettable { name } => {
                write!(f, "{name} is an output and cannot be set")
            }
            DrivetrainError::WrongKind { name, kind } => write!(f, "{name} is not {kind}"),
            DrivetrainError::StartTimeNotFinite(t) => {
                write!(f, "the start time must be finite, got {t}")
            }
            DrivetrainError::InvalidClock { start_time, time } => {
                write!(f, "start time {start_time}, time {time}")
            }
            DrivetrainError::InvalidStepSize(h) => write!(
                f,
                "communication step size must be a positive finite number, got {h}"
            ),
        }
    }
}

impl std::error::Error for DrivetrainError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            DrivetrainError::OutOfRange(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ValueError> for DrivetrainError {
    fn from(e: ValueError) -> DrivetrainError {
        DrivetrainError::OutOfRange(e)
    }
}
