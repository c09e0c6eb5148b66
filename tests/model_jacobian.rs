//! The exact Jacobian of `model::jacobian` for models built from the
//! variable table's start values (through `Simulation`): it matches
//! Richardson-extrapolated central differences of the right-hand side,
//! with defects on both bearings and with cage slip, and every non-zero
//! lies in the structure that modelDescription.xml declares
//! (`model::structure`).

use bearing_rotor::model::jacobian::INPUT_COUNT;
use bearing_rotor::model::state::{
    State, CAGE_ANGLE, PEDESTAL_X, PEDESTAL_Y, RESONATOR_DEFLECTION, ROTOR_X, ROTOR_Y, SHAFT_ANGLE,
    STATE_COUNT, VELOCITY,
};
use bearing_rotor::model::{Inputs, Model};
use bearing_rotor::Simulation;

/// Central differences of `derivatives` against the Jacobian, entry
/// by entry: the worst relative error over the entries that stand out
/// of the difference quotient's rounding noise, and the number of
/// entries checked. Panics on an entry off by more than 1e-6 relative
/// plus that noise.
fn check(model: &Model, y: &State, inputs: &Inputs) -> (f64, usize) {
    let j = model.jacobian(0.3, y, inputs);
    let (mut worst, mut checked): (f64, usize) = (0.0, 0);
    for k in 0..STATE_COUNT {
        let h = match k {
            SHAFT_ANGLE | CAGE_ANGLE => 1e-7,
            k if k >= VELOCITY => 1e-6,
            _ => 1e-11,
        };
        // Central differences at h and h/2, Richardson-extrapolated
        // (error O(h⁴)): the Hertz law's δ^{1/2} curves sharply for a
        // lightly loaded ball.
        let central = |h: f64| {
            let (mut plus, mut minus) = (*y, *y);
            plus[k] += h;
            minus[k] -= h;
            let (mut fp, mut fm) = (State::zeros(), State::zeros());
            model.derivatives(0.3, &plus, inputs, &mut fp);
            model.derivatives(0.3, &minus, inputs, &mut fm);
            ((fp - fm) / (2.0 * h), fp.abs().sup(&fm.abs()))
        };
        let (coarse, size) = central(h);
        let (fine, _) = central(0.5 * h);
        for row in 0..STATE_COUNT {
            let fd = (4.0 * fine[row] - coarse[row]) / 3.0;
            let exact = j.states[(row, k)];
            let noise = 1e4 * f64::EPSILON * size[row] / h;
            let error = (fd - exact).abs();
            assert!(
                error <= 1e-6 * exact.abs() + noise,
                "d f[{row}] / d y[{k}]: exact {exact}, differences {fd}"
            );
            if exact.abs() > 1e3 * noise {
                worst = worst.max(error / exact.abs());
                checked += 1;
            }
        }
    }
    (worst, checked)
}

#[test]
fn jacobian_matches_central_differences() {
    let mut sim = Simulation::new();
    sim.set_by_name("bearing1.inner.depth", 2e-6).unwrap();
    sim.set_by_name("bearing1.inner.width", 0.4).unwrap();
    sim.set_by_name("bearing2.outer.depth", 3e-6).unwrap();
    sim.set_by_name("bearing2.outer.width", 0.5).unwrap();
    let model = sim.model().unwrap().clone();
    let mut inputs = Inputs::held(35.0, [3.0, -7.0]);
    inputs.speed_rate = 40.0;
    let mut y = State::zeros();
    y[ROTOR_X] = 2e-6;
    y[ROTOR_Y] = -1.4e-5;
    y[PEDESTAL_Y[0]] = -1e-6;
    y[PEDESTAL_X[1]] = 3e-7;
    y[RESONATOR_DEFLECTION[0]] = 2e-10;
    y[ROTOR_X + VELOCITY] = 1e-4;
    let (mut worst, mut checked): (f64, usize) = (0.0, 0);
    for k in 0..40 {
        y[CAGE_ANGLE] = 0.05 + 0.157 * k as f64;
        y[SHAFT_ANGLE] = 0.3 + 0.411 * k as f64;
        let (w, c) = check(&model, &y, &inputs);
        worst = worst.max(w);
        checked += c;
    }
    // The input columns (ω_s, F_x, F_y), linear in the forces.
    let j = model.jacobian(0.3, &y, &inputs);
    for m in 0..INPUT_COUNT {
        let h = 1e-4;
        let shifted = |sign: f64| {
            let mut u = inputs;
            match m {
                0 => u.speed_rad_s += sign * h,
                _ => u.force_n[m - 1] += sign * h,
            }
            let mut f = State::zeros();
            model.derivatives(0.3, &y, &u, &mut f);
            f
        };
        let fd = (shifted(1.0) - shifted(-1.0)) / (2.0 * h);
        for row in 0..STATE_COUNT {
            let exact = j.inputs[(row, m)];
            assert!(
                (fd[row] - exact).abs() <= 1e-7 * exact.abs() + 1e-9,
                "d f[{row}] / d u[{m}]: exact {exact}, differences {}",
                fd[row]
            );
        }
    }
    println!(
        "Jacobian vs central differences: worst relative error {worst:e} over {checked} entries"
    );
    assert!(checked > 40 * 60, "{checked}");
    assert!(worst < 1e-6, "{worst}");
}

#[test]
fn jacobian_matches_central_differences_with_cage_slip() {
    let mut sim = Simulation::new();
    sim.set_by_name("bearing.slip", 0.05).unwrap();
    sim.set_by_name("bearing1.outer.depth", 3e-6).unwrap();
    sim.set_by_name("bearing1.outer.width", 0.5).unwrap();
    let model = sim.model().unwrap().clone();
    let inputs = Inputs::held(35.0, [3.0, -7.0]);
    let spacing = std::f64::consts::TAU / model.parameters().bearing.ball_count as f64;
    let mut y = State::zeros();
    y[ROTOR_X] = 2e-6;
    y[ROTOR_Y] = -1.4e-5;
    let (mut worst, mut checked): (f64, usize) = (0.0, 0);
    for k in 0..40 {
        // Between the slip knots (every ball spacing of θ_c), where
        // the slipped cage angle is linear in θ_c.
        y[CAGE_ANGLE] = (k as f64 + 0.37) * spacing;
        y[SHAFT_ANGLE] = 0.3 + 0.411 * k as f64;
        let (w, c) = check(&model, &y, &inputs);
        worst = worst.max(w);
        checked += c;
    }
    println!("with slip: worst relative error {worst:e} over {checked} entries");
    assert!(checked > 40 * 30, "{checked}");
    assert!(worst < 1e-6, "{worst}");
}

/// Every non-zero of the Jacobian lies in the structure that
/// modelDescription.xml declares (`model::structure`).
#[test]
fn non_zeros_lie_in_the_declared_structure() {
    use bearing_rotor::model::structure;
    let mut sim = Simulation::new();
    sim.set_by_name("bearing2.inner.depth", 2e-6).unwrap();
    sim.set_by_name("bearing2.inner.width", 0.6).unwrap();
    sim.set_by_name("rotor.stiffness", 1e6).unwrap();
    let model = sim.model().unwrap().clone();
    let mut inputs = Inputs::held(50.0, [1.0, 2.0]);
    inputs.speed_rate = 3.0;
    let mut y = State::zeros();
    y[ROTOR_Y] = -1.5e-5;
    y[ROTOR_X] = 1e-6;
    for k in 0..30 {
        y[CAGE_ANGLE] = 0.21 * k as f64;
        y[SHAFT_ANGLE] = 0.37 * k as f64;
        let j = model.jacobian(0.0, &y, &inputs);
        for row in 0..STATE_COUNT {
            let declared = structure::derivative(row);
            for col in 0..STATE_COUNT {
                assert!(
                    j.states[(row, col)] == 0.0 || declared.has_state(col),
                    "d f[{row}] / d y[{col}] = {} is not declared",
                    j.states[(row, col)]
                );
            }
            for m in 0..INPUT_COUNT {
                assert!(
                    j.inputs[(row, m)] == 0.0 || declared.inputs & (1 << m) != 0,
                    "d f[{row}] / d u[{m}] is not declared"
                );
            }
        }
    }
}
