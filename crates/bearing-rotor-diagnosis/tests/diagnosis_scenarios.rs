//! The six scenarios of docs/design/MODEL.md give the families and decisions of
//! docs/design/DIAGNOSIS.md; the healthy bearing is "none". Full scenario lengths (2 s at
//! 20 rad/s, 1 s for the spindle; 0.5 s dropped as transient).

mod diagnosis_common;

use bearing_rotor_diagnosis::{Analysis, Defect, Load};
use diagnosis_common::{diagnose, scenario};

/// The band the kurtogram chose must hold the ≈ 14.8 kHz sensor resonance.
fn assert_band_on_resonance(a: &Analysis) {
    assert!(
        a.band_hz.0 < 14_800.0 && 14_800.0 < a.band_hz.1,
        "band {:?}",
        a.band_hz
    );
}

fn assert_decision(a: &Analysis, defect: Defect, load: Load) {
    assert_eq!(a.decision.defect, defect, "{:?}", a.evidence);
    assert_eq!(a.decision.load, Some(load), "{:?}", a.evidence);
}

fn sideband_ratios(lines: &bearing_rotor_diagnosis::decision::FamilyLines) -> [f64; 4] {
    lines.sidebands.map(|s| s / lines.carrier)
}

#[test]
fn weight_outer_has_no_shaft_sidebands() {
    let a = diagnose(&scenario("weight_outer"), "resonator1.ay", None);
    let r = sideband_ratios(&a.evidence.outer);
    assert!(r[1] < 0.05 && r[2] < 0.05, "f_o ± f_s / f_o = {r:?}");
    assert_band_on_resonance(&a);
    assert_decision(&a, Defect::Outer, Load::Stationary);
}

#[test]
fn weight_inner_has_shaft_sidebands() {
    let a = diagnose(&scenario("weight_inner"), "resonator1.ay", None);
    let r = sideband_ratios(&a.evidence.inner);
    assert!(r[1] > 0.3 && r[2] > 0.3, "f_i ± f_s / f_i = {r:?}");
    assert_band_on_resonance(&a);
    assert_decision(&a, Defect::Inner, Load::Stationary);
}

fn check_rotating_outer(name: &str) {
    let a = diagnose(&scenario(name), "resonator1.ay", None);
    let r = sideband_ratios(&a.evidence.outer);
    assert!(r[1] > 0.3 && r[2] > 0.3, "{name}: f_o ± f_s / f_o = {r:?}");
    assert_band_on_resonance(&a);
    assert_decision(&a, Defect::Outer, Load::Rotating);
}

fn check_rotating_inner(name: &str) {
    let a = diagnose(&scenario(name), "resonator1.ay", None);
    let r = sideband_ratios(&a.evidence.inner);
    assert!(
        r[1] < 0.05 && r[2] < 0.05,
        "{name}: f_i ± f_s / f_i = {r:?}"
    );
    assert!(
        r[0] > 0.15 && r[3] > 0.15,
        "{name}: f_i ± 2f_s / f_i = {r:?}"
    );
    assert_band_on_resonance(&a);
    assert_decision(&a, Defect::Inner, Load::Rotating);
}

#[test]
fn equal_load_unbalance_outer() {
    check_rotating_outer("unbalance_outer");
}

#[test]
fn equal_load_unbalance_inner() {
    check_rotating_inner("unbalance_inner");
}

#[test]
fn spindle_outer() {
    check_rotating_outer("spindle_outer");
}

#[test]
fn spindle_inner() {
    check_rotating_inner("spindle_inner");
}

#[test]
fn healthy_bearing_is_none_although_it_has_lines_at_n_f_o() {
    let a = diagnose(&scenario("healthy"), "resonator1.ay", None);
    // docs/design/MODEL.md, case 4: the varying compliance still gives lines at n f_o ...
    assert!(a.evidence.outer.labelled_total > 0.0);
    // ... but no energy beyond the defect-free baseline reaches the band.
    assert!(a.evidence.excess_band_energy_db.unwrap().abs() < 1.0);
    assert_eq!(a.decision.defect, Defect::None);
    // n f_o compliance lines: the balls pass a fixed load zone.
    assert_eq!(a.decision.load, Some(Load::Stationary));
}

#[test]
fn healthy_bearing_under_rotating_load_is_none_with_lines_at_n_f_i() {
    // The equal-load unbalance case of docs/design/MODEL.md without a defect.
    let s = bearing_rotor_scenario::Scenario::parse(
        r#"{ "parameters": { "gravity.y": 0.0, "unbalance.mass": 0.147,
             "unbalance.eccentricity": 0.5, "bearing1.outer.depth": 0.0 },
             "stop_time": 2.0, "output_interval": 2e-05 }"#,
    )
    .unwrap();
    let a = diagnose(&s, "resonator1.ay", None);
    assert!(a.evidence.inner.labelled_total > a.evidence.outer.labelled_total);
    assert_eq!(a.decision.defect, Defect::None);
    assert_eq!(a.decision.load, Some(Load::Rotating));
}
