//! `bearing-rotor simulate` refuses bad scenario files before
//! simulating (naming the field, nonzero exit, no file left behind), and the
//! CSV and Parquet files it writes hold the very numbers of the library run.

use bearing_rotor_test_support as support;

use std::path::{Path, PathBuf};
use std::process::Command;

use bearing_rotor::variables;
use bearing_rotor_scenario::results::{self, parquet_file};
use bearing_rotor_scenario::Scenario;

fn binary() -> &'static str {
    env!("CARGO_BIN_EXE_bearing-rotor")
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bearing-rotor-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn simulate(scenario: &Path, csv: &Path) -> std::process::Output {
    Command::new(binary())
        .arg("simulate")
        .arg(scenario)
        .arg("-o")
        .arg(csv)
        .output()
        .unwrap()
}

#[test]
fn bad_scenarios_are_refused_naming_the_field() {
    let dir = temp_dir("bad");
    let cases = [
        (
            r#"{"parameters": {"rotor.mas": 3}, "stop_time": 0.01, "output_interval": 1e-4}"#,
            "rotor.mas",
        ),
        (
            r#"{"parameters": {"rotor.mass": "heavy"}, "stop_time": 0.01, "output_interval": 1e-4}"#,
            "rotor.mass",
        ),
        (
            r#"{"parameters": {"rotor.mass": 0}, "stop_time": 0.01, "output_interval": 1e-4}"#,
            "rotor.mass",
        ),
        (
            r#"{"parameters": {"pedestal2.stiffness": -1}, "stop_time": 0.01, "output_interval": 1e-4}"#,
            "pedestal2.stiffness",
        ),
        (
            r#"{"parameters": {"bearing.ballCount": 2}, "stop_time": 0.01, "output_interval": 1e-4}"#,
            "bearing.ballCount",
        ),
        (
            r#"{"parameters": {"bearing1.inner.width": 0}, "stop_time": 0.01, "output_interval": 1e-4}"#,
            "bearing1.inner.width",
        ),
        (
            r#"{"parameters": {"unbalance.mass": -0.1}, "stop_time": 0.01, "output_interval": 1e-4}"#,
            "unbalance.mass",
        ),
        (
            r#"{"parameters": {"load.Fx": 1e999}, "stop_time": 0.01, "output_interval": 1e-4}"#,
            "JSON",
        ),
        (
            r#"{"parameters": {"shaft.speed": "NaN"}, "stop_time": 0.01, "output_interval": 1e-4}"#,
            "shaft.speed",
        ),
        (
            r#"{"parameters": {}, "stop_time": 0.01}"#,
            "output_interval",
        ),
        (
            r#"{"parameters": {}, "stop_time": "1", "output_interval": 1e-4}"#,
            "stop_time",
        ),
        (r#"[1, 2]"#, "object"),
        (r#"{"parameters": {"#, "JSON"),
    ];
    for (k, (text, field)) in cases.iter().enumerate() {
        let scenario = dir.join(format!("bad{k}.json"));
        let csv = dir.join(format!("bad{k}.csv"));
        std::fs::write(&scenario, text).unwrap();
        let out = simulate(&scenario, &csv);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{text} was accepted");
        assert!(
            stderr.contains(field),
            "{text}: message '{stderr}' does not name {field}"
        );
        assert!(
            !csv.exists() && !csv.with_extension("csv.partial").exists(),
            "{text}: a CSV was left behind"
        );
    }
    let missing = simulate(&dir.join("does-not-exist.json"), &dir.join("x.csv"));
    assert!(!missing.status.success());
    assert!(String::from_utf8_lossy(&missing.stderr).contains("does-not-exist.json"));
}

#[test]
fn a_bearing_past_the_models_range_is_a_warning_on_stderr_and_the_run_completes() {
    let dir = temp_dir("overload");
    let scenario = dir.join("overload.json");
    std::fs::write(
        &scenario,
        r#"{"parameters": {"load.Fy": -1e7}, "stop_time": 0.03, "output_interval": 1e-3}"#,
    )
    .unwrap();
    let csv = dir.join("overload.csv");
    let out = simulate(&scenario, &csv);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert_eq!(stderr.matches("warning: ").count(), 1, "{stderr}");
    assert!(
        stderr.contains("a ball of bearing 1 is deformed by") && stderr.contains("load.Fy"),
        "{stderr}"
    );
    assert_eq!(std::fs::read_to_string(&csv).unwrap().lines().count(), 32);
}

#[test]
fn csv_round_trips_to_the_library_run() {
    let dir = temp_dir("good");
    let scenario_path = dir.join("short.json");
    let text = r#"{"parameters": {"unbalance.mass": 0, "bearing1.outer.angle": 0.1},
                   "stop_time": 0.02, "output_interval": 2e-5}"#;
    std::fs::write(&scenario_path, text).unwrap();
    let csv_path = dir.join("short.csv");
    let out = simulate(&scenario_path, &csv_path);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(&csv_path).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let mut expected_header = vec!["time"];
    expected_header.extend(variables::outputs().map(|v| v.name));
    assert_eq!(header, expected_header);
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();

    let scenario = Scenario::parse(text).unwrap();
    let mut expected = Vec::new();
    scenario
        .run(
            |t, sim| {
                let mut row = vec![t];
                row.extend(variables::outputs().map(|v| sim.get_real(v.value_reference).unwrap()));
                expected.push(row);
            },
            |_| {},
        )
        .unwrap();
    assert_eq!(rows.len(), 1001);
    assert_eq!(rows, expected, "CSV values differ from the library's");
    assert_eq!(rows[500][0], 0.01);
    assert!(rows.iter().flatten().all(|x| x.is_finite()));
}

#[test]
fn parquet_holds_the_library_run_and_its_scenario() {
    let dir = temp_dir("parquet");
    let scenario_path = dir.join("short.json");
    let text = r#"{"parameters": {"unbalance.mass": 0, "bearing1.outer.angle": 0.1},
                   "stop_time": 0.02, "output_interval": 2e-5}"#;
    std::fs::write(&scenario_path, text).unwrap();
    let parquet_path = dir.join("short.parquet");
    let out = simulate(&scenario_path, &parquet_path);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!dir.join("short.parquet.partial").exists());
    let names: Vec<&str> = variables::outputs().map(|v| v.name).collect();
    let file = results::read_file(&parquet_path, &names).unwrap();
    let scenario = Scenario::parse(text).unwrap();
    let (mut time, mut columns) = (Vec::new(), vec![Vec::new(); names.len()]);
    scenario
        .run(
            |t, sim| {
                time.push(t);
                for (column, v) in columns.iter_mut().zip(variables::outputs()) {
                    column.push(sim.get_real(v.value_reference).unwrap());
                }
            },
            |_| {},
        )
        .unwrap();
    assert_eq!(file.time, time);
    assert_eq!(
        file.columns, columns,
        "Parquet values differ from the library's"
    );
    let metadata = parquet_file::read_metadata(&parquet_path).unwrap();
    let value = |key: &str| {
        metadata
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.clone())
            .unwrap_or_else(|| panic!("no {key} in {metadata:?}"))
    };
    assert_eq!(value("bearing_rotor.scenario"), text);
    assert_eq!(value("bearing_rotor.guid"), bearing_rotor::generated::GUID);
}

#[test]
fn an_unknown_result_format_is_a_usage_error() {
    let dir = temp_dir("format");
    let out = simulate(
        &support::workspace_root().join("scenarios/weight_outer.json"),
        &dir.join("result.xlsx"),
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("result.xlsx") && stderr.contains(".csv or .parquet"),
        "{stderr}"
    );
}
