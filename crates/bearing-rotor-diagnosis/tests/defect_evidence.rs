//! The two kinds of defect evidence (docs/design/DIAGNOSIS.md, "Defect or none"):
//! a small inner defect whose impacts drown in sensor noise raises the
//! band's energy by less than 10 dB but its family's lines by far more; a
//! defect that never meets a loaded ball changes nothing and is "none"; a
//! healthy record compared with another healthy record (other noise) is
//! "none".

use bearing_rotor_diagnosis::decision::{Grounds, MIN_EXCESS_DB, MIN_LINE_EXCESS_DB};
use bearing_rotor_diagnosis::simulated::{diagnose_record, simulate_signal};
use bearing_rotor_diagnosis::{Defect, Load, Settings};
use bearing_rotor_scenario::Scenario;

/// A 20 µm inner defect on bearing 1 at 300 rad/s under the weight and a
/// 5 N load, 0.03 m/s² rms sensor noise, 2 % cage slip (a case of
/// `sweeps/diagnosis.json`, shortened to 0.6 s).
const NOISY_SMALL_INNER: &str = r#"{
    "parameters": {
        "unbalance.mass": 1.962e-05, "unbalance.eccentricity": 0.5,
        "bearing1.outer.depth": 0, "bearing1.inner.depth": 2e-05, "bearing1.inner.angle": 3.8246218890699484,
        "bearing.slip": 0.019791716826671756, "bearing.slipSeed": 792658,
        "load.Fy": -4.930206707015174, "noise.acceleration": 0.03, "noise.seed": 459607, "shaft.speed": 300
    },
    "stop_time": 0.6, "output_interval": 2e-05
}"#;

#[test]
fn a_defect_drowned_in_noise_is_shown_by_its_lines() {
    let s = Scenario::parse(NOISY_SMALL_INNER).unwrap();
    let record = simulate_signal(&s, "resonator1.ay").unwrap();
    let a = diagnose_record(&s, &record, None, &Settings::default(), "resonator1.ay").unwrap();
    let e = &a.evidence;
    let band_db = e.excess_band_energy_db.unwrap();
    let lines_db = e.inner.line_excess_db().unwrap();
    // The band energy alone would say "none"; the inner lines say inner.
    assert!(band_db < MIN_EXCESS_DB, "{band_db} dB");
    assert!(lines_db > MIN_LINE_EXCESS_DB + 10.0, "{lines_db} dB");
    assert_eq!(a.decision.defect, Defect::Inner, "{e:?}");
    assert_eq!(a.decision.grounds, Some(Grounds::Lines));
    // The defect changed the signal well beyond rounding.
    assert!(a.baseline.twin_difference_ratio().unwrap() > 1e-3);
    assert_eq!(a.decision.load, Some(Load::Stationary), "{e:?}");
}

/// An inner defect on bearing 1 at 100 rad/s, 20 µm deep, under an
/// unbalance force 14 times the static load: the load zone turns with the
/// shaft, and this defect sits 167° from its centre, on the unloaded side.
const SILENT_INNER: &str = r#"{
    "parameters": {
        "unbalance.mass": 0.1766, "unbalance.eccentricity": 0.5,
        "bearing1.outer.depth": 0, "bearing1.inner.depth": 2e-05, "bearing1.inner.angle": 2.9103269039017543,
        "bearing.slip": 0.0024154325073410953, "bearing.slipSeed": 95203,
        "load.Fy": -35.192807011872496, "shaft.speed": 100
    },
    "stop_time": 0.4, "output_interval": 2e-05
}"#;

#[test]
fn a_defect_no_loaded_ball_meets_is_none() {
    let s = Scenario::parse(SILENT_INNER).unwrap();
    let record = simulate_signal(&s, "resonator1.ay").unwrap();
    let a = diagnose_record(&s, &record, None, &Settings::default(), "resonator1.ay").unwrap();
    assert_eq!(a.decision.defect, Defect::None, "{:?}", a.evidence);
    // The record is the healthy machine's to rounding: nothing to detect.
    let mut healthy = s.clone();
    healthy
        .parameters
        .push(("bearing1.inner.depth".to_string(), 0.0));
    let twin = simulate_signal(&healthy, "resonator1.ay").unwrap();
    let skip = (0.12 / 2e-5) as usize;
    let (difference, reference) = record.samples[skip..]
        .iter()
        .zip(&twin.samples[skip..])
        .fold((0.0, 0.0), |(d, r), (x, y)| {
            (d + (x - y) * (x - y), r + y * y)
        });
    assert!(
        difference < 1e-9 * reference,
        "the defect changed the signal by {:.1} dB",
        10.0 * (difference / reference).log10()
    );
    // The report measures the same against its own twin (dropping its
    // start-up transient, 0.114 s here).
    let ratio = a.baseline.twin_difference_ratio().unwrap();
    assert!(ratio < 3.2e-5, "{ratio}");
}

#[test]
fn a_healthy_record_against_another_healthy_record_is_none() {
    let healthy = |seed: u64| {
        Scenario::parse(&format!(
            r#"{{"parameters": {{"unbalance.mass": 0, "bearing1.outer.depth": 0, "shaft.speed": 300,
                 "noise.acceleration": 0.01, "noise.seed": {seed}, "bearing.slip": 0.01, "bearing.slipSeed": {seed}}},
                 "stop_time": 0.6, "output_interval": 2e-05}}"#
        ))
        .unwrap()
    };
    let record = simulate_signal(&healthy(11), "resonator1.ay").unwrap();
    let other = simulate_signal(&healthy(12), "resonator1.ay").unwrap();
    let a = diagnose_record(
        &healthy(11),
        &record,
        Some(&other),
        &Settings::default(),
        "resonator1.ay",
    )
    .unwrap();
    let e = &a.evidence;
    assert_eq!(a.decision.defect, Defect::None, "{e:?}");
    for family in [&e.outer, &e.inner] {
        if let Some(db) = family.line_excess_db() {
            assert!(db < MIN_LINE_EXCESS_DB, "{db} dB: {e:?}");
        }
    }
}
