//! What a call into an instance returns to the layer, typed so that a
//! status and its message cannot disagree: a call that did its job
//! returns [`Completed`] (fmi2OK, or fmi2Warning with what the master must
//! know), one that did not returns a [`CallError`] (fmi2Discard or
//! fmi2Error, always with the reason for the log). [`crate::guard`] turns
//! either into the status and the log message.
//!
//! No call returns fmi2Fatal: instances share nothing (no global state),
//! so no failure of one can corrupt another, which is what fmi2Fatal says
//! (FMI 2.0 section 2.1.3). A panic inside a call is an fmi2Error of that
//! instance.

use std::fmt;

use crate::error::{ArgumentError, FmiError, ModelError, NotSettable};
use crate::types::{fmi2Discard, fmi2Error, fmi2OK, fmi2Status, fmi2StatusKind, fmi2Warning};

/// What a model found that the master must know, kept as the model's
/// type; its `Display` is the message.
pub type Finding = Box<dyn fmt::Display + Send + Sync>;

/// A call that did what it was asked.
pub enum Completed {
    /// fmi2OK.
    Ok,
    /// fmi2Warning: done, but the master must know this (logged in
    /// category `logStatusWarning`).
    Warning(Finding),
}

impl fmt::Debug for Completed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Completed::Ok => f.write_str("Ok"),
            Completed::Warning(finding) => write!(f, "Warning({finding})"),
        }
    }
}

/// Why a status query has no answer (FMI 2.0 section 4.2.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Discarded {
    /// The status kind has no value of the query's type (`value_type`
    /// as the standard names it: `fmi2Status`, `Real`, `Integer`,
    /// `Boolean`).
    NoValueOfType {
        kind: fmi2StatusKind,
        value_type: &'static str,
    },
    /// A string status asked for while no asynchronous step is pending.
    NoPendingStep { kind: fmi2StatusKind },
}

impl fmt::Display for Discarded {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Discarded::NoValueOfType { kind, value_type } => {
                write!(f, "status kind {kind} has no {value_type} value")
            }
            Discarded::NoPendingStep { kind } => {
                write!(f, "status kind {kind}: no asynchronous step is pending")
            }
        }
    }
}

/// A call that did not do what it was asked.
#[derive(Debug)]
pub enum CallError {
    /// fmi2Discard: the call has no answer here (a status query of a kind
    /// that does not apply); the instance stays usable (logged in category
    /// `logStatusDiscard`).
    Discard(Discarded),
    /// fmi2Error: the call was refused or failed; the instance enters the
    /// error state (logged in category `logStatusError`).
    Error(FmiError),
}

impl CallError {
    /// The status the call returns.
    pub fn status(&self) -> fmi2Status {
        match self {
            CallError::Discard(_) => fmi2Discard,
            CallError::Error(_) => fmi2Error,
        }
    }
}

impl Completed {
    /// The status the call returns.
    pub fn status(&self) -> fmi2Status {
        match self {
            Completed::Ok => fmi2OK,
            Completed::Warning(_) => fmi2Warning,
        }
    }
}

/// The message for the log.
impl fmt::Display for CallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CallError::Discard(reason) => write!(f, "{reason}"),
            CallError::Error(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for CallError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            CallError::Discard(_) => None,
            CallError::Error(e) => Some(e),
        }
    }
}

/// Every failure of the layer or the model is an fmi2Error.
impl From<FmiError> for CallError {
    fn from(e: FmiError) -> CallError {
        CallError::Error(e)
    }
}

impl From<ModelError> for CallError {
    fn from(e: ModelError) -> CallError {
        CallError::Error(FmiError::Model(e))
    }
}

impl From<ArgumentError> for CallError {
    fn from(e: ArgumentError) -> CallError {
        CallError::Error(FmiError::Argument(e))
    }
}

impl From<NotSettable> for CallError {
    fn from(e: NotSettable) -> CallError {
        CallError::Error(e.into())
    }
}

/// What every call into an instance returns.
pub type CallResult = Result<Completed, CallError>;
