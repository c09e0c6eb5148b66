//! The characteristic frequencies [Hz]: of a scenario (the CLI's
//! `frequencies --json` object) or of a bare geometry and speed.

use bearing_rotor::model::{BearingGeometry, FaultFrequencies};
use bearing_rotor::variables;
use bearing_rotor_diagnosis::report::frequencies_json;
use bearing_rotor_diagnosis::simulated;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::{json_py, scenario_input};

/// The frequencies of a scenario's bearings at its shaft speed (at t = 0
/// under a speed table).
#[pyfunction]
#[pyo3(signature = (json, origin=None))]
pub fn scenario_frequencies<'py>(
    py: Python<'py>,
    json: &str,
    origin: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    let scenario = scenario_input::parse(json, origin)?;
    let f = simulated::scenario_frequencies(&scenario).map_err(PyValueError::new_err)?;
    json_py::to_python(py, &frequencies_json(&f))
}

/// The frequencies of `balls` balls of diameter `ball_diameter` [m] on
/// pitch diameter `pitch_diameter` [m] at `speed` [rad/s] (checked by the
/// caller).
#[pyfunction]
pub fn geometry_frequencies<'py>(
    py: Python<'py>,
    balls: usize,
    ball_diameter: f64,
    pitch_diameter: f64,
    speed: f64,
) -> PyResult<Bound<'py, PyAny>> {
    // Stiffness and clearance do not enter the frequencies.
    let start = |name: &str| {
        variables::by_name(name)
            .and_then(|v| v.start)
            .unwrap_or(0.0)
    };
    let geometry = BearingGeometry {
        pitch_diameter_m: pitch_diameter,
        ball_diameter_m: ball_diameter,
        ball_count: balls,
        contact_stiffness: start("bearing.contactStiffness"),
        clearance_m: start("bearing.clearance"),
    };
    json_py::to_python(
        py,
        &frequencies_json(&FaultFrequencies::new(&geometry, speed)),
    )
}
