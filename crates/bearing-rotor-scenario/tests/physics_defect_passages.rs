//! At 1000 rad/s (the vertical spindle of docs/design/MODEL.md, 2.4 µs
//! defect passages) every passage of a ball over the outer-race defect in
//! 0.05 s is resolved. The passages are counted from the kinematics alone
//! and compared with (a) the steps the solver ended on defect edges, (b) the
//! ball over the defect being unloaded mid-passage wherever it would carry
//! load without the defect, and (c) the resonator's response to each loaded
//! passage, measured against a defect-free run, scaling with the load the
//! ball lost (a skipped passage would give no response at all).

use bearing_rotor_test_support as common;

use std::f64::consts::TAU;

use bearing_rotor::model::state::{CAGE_ANGLE, PEDESTAL_X, PEDESTAL_Y, ROTOR_X, ROTOR_Y};
use bearing_rotor::variables as var;
use bearing_rotor_scenario::Scenario;

/// Loads `scenarios/NAME.json`.
fn scenario(name: &str) -> Scenario {
    Scenario::load(&common::scenario_file(name)).unwrap()
}

const DURATION: f64 = 0.05;

/// The defect passages of the spindle scenario from kinematics alone:
/// (entry time, exit time, ball index).
fn kinematic_passages(
    speed: f64,
    ratio: f64,
    balls: usize,
    defect_angle: f64,
    width: f64,
) -> Vec<(f64, f64, usize)> {
    let cage_speed = ratio * speed;
    let mut passages = Vec::new();
    for j in 0..balls {
        // Ball j reaches the leading edge when θ_c + 2π j / N = θ_d + 2π m.
        let offset = TAU * j as f64 / balls as f64;
        let mut m = ((offset - defect_angle) / TAU).ceil();
        loop {
            let entry = (defect_angle + TAU * m - offset) / cage_speed;
            if entry > DURATION {
                break;
            }
            if entry > 0.0 {
                passages.push((entry, entry + width / cage_speed, j));
            }
            m += 1.0;
        }
    }
    passages.sort_by(|a, b| a.0.total_cmp(&b.0));
    passages
}

#[test]
fn every_defect_passage_at_1000_rad_s_is_resolved() {
    passages_resolved(0);
}

#[test]
fn every_defect_passage_at_1000_rad_s_is_resolved_by_the_exponential_method() {
    passages_resolved(1);
}

/// The checks with `solver.method` = `method` at its default tolerance.
fn passages_resolved(method: i32) {
    let spindle = scenario("spindle_outer");
    let mut sim = spindle.instantiate().unwrap();
    sim.set_integer(var::SOLVER_METHOD, method).unwrap();
    let speed = sim.get_real(var::SHAFT_SPEED).unwrap();
    let width = sim.get_real(var::BEARING1_OUTER_WIDTH).unwrap();
    let angle = sim.get_real(var::BEARING1_OUTER_ANGLE).unwrap();
    let balls = sim.get_integer(var::BEARING_BALL_COUNT).unwrap() as usize;
    let ratio = sim.model().unwrap().cage_speed_ratio();
    let contact_stiffness = sim.get_real(var::BEARING_CONTACT_STIFFNESS).unwrap();
    let passages = kinematic_passages(speed, ratio, balls, angle, width);
    // 0.05 s × N_b f_c = 26.7 passages.
    assert_eq!(passages.len(), 27);
    assert!((passages[1].0 - passages[0].0 - TAU / balls as f64 / (ratio * speed)).abs() < 1e-12);

    let mut healthy = spindle.instantiate().unwrap();
    healthy.set_integer(var::SOLVER_METHOD, method).unwrap();
    healthy.set_real(var::BEARING1_OUTER_DEPTH, 0.0).unwrap();

    // Communication points: every passage's midpoint and a 1 µs grid for the response.
    let h = 1e-6;
    let mut responses = Vec::new();
    let mut loaded_passages = 0;
    for &(entry, exit, ball) in &passages {
        let middle = 0.5 * (entry + exit);
        for s in [&mut sim, &mut healthy] {
            let dt = middle - s.time();
            s.do_step(dt).unwrap();
        }
        // (b) Mid-passage: would the ball carry load without the defect?
        let y = *sim.state();
        let theta = y[CAGE_ANGLE] + TAU * ball as f64 / balls as f64;
        assert!(
            ((theta - angle).rem_euclid(TAU) - width / 2.0).abs() < 1e-9,
            "midpoint from kinematics"
        );
        let nominal_deformation = (y[ROTOR_X] - y[PEDESTAL_X[0]]) * theta.cos()
            + (y[ROTOR_Y] - y[PEDESTAL_Y[0]]) * theta.sin()
            - sim.get_real(var::BEARING_CLEARANCE).unwrap();
        let load_on_ball = sim.ball_loads(0).unwrap().forces()[ball];
        assert_eq!(
            load_on_ball, 0.0,
            "ball {ball} over the defect at t = {middle} carries {load_on_ball} N"
        );
        let lost_load = contact_stiffness * nominal_deformation.max(0.0).powf(1.5);
        // (c) The response over the next 40 µs against the defect-free run.
        let mut response: f64 = 0.0;
        for _ in 0..40 {
            for s in [&mut sim, &mut healthy] {
                s.do_step(h).unwrap();
            }
            let difference = sim.get_real(var::RESONATOR1_AY).unwrap()
                - healthy.get_real(var::RESONATOR1_AY).unwrap();
            response = response.max(difference.abs());
        }
        if lost_load > 0.05 {
            loaded_passages += 1;
            responses.push(response / lost_load);
        }
    }
    // (a) Every entry and exit edge ended a solver step.
    let stats = sim.solver_stats();
    eprintln!(
        "{} passages, {loaded_passages} loaded; solver: {} entries, {} exits, {} steps; response per newton lost: {:?}",
        passages.len(),
        stats.defect_entries,
        stats.defect_exits,
        stats.accepted_steps,
        responses
    );
    assert_eq!(stats.defect_entries as usize, passages.len());
    assert_eq!(stats.defect_exits as usize, passages.len());
    // A loaded ball loses contact just after the leading edge and regains
    // it just before the trailing edge; steps end on both points.
    assert!(
        stats.contact_switches as usize >= 2 * loaded_passages,
        "{stats:?}"
    );
    assert!(
        stats.contact_switches as usize <= 2 * passages.len(),
        "{stats:?}"
    );
    assert!(
        loaded_passages >= 10,
        "the rotating load zone covers the defect in many passages"
    );
    let mut sorted = responses.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[sorted.len() / 2];
    for (k, r) in responses.iter().enumerate() {
        assert!(
            *r > 0.7 * median,
            "loaded passage {k}: response {r} (median {median}) m/s² per N"
        );
    }
}
