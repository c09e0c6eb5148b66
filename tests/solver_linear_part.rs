//! The linear part L of the exponential integrator's split
//! (`solver::linear_part`) for the supports of the variable table's start
//! values (built through `Simulation`): the remainder f − L y does not
//! depend on the pedestal and resonator states while no ball touches, and
//! the operator e^{hL} matches its Taylor series.

use bearing_rotor::model::state::{
    State, CAGE_ANGLE, PEDESTAL_X, PEDESTAL_Y, RESONATOR_DEFLECTION, ROTOR_X, VELOCITY,
};
use bearing_rotor::model::Inputs;
use bearing_rotor::solver::linear_part::{LinearPart, Operator, StepOperators};
use bearing_rotor::Simulation;

#[test]
fn the_remainder_does_not_depend_on_the_supports() {
    // Rotor concentric and clearance > 0: no ball touches, so f − L y
    // must not change when any pedestal or resonator state does.
    let mut sim = Simulation::new();
    let model = sim.model().unwrap().clone();
    assert!(model.parameters().bearing.clearance_m > 1e-7);
    let linear = LinearPart::of_supports(model.parameters());
    assert_eq!(linear.rejected_blocks(), 0);
    assert!(
        linear.spectral_radius() > 9e4,
        "{}",
        linear.spectral_radius()
    );
    let inputs = Inputs::held(20.0, [0.0; 2]);
    let remainder = |y: &State| {
        let mut f = State::zeros();
        model.derivatives(0.0, y, &inputs, &mut f);
        f - linear.apply(y)
    };
    let mut y = State::zeros();
    y[CAGE_ANGLE] = 0.3;
    y[ROTOR_X + VELOCITY] = 1e-4;
    let base = remainder(&y);
    for i in 0..2 {
        for (state, size) in [
            (PEDESTAL_X[i], 1e-9),
            (PEDESTAL_Y[i], 1e-9),
            (RESONATOR_DEFLECTION[i], 1e-10),
            (PEDESTAL_X[i] + VELOCITY, 1e-5),
            (PEDESTAL_Y[i] + VELOCITY, 1e-5),
            (RESONATOR_DEFLECTION[i] + VELOCITY, 1e-5),
        ] {
            let mut moved = y;
            moved[state] += size;
            let change = (remainder(&moved) - base).amax();
            let f_size = linear.apply(&moved).amax();
            assert!(
                change <= 1e-12 * f_size,
                "state {state}: {change:e} of {f_size:e}"
            );
        }
    }
}

#[test]
fn exponential_matches_its_taylor_series() {
    let sim = Simulation::new();
    let linear = LinearPart::of_supports(sim.clone().model().unwrap().parameters());
    let mut ops = StepOperators::empty();
    // |hλ| ≈ 0.09 for the resonator.
    let h = 1e-6;
    linear.operators(h, &mut ops);
    // Physical sizes: displacements 1e-6 m, velocities 1e-3 m/s.
    let mut v = State::zeros();
    for (i, x) in v.iter_mut().enumerate() {
        *x = (1.0 + i as f64)
            * if (VELOCITY..2 * VELOCITY).contains(&i) {
                1e-3
            } else {
                1e-6
            };
    }
    // e^{hL} v against the Taylor series I + hL + (hL)²/2 + (hL)³/6 + …
    let mut term = v;
    let mut series = v;
    for k in 1..30 {
        term = linear.apply(&term) * (h / k as f64);
        series += term;
    }
    let exp = linear.combine(&ops, &[(Operator::Exponential, &v)]);
    // The floor is the conditioning of the eigenvectors in mixed units
    // (positions and velocities differ by |λ| ~ 1e5): about 1e-9 of the
    // largest component, far below the solver tolerances used.
    let error = (exp - series).amax();
    assert!(error < 1e-9 * series.amax(), "{error:e}");
}
