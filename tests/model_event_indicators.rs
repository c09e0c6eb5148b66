//! The event indicators of `model::event_indicators` for the variable
//! table's start values (built through `Simulation`, without unbalance;
//! the table's outer-race defect on bearing 1): absent defects give
//! constant indicators, the leading- and trailing-edge indicators vanish
//! exactly when a ball sits on an edge, and the contact indicator is
//! continuous and changes sign exactly where the ball over the defect
//! loses or regains contact.

use bearing_rotor::model::angle::wrap_to_turn;
use bearing_rotor::model::event_indicators::{indicator_of, IndicatorKind, EVENT_INDICATOR_COUNT};
use bearing_rotor::model::state::{State, CAGE_ANGLE, ROTOR_Y};
use bearing_rotor::model::Model;
use bearing_rotor::Simulation;
use std::f64::consts::TAU;

fn weight_outer() -> Model {
    let mut sim = Simulation::new();
    sim.set_by_name("unbalance.mass", 0.0).unwrap();
    sim.model().unwrap().clone()
}

#[test]
fn absent_defects_give_constant_indicators() {
    let model = weight_outer();
    let mut z = [0.0; EVENT_INDICATOR_COUNT];
    let mut y = State::zeros();
    y[CAGE_ANGLE] = 1.234;
    model.event_indicators(&y, &mut z);
    assert!(z[3..].iter().all(|&x| x == 1.0), "{z:?}");
    assert!(z[0] != 1.0 && z[1] != 1.0);
    assert_eq!(indicator_of(5), (1, IndicatorKind::Contact));
    assert_eq!(indicator_of(6), (2, IndicatorKind::LeadingEdge));
}

#[test]
fn entry_and_exit_vanish_on_the_edges() {
    let model = weight_outer();
    let d = model.active_defects()[0];
    let balls = model.balls().count();
    let mut z = [0.0; EVENT_INDICATOR_COUNT];
    let mut y = State::zeros();
    for j in 0..balls {
        let offset = TAU * j as f64 / balls as f64;
        // Ball j on the leading edge, then on the trailing edge.
        y[CAGE_ANGLE] = d.defect.angle_rad - offset + 3.0 * TAU;
        model.event_indicators(&y, &mut z);
        assert!(z[0].abs() < 1e-12 && z[1].abs() > 1e-4, "{j}: {z:?}");
        y[CAGE_ANGLE] += d.defect.width_rad;
        model.event_indicators(&y, &mut z);
        assert!(z[1].abs() < 1e-12 && z[0].abs() > 1e-4, "{j}: {z:?}");
    }
}

/// Sweeping the cage angle over a turn with a loaded rotor: the contact
/// indicator has no jump (steps of the sweep change it by little), and
/// it changes sign exactly where the force of the ball over the defect
/// switches.
#[test]
fn the_contact_indicator_is_continuous_and_marks_the_switches() {
    let model = weight_outer();
    let d = model.active_defects()[0];
    let mut y = State::zeros();
    y[ROTOR_Y] = -1.3e-5;
    let mut z = [0.0; EVENT_INDICATOR_COUNT];
    let n = 2_000_000;
    let mut previous: Option<f64> = None;
    let mut crossings = 0;
    let mut largest_jump: f64 = 0.0;
    for k in 0..=n {
        y[CAGE_ANGLE] = d.defect.angle_rad - 0.3 + TAU * k as f64 / n as f64;
        model.event_indicators(&y, &mut z);
        if let Some(p) = previous {
            largest_jump = largest_jump.max((z[2] - p).abs());
            if (p > 0.0) != (z[2] > 0.0) {
                crossings += 1;
                // Within the defect of some ball: the dip is what unloads it.
                let u = y[CAGE_ANGLE] - d.defect.angle_rad;
                let spacing = TAU / 8.0;
                let r = wrap_to_turn(u) % spacing;
                assert!(r < d.defect.width_rad, "crossing outside the defect at {u}");
            }
        }
        previous = Some(z[2]);
    }
    // Each of the 8 balls passes the defect, near the bottom of the load
    // zone, loaded: it loses and regains contact there.
    assert_eq!(crossings, 16);
    // A 1 mm dip swept in 3e-6 rad steps: at most h π/φ_d · step.
    let step = TAU / n as f64;
    assert!(
        largest_jump <= 1.01 * d.defect.depth_m * std::f64::consts::PI / d.defect.width_rad * step,
        "{largest_jump}"
    );
}
