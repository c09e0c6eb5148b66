//! A simulated defect on ball 0 (`docs/design/MODEL.md#ball-defect`) is
//! named `ball`, never a race, on either bearing and under either load:
//! the weight (a load zone that stays put, ball 0 passing it at the cage
//! frequency) and an unbalance 3 times the weight (a load zone turning with
//! the shaft, passed at f_s − FTF). The cases are those of the ball sweep
//! (`sweeps/ball.json`) at 100 rad/s, 2 s long: over 1 s the comb of an
//! unbalance-dominant case is not yet significant in the residual.

use bearing_rotor_diagnosis::simulated::{diagnose_record, simulate_signal};
use bearing_rotor_diagnosis::{Analysis, Defect, Load, Settings};
use bearing_rotor_scenario::Scenario;

/// Unbalance masses at e_u = 0.5 m giving m_u e_u ω² / (m_s g) = 0.03
/// (weight-dominant) and 3 (unbalance-dominant) at 100 rad/s.
const WEIGHT_DOMINANT_MASS: f64 = 0.000_176_6;
const UNBALANCE_DOMINANT_MASS: f64 = 0.017_658;

/// A ball defect of 0.1 mm, 0.05 rad of spin wide, on `bearing` (1 or 2),
/// without race defects, at 100 rad/s with the unbalance `mass`.
fn ball_scenario(bearing: u8, mass: f64) -> Scenario {
    let text = format!(
        r#"{{
            "parameters": {{
                "bearing1.outer.depth": 0.0,
                "bearing{bearing}.ball.depth": 1e-4,
                "bearing{bearing}.ball.width": 0.05,
                "bearing{bearing}.ball.angle": 0.3,
                "unbalance.eccentricity": 0.5,
                "unbalance.mass": {mass},
                "shaft.speed": 100.0
            }},
            "stop_time": 2.0,
            "output_interval": 2e-5
        }}"#
    );
    Scenario::parse(&text).unwrap()
}

/// Simulates the case and diagnoses the defective bearing's resonator
/// against the simulated defect-free twin.
fn diagnose(bearing: u8, mass: f64) -> Analysis {
    let scenario = ball_scenario(bearing, mass);
    let signal = format!("resonator{bearing}.ay");
    let record = simulate_signal(&scenario, &signal).unwrap();
    diagnose_record(&scenario, &record, None, &Settings::default(), &signal).unwrap()
}

fn assert_ball(bearing: u8, mass: f64, load: Load) {
    let a = diagnose(bearing, mass);
    assert!(
        !matches!(a.decision.defect, Defect::Outer | Defect::Inner),
        "bearing {bearing}, m_u = {mass}: a ball defect named a race: {:?} (residual {:?})",
        a.decision,
        a.residual_combs
    );
    assert_eq!(
        a.decision.defect,
        Defect::Ball,
        "bearing {bearing}, m_u = {mass}: {:?} ({:?}, twin {:?})",
        a.decision,
        a.evidence.combs,
        a.baseline
    );
    assert_eq!(
        a.decision.load,
        Some(load),
        "bearing {bearing}, m_u = {mass}"
    );
}

#[test]
fn weight_dominant_ball_defect_on_bearing_1_is_ball() {
    assert_ball(1, WEIGHT_DOMINANT_MASS, Load::Stationary);
}

#[test]
fn weight_dominant_ball_defect_on_bearing_2_is_ball() {
    assert_ball(2, WEIGHT_DOMINANT_MASS, Load::Stationary);
}

#[test]
fn unbalance_dominant_ball_defect_on_bearing_1_is_ball() {
    assert_ball(1, UNBALANCE_DOMINANT_MASS, Load::Rotating);
}

#[test]
fn unbalance_dominant_ball_defect_on_bearing_2_is_ball() {
    assert_ball(2, UNBALANCE_DOMINANT_MASS, Load::Rotating);
}
