//! `bearing_rotor._native`: the thin PyO3 layer of the Python package
//! `bearing_rotor` over the model library, the scenario runner and the
//! diagnosis. The public API, its argument checks and its docstrings are
//! in `crates/bearing-rotor-python/bearing_rotor/__init__.py`; this module takes scenarios as
//! JSON text (or reads them from a file), runs them with the GIL released
//! and hands the samples to numpy without copying.
//!
//! One file per job: [`scenario_input`] (JSON or file to a checked
//! scenario), [`errors`] (Rust errors to Python exceptions), [`outputs`]
//! (which outputs to record), [`run`] (one run into preallocated columns,
//! no Python), [`pool`] (the OS-thread pool of `simulate_many`, panics
//! caught), [`simulate`] (the two simulate functions), [`parquet`] (result
//! files), [`frequencies`], [`diagnose`], [`json_py`] (report JSON to
//! Python objects), [`tables`] (the module constants) and [`panic_test`].

use pyo3::prelude::*;

mod diagnose;
mod errors;
mod frequencies;
mod input_errors;
mod interrupt;
mod json_py;
mod outputs;
mod panic_test;
mod parquet;
mod pool;
mod run;
mod scenario_input;
mod simulate;
mod tables;

/// The native part of bearing_rotor (use the functions of `bearing_rotor`).
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    tables::add_constants(m)?;
    m.add(
        "SimulationError",
        m.py().get_type::<errors::SimulationError>(),
    )?;
    m.add_function(wrap_pyfunction!(scenario_input::read_scenario_file, m)?)?;
    m.add_function(wrap_pyfunction!(scenario_input::check_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate_many, m)?)?;
    m.add_function(wrap_pyfunction!(parquet::write_parquet, m)?)?;
    m.add_function(wrap_pyfunction!(frequencies::scenario_frequencies, m)?)?;
    m.add_function(wrap_pyfunction!(frequencies::geometry_frequencies, m)?)?;
    m.add_function(wrap_pyfunction!(diagnose::diagnose, m)?)?;
    m.add_function(wrap_pyfunction!(panic_test::_panic_for_test, m)?)?;
    Ok(())
}
