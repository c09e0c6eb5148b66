//! The `frequencies` and `diagnose` commands end to end: simulate to CSV
//! and Parquet, diagnose them (the baseline simulated by the command), plot.

use bearing_rotor_test_support as support;

use std::path::PathBuf;

fn bearing_rotor(args: &[&str]) -> (bool, String, String) {
    support::run_in_workspace(env!("CARGO_BIN_EXE_bearing-rotor"), args)
}

#[test]
fn frequencies_match_the_model_documentation() {
    let (ok, out, err) = bearing_rotor(&["frequencies", "scenarios/weight_outer.json", "--json"]);
    assert!(ok, "{err}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    // docs/design/MODEL.md at 20 rad/s: f_s = 3.183, f_o = 10.691, f_i = 14.774 Hz.
    assert!((json["shaft_hz"].as_f64().unwrap() - 3.183).abs() < 5e-4);
    assert!((json["bpfo_hz"].as_f64().unwrap() - 10.691).abs() < 5e-4);
    assert!((json["bpfi_hz"].as_f64().unwrap() - 14.774).abs() < 5e-4);
    let (ok, table, _) = bearing_rotor(&["frequencies", "scenarios/weight_outer.json"]);
    assert!(
        ok && table.contains("BPFO") && table.contains("10.6907"),
        "{table}"
    );
}

#[test]
fn simulate_then_diagnose_with_svg_plot() {
    let dir = std::env::temp_dir().join(format!("bearing-rotor-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("weight_inner.csv");
    let svg: PathBuf = dir.join("weight_inner.svg");
    let (ok, _, err) = bearing_rotor(&[
        "simulate",
        "scenarios/weight_inner.json",
        "-o",
        csv.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let (ok, out, err) = bearing_rotor(&[
        "diagnose",
        "scenarios/weight_inner.json",
        csv.to_str().unwrap(),
        "--signal",
        "resonator1.ay",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(out.contains("defect: inner   load: stationary"), "{out}");
    let figure = std::fs::read_to_string(&svg).unwrap();
    assert!(figure.starts_with("<svg") && figure.contains(">f_i<") && figure.contains("f_i+f_s"));
    // The same run as Parquet diagnoses to the same report.
    let parquet = dir.join("weight_inner.parquet");
    let (ok, _, err) = bearing_rotor(&[
        "simulate",
        "scenarios/weight_inner.json",
        "-o",
        parquet.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let report = |result: &PathBuf| {
        let (ok, out, err) = bearing_rotor(&[
            "diagnose",
            "scenarios/weight_inner.json",
            result.to_str().unwrap(),
            "--signal",
            "resonator1.ay",
            "--json",
        ]);
        assert!(ok, "{err}");
        out
    };
    assert_eq!(report(&parquet), report(&csv));
    let (ok, _, err) = bearing_rotor(&[
        "diagnose",
        "scenarios/weight_inner.json",
        csv.to_str().unwrap(),
        "--signal",
        "resonator1.ay",
        "--plot",
        "figure.pdf",
    ]);
    assert!(!ok && err.contains(".svg or .png"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_short_spindle_record_is_diagnosed_after_the_models_start_up_transient() {
    // 0.4 s of the 1000 rad/s spindle at 100 kHz: 64 revolutions, 214
    // outer-race passes. The start-up transient is ten times the model's
    // slowest decay time, the pedestals' 2 m_p / c_p = 11.4 ms.
    let dir = std::env::temp_dir().join(format!("bearing-rotor-short-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut scenario: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(support::workspace_root().join("scenarios/spindle_outer.json"))
            .unwrap(),
    )
    .unwrap();
    scenario["stop_time"] = 0.4.into();
    let scenario_path = dir.join("spindle_short.json");
    std::fs::write(&scenario_path, scenario.to_string()).unwrap();
    let parquet = dir.join("spindle_short.parquet");
    let (ok, _, err) = bearing_rotor(&[
        "simulate",
        scenario_path.to_str().unwrap(),
        "-o",
        parquet.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let (ok, out, err) = bearing_rotor(&[
        "diagnose",
        scenario_path.to_str().unwrap(),
        parquet.to_str().unwrap(),
        "--signal",
        "resonator1.ay",
        "--json",
    ]);
    assert!(ok, "{err}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(json["defect"], "outer", "{json}");
    assert_eq!(json["load"], "rotating", "{json}");
    let skipped = json["analysed"]["skipped_s"].as_f64().unwrap();
    assert!(
        (skipped - 10.0 * 2.0 * 12.638 / 2210.0).abs() < 1e-9,
        "{skipped}"
    );
    assert!(
        json["analysed"]["skipped_because"]
            .as_str()
            .unwrap()
            .contains("start-up transient"),
        "{json}"
    );
    // --skip overrides it, and a record too short after it says how long
    // it must be.
    let (ok, _, err) = bearing_rotor(&[
        "diagnose",
        scenario_path.to_str().unwrap(),
        parquet.to_str().unwrap(),
        "--signal",
        "resonator1.ay",
        "--skip",
        "0.39",
    ]);
    assert!(
        !ok && err.contains("needs at least") && err.contains("0.3900 s (given (--skip))"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
