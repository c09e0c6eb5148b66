//! Dormand–Prince against the exponential integrator (ETDRK4) on the cases
//! of docs/results/BENCHMARKS.md: accuracy against a converged Dormand–Prince run (tolerance
//! 1e-9), real-time factor, steps and evaluations per simulated second, and
//! defect entries/exits against the kinematic count.
//!
//! `cargo bench --bench solver_comparison -- [weight50k|weight1k|spindle|SCENARIO@INTERVAL] [seconds]`
//! Extra arguments `method=TOL` (e.g. `1=3e-4`) replace the default runs.

use std::time::Instant;

use bearing_rotor::variables as var;
use bearing_rotor::Simulation;
use bearing_rotor_scenario::Scenario;
use bearing_rotor_test_support::scenario_file;

const SIGNALS: [(&str, var::ValueReference); 5] = [
    ("resonator1.ay", var::RESONATOR1_AY),
    ("resonator2.ay", var::RESONATOR2_AY),
    ("pedestal1.ay", var::PEDESTAL1_AY),
    ("pedestal1.ax", var::PEDESTAL1_AX),
    ("pedestal2.ay", var::PEDESTAL2_AY),
];

struct Run {
    columns: Vec<Vec<f64>>,
    wall: f64,
    stats: bearing_rotor::solver::SolverStats,
}

fn simulation(name: &str, method: i32, tolerance: f64) -> Simulation {
    let scenario = Scenario::load(&scenario_file(name)).unwrap();
    let mut sim = scenario.instantiate().unwrap();
    sim.set_integer(var::SOLVER_METHOD, method).unwrap();
    sim.set_real(var::SOLVER_TOLERANCE, tolerance).unwrap();
    sim.initialize(0.0).unwrap();
    sim
}

fn run(name: &str, method: i32, tolerance: f64, interval: f64, samples: usize) -> Run {
    let mut sim = simulation(name, method, tolerance);
    let mut columns = vec![Vec::with_capacity(samples); SIGNALS.len()];
    let start = Instant::now();
    for k in 1..=samples {
        let target = k as f64 * interval;
        sim.do_step(target - sim.time()).unwrap();
        for (column, (_, vr)) in columns.iter_mut().zip(SIGNALS) {
            column.push(sim.get_real(vr).unwrap());
        }
    }
    Run {
        columns,
        wall: start.elapsed().as_secs_f64(),
        stats: sim.solver_stats(),
    }
}

fn relative_rms_error(a: &[f64], b: &[f64]) -> f64 {
    let diff: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    let norm: f64 = b.iter().map(|y| y * y).sum();
    (diff / norm).sqrt()
}

/// A second-order section (RBJ audio-EQ cookbook, bilinear transform).
fn biquad(signal: &[f64], rate: f64, corner: f64, high_pass: bool) -> Vec<f64> {
    let w = std::f64::consts::TAU * corner / rate;
    let (s, c) = w.sin_cos();
    let alpha = s / (2.0 * std::f64::consts::FRAC_1_SQRT_2.recip());
    let (b0, b1) = if high_pass {
        ((1.0 + c) / 2.0, -(1.0 + c))
    } else {
        ((1.0 - c) / 2.0, 1.0 - c)
    };
    let (a0, a1, a2) = (1.0 + alpha, -2.0 * c, 1.0 - alpha);
    let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
    signal
        .iter()
        .map(|&x| {
            let y = (b0 * x + b1 * x1 + b0 * x2 - a1 * y1 - a2 * y2) / a0;
            (x2, x1, y2, y1) = (x1, x, y1, y);
            y
        })
        .collect()
}

/// 8–20 kHz: two Butterworth high-pass and two low-pass sections.
fn band_pass(signal: &[f64], rate: f64) -> Vec<f64> {
    let mut x = signal.to_vec();
    for _ in 0..2 {
        x = biquad(&x, rate, 8_000.0, true);
        x = biquad(&x, rate, 20_000.0, false);
    }
    x
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let case = args.first().map(String::as_str).unwrap_or("weight50k");
    let (name, interval, default_seconds) = match case {
        "weight50k" => ("weight_outer", 2e-5, 2.0),
        "weight1k" => ("weight_outer", 1e-3, 2.0),
        "spindle" => ("spindle_outer", 1e-5, 0.5),
        // SCENARIO@INTERVAL: any scenario of scenarios/ at any output interval.
        other => match other.split_once('@') {
            Some((scenario, interval)) => (
                scenario,
                interval.parse().expect("an output interval in seconds"),
                2.0,
            ),
            None => {
                panic!("unknown case {other} (weight50k, weight1k, spindle or SCENARIO@INTERVAL)")
            }
        },
    };
    let seconds: f64 = args
        .get(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(default_seconds);
    let mut runs: Vec<(i32, f64)> = args
        .iter()
        .skip(2)
        .filter_map(|a| {
            let (m, t) = a.split_once('=')?;
            Some((m.parse().ok()?, t.parse().ok()?))
        })
        .collect();
    if runs.is_empty() {
        runs = vec![(0, 1e-5), (1, 1e-5)];
    }
    let samples = (seconds / interval).round() as usize;
    let rate = 1.0 / interval;
    // PROFILE=1 skips the reference (for a profiler).
    let profile = std::env::var_os("PROFILE").is_some();
    let reference = if profile {
        run(name, runs[0].0, runs[0].1, interval, samples)
    } else {
        run(name, 0, 1e-9, interval, samples)
    };
    if profile {
        return;
    }
    println!(
        "{case}: {seconds} s, {samples} samples; reference DP5 1e-9: {:.0} steps/s, entries {} exits {}",
        reference.stats.accepted_steps as f64 / seconds,
        reference.stats.defect_entries,
        reference.stats.defect_exits
    );
    for (method, tolerance) in runs {
        // Best of three for the time.
        let mut best = run(name, method, tolerance, interval, samples);
        for _ in 0..2 {
            let again = run(name, method, tolerance, interval, samples);
            if again.wall < best.wall {
                best = again;
            }
        }
        let s = best.stats;
        println!(
            "method {method} tol {tolerance:e}: RTF {:.1}, {:.0} steps/s ({} rejected), {:.0} evals/s, entries {} exits {}",
            seconds / best.wall,
            s.accepted_steps as f64 / seconds,
            s.rejected_steps,
            s.derivative_evaluations as f64 / seconds,
            s.defect_entries,
            s.defect_exits
        );
        for ((label, _), (a, b)) in SIGNALS
            .iter()
            .zip(best.columns.iter().zip(&reference.columns))
        {
            let raw = relative_rms_error(a, b);
            if rate >= 40_000.0 {
                let band = relative_rms_error(&band_pass(a, rate), &band_pass(b, rate));
                println!(
                    "    {label}: raw {:.4} %, 8-20 kHz {:.4} %",
                    raw * 100.0,
                    band * 100.0
                );
            } else {
                println!("    {label}: raw {:.4} %", raw * 100.0);
            }
        }
    }
}
