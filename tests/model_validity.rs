//! Where the model stops describing a real bearing (`model::validity`),
//! for the variable table's start values (built through `Simulation`):
//! the largest ball deformation is that of the ball below the rotor, and a
//! deformation past a hundredth of the ball diameter is reported, with a
//! message that says where and how much.

use bearing_rotor::model::state::{State, CAGE_ANGLE, ROTOR_Y};
use bearing_rotor::model::validity::DEFORMATION_LIMIT_OF_DIAMETER;
use bearing_rotor::model::Model;
use bearing_rotor::Simulation;
use std::f64::consts::FRAC_PI_2;

/// The table's defaults (7.2 mm balls, 10 µm clearance), with ball 0
/// straight below the rotor.
fn rotor_lowered_by(depth_past_clearance: f64) -> (Model, State) {
    let mut sim = Simulation::new();
    let model = sim.model().unwrap().clone();
    let mut y = State::zeros();
    y[CAGE_ANGLE] = -FRAC_PI_2;
    y[ROTOR_Y] = -(model.parameters().bearing.clearance_m + depth_past_clearance);
    (model, y)
}

#[test]
fn the_largest_deformation_is_that_of_the_ball_below_the_rotor() {
    let (model, y) = rotor_lowered_by(1e-6);
    for deformation in model.largest_deformations(&y) {
        assert!((deformation - 1e-6).abs() < 1e-15, "{deformation}");
    }
    assert_eq!(model.overload(0.0, &y), None);
    let (model, y) = rotor_lowered_by(-1e-6);
    assert_eq!(model.largest_deformations(&y), [0.0; 2]);
}

#[test]
fn a_deformation_past_a_hundredth_of_the_ball_is_reported() {
    let limit = DEFORMATION_LIMIT_OF_DIAMETER * 0.0072;
    let (model, y) = rotor_lowered_by(0.99 * limit);
    assert_eq!(model.overload(0.25, &y), None);
    let (model, y) = rotor_lowered_by(2.0 * limit);
    let overload = model.overload(0.25, &y).expect("past the limit");
    assert_eq!(overload.bearing, 0);
    assert_eq!(overload.time, 0.25);
    assert!((overload.deformation_m - 2.0 * limit).abs() < 1e-12);
    assert!((overload.limit_m - limit).abs() < 1e-18);
    let message = overload.to_string();
    for needle in [
        "t = 0.25 s",
        "bearing 1",
        "1.440e-4 m",
        "7.200e-5 m",
        "load.Fy",
    ] {
        assert!(message.contains(needle), "{needle}: {message}");
    }
}
