//! The continuous extension of a Dormand–Prince step: a quartic in time
//! through both ends of the step, exact in the derivative at both ends and
//! fourth-order accurate inside (Hairer, Nørsett & Wanner, Solving ODEs I,
//! II.6, the dense output of DOPRI5; the coefficients d_i are Shampine's).
//!
//! It lets a step span several communication points: the state at each
//! point inside the step is read from the polynomial instead of ending a
//! step there, so at 50 kHz output the step size is set by accuracy (about
//! one step per two samples) rather than by the sampling rate.

use crate::model::State;

// The dense-output weights of the stages (d_2 = 0).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// y(t0 + θh) = r0 + θ(r1 + (1 − θ)(r2 + θ(r3 + (1 − θ) r4))) on [t0, t0 + h].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DenseOutput {
    pub start: f64,
    pub step: f64,
    pub coefficients: [State; 5],
}

/// The stages of one Dormand–Prince step (k2 has no dense weight).
pub struct Stages<'a> {
    pub k1: &'a State,
    pub k3: &'a State,
    pub k4: &'a State,
    pub k5: &'a State,
    pub k6: &'a State,
    pub k7: &'a State,
}

impl DenseOutput {
    /// No step yet: covers no time.
    pub fn none() -> Self {
        DenseOutput {
            start: 0.0,
            step: 0.0,
            coefficients: [State::zeros(); 5],
        }
    }

    /// The extension of the step of size `h` from (t0, y0) to y1.
    pub fn dormand_prince(t0: f64, h: f64, y0: &State, y1: &State, k: Stages) -> Self {
        let r1 = y1 - y0;
        let r2 = h * k.k1 - r1;
        let r3 = r1 - h * k.k7 - r2;
        let r4 = h * (D1 * k.k1 + D3 * k.k3 + D4 * k.k4 + D5 * k.k5 + D6 * k.k6 + D7 * k.k7);
        DenseOutput {
            start: t0,
            step: h,
            coefficients: [*y0, r1, r2, r3, r4],
        }
    }

    /// The end of the step it extends.
    pub fn end(&self) -> f64 {
        self.start + self.step
    }

    /// Whether `t` lies in the step.
    pub fn covers(&self, t: f64) -> bool {
        self.step > 0.0 && t >= self.start && t <= self.end()
    }

    /// The state at `t` (meant for t in the step).
    pub fn at(&self, t: f64) -> State {
        let theta = (t - self.start) / self.step;
        let rest = 1.0 - theta;
        let [r0, r1, r2, r3, r4] = &self.coefficients;
        r0 + theta * (r1 + rest * (r2 + theta * (r3 + rest * r4)))
    }

    /// The time derivative of [`DenseOutput::at`] at `t`: exact at both
    /// ends of the step (f(t0, y0) and f(t1, y1)), third-order inside.
    pub fn derivative_at(&self, t: f64) -> State {
        let theta = (t - self.start) / self.step;
        let rest = 1.0 - theta;
        let [_, r1, r2, r3, r4] = &self.coefficients;
        // p = θq, q = r1 + (1 − θ)s, s = r2 + θu, u = r3 + (1 − θ)r4.
        let u = r3 + rest * r4;
        let s = r2 + theta * u;
        let ds = u - theta * r4;
        let q = r1 + rest * s;
        let dq = rest * ds - s;
        (q + theta * dq) / self.step
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn the_weights_vanish_on_a_constant_derivative() {
        // y' = c is integrated exactly; the quartic must reduce to a line.
        assert!((D1 + D3 + D4 + D5 + D6 + D7).abs() < 1e-12);
    }
}
