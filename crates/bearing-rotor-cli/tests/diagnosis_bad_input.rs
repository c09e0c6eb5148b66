//! `bearing-rotor diagnose` refuses bad input with a message saying what to
//! fix and a nonzero exit code.

use bearing_rotor_test_support as support;

use std::path::PathBuf;
use std::process::Command;

fn scratch(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bearing-rotor-bad-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// A CLI-style CSV of `seconds` at 50 kHz: a 14.8 kHz tone in resonator1.ay.
fn csv(seconds: f64, edit: impl Fn(usize, &mut f64, &mut f64)) -> String {
    let mut text = String::from("time,resonator1.ay\n");
    let n = (seconds * 50_000.0) as usize + 1;
    for k in 0..n {
        let mut t = k as f64 / 50_000.0;
        let mut x = (2.0 * std::f64::consts::PI * 14_800.0 * t).sin();
        edit(k, &mut t, &mut x);
        text.push_str(&format!("{t},{x:e}\n"));
    }
    text
}

fn diagnose(csv_path: &PathBuf, signal: &str) -> (i32, String) {
    diagnose_with(
        &support::workspace_root().join("scenarios/weight_outer.json"),
        csv_path,
        signal,
    )
}

fn diagnose_with(scenario: &PathBuf, csv_path: &PathBuf, signal: &str) -> (i32, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_bearing-rotor"))
        .args(["diagnose"])
        .arg(scenario)
        .arg(csv_path)
        .args(["--signal", signal])
        .output()
        .unwrap();
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[test]
fn missing_column_lists_the_columns() {
    let path = scratch("missing.csv", &csv(2.0, |_, _, _| {}));
    let (code, message) = diagnose(&path, "resonator2.ay");
    assert_ne!(code, 0);
    assert!(
        message.contains("no column 'resonator2.ay'") && message.contains("resonator1.ay"),
        "{message}"
    );
}

#[test]
fn nan_is_refused_with_its_row() {
    let path = scratch(
        "nan.csv",
        &csv(2.0, |k, _, x| {
            if k == 1234 {
                *x = f64::NAN
            }
        }),
    );
    let (code, message) = diagnose(&path, "resonator1.ay");
    assert_ne!(code, 0);
    assert!(
        message.contains("NaN") && message.contains("row 1234"),
        "{message}"
    );
}

#[test]
fn non_uniform_time_is_refused() {
    // One sample missing half-way: every later row is off the grid.
    let path = scratch(
        "gap.csv",
        &csv(2.0, |k, t, _| {
            if k >= 50_000 {
                *t += 2e-5
            }
        }),
    );
    let (code, message) = diagnose(&path, "resonator1.ay");
    assert_ne!(code, 0);
    assert!(message.contains("not uniformly sampled"), "{message}");
}

#[test]
fn too_short_a_record_is_refused_with_the_length_needed() {
    // 1.3 s less the 0.114 s start-up transient of the model is 1.186 s;
    // 4/f_s = 1.257 s at 20 rad/s.
    let path = scratch("short.csv", &csv(1.3, |_, _, _| {}));
    // weight_outer.json simulated for 1.3 s, as the record.
    let text =
        std::fs::read_to_string(support::workspace_root().join("scenarios/weight_outer.json"))
            .unwrap()
            .replace("\"stop_time\": 2.0", "\"stop_time\": 1.3");
    let scenario = scratch("short.json", &text);
    let (code, message) = diagnose_with(&scenario, &path, "resonator1.ay");
    assert_ne!(code, 0);
    assert!(message.contains("needs at least 1.257 s"), "{message}");
    // With the 2 s scenario the record is not one it can have made.
    let (code, message) = diagnose(&path, "resonator1.ay");
    assert_eq!(code, 1);
    assert!(
        message.contains("spans 1.300000 s") && message.contains("simulates 2 s"),
        "{message}"
    );
}

#[test]
fn unknown_signal_is_refused() {
    let path = scratch("unknown.csv", "time,rotor.mass\n0,3\n");
    let (code, message) = diagnose(&path, "rotor.mass");
    assert_ne!(code, 0);
    assert!(
        message.contains("not an output") && message.contains("resonator1.ay"),
        "{message}"
    );
}
