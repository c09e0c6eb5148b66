//! The same simulation through every front end a user has: the FMU's C API
//! (the reference), the Python package (`bearing_rotor.simulate`, and
//! `simulate_many` on one and two threads), fmpy's `simulate_fmu`, and the
//! command line writing CSV and Parquet. The Python figures come from
//! `front_ends.py`, run with the project's venv.

use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

use bearing_rotor_scenario::Scenario;

use crate::master::Fmu;

/// One front end's figure.
pub struct FrontEnd {
    pub label: String,
    pub wall_s: f64,
    pub real_time_factor: f64,
    /// Its real-time factor over the C API's.
    pub relative: f64,
}

/// The two-thread batch against the one-thread batch.
pub struct ThreadScaling {
    pub cases: usize,
    pub case_s: f64,
    pub one_thread_s: f64,
    pub two_threads_s: f64,
}

pub struct FrontEnds {
    pub stop_time: f64,
    pub interval: f64,
    pub rows: Vec<FrontEnd>,
    pub threads: ThreadScaling,
}

fn root() -> PathBuf {
    bearing_rotor_test_support::workspace_root()
}

fn best_of(repeats: usize, mut run: impl FnMut()) -> f64 {
    (0..repeats)
        .map(|_| {
            let start = Instant::now();
            run();
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Runs every front end on the scenario `scenarios/NAME.json` cut to
/// `stop_time`, sampled every `interval` seconds, all outputs.
pub fn measure(fmu: &Fmu, name: &str, stop_time: f64, interval: f64) -> FrontEnds {
    let dir = std::env::temp_dir().join(format!("bearing-rotor-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    let source = root().join("scenarios").join(format!("{name}.json"));
    let mut json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&source).expect("the scenario"))
            .expect("scenario JSON");
    json["stop_time"] = stop_time.into();
    json["output_interval"] = interval.into();
    let scenario_path = dir.join(format!("{name}.json"));
    std::fs::write(&scenario_path, json.to_string()).expect("write the scenario");
    let scenario = Scenario::load(&scenario_path).expect("a valid scenario");
    let repeats = 5;

    let c_api = best_of(repeats, || {
        fmu.run_all_outputs(&scenario, interval);
    });
    let cli = root().join("target/release/bearing-rotor");
    assert!(
        cli.is_file(),
        "{} is missing: run `cargo build --release` first",
        cli.display()
    );
    let cli_run = |extension: &str| {
        let out = dir.join(format!("result.{extension}"));
        best_of(repeats, || {
            let status = Command::new(&cli)
                .arg("simulate")
                .arg(&scenario_path)
                .arg("-o")
                .arg(&out)
                .status()
                .expect("run the CLI");
            assert!(status.success(), "bearing-rotor simulate failed");
        })
    };
    let csv = cli_run("csv");
    let parquet = cli_run("parquet");

    let python = root().join(".venv/bin/python");
    let output = Command::new(&python)
        .arg(root().join("crates/bearing-rotor-fmu/benches/fmu_speed/front_ends.py"))
        .arg(&scenario_path)
        .arg(root().join("target/fmu/BearingRotor.fmu"))
        .arg(stop_time.to_string())
        .arg(interval.to_string())
        .arg(repeats.to_string())
        .output()
        .unwrap_or_else(|e| panic!("run {}: {e}", python.display()));
    assert!(
        output.status.success(),
        "the Python benchmark failed (is the package installed? `bash scripts/test.sh` builds and installs it):\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let figures: serde_json::Value =
        serde_json::from_slice(&output.stdout).expect("the Python benchmark's JSON");
    let figure = |key: &str| {
        figures[key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key} missing in {figures}"))
    };
    let _ = std::fs::remove_dir_all(&dir);
    let row = |label: &str, wall_s: f64| FrontEnd {
        label: label.to_string(),
        wall_s,
        real_time_factor: stop_time / wall_s,
        relative: c_api / wall_s,
    };
    FrontEnds {
        stop_time,
        interval,
        rows: vec![
            row(
                "FMU through its C API (do_step and get_real of every output)",
                c_api,
            ),
            row(
                "`bearing_rotor.simulate` (Python, numpy arrays)",
                figure("python_simulate_s"),
            ),
            row("`bearing-rotor simulate -o result.csv`", csv),
            row("`bearing-rotor simulate -o result.parquet`", parquet),
            row(
                "fmpy `simulate_fmu` (the FMU, every output)",
                figure("fmpy_simulate_fmu_s"),
            ),
        ],
        threads: ThreadScaling {
            cases: figure("batch_cases") as usize,
            case_s: figure("batch_case_s"),
            one_thread_s: figure("simulate_many_1_threads_s"),
            two_threads_s: figure("simulate_many_2_threads_s"),
        },
    }
}
