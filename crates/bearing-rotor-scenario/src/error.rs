//! Why a scenario was refused: a message naming the offending field (its
//! path in the file) and saying what is wrong, and the kind of mistake, so
//! that a front end can raise the fitting error (the Python package: a
//! `KeyError` for an unknown or missing name, a `TypeError` for a wrong
//! type, a `ValueError` for a bad value).

use std::fmt;

/// The kind of mistake in a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScenarioErrorKind {
    /// The text is not JSON.
    Syntax,
    /// A field or variable name that does not exist.
    UnknownName,
    /// A required field that is absent.
    MissingField,
    /// A value of the wrong JSON type (a string for a number, 8.5 for an
    /// integer, an array of the wrong length).
    WrongType,
    /// A value the variable or the model does not accept.
    InvalidValue,
    /// The file cannot be read.
    Io,
}

/// A refused scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    pub kind: ScenarioErrorKind,
    /// `field: what is wrong`, as the command line prints it.
    pub message: String,
}

impl ScenarioError {
    pub fn new(kind: ScenarioErrorKind, message: impl Into<String>) -> ScenarioError {
        ScenarioError {
            kind,
            message: message.into(),
        }
    }

    /// The same error with `prefix: ` before its message (the file name).
    pub fn within(self, prefix: impl fmt::Display) -> ScenarioError {
        ScenarioError {
            kind: self.kind,
            message: format!("{prefix}: {}", self.message),
        }
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ScenarioError {}

/// Where errors are messages (the command line), a refused scenario is its
/// message.
impl From<ScenarioError> for String {
    fn from(e: ScenarioError) -> String {
        e.message
    }
}
