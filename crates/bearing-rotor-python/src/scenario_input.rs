//! A scenario from Python: JSON text (the package turns a dict into it) or
//! a file, parsed and checked by `Scenario::parse` with the CLI's checks
//! and words.

use std::io::ErrorKind;
use std::path::PathBuf;

use bearing_rotor_scenario::Scenario;
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyPermissionError};
use pyo3::prelude::*;

use crate::errors::scenario_error;

/// The text of a scenario file; the error as `Scenario::load` words it
/// ("cannot read PATH: …"), a FileNotFoundError for a missing file.
#[pyfunction]
#[pyo3(signature = (*, path))]
pub fn read_scenario_file(path: PathBuf) -> PyResult<String> {
    std::fs::read_to_string(&path).map_err(|e| {
        let message = format!("cannot read {}: {e}", path.display());
        match e.kind() {
            ErrorKind::NotFound => PyFileNotFoundError::new_err(message),
            ErrorKind::PermissionDenied => PyPermissionError::new_err(message),
            _ => PyOSError::new_err(message),
        }
    })
}

/// Parses and checks scenario JSON; errors are prefixed with `origin: `
/// (the file name, as the CLI does) when given.
pub fn parse(json: &str, origin: Option<&str>) -> PyResult<Scenario> {
    Scenario::parse(json).map_err(|e| {
        scenario_error(match origin {
            Some(o) => e.within(o),
            None => e,
        })
    })
}

/// Checks scenario JSON without running it (raises what `simulate` would).
#[pyfunction]
#[pyo3(signature = (*, json, origin=None))]
pub fn check_scenario(json: &str, origin: Option<&str>) -> PyResult<usize> {
    Ok(parse(json, origin)?.sample_count())
}
