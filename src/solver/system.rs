//! What an integrator needs to know about the system it integrates.

use crate::model::state::{CAGE_ANGLE, RESONATOR_DEFLECTION, SHAFT_ANGLE, STATE_COUNT, VELOCITY};
use crate::model::{EdgeCrossing, Inputs, Model, State};

use super::error_scale::ErrorScale;
use super::linear_part::LinearPart;

/// A first-order system dy/dt = f(t, y) with known non-smooth points.
pub trait OdeSystem {
    /// f(t, y) into `dy`.
    fn derivatives(&self, t: f64, y: &State, dy: &mut State);

    /// The time from `t` to the first point in (0, `horizon`] where the
    /// right-hand side stops being smooth, if any.
    fn next_discontinuity(&self, t: f64, y: &State, horizon: f64) -> Option<(f64, EdgeCrossing)>;

    /// How the error of each state is measured: against an absolute size,
    /// against the state itself, or both.
    fn error_scale(&self) -> &ErrorScale;
}

/// The rotor-bearing model together with the inputs held over a step.
#[derive(Debug, Clone)]
pub struct RotorBearingSystem {
    pub model: Model,
    pub inputs: Inputs,
    error_scale: ErrorScale,
    /// The same for the exponential integrator (see [`SplitSystem`]).
    split_error_scale: ErrorScale,
    /// The supports, for the exponential integrator.
    linear: LinearPart,
}

/// Displacement size under which errors are measured absolutely [m]:
/// a hundredth of the contact deformation under the paper's loads (~1.8 µm).
const DISPLACEMENT_SCALE_M: f64 = 1e-8;

/// The resonator acceleration at which the resonator's error is measured
/// [m/s²], absolutely. The 8–20 kHz band that carries the fault impulses
/// can be a thousandth of the raw acceleration (~2e-4 m/s² rms under
/// ~0.65 m/s² of unbalance response on the vertical spindle at 1000 rad/s),
/// and the raw deflection is mostly the resonator following its pedestal
/// quasi-statically. Measured against the deflection itself (as first
/// built) or against the pedestal's force level, the error control let the
/// band be wrong by 1–4 % while the raw signal was right to 1e-5; measured
/// at this fixed size, the band error of the benchmark cases is ~0.3 % at
/// the default tolerance, and it scales with tolerance × this size.
const RESONATOR_ACCELERATION_SCALE: f64 = 3e-3;

impl RotorBearingSystem {
    /// Wraps a model; the error scales follow from its stiffnesses and masses.
    pub fn new(model: Model, inputs: Inputs) -> Self {
        let p = model.parameters();
        let mut scale = ErrorScale::mixed(State::from_element(DISPLACEMENT_SCALE_M));
        let stiffest_pedestal = p
            .supports
            .iter()
            .map(|s| s.pedestal_stiffness)
            .fold(0.0, f64::max);
        let heaviest_pedestal = p
            .supports
            .iter()
            .map(|s| s.pedestal_mass_kg)
            .fold(0.0, f64::max);
        // Rotor and pedestal velocities: displacement scale times the pedestal frequency.
        let pedestal_rate = (stiffest_pedestal / heaviest_pedestal).sqrt();
        for i in 0..8 {
            scale.absolute[i + VELOCITY] = DISPLACEMENT_SCALE_M * pedestal_rate;
        }
        // A resonator deflection r shows as the acceleration ω_r² r of the
        // resonance band that envelope analysis reads: measure it, only
        // absolutely, at the deflection of a band signal of
        // RESONATOR_ACCELERATION_SCALE, and its rate at the same amplitude
        // at the resonator's own frequency.
        for (i, s) in p.supports.iter().enumerate() {
            let r = RESONATOR_DEFLECTION[i];
            let resonator_rate = (s.resonator_stiffness / s.resonator_mass_kg).sqrt();
            scale.absolute[r] = RESONATOR_ACCELERATION_SCALE / (resonator_rate * resonator_rate);
            scale.absolute[r + VELOCITY] = scale.absolute[r] * resonator_rate;
            scale.relative[r] = 0.0;
            scale.relative[r + VELOCITY] = 0.0;
        }
        scale.absolute[SHAFT_ANGLE] = 1.0;
        scale.absolute[CAGE_ANGLE] = 1.0;
        // The exponential integrator carries the resonators' own motion
        // exactly; their error there is only what the contact forces pass
        // on through the pedestals, measured like the pedestals' own: at the
        // pedestal's force level and against the deflection itself.
        let mut split_scale = scale;
        for (i, s) in p.supports.iter().enumerate() {
            let r = RESONATOR_DEFLECTION[i];
            let resonator_rate = (s.resonator_stiffness / s.resonator_mass_kg).sqrt();
            split_scale.absolute[r] =
                DISPLACEMENT_SCALE_M * s.pedestal_stiffness / s.resonator_stiffness;
            split_scale.absolute[r + VELOCITY] = split_scale.absolute[r] * resonator_rate;
            split_scale.relative[r] = 1.0;
            split_scale.relative[r + VELOCITY] = 1.0;
        }
        debug_assert_eq!(scale.absolute.len(), STATE_COUNT);
        RotorBearingSystem {
            linear: LinearPart::of_supports(p),
            model,
            inputs,
            error_scale: scale,
            split_error_scale: split_scale,
        }
    }
}

impl OdeSystem for RotorBearingSystem {
    #[inline]
    fn derivatives(&self, t: f64, y: &State, dy: &mut State) {
        self.model.derivatives(t, y, &self.inputs, dy);
    }

    fn next_discontinuity(&self, t: f64, y: &State, horizon: f64) -> Option<(f64, EdgeCrossing)> {
        self.model.next_defect_edge(t, y, &self.inputs, horizon)
    }

    fn error_scale(&self) -> &ErrorScale {
        &self.error_scale
    }
}

/// A system split into a constant linear part and the rest.
pub trait SplitSystem: OdeSystem {
    /// L; N(t, y) = f(t, y) − L y.
    fn linear_part(&self) -> &LinearPart;

    /// How the exponential integrator measures errors, where it differs
    /// from [`OdeSystem::error_scale`] because L is integrated exactly.
    fn split_error_scale(&self) -> &ErrorScale {
        self.error_scale()
    }
}

impl SplitSystem for RotorBearingSystem {
    fn linear_part(&self) -> &LinearPart {
        &self.linear
    }

    fn split_error_scale(&self) -> &ErrorScale {
        &self.split_error_scale
    }
}
