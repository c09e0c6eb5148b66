//! A result as Parquet: the Rust writer and metadata of the CLI, written
//! to `PATH.partial` and renamed, so that a failed write leaves no file
//! that looks complete.

use std::ffi::OsString;
use std::path::PathBuf;

use bearing_rotor_scenario::results::{self, parquet_file};
use numpy::PyReadonlyArray1;
use pyo3::exceptions::{PyOSError, PyTypeError, PyValueError};
use pyo3::prelude::*;

/// Writes `time` and `columns` (named `names`) with the scenario's JSON in
/// the key-value metadata. The GIL is held: the arrays are Python's.
#[pyfunction]
#[pyo3(signature = (*, path, names, time, columns, scenario_json))]
pub fn write_parquet(
    path: PathBuf,
    names: Vec<String>,
    time: PyReadonlyArray1<'_, f64>,
    columns: Vec<PyReadonlyArray1<'_, f64>>,
    scenario_json: &str,
) -> PyResult<()> {
    if names.len() != columns.len() {
        return Err(PyValueError::new_err(format!(
            "{} names for {} columns",
            names.len(),
            columns.len()
        )));
    }
    let contiguous = |e: numpy::AsSliceError| PyTypeError::new_err(e.to_string());
    let time = time.as_slice().map_err(contiguous)?;
    let slices = columns
        .iter()
        .map(|c| c.as_slice().map_err(contiguous))
        .collect::<PyResult<Vec<_>>>()?;
    if let Some((name, c)) = names
        .iter()
        .zip(&slices)
        .find(|(_, c)| c.len() != time.len())
    {
        return Err(PyValueError::new_err(format!(
            "column '{name}' has {} samples but time has {}",
            c.len(),
            time.len()
        )));
    }
    let mut partial = OsString::from(path.as_os_str());
    partial.push(".partial");
    let partial = PathBuf::from(partial);
    let name_refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let written = parquet_file::write_columns(
        &partial,
        &name_refs,
        time,
        &slices,
        &results::metadata(scenario_json),
    );
    if let Err(e) = written {
        let _ = std::fs::remove_file(&partial);
        return Err(PyOSError::new_err(e.0));
    }
    std::fs::rename(&partial, &path).map_err(|e| {
        let _ = std::fs::remove_file(&partial);
        PyOSError::new_err(format!("cannot write {}: {e}", path.display()))
    })
}
