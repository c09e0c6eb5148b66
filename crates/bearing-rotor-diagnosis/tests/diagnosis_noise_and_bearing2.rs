//! Robustness: white noise at 0 dB SNR in the band, and a defect on
//! bearing 2 read from `resonator2.ay`.

mod diagnosis_common;

use bearing_rotor_diagnosis::{Defect, Load};
use bearing_rotor_scenario::Scenario;
use diagnosis_common::{diagnose, scenario};

#[test]
fn weight_outer_with_noise_at_0_db() {
    let a = diagnose(&scenario("weight_outer"), "resonator1.ay", Some(17));
    assert_eq!(a.decision.defect, Defect::Outer, "{:?}", a.evidence);
    assert_eq!(a.decision.load, Some(Load::Stationary), "{:?}", a.evidence);
}

#[test]
fn unbalance_inner_with_noise_at_0_db() {
    let a = diagnose(&scenario("unbalance_inner"), "resonator1.ay", Some(29));
    assert_eq!(a.decision.defect, Defect::Inner, "{:?}", a.evidence);
    assert_eq!(a.decision.load, Some(Load::Rotating), "{:?}", a.evidence);
}

#[test]
fn defect_on_bearing_2_is_seen_by_resonator_2() {
    // Case 1 of docs/design/MODEL.md moved to bearing 2.
    let s = Scenario::parse(
        r#"{
        "parameters": {
            "unbalance.mass": 0.0,
            "bearing1.outer.depth": 0.0,
            "bearing2.outer.depth": 0.001,
            "bearing2.outer.angle": 4.812388980384689
        },
        "stop_time": 2.0,
        "output_interval": 2e-05
    }"#,
    )
    .unwrap();
    let a = diagnose(&s, "resonator2.ay", None);
    assert_eq!(a.decision.defect, Defect::Outer, "{:?}", a.evidence);
    assert_eq!(a.decision.load, Some(Load::Stationary));
    assert!(a.band_hz.0 < 14_800.0 && 14_800.0 < a.band_hz.1);
}
