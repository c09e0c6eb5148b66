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

use crate::types::{fmi2Discard, fmi2Error, fmi2OK, fmi2Status, fmi2Warning};

/// A call that did what it was asked.
#[derive(Debug, Clone, PartialEq)]
pub enum Completed {
    /// fmi2OK.
    Ok,
    /// fmi2Warning: done, but the master must know this (logged in
    /// category `logStatusWarning`).
    Warning(String),
}

/// A call that did not do what it was asked.
#[derive(Debug, Clone, PartialEq)]
pub enum CallError {
    /// fmi2Discard: the call has no answer here (a status query of a kind
    /// that does not apply); the instance stays usable (logged in category
    /// `logStatusDiscard`).
    Discard(String),
    /// fmi2Error: the call was refused or failed; the instance enters the
    /// error state (logged in category `logStatusError`).
    Error(String),
}

impl CallError {
    /// The message for the log.
    pub fn message(&self) -> &str {
        match self {
            CallError::Discard(m) | CallError::Error(m) => m,
        }
    }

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

impl fmt::Display for CallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}

impl std::error::Error for CallError {}

/// The layer's and the model's own failures are messages: an error.
impl From<String> for CallError {
    fn from(message: String) -> CallError {
        CallError::Error(message)
    }
}

impl From<&str> for CallError {
    fn from(message: &str) -> CallError {
        CallError::Error(message.to_string())
    }
}

/// What every call into an instance returns.
pub type CallResult = Result<Completed, CallError>;
