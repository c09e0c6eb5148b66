//! The right-hand side of Eq. 4 and the outputs of `model::equations`,
//! for models built from the variable table's start values (through
//! `Simulation`): the bearing forces are the sum of the ball loads
//! whichever bearing has the defect, a ball defect alone moves them, the outputs reconstruct the bearing
//! forces, and a force rate enters the rotor acceleration.

use bearing_rotor::model::state::{
    State, CAGE_ANGLE, PEDESTAL_X, PEDESTAL_Y, RESONATOR_DEFLECTION, ROTOR_X, ROTOR_Y, VELOCITY,
};
use bearing_rotor::model::{Inputs, Model};
use bearing_rotor::Simulation;

/// The resultant [x, y] of bearing `bearing`'s ball loads in state `y`:
/// what its bearing force must be.
fn ball_load_sum(model: &Model, y: &State, bearing: usize) -> [f64; 2] {
    let loads = model.ball_loads(y, bearing);
    let mut sum = [0.0; 2];
    for (q, angle) in loads.forces().iter().zip(loads.angle_rad) {
        sum[0] += q * angle.cos();
        sum[1] += q * angle.sin();
    }
    sum
}

/// The bearing forces equal the sum of the ball loads (which go through
/// every bearing's windows) with the defect on either bearing or both;
/// the forces skip the windows of a bearing without a defect.
#[test]
fn bearing_forces_sum_the_ball_loads_whichever_bearing_has_the_defect() {
    for defects in [
        &["bearing2.outer"][..],
        &["bearing1.inner", "bearing2.outer"],
    ] {
        let mut sim = Simulation::new();
        for name in defects {
            sim.set_by_name(&format!("{name}.depth"), 2e-6).unwrap();
            sim.set_by_name(&format!("{name}.width"), 0.6).unwrap();
            sim.set_by_name(&format!("{name}.angle"), 4.4).unwrap();
        }
        let model = sim.model().unwrap().clone();
        let mut y = State::zeros();
        y[ROTOR_Y] = -1.3e-5;
        y[ROTOR_X] = 1e-6;
        let mut changed = 0;
        for k in 0..40 {
            y[CAGE_ANGLE] = k as f64 * 0.05;
            let forces = model.bearing_forces(&y);
            for (bearing, force) in forces.iter().enumerate() {
                let sum = ball_load_sum(&model, &y, bearing);
                for axis in 0..2 {
                    assert!(
                        (force[axis] - sum[axis]).abs() <= 1e-9 * (1.0 + sum[axis].abs()),
                        "{defects:?}, bearing {bearing}, cage {}: {force:?} vs {sum:?}",
                        y[CAGE_ANGLE]
                    );
                }
            }
            // The defect on bearing 2 takes load off some ball at some
            // angle (the pedestals are at rest: r is the rotor's position).
            let healthy = model.balls().restoring_forces(
                &model.parameters().bearing,
                [(y[CAGE_ANGLE].cos(), y[CAGE_ANGLE].sin()); 2],
                [[y[ROTOR_X], y[ROTOR_Y]]; 2],
            );
            if (forces[1][1] - healthy[1][1]).abs() > 1e-3 {
                changed += 1;
            }
        }
        assert!(
            changed > 0,
            "{defects:?}: the defect never touched a loaded ball"
        );
    }
}

/// A defect on ball 0 with no race defect anywhere still reaches the
/// bearing forces (the equations of motion), not only the ball loads: the
/// forces equal the ball loads' sum, the defective bearing's force leaves
/// the healthy one wherever the spin phase is in a window, and the other
/// bearing's force is the healthy one exactly.
#[test]
fn a_ball_defect_alone_reaches_the_bearing_forces() {
    for bearing in [0, 1] {
        let mut sim = Simulation::new();
        sim.set_by_name("bearing1.outer.depth", 0.0).unwrap();
        let name = format!("bearing{}.ball", bearing + 1);
        sim.set_by_name(&format!("{name}.depth"), 2e-6).unwrap();
        sim.set_by_name(&format!("{name}.width"), 0.6).unwrap();
        let model = sim.model().unwrap().clone();
        assert!(model.active_defects().is_empty());
        let mut in_window = 0;
        for k in 0..200 {
            let cage = k as f64 * 0.013;
            let mut y = State::zeros();
            y[CAGE_ANGLE] = cage;
            // The rotor pressed towards ball 0 by 1.3e-5 m: ball 0 carries
            // 3e-6 m of deformation, more than the dip takes off.
            y[ROTOR_X] = 1.3e-5 * cage.cos();
            y[ROTOR_Y] = 1.3e-5 * cage.sin();
            let forces = model.bearing_forces(&y);
            let healthy = model.balls().restoring_forces(
                &model.parameters().bearing,
                [(cage.cos(), cage.sin()); 2],
                [[y[ROTOR_X], y[ROTOR_Y]]; 2],
            );
            let other = 1 - bearing;
            for axis in 0..2 {
                assert!(
                    (forces[other][axis] - healthy[other][axis]).abs() <= 1e-12 * 50.0,
                    "bearing {other} without a defect: {:?} vs {:?}",
                    forces[other],
                    healthy[other]
                );
            }
            let sum = ball_load_sum(&model, &y, bearing);
            for axis in 0..2 {
                assert!(
                    (forces[bearing][axis] - sum[axis]).abs() <= 1e-9 * (1.0 + sum[axis].abs()),
                    "bearing {bearing}, cage {cage}: {:?} vs the ball loads' {sum:?}",
                    forces[bearing]
                );
            }
            // Ball 0 loses K_c (δ^1.5 − (δ − d)^1.5) along its direction,
            // d = h sin(π u/φ) the dip at u = ψ mod π (0 outside [0, φ)).
            let u = model
                .ball_spin_phase(&y, bearing)
                .unwrap()
                .rem_euclid(std::f64::consts::PI);
            let dip = if u < 0.6 {
                in_window += 1;
                2e-6 * (std::f64::consts::PI * u / 0.6).sin()
            } else {
                0.0
            };
            let geometry = &model.parameters().bearing;
            let deformation = 1.3e-5 - geometry.clearance_m;
            let expected = geometry.contact_stiffness
                * (deformation.powf(1.5) - (deformation - dip).powf(1.5));
            let lost = (healthy[bearing][0] - forces[bearing][0])
                .hypot(healthy[bearing][1] - forces[bearing][1]);
            assert!(
                (lost - expected).abs() <= 1e-8 * (1.0 + expected),
                "bearing {bearing}, u {u}: lost {lost} N, expected {expected} N"
            );
        }
        assert!(in_window > 10, "{in_window} samples in a window");
    }
}

#[test]
fn outputs_reconstruct_the_bearing_forces() {
    let sim = Simulation::new();
    let mut model_sim = sim.clone();
    let model = model_sim.model().unwrap().clone();
    let mut y = State::zeros();
    y[ROTOR_Y] = -1.3e-5;
    y[ROTOR_X] = 2e-6;
    y[PEDESTAL_Y[0]] = -1e-6;
    y[RESONATOR_DEFLECTION[0]] = 1e-9;
    y[RESONATOR_DEFLECTION[0] + VELOCITY] = -3e-5;
    y[PEDESTAL_X[1] + VELOCITY] = 1e-3;
    y[CAGE_ANGLE] = 0.3;
    let inputs = Inputs::held(20.0, [0.0; 2]);
    let direct = model.bearing_forces(&y);
    let out = model.outputs(0.0, &y, &inputs);
    for (reconstructed, exact) in out
        .bearing_force
        .iter()
        .flatten()
        .zip(direct.iter().flatten())
    {
        assert!((reconstructed - exact).abs() < 1e-12 * (1.0 + exact.abs()));
    }
    assert!(direct[0][1] < -1.0, "bearing 1 is loaded: {direct:?}");
}

#[test]
fn a_force_rate_enters_the_rotor_acceleration() {
    let mut sim = Simulation::new();
    let model = sim.model().unwrap().clone();
    let y = State::zeros();
    let mut held = State::zeros();
    let mut ramped = State::zeros();
    let mut inputs = Inputs::held(20.0, [0.0, 10.0]);
    model.derivatives(0.5, &y, &inputs, &mut held);
    inputs.force_rate = [0.0, 8.0];
    model.derivatives(0.5, &y, &inputs, &mut ramped);
    let mass = model.parameters().rotor.mass_kg;
    let dv = ramped[ROTOR_Y + VELOCITY] - held[ROTOR_Y + VELOCITY];
    assert!((dv - 8.0 * 0.5 / mass).abs() < 1e-12, "{dv}");
    assert_eq!(ramped[ROTOR_X + VELOCITY], held[ROTOR_X + VELOCITY]);
}
