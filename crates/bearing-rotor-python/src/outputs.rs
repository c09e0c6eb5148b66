//! Which outputs a run records: every output in table order, or the named
//! ones (a name that is not an output is a KeyError listing the outputs).

use bearing_rotor::variables::{self, Variable};
use bearing_rotor_diagnosis::simulated::check_signal_name;
use pyo3::exceptions::{PyKeyError, PyValueError};
use pyo3::PyResult;

/// The variables of `names` (every output when `None`).
pub fn select(names: Option<Vec<String>>) -> PyResult<Vec<&'static Variable>> {
    let Some(names) = names else {
        return Ok(variables::outputs().collect());
    };
    let mut chosen: Vec<&'static Variable> = Vec::with_capacity(names.len());
    for name in &names {
        check_signal_name(name).map_err(|e| PyKeyError::new_err(e.to_string()))?;
        let v = variables::by_name(name).expect("checked to be an output");
        if chosen.iter().any(|c| c.name == v.name) {
            return Err(PyValueError::new_err(format!(
                "outputs: '{name}' is listed twice"
            )));
        }
        chosen.push(v);
    }
    Ok(chosen)
}
