//! The exponential integrator (solver.method = 1) on the weight-dominant
//! outer-race case, against Dormand–Prince at a tight tolerance, within
//! the accuracy it is documented for (docs/results/BENCHMARKS.md): 0.5 % relative
//! rms at 50 kHz output (raw and 8–20 kHz), 1 % at 1 kHz communication.

use bearing_rotor_test_support as common;

use bearing_rotor::model::State;
use bearing_rotor::variables as var;
use bearing_rotor::Simulation;
use bearing_rotor_scenario::Scenario;
use common::*;

/// Loads `scenarios/NAME.json`.
fn scenario(name: &str) -> Scenario {
    Scenario::load(&common::scenario_file(name)).unwrap()
}

const SIGNALS: [(&str, var::ValueReference); 4] = [
    ("resonator1.ay", var::RESONATOR1_AY),
    ("pedestal1.ay", var::PEDESTAL1_AY),
    ("pedestal1.ax", var::PEDESTAL1_AX),
    ("resonator2.ay", var::RESONATOR2_AY),
];
/// As in physics_accuracy.rs: the window holds the impact at t ≈ 0.199 s.
const WINDOW_START: f64 = 0.18;
/// The tolerances at which the exponential method is measured in
/// `benches/solver_comparison.rs` (its error estimate is of second order,
/// so it needs a looser setting than Dormand–Prince for the same error).
const TOLERANCE_50KHZ: f64 = 3e-4;
const TOLERANCE_1KHZ: f64 = 3e-3;

fn state_at_window_start() -> State {
    let mut sim = scenario("weight_outer").instantiate().unwrap();
    sim.set_real(var::SOLVER_TOLERANCE, 1e-8).unwrap();
    record(&mut sim, 2e-5, (WINDOW_START / 2e-5).round() as usize, &[]);
    *sim.state()
}

fn run(
    start: &State,
    method: i32,
    tolerance: f64,
    h: f64,
    count: usize,
) -> (Vec<Vec<f64>>, Simulation) {
    let mut sim = scenario("weight_outer").instantiate().unwrap();
    sim.set_integer(var::SOLVER_METHOD, method).unwrap();
    sim.set_real(var::SOLVER_TOLERANCE, tolerance).unwrap();
    sim.set_state(*start).unwrap();
    let vrs: Vec<_> = SIGNALS.iter().map(|s| s.1).collect();
    let columns = record(&mut sim, h, count, &vrs);
    let s = sim.solver_stats();
    eprintln!(
        "method {method}, tolerance {tolerance:e}: {} steps ({} rejected), {} evaluations",
        s.accepted_steps, s.rejected_steps, s.derivative_evaluations
    );
    (columns, sim)
}

#[test]
fn exponential_at_50_khz_output_within_half_a_percent() {
    let start = state_at_window_start();
    let (fast, sim) = run(&start, 1, TOLERANCE_50KHZ, 2e-5, 1500);
    assert_eq!(sim.get_integer(var::SOLVER_METHOD).unwrap(), 1);
    let (reference, _) = run(&start, 0, 1e-9, 2e-5, 1500);
    for ((name, _), (a, b)) in SIGNALS.iter().zip(fast.iter().zip(&reference)) {
        let raw = relative_rms_error(a, b);
        let band = relative_rms_error(
            &ideal_band_pass(a, 50_000.0, 8_000.0, 20_000.0),
            &ideal_band_pass(b, 50_000.0, 8_000.0, 20_000.0),
        );
        eprintln!(
            "{name}: raw {:.4} %, 8-20 kHz {:.4} %",
            raw * 100.0,
            band * 100.0
        );
        assert!(raw < 5e-3, "{name}: raw error {raw}");
        assert!(band < 5e-3, "{name}: band error {band}");
    }
}

#[test]
fn exponential_at_1_khz_communication_within_one_percent() {
    // 0.3 s of 1 ms steps: four outer-race impacts (every 93 ms).
    let start = state_at_window_start();
    let (fast, sim) = run(&start, 1, TOLERANCE_1KHZ, 1e-3, 300);
    let (reference, reference_sim) = run(&start, 0, 1e-9, 1e-3, 300);
    for ((name, _), (a, b)) in SIGNALS.iter().zip(fast.iter().zip(&reference)) {
        let raw = relative_rms_error(a, b);
        eprintln!("{name}: raw {:.4} %", raw * 100.0);
        assert!(raw < 1e-2, "{name}: raw error {raw}");
    }
    // Every defect edge ends a step, as with Dormand–Prince.
    let (s, r) = (sim.solver_stats(), reference_sim.solver_stats());
    assert!(s.defect_entries >= 3, "{s:?}");
    assert_eq!(
        (s.defect_entries, s.defect_exits),
        (r.defect_entries, r.defect_exits)
    );
    // Far fewer steps than the resonator's stability limit allows an explicit method.
    assert!(s.accepted_steps < r.accepted_steps / 10, "{s:?} vs {r:?}");
}
