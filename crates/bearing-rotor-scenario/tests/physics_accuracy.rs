//! On the weight-dominant outer-race case, the adaptive solver
//! at its default tolerance agrees with (a) the same code at a 100× tighter
//! tolerance and (b) classical fixed-step RK4 at h = 1e-8 s, to 0.5 %
//! relative rms, raw and after an 8–20 kHz band-pass.

use bearing_rotor_test_support as common;

use bearing_rotor::model::{Inputs, State};
use bearing_rotor::variables as var;
use bearing_rotor_scenario::Scenario;
use common::*;

/// Loads `scenarios/NAME.json`.
fn scenario(name: &str) -> Scenario {
    Scenario::load(&common::scenario_file(name)).unwrap()
}

const SIGNALS: [var::ValueReference; 4] = [
    var::RESONATOR1_AY,
    var::PEDESTAL1_AY,
    var::PEDESTAL1_AX,
    var::RESONATOR2_AY,
];
const SAMPLE_RATE: f64 = 50_000.0;
/// The window holds the outer-race impact at t ≈ 0.199 s (first passage at
/// θ_c = 0.1 rad, then every 2π/8 of cage angle at 8.40 rad/s).
const WINDOW_START: f64 = 0.18;
const WINDOW_SAMPLES: usize = 1500;

fn tolerance_of(sim: &bearing_rotor::Simulation) -> f64 {
    sim.get_real(var::SOLVER_TOLERANCE).unwrap()
}

/// Runs the weight-dominant case to the window start at a tight tolerance.
fn state_at_window_start() -> State {
    let mut sim = scenario("weight_outer").instantiate().unwrap();
    let default_tolerance = tolerance_of(&sim);
    sim.set_real(var::SOLVER_TOLERANCE, default_tolerance / 100.0)
        .unwrap();
    let steps = (WINDOW_START * SAMPLE_RATE).round() as usize;
    record(&mut sim, 1.0 / SAMPLE_RATE, steps, &[]);
    *sim.state()
}

fn adaptive_run(start: &State, tolerance_factor: f64) -> Vec<Vec<f64>> {
    let mut sim = scenario("weight_outer").instantiate().unwrap();
    let tolerance = tolerance_of(&sim) * tolerance_factor;
    sim.set_real(var::SOLVER_TOLERANCE, tolerance).unwrap();
    sim.set_state(*start).unwrap();
    let columns = record(&mut sim, 1.0 / SAMPLE_RATE, WINDOW_SAMPLES, &SIGNALS);
    let stats = sim.solver_stats();
    eprintln!(
        "tolerance {tolerance:e}: {} steps ({} rejected), {} evaluations over {WINDOW_SAMPLES} samples",
        stats.accepted_steps, stats.rejected_steps, stats.derivative_evaluations
    );
    columns
}

/// Classical RK4 at a fixed step (`bearing_rotor_test_support::rk4`), independent of the solver.
fn rk4_run(start: &State, h: f64) -> Vec<Vec<f64>> {
    let sim = scenario("weight_outer").instantiate().unwrap();
    let speed = sim.get_real(var::SHAFT_SPEED).unwrap();
    let mut probe = sim.clone();
    let model = probe.model().unwrap().clone();
    let substeps = (1.0 / SAMPLE_RATE / h).round() as usize;
    let mut columns = vec![Vec::new(); SIGNALS.len()];
    let inputs = Inputs::held(speed, [0.0, 0.0]);
    rk4_sampled(&model, inputs, *start, h, substeps, WINDOW_SAMPLES, |out| {
        let values = [
            out.resonator_acceleration[0],
            out.pedestal_acceleration[0][1],
            out.pedestal_acceleration[0][0],
            out.resonator_acceleration[1],
        ];
        for (column, value) in columns.iter_mut().zip(values) {
            column.push(value);
        }
    });
    columns
}

fn compare(label: &str, run: &[Vec<f64>], reference: &[Vec<f64>]) {
    let names = [
        "resonator1.ay",
        "pedestal1.ay",
        "pedestal1.ax",
        "resonator2.ay",
    ];
    for ((name, a), b) in names.iter().zip(run).zip(reference) {
        let raw = relative_rms_error(a, b);
        let band_a = ideal_band_pass(a, SAMPLE_RATE, 8_000.0, 20_000.0);
        let band_b = ideal_band_pass(b, SAMPLE_RATE, 8_000.0, 20_000.0);
        let band = relative_rms_error(&band_a, &band_b);
        eprintln!(
            "{label}: {name}: raw {:.4} %, 8-20 kHz {:.4} %",
            raw * 100.0,
            band * 100.0
        );
        assert!(raw < 5e-3, "{label}: {name} raw error {raw}");
        assert!(band < 5e-3, "{label}: {name} band error {band}");
    }
}

#[test]
fn default_tolerance_matches_tighter_tolerance_and_fine_rk4() {
    let start = state_at_window_start();
    let default = adaptive_run(&start, 1.0);
    let tight = adaptive_run(&start, 0.01);
    compare("vs 100x tighter tolerance", &default, &tight);
    let rk4 = rk4_run(&start, 1e-8);
    compare("vs RK4 at 1e-8 s", &default, &rk4);
    compare("tight vs RK4 at 1e-8 s", &tight, &rk4);
}
