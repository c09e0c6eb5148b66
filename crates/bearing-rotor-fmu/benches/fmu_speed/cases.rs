//! The benchmark cases and how each is measured.

use bearing_rotor_scenario::Scenario;

use crate::accuracy::signal_errors;
use crate::master::Fmu;
use crate::reference::{self, References};

/// Indices into `master::SIGNALS`.
pub const RESONATORS: [usize; 2] = [0, 1];
const PEDESTALS: [usize; 4] = [2, 3, 4, 5];
/// The first 0.05 s (the rotor settling from concentric) are left out of the error.
const SETTLING_S: f64 = 0.05;

pub struct Case {
    pub label: String,
    pub scenario: Scenario,
    pub extra: Vec<(&'static str, f64)>,
    /// Communication step [s].
    pub step: f64,
    /// Fixed-step RK4 with this internal step instead of the FMU.
    pub rk4_step: Option<f64>,
}

fn scenario(name: &str, stop_time: f64) -> Scenario {
    let mut s = Scenario::load(&bearing_rotor_test_support::scenario_file(name)).expect("scenario");
    s.stop_time = stop_time;
    s
}

/// The headline cases: the targets of docs/results/BENCHMARKS.md.
pub fn headline(quick: bool) -> Vec<Case> {
    let t = if quick { 0.5 } else { 10.0 };
    vec![
        Case {
            label: format!("weight-dominant outer race, {t} s, 50 kHz output, default settings (auto: Dormand–Prince)"),
            scenario: scenario("weight_outer", t),
            extra: vec![],
            step: 2e-5,
            rk4_step: None,
        },
        Case {
            label: "vertical spindle outer race, 1000 rad/s, 0.5 s, 100 kHz output, default settings".into(),
            scenario: scenario("spindle_outer", 0.5),
            extra: vec![],
            step: 1e-5,
            rk4_step: None,
        },
        Case {
            label: format!("weight-dominant outer race, {t} s, 1 kHz communication, default settings (solver.method auto: ETDRK4)"),
            scenario: scenario("weight_outer", t),
            extra: vec![],
            step: 1e-3,
            rk4_step: None,
        },
        Case {
            label: format!("Dormand–Prince (solver.method 0): weight-dominant, {t} s, 1 kHz communication"),
            scenario: scenario("weight_outer", t),
            extra: vec![("solver.method", 0.0)],
            step: 1e-3,
            rk4_step: None,
        },
        Case {
            label: format!("ETDRK4 (solver.method 1, tolerance 3e-4): weight-dominant, {t} s, 50 kHz output"),
            scenario: scenario("weight_outer", t),
            extra: vec![("solver.method", 1.0), ("solver.tolerance", 3e-4)],
            step: 2e-5,
            rk4_step: None,
        },
        Case {
            label: format!("ETDRK4 (solver.method 1, tolerance 3e-3): weight-dominant, {t} s, 1 kHz communication"),
            scenario: scenario("weight_outer", t),
            extra: vec![("solver.method", 1.0), ("solver.tolerance", 3e-3)],
            step: 1e-3,
            rk4_step: None,
        },
        Case {
            label: format!(
                "baseline: fixed-step RK4 at h = 1e-6 s, weight-dominant, {t} s, 50 kHz"
            ),
            scenario: scenario("weight_outer", t),
            extra: vec![],
            step: 2e-5,
            rk4_step: Some(1e-6),
        },
    ]
}

/// Dormand–Prince on the weight-dominant 50 kHz case at tolerances from the
/// default to the loosest the FMU accepts: what accuracy costs, and, at the
/// loose end, the 14.8 kHz resonator's stability limit, which holds the step
/// count however loose the tolerance (docs/results/PERFORMANCE.md).
pub fn tolerance_sweep(quick: bool) -> Vec<Case> {
    let t = if quick { 0.5 } else { 10.0 };
    [1e-5, 3e-5, 1e-4, 1e-3, 1e-2]
        .into_iter()
        .map(|tolerance| Case {
            label: format!("{tolerance:e}"),
            scenario: scenario("weight_outer", t),
            extra: vec![("solver.method", 0.0), ("solver.tolerance", tolerance)],
            step: 2e-5,
            rk4_step: None,
        })
        .collect()
}

/// How the cost grows with simulated time, speed and ball count.
pub fn scaling(quick: bool) -> Vec<Case> {
    let mut cases = Vec::new();
    let times: &[f64] = if quick { &[0.2, 0.4] } else { &[1.0, 2.0, 5.0] };
    for &t in times {
        cases.push(Case {
            label: format!("time: weight-dominant, {t} s"),
            scenario: scenario("weight_outer", t),
            extra: vec![],
            step: 2e-5,
            rk4_step: None,
        });
    }
    for speed in [20.0, 200.0, 2000.0] {
        cases.push(Case {
            label: format!("speed: weight-dominant, {speed} rad/s, 0.5 s"),
            scenario: scenario("weight_outer", 0.5),
            extra: vec![("shaft.speed", speed)],
            step: 2e-5,
            rk4_step: None,
        });
    }
    // 32 balls of the Table 1 diameter do not fit on its pitch circle:
    // the ball-count series uses 4 mm balls throughout.
    for balls in [8.0, 16.0, 32.0] {
        cases.push(Case {
            label: format!("balls: {balls} balls of 4 mm, weight-dominant, 0.5 s"),
            scenario: scenario("weight_outer", 0.5),
            extra: vec![
                ("bearing.ballDiameter", 0.004),
                ("bearing.ballCount", balls),
            ],
            step: 2e-5,
            rk4_step: None,
        });
    }
    cases
}

/// One row of the headline table.
pub struct Row {
    pub label: String,
    pub real_time_factor: f64,
    pub steps_per_s: Option<f64>,
    pub evaluations_per_s: Option<f64>,
    pub resonator_error: (f64, Option<f64>),
    pub pedestal_error: (f64, Option<f64>),
    pub passages: Option<(u64, u64)>,
    /// Per signal of `master::SIGNALS`: the reference's band rms [m/s²]
    /// and the band error (None without the band).
    pub band_by_signal: Option<Vec<(f64, f64)>>,
}

/// A case's row, against the converged reference of its scenario.
pub fn measure(fmu: &Fmu, case: &Case, references: &mut References) -> Row {
    let reference = references.converged(&case.scenario, &case.extra, case.step);
    let sample_rate = 1.0 / case.step;
    let skip = (SETTLING_S * sample_rate).round() as usize;
    let simulated = case.scenario.stop_time;
    let (record, wall, stats) = match case.rk4_step {
        Some(h) => {
            let (record, wall) = reference::rk4(&case.scenario, h, case.step);
            (record, wall, None)
        }
        None => {
            // The fastest of five runs, the least disturbed by the rest of
            // the machine (their records are identical).
            let record = (0..5)
                .map(|_| fmu.run(&case.scenario, &case.extra, case.step))
                .min_by(|a, b| a.wall_s.total_cmp(&b.wall_s))
                .expect("five runs");
            let (native, stats) = reference::native(&case.scenario, &case.extra, case.step);
            assert!(
                native == record.columns,
                "the FMU and the native library disagree"
            );
            (record.columns, record.wall_s, Some(stats))
        }
    };
    let passages = stats.map(|s| (s.defect_entries, s.defect_exits));
    let errors = signal_errors(&record, reference, sample_rate, skip);
    if std::env::var_os("BENCH_DETAIL").is_some() {
        for (index, (name, _)) in crate::master::SIGNALS.iter().enumerate() {
            let (raw, band) = errors.worst(&[index]);
            eprintln!(
                "  {name}: raw {:.4} %, band {:?} %",
                raw * 100.0,
                band.map(|b| b * 100.0)
            );
        }
    }
    Row {
        label: case.label.clone(),
        real_time_factor: simulated / wall,
        steps_per_s: stats.map(|s| s.accepted_steps as f64 / simulated),
        evaluations_per_s: stats.map(|s| s.derivative_evaluations as f64 / simulated),
        resonator_error: errors.worst(&RESONATORS),
        pedestal_error: errors.worst(&PEDESTALS),
        passages,
        band_by_signal: errors.band,
    }
}

/// One row of the scaling table: cost only.
pub struct CostRow {
    pub label: String,
    pub wall_s: f64,
    pub real_time_factor: f64,
    pub steps_per_s: f64,
    pub evaluations_per_s: f64,
}

pub fn measure_cost(fmu: &Fmu, case: &Case) -> CostRow {
    // The fastest of three runs: the least disturbed by the rest of the machine.
    let wall_s = (0..3)
        .map(|_| fmu.run(&case.scenario, &case.extra, case.step).wall_s)
        .fold(f64::INFINITY, f64::min);
    let (_, stats) = reference::native(&case.scenario, &case.extra, case.step);
    let simulated = case.scenario.stop_time;
    CostRow {
        label: case.label.clone(),
        wall_s,
        real_time_factor: simulated / wall_s,
        steps_per_s: stats.accepted_steps as f64 / simulated,
        evaluations_per_s: stats.derivative_evaluations as f64 / simulated,
    }
}
