//! `diagnose --json` on a CSV in fmpy's `write_csv` format: quoted names in
//! the header and every value printed with `%g` (six significant digits,
//! so from t = 10 s on the time column has 1e-4 s steps at 50 kHz).

use bearing_rotor_test_support as support;

use std::process::Command;

use bearing_rotor_diagnosis::simulated::simulate_signal;
use bearing_rotor_scenario::Scenario;
use support::{scenario_file, workspace_root};

/// Loads `scenarios/NAME.json`.
fn scenario(name: &str) -> Scenario {
    Scenario::load(&scenario_file(name)).unwrap()
}

/// C's `%g`: six significant digits, trailing zeros removed.
fn percent_g(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let exponent = x.abs().log10().floor() as i32;
    let trim = |s: String| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    if (-4..6).contains(&exponent) {
        trim(format!("{:.*}", (5 - exponent).max(0) as usize, x))
    } else {
        let text = format!("{x:.5e}");
        let (mantissa, power) = text.split_once('e').unwrap();
        let power: i32 = power.parse().unwrap();
        format!(
            "{}e{}{:02}",
            trim(mantissa.to_string()),
            if power < 0 { '-' } else { '+' },
            power.abs()
        )
    }
}

#[test]
fn fmpy_format_diagnoses_like_the_cli_format() {
    let s = scenario("unbalance_inner");
    let record = simulate_signal(&s, "resonator1.ay").unwrap();
    // Shift the time origin to 9 s so that rows past 10 s have 1e-4 s precision.
    let mut text = String::from("\"time\",\"resonator1.ay\"\n");
    for (k, x) in record.samples.iter().enumerate() {
        let t = 9.0 + k as f64 / record.sample_rate_hz;
        text.push_str(&format!("{},{}\n", percent_g(t), percent_g(*x)));
    }
    let path = std::env::temp_dir().join(format!("bearing-rotor-fmpy-{}.csv", std::process::id()));
    std::fs::write(&path, text).unwrap();
    // The baseline must come from the same record layout: give the CLI's
    // own defect-free simulation via --baseline in the same format.
    let baseline = simulate_signal(
        &bearing_rotor_diagnosis::simulated::defect_free(&s, record.sample_rate_hz, s.stop_time),
        "resonator1.ay",
    )
    .unwrap();
    let mut text = String::from("\"time\",\"resonator1.ay\"\n");
    for (k, x) in baseline.samples.iter().enumerate() {
        let t = 9.0 + k as f64 / baseline.sample_rate_hz;
        text.push_str(&format!("{},{}\n", percent_g(t), percent_g(*x)));
    }
    let baseline_path = path.with_extension("baseline.csv");
    std::fs::write(&baseline_path, text).unwrap();
    let scenario_path = workspace_root().join("scenarios/unbalance_inner.json");
    let output = Command::new(env!("CARGO_BIN_EXE_bearing-rotor"))
        .arg("diagnose")
        .arg(&scenario_path)
        .arg(&path)
        .args(["--signal", "resonator1.ay", "--json", "--baseline"])
        .arg(&baseline_path)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(json["defect"], "inner", "{json}");
    assert_eq!(json["load"], "rotating");
    assert!((json["frequencies"]["bpfi_hz"].as_f64().unwrap() - 14.774).abs() < 1e-3);
    assert!(json["evidence"]["excess_band_energy_db"].as_f64().unwrap() > 10.0);
    let first = &json["lines"][0];
    assert_eq!(first["label"], "f_i", "{first}");
    let _ = std::fs::remove_file(&path);
    let _ = std::fs::remove_file(&baseline_path);
}
