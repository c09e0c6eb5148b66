//! What a ball defect costs, and that a case without one costs what it did:
//! `cargo bench -p bearing-rotor-scenario --bench ball_defect_cost`.
//!
//! Steps the library's `Simulation` (no FMU, no I/O) through shipped
//! scenarios at their output interval, as shipped and, where the variable
//! table has it, with a defect on ball 0 of bearing 1 (0.1 mm deep, 0.05 rad
//! of spin wide), and prints per case the best wall time of three runs, the
//! real-time factor and the integrator's work per simulated second. The
//! source needs nothing the model had before the ball defect, so the same
//! file measures the code before and after it (docs/results/BENCHMARKS.md).

use std::time::Instant;

use bearing_rotor_scenario::Scenario;

/// (scenario, simulated seconds).
const CASES: [(&str, f64); 4] = [
    ("weight_outer", 2.0),
    ("unbalance_inner", 2.0),
    ("healthy", 2.0),
    ("spindle_outer", 0.2),
];

const BALL_DEFECT: [(&str, f64); 2] =
    [("bearing1.ball.depth", 1e-4), ("bearing1.ball.width", 0.05)];

fn load(name: &str) -> Scenario {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(format!("{name}.json"));
    Scenario::load(&path).unwrap()
}

/// Best wall time [s] of three runs, accepted steps and evaluations per run;
/// None when the model has no such variables.
fn measure(scenario: &Scenario, duration: f64) -> Option<(f64, u64, u64)> {
    let mut best = f64::INFINITY;
    let mut work = (0, 0);
    for _ in 0..3 {
        let mut sim = scenario.instantiate().ok()?;
        let h = scenario.output_interval;
        let steps = (duration / h).round() as usize;
        let start = Instant::now();
        for k in 1..=steps {
            sim.do_step(k as f64 * h - sim.time()).unwrap();
            std::hint::black_box(sim.outputs());
        }
        best = best.min(start.elapsed().as_secs_f64());
        let stats = sim.solver_stats();
        work = (stats.accepted_steps, stats.derivative_evaluations);
    }
    Some((best, work.0, work.1))
}

fn main() {
    println!("| case | variant | simulated [s] | wall [s] | real-time factor | steps / s | evaluations / s |");
    println!("|---|---|---:|---:|---:|---:|---:|");
    for (name, duration) in CASES {
        let shipped = load(name);
        let mut with_ball = shipped.clone();
        for (variable, value) in BALL_DEFECT {
            with_ball.parameters.push((variable.to_string(), value));
        }
        for (variant, scenario) in [("as shipped", &shipped), ("+ ball defect", &with_ball)] {
            match measure(scenario, duration) {
                Some((wall, steps, evaluations)) => println!(
                    "| {name} | {variant} | {duration} | {wall:.3} | {:.1} | {:.0} | {:.0} |",
                    duration / wall,
                    steps as f64 / duration,
                    evaluations as f64 / duration
                ),
                None => println!("| {name} | {variant} | {duration} | – | – | – | – |"),
            }
        }
    }
}
