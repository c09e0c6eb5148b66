//! The characteristic frequencies [Hz]: of a scenario (the CLI's
//! `frequencies --json` object) or of a bare geometry and speed.

use std::f64::consts::TAU;

use bearing_rotor_diagnosis::report::frequencies_json;
use bearing_rotor_diagnosis::{simulated, Speed};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::diagnose::measured_geometry;
use crate::input_errors::{input_error, SpeedGiven};
use crate::{json_py, scenario_input};

/// The frequencies of a scenario's bearings at its shaft speed (at t = 0
/// under a speed table).
#[pyfunction]
#[pyo3(signature = (*, json, origin=None))]
pub fn scenario_frequencies<'py>(
    py: Python<'py>,
    json: &str,
    origin: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    let scenario = scenario_input::parse(json, origin)?;
    let f = simulated::scenario_frequencies(&scenario)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    json_py::to_python(py, &frequencies_json(&f))
}

/// The frequencies of `balls` balls of diameter `ball_diameter` [m] on
/// pitch diameter `pitch_diameter` [m] with contact angle `contact_angle`
/// [degrees, default 0] at `speed` [rad/s] or `rpm`; each checked, a
/// refusal naming its keyword.
#[pyfunction]
#[pyo3(signature = (*, balls, ball_diameter, pitch_diameter, contact_angle=None, speed=None, rpm=None))]
pub fn geometry_frequencies<'py>(
    py: Python<'py>,
    balls: Option<f64>,
    ball_diameter: Option<f64>,
    pitch_diameter: Option<f64>,
    contact_angle: Option<f64>,
    speed: Option<f64>,
    rpm: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let geometry = measured_geometry(balls, ball_diameter, pitch_diameter, contact_angle)
        .map_err(|e| PyValueError::new_err(e.value(py).to_string()))?;
    let (speed_rad_s, given) = match (speed, rpm) {
        (Some(_), Some(_)) => return Err(PyTypeError::new_err("give speed= or rpm=, not both")),
        (Some(w), None) => (w, SpeedGiven::RadPerSecond),
        (None, Some(rpm)) => (rpm * TAU / 60.0, SpeedGiven::Rpm(rpm)),
        (None, None) => {
            return Err(PyValueError::new_err(
                "speed is missing: give speed= [rad/s] or rpm=",
            ))
        }
    };
    Speed::Constant(speed_rad_s)
        .check(1)
        .map_err(|e| input_error(&e, given))?;
    json_py::to_python(py, &frequencies_json(&geometry.frequencies(speed_rad_s)))
}
