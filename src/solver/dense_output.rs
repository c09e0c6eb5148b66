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
    use crate::model::EdgeCrossing;
    use crate::solver::{DormandPrince, ErrorScale, Landing, OdeSystem, SolverSettings};

    /// x'' = −x in states 0 (x) and 8 (v): x = sin t, v = cos t.
    struct Oscillator(ErrorScale);

    impl OdeSystem for Oscillator {
        fn derivatives(&self, _: f64, y: &State, dy: &mut State) {
            dy.fill(0.0);
            dy[0] = y[8];
            dy[8] = -y[0];
        }
        fn next_discontinuity(&self, _: f64, _: &State, _: f64) -> Option<(f64, EdgeCrossing)> {
            None
        }
        fn error_scale(&self) -> &ErrorScale {
            &self.0
        }
    }

    /// The largest error of the extension of one step of size h from t = 0
    /// over nine interior points.
    fn interior_error(h: f64) -> f64 {
        let dense = one_step(h);
        (1..10)
            .map(|k| {
                let s = k as f64 * h / 10.0;
                let y = dense.at(s);
                (y[0] - s.sin()).abs().max((y[8] - s.cos()).abs())
            })
            .fold(0.0, f64::max)
    }

    /// The extension of one step of size h from t = 0 on the oscillator.
    fn one_step(h: f64) -> DenseOutput {
        let system = Oscillator(ErrorScale::mixed(State::from_element(1.0)));
        let mut memory = DormandPrince::new(SolverSettings {
            tolerance: 1.0,
            max_step: h,
        })
        .memory();
        memory.step = h;
        let mut solver = DormandPrince::from_memory(memory);
        let (mut t, mut y) = (0.0, State::zeros());
        y[8] = 1.0;
        // Past the target: one step of the largest size h.
        solver
            .advance(&system, &mut t, &mut y, 0.1 * h, Landing::Past)
            .unwrap();
        assert_eq!(t, h);
        *solver.dense_output()
    }

    #[test]
    fn the_extension_is_fourth_order_inside_the_step() {
        // Local error of a fourth-order interpolant: O(h^5), so halving h
        // divides it by about 32.
        let (coarse, fine) = (interior_error(0.2), interior_error(0.1));
        let ratio = coarse / fine;
        assert!(coarse < 1e-5, "error {coarse:e} at h = 0.2");
        assert!(ratio > 24.0 && ratio < 40.0, "error ratio {ratio}");
    }

    /// The largest error of the extension's derivative over nine interior
    /// points of one step of size h, and its largest mismatch at the two
    /// ends against f(t, y) there.
    fn derivative_errors(h: f64) -> (f64, f64) {
        let dense = one_step(h);
        let interior = (1..10)
            .map(|k| {
                let s = k as f64 * h / 10.0;
                let dy = dense.derivative_at(s);
                (dy[0] - s.cos()).abs().max((dy[8] + s.sin()).abs())
            })
            .fold(0.0, f64::max);
        let ends = [dense.start, dense.end()]
            .into_iter()
            .map(|t| {
                let (y, dy) = (dense.at(t), dense.derivative_at(t));
                (dy[0] - y[8]).abs().max((dy[8] + y[0]).abs())
            })
            .fold(0.0, f64::max);
        (interior, ends)
    }

    #[test]
    fn the_derivative_is_third_order_inside_and_exact_at_the_ends() {
        let ((coarse, coarse_ends), (fine, fine_ends)) =
            (derivative_errors(0.2), derivative_errors(0.1));
        // Error O(h^4) of a derivative of a fourth-order interpolant:
        // halving h divides it by about 16.
        let ratio = coarse / fine;
        assert!(coarse < 1e-4, "error {coarse:e} at h = 0.2");
        assert!(ratio > 12.0 && ratio < 20.0, "error ratio {ratio}");
        // At the ends it is f(t, y) of the step's own end points (k1, k7).
        assert!(
            coarse_ends < 1e-15 && fine_ends < 1e-15,
            "{coarse_ends:e} {fine_ends:e}"
        );
    }

    #[test]
    fn the_extension_meets_both_ends_of_the_step() {
        let system = Oscillator(ErrorScale::mixed(State::from_element(1.0)));
        let mut solver = DormandPrince::new(SolverSettings {
            tolerance: 1e-6,
            max_step: 0.0,
        });
        let (mut t, mut y) = (0.0, State::zeros());
        y[8] = 1.0;
        solver
            .advance(&system, &mut t, &mut y, 0.3, Landing::Past)
            .unwrap();
        let dense = solver.dense_output();
        assert!(t >= 0.3 && dense.end() == t);
        assert_eq!(dense.at(dense.end()), y);
        assert!(dense.covers(0.3));
    }

    #[test]
    fn the_weights_vanish_on_a_constant_derivative() {
        // y' = c is integrated exactly; the quartic must reduce to a line.
        assert!((D1 + D3 + D4 + D5 + D6 + D7).abs() < 1e-12);
    }
}
