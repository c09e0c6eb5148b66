//! The inputs of `diagnose` and `frequencies`: MATLAB `.mat` records, a
//! one-column CSV with `--sample-rate`, `--rpm` beside `--speed`,
//! `--contact-angle`, `--unit`, a baseline of another length, and every
//! refusal naming its option and value (a negative or implausible speed, a
//! record that does not match its scenario).

use bearing_rotor_test_support as support;

use std::f64::consts::TAU;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The committed synthetic `.mat` record (see its generating script beside
/// it): 1 s at 12 kHz of outer-race impacts, 9 balls of 7.94 mm on a
/// 39.04 mm pitch circle at 1797 rpm.
fn small_mat() -> PathBuf {
    support::workspace_root().join("crates/bearing-rotor-scenario/tests/data/small_v5.mat")
}

const RPM: f64 = 1797.0;

fn bearing() -> Vec<String> {
    [
        "--balls",
        "9",
        "--ball-diameter",
        "0.00794",
        "--pitch-diameter",
        "0.03904",
    ]
    .map(String::from)
    .to_vec()
}

fn run(args: &[String]) -> (i32, serde_json::Value, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_bearing-rotor"))
        .args(args)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    let json = serde_json::from_str(&stdout).unwrap_or(serde_json::Value::Null);
    (output.status.code().unwrap_or(-1), json, stdout, stderr)
}

/// `diagnose` of the small .mat record with `extra` options.
fn diagnose_mat(extra: &[&str]) -> (i32, serde_json::Value, String, String) {
    let mut args: Vec<String> = vec![
        "diagnose".into(),
        small_mat().display().to_string(),
        "--signal".into(),
        "X001_DE_time".into(),
        "--json".into(),
    ];
    args.extend(bearing());
    args.extend(extra.iter().map(|s| s.to_string()));
    run(&args)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "bearing-rotor-inputs-{}-{name}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The frequencies of the record's bearing at `rpm` with contact angle
/// `alpha_deg`, by the formulas.
fn expected(rpm: f64, alpha_deg: f64) -> (f64, f64, f64, f64) {
    let f_s = rpm / 60.0;
    let projected = 0.00794 / 0.03904 * alpha_deg.to_radians().cos();
    let ftf = 0.5 * f_s * (1.0 - projected);
    let bsf = 0.03904 / (2.0 * 0.00794) * f_s * (1.0 - projected * projected);
    (ftf, 9.0 * ftf, 9.0 * (f_s - ftf), bsf)
}

fn close(a: &serde_json::Value, b: f64) -> bool {
    (a.as_f64().unwrap() - b).abs() < 1e-9 * b.abs().max(1.0)
}

#[test]
fn a_mat_record_is_read_with_its_sample_rate_and_rpm_equals_speed() {
    let rate = ["--sample-rate", "12000"];
    let (code, by_rpm, _, stderr) = diagnose_mat(&[&rate[..], &["--rpm", "1797"]].concat());
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(by_rpm["analysed"]["sample_rate_hz"], 12000.0);
    assert!((by_rpm["analysed"]["duration_s"].as_f64().unwrap() - 1.0).abs() < 0.01);
    // A synthetic record without a shaft line: the given speed stands.
    let (ftf, bpfo, bpfi, bsf) = expected(RPM, 0.0);
    let f = &by_rpm["frequencies"];
    assert!(close(&f["shaft_hz"], RPM / 60.0), "{f}");
    assert!(
        close(&f["cage_hz"], ftf) && close(&f["bpfo_hz"], bpfo),
        "{f}"
    );
    assert!(
        close(&f["bpfi_hz"], bpfi) && close(&f["bsf_hz"], bsf),
        "{f}"
    );
    let speed = (RPM * TAU / 60.0).to_string();
    let (code, by_speed, _, stderr) = diagnose_mat(&[&rate[..], &["--speed", &speed]].concat());
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(by_rpm, by_speed);
    // Without the sample rate a .mat file has no time: refused, naming it.
    let (code, _, _, stderr) = diagnose_mat(&["--rpm", "1797"]);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("sample rate") && stderr.contains("X001RPM"),
        "{stderr}"
    );
    // A variable that is not there is named with the ones that are.
    let mut args: Vec<String> = vec![
        "diagnose".into(),
        small_mat().display().to_string(),
        "--signal".into(),
        "X105_DE_time".into(),
        "--sample-rate".into(),
        "12000".into(),
        "--rpm".into(),
        "1797".into(),
    ];
    args.extend(bearing());
    let (code, _, _, stderr) = run(&args);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("no variable 'X105_DE_time'") && stderr.contains("X001_DE_time"),
        "{stderr}"
    );
}

#[test]
fn the_contact_angle_enters_every_fault_frequency() {
    let (code, report, _, stderr) = diagnose_mat(&[
        "--sample-rate",
        "12000",
        "--rpm",
        "1797",
        "--contact-angle",
        "40",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let (ftf, bpfo, bpfi, bsf) = expected(RPM, 40.0);
    let f = &report["frequencies"];
    assert!(
        close(&f["cage_hz"], ftf) && close(&f["bpfo_hz"], bpfo),
        "{f}"
    );
    assert!(
        close(&f["bpfi_hz"], bpfi) && close(&f["bsf_hz"], bsf),
        "{f}"
    );
    for angle in ["95", "-5"] {
        let (code, _, _, stderr) = diagnose_mat(&[
            "--sample-rate",
            "12000",
            "--rpm",
            "1797",
            "--contact-angle",
            angle,
        ]);
        assert_eq!(code, 2, "{stderr}");
        assert!(
            stderr.contains(&format!("--contact-angle {angle}")),
            "{stderr}"
        );
    }
}

#[test]
fn a_negative_or_implausible_speed_is_refused_naming_it() {
    let (code, _, _, stderr) = diagnose_mat(&["--sample-rate", "12000", "--speed=-5"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--speed -5") && stderr.contains("negative"),
        "{stderr}"
    );
    let (code, _, _, stderr) = diagnose_mat(&["--sample-rate", "12000", "--speed", "-188"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("--speed -188"), "{stderr}");
    // The rpm given as rad/s: its fault frequencies do not fit the band.
    let (code, _, _, stderr) = diagnose_mat(&["--sample-rate", "12000", "--speed", "1796"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--speed 1796")
            && stderr.contains("shaft frequency of 285.8")
            && stderr.contains("--rpm"),
        "{stderr}"
    );
    let (code, _, _, stderr) = diagnose_mat(&["--sample-rate", "12000", "--rpm", "17970"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--rpm 17970") && stderr.contains("rad/s"),
        "{stderr}"
    );
    // A speed so low that the cage frequency is below one bin of 1 s.
    let (code, _, _, stderr) = diagnose_mat(&["--sample-rate", "12000", "--rpm", "60"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--rpm 60") && stderr.contains("resolution"),
        "{stderr}"
    );
    let (code, _, _, stderr) =
        diagnose_mat(&["--sample-rate", "12000", "--rpm", "1797", "--speed", "188"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--rpm") && stderr.contains("--speed"),
        "{stderr}"
    );
}

/// Writes a one-column CSV of the .mat record's signal.
fn one_column_csv(dir: &Path, name: &str, column: &str, samples: usize) -> PathBuf {
    let path = dir.join(name);
    let columns = bearing_rotor_scenario::results::signal_file::read_signal(
        &small_mat(),
        &bearing_rotor_scenario::results::signal_file::SignalRequest {
            signal: "X001_DE_time",
            time_column: None,
            sample_rate_hz: Some(12_000.0),
            companion: None,
            companion_optional: false,
        },
    )
    .unwrap();
    let mut text = format!("{column}\n");
    for x in &columns.signal[..samples] {
        text.push_str(&format!("{x}\n"));
    }
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_one_column_csv_needs_its_sample_rate() {
    let dir = scratch("one-column");
    let csv = one_column_csv(&dir, "accel.csv", "accel", 12_000);
    let mut args: Vec<String> = vec![
        "diagnose".into(),
        csv.display().to_string(),
        "--signal".into(),
        "accel".into(),
        "--rpm".into(),
        "1797".into(),
        "--json".into(),
    ];
    args.extend(bearing());
    let (code, _, _, stderr) = run(&args);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("no time column") && stderr.contains("sample rate"),
        "{stderr}"
    );
    args.extend(["--sample-rate".into(), "12000".into()]);
    let (code, from_csv, _, stderr) = run(&args);
    assert_eq!(code, 0, "{stderr}");
    let (_, from_mat, _, _) = diagnose_mat(&["--sample-rate", "12000", "--rpm", "1797"]);
    // The same samples as the .mat record (f32 values printed exactly).
    assert_eq!(from_csv["frequencies"], from_mat["frequencies"]);
    assert_eq!(from_csv["defect"], from_mat["defect"]);
    for bad in ["0", "-1", "nan"] {
        let mut refused = args.clone();
        let n = refused.len();
        refused[n - 1] = bad.into();
        let (code, _, _, stderr) = run(&refused);
        assert_eq!(code, 2, "{stderr}");
        assert!(stderr.contains("--sample-rate"), "{stderr}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_shorter_baseline_is_refused_and_a_longer_one_cut() {
    let dir = scratch("baseline");
    let short = one_column_csv(&dir, "short.csv", "X001_DE_time", 6_000);
    let (code, _, _, stderr) = diagnose_mat(&[
        "--sample-rate",
        "12000",
        "--rpm",
        "1797",
        "--baseline",
        short.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("--baseline") && stderr.contains("0.5 s") && stderr.contains("resolution"),
        "{stderr}"
    );
    let (code, report, _, stderr) = diagnose_mat(&[
        "--sample-rate",
        "12000",
        "--rpm",
        "1797",
        "--baseline",
        small_mat().to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        report["analysed"]["baseline"]
            .as_str()
            .unwrap()
            .contains("given"),
        "{report}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_unit_labels_the_figure() {
    let dir = scratch("unit");
    let svg = dir.join("g.svg");
    let (code, _, _, stderr) = diagnose_mat(&[
        "--sample-rate",
        "12000",
        "--rpm",
        "1797",
        "--unit",
        "g",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("envelope amplitude [g]") && !text.contains("m/s²"),
        "{text}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn frequencies_from_geometry_and_speed_alone() {
    let mut args: Vec<String> = vec!["frequencies".into(), "--json".into()];
    args.extend(bearing());
    args.extend([
        "--rpm".into(),
        "1797".into(),
        "--contact-angle".into(),
        "15".into(),
    ]);
    let (code, f, _, stderr) = run(&args);
    assert_eq!(code, 0, "{stderr}");
    let (ftf, bpfo, bpfi, bsf) = expected(RPM, 15.0);
    assert!(
        close(&f["shaft_hz"], RPM / 60.0) && close(&f["cage_hz"], ftf),
        "{f}"
    );
    assert!(
        close(&f["bpfo_hz"], bpfo) && close(&f["bpfi_hz"], bpfi),
        "{f}"
    );
    assert!(close(&f["bsf_hz"], bsf), "{f}");
    // The table names the contact angle.
    let table: Vec<String> = args.iter().filter(|a| *a != "--json").cloned().collect();
    let (code, _, stdout, _) = run(&table);
    assert_eq!(code, 0);
    assert!(
        stdout.contains("contact angle 15°") && stdout.contains("BPFO"),
        "{stdout}"
    );
    // A scenario's table names the scenario's contact angle.
    let dir = scratch("frequencies-angle");
    let scenario = dir.join("angular.json");
    std::fs::write(
        &scenario,
        r#"{"parameters": {"bearing.contactAngle": 0.5}, "stop_time": 0.1, "output_interval": 2e-5}"#,
    )
    .unwrap();
    let (code, _, stdout, stderr) = run(&["frequencies".into(), scenario.display().to_string()]);
    assert_eq!(code, 0, "{stderr}");
    let degrees = 0.5f64.to_degrees();
    assert!(
        stdout.contains(&format!("contact angle {degrees}°")),
        "{stdout}"
    );
    std::fs::remove_dir_all(&dir).ok();
    // Refusals name the option and value.
    for (options, words) in [
        (vec!["--rpm", "-100"], "--rpm -100"),
        (vec!["--speed", "0"], "--speed 0"),
        (
            vec!["--rpm", "1797", "--contact-angle", "100"],
            "--contact-angle 100",
        ),
    ] {
        let mut refused: Vec<String> = vec!["frequencies".into()];
        refused.extend(bearing());
        refused.extend(options.iter().map(|s| s.to_string()));
        let (code, _, _, stderr) = run(&refused);
        assert_eq!(code, 2, "{stderr}");
        assert!(stderr.contains(words), "{words}: {stderr}");
    }
    let mut no_speed: Vec<String> = vec!["frequencies".into()];
    no_speed.extend(bearing());
    let (code, _, _, stderr) = run(&no_speed);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--rpm") && stderr.contains("--speed"),
        "{stderr}"
    );
    let bad_balls: Vec<String> = [
        "frequencies",
        "--balls",
        "2",
        "--ball-diameter",
        "0.00794",
        "--pitch-diameter",
        "0.03904",
        "--rpm",
        "1797",
    ]
    .map(String::from)
    .to_vec();
    let (code, _, _, stderr) = run(&bad_balls);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("--balls 2"), "{stderr}");
    // A geometry given in part names what is missing.
    let partial: Vec<String> = ["frequencies", "--ball-diameter", "0.00794", "--rpm", "1797"]
        .map(String::from)
        .to_vec();
    let (code, _, _, stderr) = run(&partial);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--balls N") && stderr.contains("--pitch-diameter M"),
        "{stderr}"
    );
}

/// A short scenario: Table 1 with an outer defect, 0.1 s at 50 kHz.
fn short_scenario(dir: &Path, name: &str, depth: f64) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(
        &path,
        format!(
            r#"{{"parameters": {{"bearing1.outer.depth": {depth}}}, "stop_time": 0.1, "output_interval": 2e-5}}"#
        ),
    )
    .unwrap();
    path
}

/// Writes a CSV of `rows` rows under `header` and diagnoses it against
/// `scenario`: the command must fail (exit code 1); its stderr.
fn refused_against(
    scenario: &Path,
    dir: &Path,
    name: &str,
    header: &str,
    rows: usize,
    row: impl Fn(usize) -> String,
) -> String {
    let csv = dir.join(name);
    let mut text = format!("{header}\n");
    for k in 0..rows {
        text.push_str(&row(k));
        text.push('\n');
    }
    std::fs::write(&csv, text).unwrap();
    let (code, _, _, stderr) = run(&[
        "diagnose".into(),
        scenario.display().to_string(),
        csv.display().to_string(),
        "--signal".into(),
        "resonator1.ay".into(),
    ]);
    assert_eq!(code, 1, "{name}: {stderr}");
    stderr
}

#[test]
fn a_record_that_its_scenario_cannot_have_made_is_refused() {
    let dir = scratch("mismatch");
    let scenario = short_scenario(&dir, "a.json", 1e-3);
    let other = short_scenario(&dir, "b.json", 2e-3);
    let parquet = dir.join("a.parquet");
    let (code, _, _, stderr) = run(&[
        "simulate".into(),
        scenario.display().to_string(),
        "-o".into(),
        parquet.display().to_string(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    // The Parquet record carries its scenario: another one is refused.
    let (code, _, _, stderr) = run(&[
        "diagnose".into(),
        other.display().to_string(),
        parquet.display().to_string(),
        "--signal".into(),
        "resonator1.ay".into(),
    ]);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("another scenario") && stderr.contains("bearing1.outer.depth"),
        "{stderr}"
    );
    // A record at another sample rate than the scenario's, and one longer
    // than the scenario simulates.
    for (name, step, rows, words) in [
        ("slow.csv", 1e-4, 1001, ["sampled at 10000", "50000"]),
        (
            "long.csv",
            2e-5,
            10_001,
            ["spans 0.200000 s", "simulates 0.1 s"],
        ),
    ] {
        let stderr = refused_against(&scenario, &dir, name, "time,resonator1.ay", rows, |k| {
            format!("{},{}", k as f64 * step, (k as f64).sin())
        });
        assert!(words.iter().all(|w| stderr.contains(w)), "{name}: {stderr}");
    }
    // A record whose shaft turns at another speed.
    let header = "time,resonator1.ay,shaft.angle";
    let stderr = refused_against(&scenario, &dir, "fast.csv", header, 5001, |k| {
        let t = k as f64 * 2e-5;
        format!("{t},{},{}", (k as f64).sin(), 30.0 * t)
    });
    assert!(
        stderr.contains("30.0000 rad/s") && stderr.contains("shaft.speed 20"),
        "{stderr}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
