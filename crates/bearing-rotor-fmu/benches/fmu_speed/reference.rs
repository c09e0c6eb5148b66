//! Native runs of the same scenarios: the converged reference, the work
//! counters of the default run, and the fixed-step RK4 baseline.

use std::time::Instant;

use bearing_rotor::model::Inputs;
use bearing_rotor::solver::SolverStats;
use bearing_rotor::variables as var;
use bearing_rotor::Simulation;
use bearing_rotor_scenario::Scenario;

use crate::master::SIGNALS;
use bearing_rotor_test_support::rk4_sampled;

/// Tolerance of the converged reference: 1e4 times tighter than the default.
pub const REFERENCE_TOLERANCE: f64 = 1e-9;

fn instantiate(scenario: &Scenario, extra: &[(&str, f64)]) -> Simulation {
    let mut sim = scenario.instantiate().expect("scenario");
    for (name, value) in extra {
        sim.set_by_name(name, *value).expect("setting");
    }
    sim
}

/// Steps the native simulation like the master steps the FMU; returns the
/// signals at every communication point and the solver's counters.
pub fn native(
    scenario: &Scenario,
    extra: &[(&str, f64)],
    step: f64,
) -> (Vec<Vec<f64>>, SolverStats) {
    let mut sim = instantiate(scenario, extra);
    let steps = (scenario.stop_time / step).round() as usize;
    let mut columns = vec![Vec::with_capacity(steps); SIGNALS.len()];
    let mut t = 0.0;
    for k in 1..=steps {
        let t_next = k as f64 * step;
        sim.do_step(t_next - t).expect("do_step");
        t = t_next;
        for (column, (_, vr)) in columns.iter_mut().zip(SIGNALS) {
            column.push(sim.get_real(vr).unwrap());
        }
    }
    (columns, sim.solver_stats())
}

/// The converged references computed so far. A reference depends on the
/// scenario, its settings other than the solver's, and the communication
/// step, so cases that differ only in their solver settings (the 50 kHz
/// cases of the weight-dominant scenario, the tolerance sweep) share one.
#[derive(Default)]
pub struct References {
    computed: Vec<(ReferenceKey, Vec<Vec<f64>>)>,
}

#[derive(PartialEq)]
struct ReferenceKey {
    scenario: Scenario,
    settings: Vec<(String, f64)>,
    step: f64,
}

impl References {
    /// The converged reference of the same scenario, computed once.
    pub fn converged(
        &mut self,
        scenario: &Scenario,
        extra: &[(&str, f64)],
        step: f64,
    ) -> &[Vec<f64>] {
        let key = ReferenceKey {
            scenario: scenario.clone(),
            settings: extra
                .iter()
                .filter(|(name, _)| !name.starts_with("solver."))
                .map(|&(name, value)| (name.to_string(), value))
                .collect(),
            step,
        };
        let index = match self.computed.iter().position(|(k, _)| *k == key) {
            Some(index) => index,
            None => {
                let reference = converged(&key.scenario, &key.settings, step);
                self.computed.push((key, reference));
                self.computed.len() - 1
            }
        };
        &self.computed[index].1
    }
}

/// The converged reference: always Dormand–Prince at the reference
/// tolerance, whatever the case uses.
fn converged(scenario: &Scenario, settings: &[(String, f64)], step: f64) -> Vec<Vec<f64>> {
    let mut settings: Vec<(&str, f64)> = settings
        .iter()
        .map(|(name, value)| (name.as_str(), *value))
        .collect();
    settings.push(("solver.method", 0.0));
    settings.push(("solver.tolerance", REFERENCE_TOLERANCE));
    native(scenario, &settings, step).0
}

/// Classical RK4 at a fixed internal step `h` (the tests' independent
/// RK4), sampled every `step`, timed; what the literature's simulations do.
pub fn rk4(scenario: &Scenario, h: f64, step: f64) -> (Vec<Vec<f64>>, f64) {
    let mut sim = instantiate(scenario, &[]);
    let speed = sim.get_real(var::SHAFT_SPEED).unwrap();
    let model = sim.model().unwrap().clone();
    let inputs = Inputs::held(speed, [0.0; 2]);
    let substeps = (step / h).round() as usize;
    let samples = (scenario.stop_time / step).round() as usize;
    let mut columns = vec![Vec::with_capacity(samples); SIGNALS.len()];
    let start = Instant::now();
    rk4_sampled(&model, inputs, *sim.state(), h, substeps, samples, |out| {
        let values = [
            out.resonator_acceleration[0],
            out.resonator_acceleration[1],
            out.pedestal_acceleration[0][0],
            out.pedestal_acceleration[0][1],
            out.pedestal_acceleration[1][0],
            out.pedestal_acceleration[1][1],
        ];
        for (column, value) in columns.iter_mut().zip(values) {
            column.push(value);
        }
    });
    (columns, start.elapsed().as_secs_f64())
}
