//! A function that panics, so that the test suite can check that a Rust
//! panic reaches Python as `PanicException` (the extension is built with
//! `panic = "unwind"`) and does not abort the interpreter.

use pyo3::panic::PanicException;
use pyo3::prelude::*;

use crate::pool;

/// Panics on purpose (exists for the test suite). With `in_worker`, the
/// panic happens in a thread of the `simulate_many` pool and comes back
/// through its join, as a failed batch would.
#[pyfunction]
#[pyo3(signature = (*, in_worker=false))]
pub fn _panic_for_test(py: Python<'_>, in_worker: bool) -> PyResult<()> {
    if !in_worker {
        panic!("bearing_rotor._native._panic_for_test: a deliberate panic");
    }
    let results = py.detach(|| {
        pool::run_indexed(
            2,
            2,
            |i| {
                if i == 1 {
                    panic!("bearing_rotor._native._panic_for_test: a deliberate panic in a worker");
                }
            },
            || {},
        )
    });
    match results.into_iter().find_map(Result::err) {
        Some(message) => Err(PanicException::new_err(message)),
        None => Ok(()),
    }
}
