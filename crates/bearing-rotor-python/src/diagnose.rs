//! `diagnose`: envelope diagnosis of a sampled signal, of a simulated
//! scenario or of a measured bearing (its geometry and shaft speed): the
//! CLI's `diagnose --json` object (or `--orders`), run with the GIL
//! released.

use bearing_rotor_diagnosis::measured::{
    diagnose_measured, diagnose_measured_orders, Geometry, Speed,
};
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

/// The machine a signal comes from: a simulated scenario, or a measured
/// bearing given by its geometry and shaft speed.
enum Machine {
    Simulated {
        scenario: bearing_rotor_scenario::Scenario,
        signal_name: String,
    },
    Measured {
        geometry: Geometry,
        speed: Speed,
    },
}

/// The shaft speed of a measured record: a constant [rad/s], or one value
/// per sample.
#[derive(FromPyObject)]
pub enum SpeedArgument<'py> {
    Constant(f64),
    Samples(PyReadonlyArray1<'py, f64>),
}

/// Diagnoses `signal`, sampled at `sample_rate` Hz from `start_time` s:
/// of the scenario `json` (output `signal_name`), or, without a scenario,
/// of a measured bearing of `geometry` (balls, ball and pitch diameter)
/// turning at `speed` or with the tachometer `shaft_angle`.
#[pyfunction]
#[pyo3(signature = (signal, sample_rate, json, origin, signal_name, baseline, band, start_time, shaft_angle, skip, orders, geometry, speed))]
#[allow(clippy::too_many_arguments)]
pub fn diagnose<'py>(
    py: Python<'py>,
    signal: PyReadonlyArray1<'py, f64>,
    sample_rate: f64,
    json: Option<&str>,
    origin: Option<&str>,
    signal_name: &str,
    baseline: Option<PyReadonlyArray1<'py, f64>>,
    band: Option<(f64, f64)>,
    start_time: f64,
    shaft_angle: Option<PyReadonlyArray1<'py, f64>>,
    skip: Option<f64>,
    orders: Option<bool>,
    geometry: Option<(usize, f64, f64)>,
    speed: Option<SpeedArgument<'py>>,
) -> PyResult<Bound<'py, PyAny>> {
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
        Some(a) => Some(per_sample("shaft_angle", a, record.samples.len())?),
        None => None,
    };
    let machine = match (json, geometry) {
        (Some(json), _) => {
            check_signal_name(signal_name)
                .map_err(|e| PyKeyError::new_err(format!("signal_name: {e}")))?;
            Machine::Simulated {
                scenario: scenario_input::parse(json, origin)?,
                signal_name: signal_name.to_string(),
            }
        }
        (None, Some((balls, ball_diameter_m, pitch_diameter_m))) => {
            let geometry = Geometry {
                balls,
                ball_diameter_m,
                pitch_diameter_m,
            }
            .checked()
            .map_err(|e| PyValueError::new_err(python_names(&e)))?;
            let speed = match (speed, &angle) {
                (Some(SpeedArgument::Constant(w)), None) => Speed::Constant(w),
                (Some(SpeedArgument::Samples(v)), None) => {
                    Speed::Signal(per_sample("speed", &v, record.samples.len())?)
                }
                (None, Some(angle)) => Speed::Angle(angle.clone()),
                (Some(_), Some(_)) => {
                    return Err(PyTypeError::new_err(
                        "give the shaft speed or the shaft angle, not both",
                    ))
                }
                (None, None) => {
                    return Err(PyTypeError::new_err(
                        "a measured signal needs speed= (rad/s, a number or one value per sample) or shaft_angle= (rad per sample)",
                    ))
                }
            };
            Machine::Measured { geometry, speed }
        }
        (None, None) => unreachable!("the Python layer asks for a scenario or the geometry"),
    };
    let settings = Settings {
        band_hz: band,
        skip_s: skip,
        ..Settings::default()
    };
    let orders = match &machine {
        // A simulated record with its shaft.angle: order tracking, unless
        // asked otherwise.
        Machine::Simulated { .. } => orders.unwrap_or(angle.is_some()),
        Machine::Measured { .. } => orders.unwrap_or(false),
    };
    if orders && angle.is_none() && matches!(machine, Machine::Simulated { .. }) {
        return Err(PyTypeError::new_err(
            "orders=True needs shaft_angle= (the record's shaft.angle)",
        ));
    }
    let name = signal_name.to_string();
    let report = py.detach(|| match machine {
        Machine::Simulated {
            scenario,
            signal_name,
        } => match angle.as_ref().filter(|_| orders) {
            Some(angle) => diagnose_orders(
                &scenario,
                &record,
                angle,
                baseline.as_ref(),
                &settings,
                &signal_name,
            )
            .map(|a| orders_json(&a, &signal_name)),
            None => diagnose_record(
                &scenario,
                &record,
                baseline.as_ref(),
                &settings,
                &signal_name,
            )
            .map(|a| diagnosis_json(&a, &signal_name)),
        },
        Machine::Measured { geometry, speed } => {
            if orders {
                diagnose_measured_orders(&record, &speed, &geometry, baseline.as_ref(), &settings)
                    .map(|a| orders_json(&a, &name))
            } else {
                diagnose_measured(&record, &speed, &geometry, baseline.as_ref(), &settings)
                    .map(|a| diagnosis_json(&a, &name))
            }
        }
    });
    let report = report.map_err(|e| PyValueError::new_err(python_names(&e)))?;
    json_py::to_python(py, &report)
}

/// One finite value per sample of the signal.
fn per_sample(
    name: &str,
    array: &PyReadonlyArray1<'_, f64>,
    samples_len: usize,
) -> PyResult<Vec<f64>> {
    let values = samples(name, array)?;
    if values.len() != samples_len {
        return Err(PyValueError::new_err(format!(
            "{name} has {} samples but signal has {samples_len}",
            values.len()
        )));
    }
    if let Some(index) = values.iter().position(|a| !a.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{name}: sample {index} (counting from 0) is NaN or infinite"
        )));
    }
    Ok(values)
}

/// The diagnosis names the command line's options; Python has keywords.
fn python_names(message: &str) -> String {
    message
        .replace("--balls", "balls")
        .replace("--ball-diameter", "ball_diameter")
        .replace("--pitch-diameter", "pitch_diameter")
        .replace("--speed", "speed")
        .replace("--skip", "skip")
}
