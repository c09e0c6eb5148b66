//! Cost of one right-hand-side evaluation and of one solver step, for the
//! scenarios of `docs/design/MODEL.md` (run with `cargo bench --bench right_hand_side`).

use std::hint::black_box;
use std::time::Instant;

use bearing_rotor::model::{Inputs, State};
use bearing_rotor::variables as var;
use bearing_rotor_scenario::Scenario;
use bearing_rotor_test_support::scenario_file;

fn main() {
    for name in ["weight_outer", "unbalance_inner", "spindle_outer"] {
        let scenario = Scenario::load(&scenario_file(name)).unwrap();
        let mut sim = scenario.instantiate().unwrap();
        for _ in 0..5000 {
            sim.do_step(1e-5).unwrap();
        }
        let state = *sim.state();
        let speed = sim.get_real(var::SHAFT_SPEED).unwrap();
        let model = sim.model().unwrap().clone();
        let inputs = Inputs::held(speed, [0.0; 2]);
        let mut dy = State::zeros();
        let evaluations = 2_000_000;
        let start = Instant::now();
        for k in 0..evaluations {
            let mut y = state;
            y[17] += k as f64 * 1e-7;
            model.derivatives(black_box(0.0), black_box(&y), &inputs, &mut dy);
            black_box(&dy);
        }
        let per_evaluation = start.elapsed().as_secs_f64() / evaluations as f64;
        let steps_before = sim.solver_stats();
        let start = Instant::now();
        let samples = 20_000;
        for _ in 0..samples {
            sim.do_step(scenario.output_interval).unwrap();
        }
        let wall = start.elapsed().as_secs_f64();
        let stats = sim.solver_stats();
        let steps = stats.accepted_steps - steps_before.accepted_steps;
        let evals = stats.derivative_evaluations - steps_before.derivative_evaluations;
        let simulated = samples as f64 * scenario.output_interval;
        println!(
            "{name:16} rhs {:6.1} ns | {:6.0} steps/s {:7.0} evals/s simulated | {:5.1} ns per eval in the solver | real-time factor {:5.1}",
            per_evaluation * 1e9,
            steps as f64 / simulated,
            evals as f64 / simulated,
            wall * 1e9 / evals as f64,
            simulated / wall
        );
    }
}
