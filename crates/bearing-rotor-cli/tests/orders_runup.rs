//! Order tracking in `diagnose --orders` during a run-up
//! (20 → 300 rad/s) with a gear-mesh force and random cage slip on
//! (`scenarios/runup_outer.json`): the outer-race defect is named, the
//! order-spectrum line sits at BPFO/f_s, and the plain envelope spectrum
//! of the same record smears the same line over the swept frequencies.
//! The inner-race run-up (`scenarios/runup_inner.json`) shows BPFI/f_s
//! with its ±1-order sidebands.

use bearing_rotor_test_support as support;

use std::path::PathBuf;
use std::time::Instant;

use serde_json::Value;

fn bearing_rotor(args: &[&str]) -> (bool, String, String) {
    support::run_in_workspace(env!("CARGO_BIN_EXE_bearing-rotor"), args)
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bearing-rotor-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn diagnose_json(scenario: &str, csv: &str, extra: &[&str]) -> Value {
    let mut args = vec![
        "diagnose",
        scenario,
        csv,
        "--signal",
        "resonator1.ay",
        "--json",
    ];
    args.extend_from_slice(extra);
    let (ok, out, err) = bearing_rotor(&args);
    assert!(ok, "{err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn run_up_with_gear_mesh_and_slip_is_diagnosed_in_orders() {
    let dir = temp_dir("orders");
    let csv = dir.join("runup_outer.csv");
    let csv = csv.to_str().unwrap();
    let scenario = "scenarios/runup_outer.json";
    let started = Instant::now();
    let (ok, _, err) = bearing_rotor(&["simulate", scenario, "-o", csv]);
    assert!(ok, "{err}");
    let simulated = started.elapsed();

    let started = Instant::now();
    let orders = diagnose_json(scenario, csv, &["--orders"]);
    let order_time = started.elapsed();
    assert_eq!(orders["mode"], "orders");
    assert_eq!(orders["defect"], "outer", "{orders:#}");
    assert_eq!(orders["load"], "stationary", "{orders:#}");
    // BPFO/f_s = N_b (1 - d/D)/2 = 8 (1 - 0.0072/0.0449)/2.
    let bpfo = orders["orders"]["bpfo"].as_f64().unwrap();
    assert!((bpfo - 4.0 * (1.0 - 0.0072 / 0.0449)).abs() < 1e-12);
    let lines = orders["lines"].as_array().unwrap();
    let strongest = &lines[0];
    assert_eq!(strongest["label"], "f_o", "{strongest}");
    let order = strongest["order"].as_f64().unwrap();
    let error = (order - bpfo).abs() / bpfo;
    assert!(error < 0.01, "BPFO line at {order} orders, expected {bpfo}");
    // Its harmonics are lines too, labelled as such.
    for n in 2..=4 {
        let expected = n as f64 * bpfo;
        assert!(
            lines.iter().any(|l| l["label"] == format!("{n}f_o")
                && (l["order"].as_f64().unwrap() - expected).abs() < 0.01 * expected),
            "no {n}f_o line"
        );
    }
    let tracking = &orders["tracking"];
    assert!(tracking["shaft_hz_max"].as_f64().unwrap() > 45.0);
    assert!(tracking["shaft_hz_min"].as_f64().unwrap() < 3.3);
    let order_line = orders["evidence"]["outer"]["carrier"].as_f64().unwrap();

    // The plain envelope spectrum of the same record: the BPFO line swept
    // from 10.7 to 160 Hz spreads over the band, no line comes near the
    // height of the order line.
    let plain = diagnose_json(scenario, csv, &[]);
    let plain_lines = plain["lines"].as_array().unwrap();
    let plain_strongest = plain_lines[0]["amplitude"].as_f64().unwrap();
    println!(
        "simulate {:.2} s, diagnose --orders {:.2} s; BPFO/f_s {bpfo:.5}, line at {order:.5} \
         ({:.3} % off); order line {order_line:.3e}, strongest plain line {plain_strongest:.3e} \
         ({:.1} x weaker); plain decision {} / {}",
        simulated.as_secs_f64(),
        order_time.as_secs_f64(),
        100.0 * error,
        order_line / plain_strongest,
        plain["defect"],
        plain["load"],
    );
    assert!(
        order_line > 5.0 * plain_strongest,
        "order line {order_line} vs plain {plain_strongest}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn inner_race_run_up_shows_bpfi_with_its_one_order_sidebands() {
    let dir = temp_dir("orders-inner");
    let csv = dir.join("runup_inner.csv");
    let csv = csv.to_str().unwrap();
    let scenario = "scenarios/runup_inner.json";
    let (ok, _, err) = bearing_rotor(&["simulate", scenario, "-o", csv]);
    assert!(ok, "{err}");
    let orders = diagnose_json(scenario, csv, &["--orders"]);
    assert_eq!(orders["defect"], "inner", "{orders:#}");
    // The defect turns through the fixed load zone once per revolution.
    assert_eq!(orders["load"], "stationary", "{orders:#}");
    let bpfi = orders["orders"]["bpfi"].as_f64().unwrap();
    assert!((bpfi - 4.0 * (1.0 + 0.0072 / 0.0449)).abs() < 1e-12);
    let lines = orders["lines"].as_array().unwrap();
    let find = |label: &str, expected: f64| {
        let line = lines
            .iter()
            .find(|l| l["label"] == label)
            .unwrap_or_else(|| panic!("no {label} line: {orders:#}"));
        let order = line["order"].as_f64().unwrap();
        let error = (order - expected).abs() / expected;
        assert!(error < 0.01, "{label} at {order}, expected {expected}");
        (order, error)
    };
    let (order, error) = find("f_i", bpfi);
    find("f_i-f_s", bpfi - 1.0);
    find("f_i+f_s", bpfi + 1.0);
    find("2f_i", 2.0 * bpfi);
    let ratio = orders["evidence"]["inner"]["first_sideband_ratio"]
        .as_f64()
        .unwrap();
    println!(
        "BPFI/f_s {bpfi:.5}, line at {order:.5} ({:.3} % off); (BPFI ± 1)/BPFI {ratio:.3}",
        100.0 * error
    );
    assert!(ratio > 0.5, "{ratio}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn orders_need_the_shaft_angle_column() {
    let dir = temp_dir("orders-missing");
    let csv = dir.join("no_angle.csv");
    let mut text = String::from("time,resonator1.ay\n");
    for k in 0..2000 {
        text.push_str(&format!("{},{}\n", k as f64 * 1e-3, (k as f64).sin()));
    }
    std::fs::write(&csv, text).unwrap();
    let (ok, _, err) = bearing_rotor(&[
        "diagnose",
        "scenarios/weight_outer.json",
        csv.to_str().unwrap(),
        "--signal",
        "resonator1.ay",
        "--orders",
    ]);
    assert!(!ok);
    assert!(
        err.contains("--orders needs the tachometer column 'shaft.angle'"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
