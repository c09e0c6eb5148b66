//! `simulate` and `simulate_many`: checked scenarios run with the GIL
//! released, their columns handed to numpy without a copy.

use bearing_rotor::variables::{ValueType, Variable};
use bearing_rotor::SimError;
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::panic::PanicException;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::errors::simulation_error;
use crate::interrupt::{Interrupt, Poller};
use crate::run::{run, Failure, Run};
use crate::{outputs, pool, scenario_input};

/// A run as the dict the package's `Result` is built from: `time`,
/// `columns` (numpy arrays owning the run's vectors), `outputs`,
/// `parameters`, `stats`, `overload`.
fn to_python<'py>(
    py: Python<'py>,
    run: Run,
    outputs: &[&'static Variable],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("time", PyArray1::from_vec(py, run.time))?;
    let columns = PyList::empty(py);
    for column in run.columns {
        columns.append(PyArray1::from_vec(py, column))?;
    }
    d.set_item("columns", columns)?;
    d.set_item(
        "outputs",
        outputs.iter().map(|v| v.name).collect::<Vec<_>>(),
    )?;
    let parameters = PyDict::new(py);
    for (v, value) in run.parameters {
        match v.value_type {
            ValueType::Integer => parameters.set_item(v.name, value as i64)?,
            _ => parameters.set_item(v.name, value)?,
        }
    }
    d.set_item("parameters", parameters)?;
    let s = run.stats;
    let stats = PyDict::new(py);
    stats.set_item("accepted_steps", s.accepted_steps)?;
    stats.set_item("rejected_steps", s.rejected_steps)?;
    stats.set_item("derivative_evaluations", s.derivative_evaluations)?;
    stats.set_item("defect_entries", s.defect_entries)?;
    stats.set_item("defect_exits", s.defect_exits)?;
    stats.set_item("contact_switches", s.contact_switches)?;
    stats.set_item("wall_time_s", run.wall_time_s)?;
    d.set_item("stats", stats)?;
    d.set_item("overload", run.overload)?;
    Ok(d)
}

/// Runs one scenario (JSON text; `origin` names its file in errors).
#[pyfunction]
#[pyo3(signature = (*, json, origin=None, outputs=None))]
pub fn simulate<'py>(
    py: Python<'py>,
    json: &str,
    origin: Option<&str>,
    outputs: Option<Vec<String>>,
) -> PyResult<Bound<'py, PyDict>> {
    let scenario = scenario_input::parse(json, origin)?;
    let chosen = outputs::select(outputs)?;
    let interrupt = Interrupt::default();
    let result = py.detach(|| {
        let mut poller = Poller::new(&interrupt);
        run(&scenario, &chosen, || poller.should_stop())
    });
    match result {
        Ok(r) => to_python(py, r, &chosen),
        Err(Failure::Simulation(e)) => Err(simulation_error(py, e, None, None)),
        Err(Failure::Interrupted) => Err(interrupted(&interrupt)),
    }
}

/// Runs every scenario of `scenarios` (pairs of JSON text and origin) on
/// `threads` OS threads; all are checked before any runs. The results in
/// input order, or the error of the first scenario (by index) that failed.
#[pyfunction]
#[pyo3(signature = (*, scenarios, outputs=None, threads=1))]
pub fn simulate_many<'py>(
    py: Python<'py>,
    scenarios: Vec<(String, Option<String>)>,
    outputs: Option<Vec<String>>,
    threads: usize,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    if threads == 0 {
        return Err(PyValueError::new_err("threads must be at least 1"));
    }
    let chosen = outputs::select(outputs)?;
    let parsed = scenarios
        .iter()
        .enumerate()
        .map(|(i, (json, origin))| {
            let prefix = match origin {
                Some(o) => format!("scenarios[{i}]: {o}"),
                None => format!("scenarios[{i}]"),
            };
            scenario_input::parse(json, Some(&prefix))
        })
        .collect::<PyResult<Vec<_>>>()?;
    let interrupt = Interrupt::default();
    let results = py.detach(|| {
        pool::run_indexed(
            parsed.len(),
            threads,
            |i| run(&parsed[i], &chosen, || interrupt.raised()),
            || {
                interrupt.check_signals();
            },
        )
    });
    if interrupt.raised() {
        return Err(interrupted(&interrupt));
    }
    let mut runs = Vec::with_capacity(results.len());
    let mut failure: Option<(usize, Result<SimError, String>)> = None;
    for (i, result) in results.into_iter().enumerate() {
        match result {
            Ok(Ok(r)) => runs.push(r),
            Ok(Err(Failure::Simulation(e))) => {
                failure.get_or_insert((i, Ok(e)));
            }
            Ok(Err(Failure::Interrupted)) => unreachable!("checked above"),
            Err(panic) => {
                failure.get_or_insert((i, Err(panic)));
            }
        }
    }
    match failure {
        Some((i, Ok(e))) => Err(simulation_error(
            py,
            e,
            Some(&format!("scenarios[{i}]")),
            Some(i),
        )),
        Some((i, Err(panic))) => Err(PanicException::new_err(format!(
            "scenarios[{i}]: the run panicked: {panic}"
        ))),
        None => runs
            .into_iter()
            .map(|r| to_python(py, r, &chosen))
            .collect(),
    }
}

/// The exception of a Ctrl-C that stopped the runs.
fn interrupted(interrupt: &Interrupt) -> PyErr {
    interrupt.take_error().unwrap_or_else(|| {
        pyo3::exceptions::PyKeyboardInterrupt::new_err("the simulation was interrupted")
    })
}
