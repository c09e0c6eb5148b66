//! Rust errors as Python exceptions: a refused scenario by its kind (the
//! CLI's message), a failed run as `SimulationError` with `.time` and
//! `.reason`.

use bearing_rotor::SimError;
use bearing_rotor_scenario::{ScenarioError, ScenarioErrorKind};
use pyo3::exceptions::{PyKeyError, PyOSError, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    bearing_rotor,
    SimulationError,
    PyRuntimeError,
    "The integration of a scenario failed (the state or the outputs became \
     non-finite, or the step size underflowed). `.time` is the last good time \
     [s], `.reason` the solver's explanation; `simulate_many` adds `.index`, \
     the position of the failed scenario."
);

/// A refused scenario: KeyError for an unknown or missing name, TypeError
/// for a wrong JSON type, ValueError for a bad value or bad JSON, OSError
/// for a file that cannot be read; the message as the CLI prints it.
pub fn scenario_error(e: ScenarioError) -> PyErr {
    match e.kind {
        ScenarioErrorKind::UnknownName | ScenarioErrorKind::MissingField => {
            PyKeyError::new_err(e.to_string())
        }
        ScenarioErrorKind::WrongType => PyTypeError::new_err(e.to_string()),
        ScenarioErrorKind::InvalidValue | ScenarioErrorKind::Syntax => {
            PyValueError::new_err(e.to_string())
        }
        ScenarioErrorKind::Io => PyOSError::new_err(e.to_string()),
    }
}

/// A failed run, its message prefixed with `prefix: ` if given. A
/// numerical failure is a `SimulationError` with `.time`, `.reason` (and
/// `.index` when given); anything else the scenario check let through is
/// a ValueError.
pub fn simulation_error(
    py: Python<'_>,
    e: SimError,
    prefix: Option<&str>,
    index: Option<usize>,
) -> PyErr {
    let message = match prefix {
        Some(p) => format!("{p}: {e}"),
        None => e.to_string(),
    };
    let SimError::NumericalFailure { time, cause } = e else {
        return PyValueError::new_err(message);
    };
    let err = SimulationError::new_err(message);
    let value = err.value(py);
    let attributes = value
        .setattr("time", time)
        .and_then(|()| value.setattr("reason", cause.to_string()))
        .and_then(|()| value.setattr("index", index));
    match attributes {
        Ok(()) => err,
        Err(e) => e,
    }
}
