//! Why a scenario was refused: the offending field (its path in the file),
//! what is wrong with it, and the kind of mistake, so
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

/// A refused scenario: which field, and what is wrong with it.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    pub kind: ScenarioErrorKind,
    /// Where the scenario came from (its file, a sweep's case), when known.
    pub source: Option<String>,
    /// The path of the offending field in the scenario
    /// (`parameters.bearing1.outer.depth`, `gear_mesh.teeth`), when one
    /// field is to blame.
    pub field: Option<String>,
    /// What is wrong, in words.
    pub problem: String,
}

impl ScenarioError {
    /// An error of the scenario as a whole.
    pub fn new(kind: ScenarioErrorKind, problem: impl Into<String>) -> ScenarioError {
        ScenarioError {
            kind,
            source: None,
            field: None,
            problem: problem.into(),
        }
    }

    /// An error of the field at `field`.
    pub fn at(
        kind: ScenarioErrorKind,
        field: impl Into<String>,
        problem: impl Into<String>,
    ) -> ScenarioError {
        ScenarioError {
            field: Some(field.into()),
            ..ScenarioError::new(kind, problem)
        }
    }

    /// The same error, said to come from `source` (a file name; an outer
    /// source goes first).
    pub fn within(self, source: impl fmt::Display) -> ScenarioError {
        let source = match self.source {
            Some(inner) => format!("{source}: {inner}"),
            None => source.to_string(),
        };
        ScenarioError {
            source: Some(source),
            ..self
        }
    }
}

/// `source: field: problem`, as the command line prints it.
impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(source) = &self.source {
            write!(f, "{source}: ")?;
        }
        if let Some(field) = &self.field {
            write!(f, "{field}: ")?;
        }
        f.write_str(&self.problem)
    }
}

impl std::error::Error for ScenarioError {}

/// Where errors are messages (the command line), a refused scenario is its
/// message.
impl From<ScenarioError> for String {
    fn from(e: ScenarioError) -> String {
        e.to_string()
    }
}
