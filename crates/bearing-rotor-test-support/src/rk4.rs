//! Classical fixed-step RK4, written independently of the crate's adaptive
//! solvers: the reference of the accuracy tests, and the literature's
//! baseline in the `fmu_speed` benchmark.

use bearing_rotor::model::{Inputs, Model, Outputs, State};
use bearing_rotor::solver::{OdeSystem, RotorBearingSystem};

/// Integrates the model with the inputs held from (0, `start`) at the fixed
/// step `h`, handing `sample` the outputs after every `substeps` steps,
/// `samples` times.
pub fn rk4_sampled(
    model: &Model,
    inputs: Inputs,
    start: State,
    h: f64,
    substeps: usize,
    samples: usize,
    mut sample: impl FnMut(&Outputs),
) {
    let system = RotorBearingSystem::new(model.clone(), inputs);
    let (mut k1, mut k2, mut k3, mut k4) = (
        State::zeros(),
        State::zeros(),
        State::zeros(),
        State::zeros(),
    );
    let mut y = start;
    let mut t = 0.0;
    for _ in 0..samples {
        for _ in 0..substeps {
            system.derivatives(t, &y, &mut k1);
            system.derivatives(t + h / 2.0, &(y + (h / 2.0) * k1), &mut k2);
            system.derivatives(t + h / 2.0, &(y + (h / 2.0) * k2), &mut k3);
            system.derivatives(t + h, &(y + h * k3), &mut k4);
            y += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            t += h;
        }
        sample(&model.outputs(t, &y, &inputs));
    }
}
