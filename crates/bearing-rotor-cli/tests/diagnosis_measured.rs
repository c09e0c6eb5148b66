//! `diagnose` of a measured record, with no scenario behind it: signals
//! made here, not by the project's solver — a train of impacts at a known
//! fault frequency, each ringing a resonance, with slip jitter and white
//! noise — diagnosed from the bearing's geometry and the shaft speed (a
//! constant, a speed column or a tachometer angle column).

use bearing_rotor_test_support as support;

use std::f64::consts::TAU;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The Table 1 bearing: 8 balls of 7.2 mm on a 44.9 mm pitch circle.
const BALLS: usize = 8;
const BALL_DIAMETER: f64 = 0.0072;
const PITCH_DIAMETER: f64 = 0.0449;
const SPEED_RAD_S: f64 = 20.0;
const RATE_HZ: f64 = 20_000.0;
const SECONDS: f64 = 3.0;

/// f_s, f_o and f_i of the Table 1 bearing at `speed` (contact angle 0).
fn fault_frequencies(speed: f64) -> (f64, f64, f64) {
    let f_s = speed / TAU;
    let ratio = BALL_DIAMETER / PITCH_DIAMETER;
    let f_cage = 0.5 * f_s * (1.0 - ratio);
    let n = BALLS as f64;
    (f_s, n * f_cage, n * (f_s - f_cage))
}

/// xorshift64* with Box–Muller: reproducible noise without a crate.
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform().max(1e-300), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
    }
}

/// Impacts every 1/`fault_hz` (jittered by `slip` of the period, rms),
/// each ringing a 4 kHz resonance (ζ = 0.05) with an amplitude that
/// follows `amplitude(t)`, plus white noise of `noise_rms`.
fn impact_train(
    fault_hz: f64,
    slip: f64,
    noise_rms: f64,
    amplitude: impl Fn(f64) -> f64,
) -> Vec<f64> {
    let n = (SECONDS * RATE_HZ) as usize;
    let mut x = vec![0.0; n];
    let mut rng = Noise(0x9E37_79B9_7F4A_7C15);
    let (f_r, zeta) = (4000.0, 0.05);
    let w_r = TAU * f_r;
    let ring = (5.0 / (zeta * w_r) * RATE_HZ) as usize;
    let mut k = 0;
    loop {
        let jitter = slip * rng.normal().clamp(-3.0, 3.0);
        let t_k = (k as f64 + jitter) / fault_hz;
        k += 1;
        if t_k >= SECONDS {
            break;
        }
        if t_k < 0.0 {
            continue;
        }
        let a = amplitude(t_k);
        let first = (t_k * RATE_HZ).ceil() as usize;
        for (j, slot) in x.iter_mut().enumerate().skip(first).take(ring) {
            let tau = j as f64 / RATE_HZ - t_k;
            *slot += a * (-zeta * w_r * tau).exp() * (w_r * tau).sin();
        }
    }
    for v in &mut x {
        *v += noise_rms * rng.normal();
    }
    x
}

/// Writes `columns` (name, values) with a `time` column as CSV.
fn write_csv(dir: &Path, name: &str, columns: &[(&str, &[f64])]) -> PathBuf {
    let path = dir.join(name);
    let mut text = String::from("time");
    for (column, _) in columns {
        text.push(',');
        text.push_str(column);
    }
    text.push('\n');
    for k in 0..columns[0].1.len() {
        text.push_str(&format!("{}", k as f64 / RATE_HZ));
        for (_, values) in columns {
            text.push_str(&format!(",{:e}", values[k]));
        }
        text.push('\n');
    }
    std::fs::write(&path, text).unwrap();
    path
}

fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bearing-rotor-measured-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn diagnose(args: &[&str]) -> (i32, serde_json::Value, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_bearing-rotor"))
        .arg("diagnose")
        .args(args)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    let json = serde_json::from_slice(&output.stdout).unwrap_or(serde_json::Value::Null);
    (output.status.code().unwrap_or(-1), json, stderr)
}

fn geometry() -> Vec<String> {
    vec![
        "--balls".into(),
        BALLS.to_string(),
        "--ball-diameter".into(),
        BALL_DIAMETER.to_string(),
        "--pitch-diameter".into(),
        PITCH_DIAMETER.to_string(),
    ]
}

fn measured(record: &Path, speed: &[&str]) -> (i32, serde_json::Value, String) {
    let mut args: Vec<String> = vec![
        record.display().to_string(),
        "--signal".into(),
        "accel".into(),
        "--json".into(),
    ];
    args.extend(geometry());
    args.extend(speed.iter().map(|s| s.to_string()));
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    diagnose(&refs)
}

#[test]
fn an_outer_race_impact_train_with_slip_and_noise_is_an_outer_defect_under_a_fixed_load() {
    let (_, f_o, _) = fault_frequencies(SPEED_RAD_S);
    // The noise about as strong as the ringing (rms), slip 1 %.
    let clean = impact_train(f_o, 0.01, 0.0, |_| 1.0);
    let rms = (clean.iter().map(|v| v * v).sum::<f64>() / clean.len() as f64).sqrt();
    let signal = impact_train(f_o, 0.01, rms, |_| 1.0);
    let dir = scratch();
    let speed = vec![SPEED_RAD_S; signal.len()];
    let record = write_csv(&dir, "outer.csv", &[("accel", &signal), ("speed", &speed)]);
    for how in [vec!["--speed", "20"], vec!["--speed-column", "speed"]] {
        let (code, json, stderr) = measured(&record, &how);
        assert_eq!(code, 0, "{how:?}: {stderr}");
        assert_eq!(json["defect"], "outer", "{how:?}: {json}");
        assert_eq!(json["load"], "stationary", "{how:?}: {json}");
        let first = &json["lines"][0];
        assert_eq!(first["label"], "f_o", "{first}");
        let resolution = json["analysed"]["resolution_hz"].as_f64().unwrap();
        let found = first["frequency_hz"].as_f64().unwrap();
        assert!(
            (found - f_o).abs() <= resolution,
            "{found} Hz against f_o = {f_o} Hz"
        );
        assert_eq!(json["analysed"]["skipped_s"], 0.0);
        assert!(json["analysed"]["baseline"]
            .as_str()
            .unwrap()
            .starts_with("none"));
    }
}

#[test]
fn an_inner_race_impact_train_modulated_by_a_fixed_load_is_an_inner_defect() {
    let (f_s, _, f_i) = fault_frequencies(SPEED_RAD_S);
    // The defect turns with the shaft through a load zone fixed in space:
    // the impacts are strongest once per revolution.
    let zone = |t: f64| 0.5 * (1.0 + (TAU * f_s * t).cos());
    let clean = impact_train(f_i, 0.01, 0.0, zone);
    let rms = (clean.iter().map(|v| v * v).sum::<f64>() / clean.len() as f64).sqrt();
    let signal = impact_train(f_i, 0.01, 0.5 * rms, zone);
    let angle: Vec<f64> = (0..signal.len())
        .map(|k| SPEED_RAD_S * k as f64 / RATE_HZ)
        .collect();
    let dir = scratch();
    let record = write_csv(&dir, "inner.csv", &[("accel", &signal), ("phi", &angle)]);
    let (code, json, stderr) = measured(&record, &["--angle-column", "phi"]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(json["defect"], "inner", "{json}");
    assert_eq!(json["load"], "stationary", "{json}");
    let lines = json["lines"].as_array().unwrap();
    let labels: Vec<&str> = lines
        .iter()
        .take(6)
        .map(|l| l["label"].as_str().unwrap())
        .collect();
    // The modulation 0.5 (1 + cos) puts first-order sidebands n f_i ± f_s
    // beside every harmonic; the record is pre-whitened (no baseline),
    // which flattens the impacts' spectrum and lifts the higher harmonics
    // and their sidebands, so the sideband among the strongest lines may
    // be that of any harmonic. The modulation is symmetric: noise decides
    // which of the pair ranks higher.
    assert!(
        labels.contains(&"f_i")
            && labels
                .iter()
                .any(|l| l.ends_with("f_i-f_s") || l.ends_with("f_i+f_s")),
        "{labels:?}"
    );
    // The same record tracked by its angle: lines at BPFI/f_s orders.
    let (code, json, stderr) = measured(&record, &["--angle-column", "phi", "--orders"]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(json["mode"], "orders");
    assert_eq!(json["defect"], "inner", "{json}");
    let order = json["lines"][0]["order"].as_f64().unwrap();
    let expected = f_i / f_s;
    assert!(
        (order - expected).abs() < 0.02,
        "{order} against {expected}"
    );
}

#[test]
fn a_measured_record_needs_its_bearing_and_speed_and_a_scenario_refuses_them() {
    let dir = scratch();
    let signal = vec![0.0; 100];
    let record = write_csv(&dir, "bare.csv", &[("accel", &signal)]);
    let path = record.display().to_string();
    let (code, _, stderr) = diagnose(&[&path, "--signal", "accel", "--balls", "8"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--ball-diameter")
            && stderr.contains("--pitch-diameter")
            && stderr.contains("--speed"),
        "{stderr}"
    );
    let scenario = support::workspace_root().join("scenarios/weight_outer.json");
    let (code, _, stderr) = diagnose(&[
        scenario.to_str().unwrap(),
        &path,
        "--signal",
        "resonator1.ay",
        "--speed",
        "20",
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("--speed") && stderr.contains("without a scenario"),
        "{stderr}"
    );
    let mut args = vec![path.clone(), "--signal".into(), "accel".into()];
    args.extend(
        geometry()
            .into_iter()
            .map(|a| if a == "8" { "2".into() } else { a }),
    );
    args.extend(["--speed".to_string(), "20".to_string()]);
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, _, stderr) = diagnose(&refs);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("--balls 2"), "{stderr}");
    // A column that is not in the file is named with the ones that are.
    let mut args = vec![path, "--signal".into(), "acceleration".into()];
    args.extend(geometry());
    args.extend(["--speed".to_string(), "20".to_string()]);
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, _, stderr) = diagnose(&refs);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("no column 'acceleration'") && stderr.contains("accel"),
        "{stderr}"
    );
}
