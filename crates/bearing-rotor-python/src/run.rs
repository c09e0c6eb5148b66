//! One scenario run into columns allocated once (`sample_count()` samples
//! each), without Python: what `simulate` and every worker of
//! `simulate_many` do with the GIL released.

use std::time::Instant;

use bearing_rotor::solver::SolverStats;
use bearing_rotor::variables::{Causality, Variable, VARIABLES};
use std::ops::ControlFlow;

use bearing_rotor::SimError;
use bearing_rotor_scenario::{RunError, Scenario};

/// The samples and the facts of a finished run.
pub struct Run {
    /// Output times [s].
    pub time: Vec<f64>,
    /// One column per recorded output, in the order asked for.
    pub columns: Vec<Vec<f64>>,
    /// Every parameter and input with its value at t = 0.
    pub parameters: Vec<(&'static Variable, f64)>,
    pub stats: SolverStats,
    /// Wall time of `Scenario::run` [s].
    pub wall_time_s: f64,
    /// The first bearing past the model's range, if any (the CLI's warning).
    pub overload: Option<String>,
}

/// Why a run ended early.
pub enum Failure {
    Simulation(SimError),
    /// `stop` said so (a Ctrl-C).
    Interrupted,
}

/// Runs `scenario`, recording `outputs` at every output time; `stop` is
/// asked as the run goes (every few hundred samples) whether to give up.
pub fn run(
    scenario: &Scenario,
    outputs: &[&'static Variable],
    mut stop: impl FnMut() -> bool,
) -> Result<Run, Failure> {
    let samples = scenario.sample_count();
    let mut time = Vec::with_capacity(samples);
    let mut columns: Vec<Vec<f64>> = outputs
        .iter()
        .map(|_| Vec::with_capacity(samples))
        .collect();
    let mut parameters = Vec::new();
    let start = Instant::now();
    let sim = scenario
        .run_while(
            |t, sim| {
                if time.is_empty() {
                    parameters = VARIABLES
                        .iter()
                        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
                        .map(|v| (v, sim.value(v)))
                        .collect();
                }
                time.push(t);
                for (column, v) in columns.iter_mut().zip(outputs) {
                    column.push(sim.value(v));
                }
            },
            |_| {
                if stop() {
                    ControlFlow::Break(())
                } else {
                    ControlFlow::Continue(())
                }
            },
        )
        .map_err(|e| match e {
            RunError::Simulation(e) => Failure::Simulation(e),
            RunError::Stopped { .. } => Failure::Interrupted,
        })?;
    let wall_time_s = start.elapsed().as_secs_f64();
    Ok(Run {
        time,
        columns,
        parameters,
        stats: sim.solver_stats(),
        wall_time_s,
        overload: sim.first_overload().map(|o| o.to_string()),
    })
}
