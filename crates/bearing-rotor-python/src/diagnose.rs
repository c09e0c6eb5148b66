//! `diagnose`: envelope diagnosis of a sampled signal, of a simulated
//! scenario or of a measured bearing (its geometry and shaft speed): the
//! CLI's `diagnose --json` object (or `--orders`), run with the GIL
//! released. The arrays become the diagnosis's one record type
//! ([`Measurement`]) as a file does on the command line; every argument
//! is checked here, once.

use std::f64::consts::TAU;

use bearing_rotor_diagnosis::measured::{diagnose_measured, diagnose_measured_orders};
use bearing_rotor_diagnosis::order_report::orders_json;
use bearing_rotor_diagnosis::report::diagnosis_json;
use bearing_rotor_diagnosis::simulated::{
    check_record_matches, check_signal_name, diagnose_orders, diagnose_record,
};
use bearing_rotor_diagnosis::{
    Field, Geometry, MeasuredError, Measurement, Record, Settings, Speed, DEFAULT_UNIT,
};
use numpy::PyReadonlyArray1;
use pyo3::exceptions::{PyKeyError, PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::input_errors::{input_error, SpeedGiven};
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
    Record::from_samples(samples, rate, start).map_err(|e| {
        let what = match e {
            bearing_rotor_diagnosis::RecordError::InvalidSampleRate { .. } => "sample_rate",
            bearing_rotor_diagnosis::RecordError::InvalidStartTime { .. } => "start_time",
            _ => name,
        };
        PyValueError::new_err(format!("{what}: {e}"))
    })
}

/// The shaft speed of a measured record: a constant [rad/s], or one value
/// per sample.
#[derive(FromPyObject)]
pub enum SpeedArgument<'py> {
    Constant(f64),
    Samples(PyReadonlyArray1<'py, f64>),
}

/// The machine a signal comes from: a simulated scenario, or a measured
/// bearing given by its geometry.
enum Machine {
    Simulated {
        scenario: bearing_rotor_scenario::Scenario,
    },
    Measured {
        geometry: Geometry,
    },
}

/// Diagnoses `signal`, sampled at `sample_rate` Hz from `start_time` s:
/// of the scenario `scenario_json` (output `signal_name`), or, without a
/// scenario, of a measured bearing of `balls` balls of `ball_diameter` [m]
/// on `pitch_diameter` [m] with `contact_angle` [degrees], turning at
/// `speed` [rad/s] or `rpm`, or with the tachometer `shaft_angle` [rad].
#[pyfunction]
#[pyo3(signature = (
    *, signal, sample_rate, signal_name, scenario_json=None, origin=None, baseline=None,
    band=None, start_time=0.0, shaft_angle=None, skip=None, orders=None, balls=None,
    ball_diameter=None, pitch_diameter=None, contact_angle=None, speed=None, rpm=None,
    unit=None,
))]
#[allow(clippy::too_many_arguments)]
pub fn diagnose<'py>(
    py: Python<'py>,
    signal: PyReadonlyArray1<'py, f64>,
    sample_rate: f64,
    signal_name: &str,
    scenario_json: Option<&str>,
    origin: Option<&str>,
    baseline: Option<PyReadonlyArray1<'py, f64>>,
    band: Option<(f64, f64)>,
    start_time: f64,
    shaft_angle: Option<PyReadonlyArray1<'py, f64>>,
    skip: Option<f64>,
    orders: Option<bool>,
    balls: Option<f64>,
    ball_diameter: Option<f64>,
    pitch_diameter: Option<f64>,
    contact_angle: Option<f64>,
    speed: Option<SpeedArgument<'py>>,
    rpm: Option<f64>,
    unit: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    let geometry_given = [balls, ball_diameter, pitch_diameter, contact_angle]
        .iter()
        .any(Option::is_some)
        || speed.is_some()
        || rpm.is_some();
    let machine = match scenario_json {
        Some(_) if geometry_given => {
            return Err(PyTypeError::new_err(
                "give scenario= for a simulated signal, or balls=, ball_diameter=, \
                 pitch_diameter= and speed= (or rpm= or shaft_angle=) for a measured one, not both",
            ))
        }
        Some(json) => {
            check_signal_name(signal_name)
                .map_err(|e| PyKeyError::new_err(format!("signal_name: {e}")))?;
            Machine::Simulated {
                scenario: scenario_input::parse(json, origin)?,
            }
        }
        None => Machine::Measured {
            geometry: measured_geometry(balls, ball_diameter, pitch_diameter, contact_angle)?,
        },
    };
    let record = checked_record(
        "signal",
        samples("signal", &signal)?,
        sample_rate,
        start_time,
    )?;
    let unit = unit.unwrap_or(DEFAULT_UNIT);
    let given = match (&speed, rpm) {
        (Some(_), Some(_)) => return Err(PyTypeError::new_err("give speed= or rpm=, not both")),
        (_, Some(rpm)) => SpeedGiven::Rpm(rpm),
        _ => SpeedGiven::RadPerSecond,
    };
    let shaft = match (speed, rpm, &shaft_angle) {
        (Some(_), _, Some(_)) | (_, Some(_), Some(_)) => {
            return Err(PyTypeError::new_err(
                "give the shaft speed (speed= or rpm=) or the shaft angle, not both",
            ))
        }
        (Some(SpeedArgument::Constant(w)), _, None) => Some(Speed::Constant(w)),
        (Some(SpeedArgument::Samples(v)), _, None) => Some(Speed::Signal(samples("speed", &v)?)),
        (None, Some(rpm), None) => Some(Speed::Constant(rpm * TAU / 60.0)),
        (None, None, Some(a)) => Some(Speed::Angle(samples("shaft_angle", a)?)),
        (None, None, None) => None,
    };
    if shaft.is_none() && matches!(machine, Machine::Measured { .. }) {
        return Err(PyTypeError::new_err(
            "a measured signal needs speed= (rad/s, a number or one value per sample), rpm= or \
             shaft_angle= (rad per sample)",
        ));
    }
    let measurement = Measurement::new(record, unit, shaft).map_err(|e| input_error(&e, given))?;
    let baseline = match &baseline {
        Some(b) => Some(Measurement::of(checked_record(
            "baseline",
            samples("baseline", b)?,
            sample_rate,
            start_time,
        )?)),
        None => None,
    };
    let settings = Settings {
        band_hz: band,
        skip_s: skip,
        ..Settings::default()
    };
    let has_angle = matches!(measurement.speed, Some(Speed::Angle(_)));
    let orders = match &machine {
        // A simulated record with its shaft.angle: order tracking, unless
        // asked otherwise.
        Machine::Simulated { .. } => orders.unwrap_or(has_angle),
        Machine::Measured { .. } => orders.unwrap_or(false),
    };
    if let Machine::Simulated { scenario } = &machine {
        if orders && !has_angle {
            return Err(PyTypeError::new_err(
                "orders=True needs shaft_angle= (the record's shaft.angle)",
            ));
        }
        check_record_matches(scenario, &measurement)
            .map_err(|e| PyValueError::new_err(format!("signal: {e}")))?;
    }
    let name = signal_name.to_string();
    let report = py.detach(|| match machine {
        Machine::Simulated { scenario } => {
            let baseline = match &baseline {
                Some(b) => Some(
                    measurement
                        .baseline_for(b)
                        .map_err(|e| input_error(&e, given))?,
                ),
                None => None,
            };
            let record = &measurement.record;
            match measurement.speed.as_ref().filter(|_| orders) {
                Some(Speed::Angle(angle)) => diagnose_orders(
                    &scenario,
                    record,
                    angle,
                    baseline.as_ref(),
                    &settings,
                    &name,
                )
                .map(|a| orders_json(&a, &name)),
                _ => diagnose_record(&scenario, record, baseline.as_ref(), &settings, &name)
                    .map(|a| diagnosis_json(&a, &name)),
            }
            .map_err(|e| PyValueError::new_err(e.to_string()))
        }
        Machine::Measured { geometry } => {
            let baseline = baseline.as_ref();
            if orders {
                diagnose_measured_orders(&measurement, &geometry, baseline, &settings)
                    .map(|a| orders_json(&a, &name))
            } else {
                diagnose_measured(&measurement, &geometry, baseline, &settings)
                    .map(|a| diagnosis_json(&a, &name))
            }
            .map_err(|e| match e {
                MeasuredError::Input(e) => input_error(&e, given),
                other => PyValueError::new_err(other.to_string()),
            })
        }
    })?;
    json_py::to_python(py, &report)
}

/// The geometry of a measured bearing, every part given and checked.
pub fn measured_geometry(
    balls: Option<f64>,
    ball_diameter: Option<f64>,
    pitch_diameter: Option<f64>,
    contact_angle: Option<f64>,
) -> PyResult<Geometry> {
    let (Some(balls), Some(ball_diameter_m), Some(pitch_diameter_m)) =
        (balls, ball_diameter, pitch_diameter)
    else {
        let missing: Vec<&str> = [
            ("balls", balls.is_none()),
            ("ball_diameter", ball_diameter.is_none()),
            ("pitch_diameter", pitch_diameter.is_none()),
        ]
        .into_iter()
        .filter_map(|(name, absent)| absent.then_some(name))
        .collect();
        return Err(PyTypeError::new_err(format!(
            "without scenario=... (a dict or a path) the bearing is needed: missing {}",
            missing.join(", ")
        )));
    };
    if !(balls.is_finite() && balls.fract() == 0.0 && balls >= 0.0) {
        return Err(PyValueError::new_err(format!(
            "balls={balls}: must be a whole number"
        )));
    }
    Geometry {
        balls: balls as usize,
        ball_diameter_m,
        pitch_diameter_m,
        contact_angle_rad: contact_angle.unwrap_or(0.0).to_radians(),
    }
    .checked()
    .map_err(|e| match e.field {
        // As given, in degrees.
        Field::ContactAngle => PyValueError::new_err(format!(
            "contact_angle={}: {}",
            contact_angle.unwrap_or(0.0),
            e.problem
        )),
        _ => input_error(&e, SpeedGiven::RadPerSecond),
    })
}
