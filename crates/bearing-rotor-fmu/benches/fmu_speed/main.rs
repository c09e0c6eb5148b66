//! Speed at accuracy, through the FMI API: `cargo bench -p bearing-rotor-fmu --bench fmu_speed`.
//!
//! Loads the packed `target/fmu/BearingRotor.fmu` with the `fmi` crate's
//! importer (dlopen, as any master does), steps it through the cases whose
//! targets docs/results/BENCHMARKS.md states and reports, per case, the real-time factor on one core, the
//! integrator's steps and right-hand-side evaluations per simulated second,
//! and the relative rms error of the pedestal and resonator accelerations
//! (raw and 8–20 kHz band-passed) against a converged native run of the same
//! scenario. A fixed-step RK4 at h = 1e-6 s, what papers use, runs in the
//! same process as the baseline; Dormand–Prince's tolerance is swept on the
//! weight-dominant case. Then the same case through every front end (the
//! C API, the Python package, fmpy, the command line to CSV and Parquet;
//! `front_ends`). The tables go to stdout and to `docs/results/BENCHMARKS.md`.
//! `-- --quick` runs short versions of the cases and writes nothing;
//! `-- --only TEXT` runs the headline cases whose label contains TEXT (or,
//! for `front-ends`, the front ends) and writes nothing; `BENCH_DETAIL=1`
//! prints the error of every signal. Needs the packed FMU, the release
//! command line and the Python package in `.venv` (`bash scripts/test.sh`
//! builds all three).

mod accuracy;
mod cases;
mod front_ends;
mod master;
mod reference;
mod report;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let quick = args.iter().any(|a| a == "--quick");
    let only = args
        .iter()
        .position(|a| a == "--only")
        .and_then(|i| args.get(i + 1));
    let fmu = master::Fmu::load();
    let mut references = reference::References::default();
    let front_end_seconds = if quick { 1.0 } else { 10.0 };
    if only.is_some_and(|text| text == "front-ends") {
        let front = front_ends::measure(&fmu, "weight_outer", front_end_seconds, 2e-5);
        println!("{}", report::front_ends(&front));
        return;
    }
    if let Some(text) = only {
        for case in cases::headline(quick) {
            if case.label.contains(text.as_str()) {
                eprintln!("running {} ...", case.label);
                let row = cases::measure(&fmu, &case, &mut references);
                println!(
                    "{}",
                    report::markdown(&[row], &[], &[], &master::memory_per_instance(&fmu))
                );
            }
        }
        return;
    }
    let mut rows = Vec::new();
    for case in cases::headline(quick) {
        eprintln!("running {} ...", case.label);
        rows.push(cases::measure(&fmu, &case, &mut references));
    }
    let mut sweep = Vec::new();
    for case in cases::tolerance_sweep(quick) {
        eprintln!("running tolerance {} ...", case.label);
        sweep.push(cases::measure(&fmu, &case, &mut references));
    }
    let mut scaling = Vec::new();
    for case in cases::scaling(quick) {
        eprintln!("running {} ...", case.label);
        scaling.push(cases::measure_cost(&fmu, &case));
    }
    eprintln!("running the front ends ...");
    let front = front_ends::measure(&fmu, "weight_outer", front_end_seconds, 2e-5);
    let memory = master::memory_per_instance(&fmu);
    let mut text = report::markdown(&rows, &sweep, &scaling, &memory);
    text.push_str(&report::front_ends(&front));
    println!("{text}");
    if !quick {
        let path = bearing_rotor_test_support::workspace_root().join("docs/results/BENCHMARKS.md");
        std::fs::write(&path, &text).expect("write docs/results/BENCHMARKS.md");
        eprintln!("wrote {}", path.display());
    }
}
