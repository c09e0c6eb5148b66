//! `diagnose`: envelope diagnosis of a sampled signal against a scenario,
//! the CLI's `diagnose --json` object (or `--orders` with a shaft angle),
//! run with the GIL released.

use bearing_rotor_diagnosis::order_report::orders_json;
use bearing_rotor_diagnosis::report::diagnosis_json;
use bearing_rotor_diagnosis::simulated::{check_signal_name, diagnose_orders, diagnose_record};
use bearing_rotor_diagnosis::{Record, Settings};
use numpy::PyReadonlyArray1;
use pyo3::exceptions::{PyKeyError, PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::{json_py, scenario_input};

/// The samples of a 1-D float64 array, copied (the record owns them).
fn samples(name: &str, array: &PyReadonlyArray1<'_, f64>) -> PyResult<Vec<f64>> {
    array
        .as_slice()
        .map(<[f64]>::to_vec)
        .map_err(|e| PyTypeError::new_err(format!("{name}: {e}")))
}

/// A checked record of `name`'s samples.
fn checked_record(name: &str, samples: Vec<f64>, rate: f64, start: f64) -> PyResult<Record> {
    Record::from_samples(samples, rate, start)
        .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))
}

/// Diagnoses `signal` (output `signal_name` of the scenario's machine,
/// sampled at `sample_rate` Hz from `start_time` s).
#[pyfunction]
#[pyo3(signature = (signal, sample_rate, json, origin, signal_name, baseline, band, start_time, shaft_angle))]
#[allow(clippy::too_many_arguments)]
pub fn diagnose<'py>(
    py: Python<'py>,
    signal: PyReadonlyArray1<'py, f64>,
    sample_rate: f64,
    json: &str,
    origin: Option<&str>,
    signal_name: &str,
    baseline: Option<PyReadonlyArray1<'py, f64>>,
    band: Option<(f64, f64)>,
    start_time: f64,
    shaft_angle: Option<PyReadonlyArray1<'py, f64>>,
) -> PyResult<Bound<'py, PyAny>> {
    check_signal_name(signal_name).map_err(|e| PyKeyError::new_err(format!("signal_name: {e}")))?;
    let scenario = scenario_input::parse(json, origin)?;
    let record = checked_record(
        "signal",
        samples("signal", &signal)?,
        sample_rate,
        start_time,
    )?;
    let baseline = match &baseline {
        Some(b) => Some(checked_record(
            "baseline",
            samples("baseline", b)?,
            sample_rate,
            start_time,
        )?),
        None => None,
    };
    let angle = match &shaft_angle {
        Some(a) => {
            let angle = samples("shaft_angle", a)?;
            if angle.len() != record.samples.len() {
                return Err(PyValueError::new_err(format!(
                    "shaft_angle has {} samples but signal has {}",
                    angle.len(),
                    record.samples.len()
                )));
            }
            if let Some(index) = angle.iter().position(|a| !a.is_finite()) {
                return Err(PyValueError::new_err(format!(
                    "shaft_angle: sample {index} (counting from 0) is NaN or infinite"
                )));
            }
            Some(angle)
        }
        None => None,
    };
    let settings = Settings {
        band_hz: band,
        ..Settings::default()
    };
    let report = py.detach(|| match &angle {
        Some(angle) => diagnose_orders(
            &scenario,
            &record,
            angle,
            baseline.as_ref(),
            &settings,
            signal_name,
        )
        .map(|a| orders_json(&a, signal_name)),
        None => diagnose_record(
            &scenario,
            &record,
            baseline.as_ref(),
            &settings,
            signal_name,
        )
        .map(|a| diagnosis_json(&a, signal_name)),
    });
    let report = report.map_err(PyValueError::new_err)?;
    json_py::to_python(py, &report)
}
