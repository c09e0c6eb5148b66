//! The module constants: version, GUID and the names of the variable table.

use bearing_rotor::variables::{Causality, VARIABLES};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

/// The names of the variables of `causality`, in table order.
pub fn names(causality: Causality) -> Vec<&'static str> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == causality)
        .map(|v| v.name)
        .collect()
}

/// `__version__`, `GUID`, `OUTPUTS`, `PARAMETERS`, `INPUTS`.
pub fn add_constants(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("GUID", bearing_rotor::generated::GUID)?;
    m.add("OUTPUTS", PyTuple::new(py, names(Causality::Output))?)?;
    m.add("PARAMETERS", PyTuple::new(py, names(Causality::Parameter))?)?;
    m.add("INPUTS", PyTuple::new(py, names(Causality::Input))?)?;
    Ok(())
}
