//! An exponential Runge–Kutta integrator for y' = L y + N(t, y): the
//! fourth-order ETDRK4 of Cox & Matthews ("Exponential time differencing for
//! stiff systems", J. Comput. Phys. 176 (2002), eqs. 26–29), with an
//! embedded second-order solution for step-size control.
//!
//! L (the pedestals and resonators, `linear_part.rs`) is integrated exactly,
//! so the step is no longer bounded by the stability limit of the 14.8 kHz
//! resonator but by how fast N (the contact forces) changes. With L = 0 the
//! scheme is classical RK4. Steps end exactly at communication points and
//! at defect edges, as with Dormand–Prince.
//!
//! One step from u at t (N_u = N(t, u), all φ_k of hL, φ_k^½ of hL/2):
//!   a  = e^{hL/2} u + (h/2) φ_1^½ N_u
//!   b  = e^{hL/2} u + (h/2) φ_1^½ N_a
//!   c  = e^{hL/2} a + (h/2) φ_1^½ (2 N_b − N_u)
//!   u⁺ = e^{hL} u + h[(φ_1 − 3φ_2 + 4φ_3) N_u + 2(φ_2 − 2φ_3)(N_a + N_b)
//!                    + (4φ_3 − φ_2) N_c]
//! The error estimate is u⁺ minus the exponential trapezoidal rule
//! e^{hL} u + h(φ_1 − φ_2) N_u + h φ_2 N_c (order 2, Hochbruck & Ostermann,
//! Acta Numerica 2010, eq. 2.39 with c_2 = 1 and the stage c). Their
//! difference is 2h(2φ_3 − φ_2)(N_u − N_a − N_b + N_c); it uses only
//! stages already computed, so a rejected step costs 3 evaluations and an
//! accepted one 4 (the last is f at u⁺, which the next step and the outputs
//! reuse, as FSAL does for Dormand–Prince).

use crate::model::State;

use super::dense_output::DenseOutput;
use super::error_scale::ErrorScale;
use super::linear_part::{LinearPart, Operator, StepOperators};
use super::step_planner::{self, AdaptiveMethod, Landing, PlannedStep, StepEnd, StepperCore};
use super::system::SplitSystem;
use super::types::{SolverError, SolverMemory, SolverSettings, SolverStats};

// Step-size control for an error estimate of order h³ (Hairer, Nørsett &
// Wanner I, II.4 eq. 4.13, with q = 2).
const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
/// Growth per accepted step. The estimate is not smooth in h: through the
/// resonator's phase over the step (hω_r ≈ 6–20 here) it dips far below
/// its trend at some sizes, and growing by the h³ law from such a dip
/// overshoots, and the step is rejected. A slow growth rejects fewer
/// attempts for the same accepted steps (docs/design/EXPONENTIAL.md).
const MAX_FACTOR: f64 = 1.25;
const EXPONENT: f64 = 1.0 / 3.0;
/// |Δh| ρ(L) under which two step sizes share their operators.
const STEP_MATCH: f64 = 1e-9;
/// Steps chosen by the controller are rounded down to 2^(k/LADDER) so that
/// the φ-operators of a size repeat and come from the cache.
const LADDER: f64 = 8.0;
/// Cached ladder step sizes: a factor 2^(16/8) = 4 either side.
const LADDER_SLOTS: usize = 16;
/// Cached last steps to a communication point.
const TARGET_SLOTS: usize = 8;
const EDGE_SLOT: usize = TARGET_SLOTS;
const FIRST_LADDER_SLOT: usize = TARGET_SLOTS + 1;
/// First step when nothing is known yet [s].
const INITIAL_STEP: f64 = 1e-6;

/// The integrator and its workspace. Holds no heap memory; one per instance.
#[derive(Debug, Clone)]
pub struct Exponential {
    core: StepperCore,
    /// φ-operators of the last TARGET_SLOTS steps to a communication point
    /// (slots 0.., in turn: the last piece of an interval repeats whenever
    /// the controller's steps before it do), of the last step to a defect
    /// edge (slot EDGE_SLOT), and of the controller's steps, which lie on
    /// the ladder 2^(k/LADDER), in slot FIRST_LADDER_SLOT + k mod
    /// LADDER_SLOTS: a step size that repeats costs no φ-functions.
    operators: [StepOperators; FIRST_LADDER_SLOT + LADDER_SLOTS],
    /// The target slot to replace next.
    next_target_slot: usize,
}

impl Exponential {
    /// What the next steps depend on. The φ-operator cache is not part of
    /// it: a cached operator equals the one computed afresh, bit for bit.
    /// The controller has no memory beyond the step size.
    pub fn memory(&self) -> SolverMemory {
        SolverMemory {
            settings: self.core.settings,
            step: self.core.step,
            previous_error: 0.0,
            first_stage: self.core.first_stage,
            first_stage_valid: self.core.first_stage_valid,
            dense: DenseOutput::none(),
            stats: self.core.stats,
        }
    }

    /// The integrator continuing from `memory`, with an empty cache.
    pub fn from_memory(memory: SolverMemory) -> Self {
        Exponential {
            core: StepperCore {
                settings: memory.settings,
                step: memory.step,
                first_stage: memory.first_stage,
                first_stage_valid: memory.first_stage_valid,
                stats: memory.stats,
            },
            ..Exponential::new(memory.settings)
        }
    }

    pub fn new(settings: SolverSettings) -> Self {
        Exponential {
            core: StepperCore::new(settings, INITIAL_STEP),
            operators: std::array::from_fn(|_| StepOperators::empty()),
            next_target_slot: 0,
        }
    }

    /// Forgets the step history and the counters.
    pub fn reset(&mut self) {
        *self = Exponential::new(self.core.settings);
    }

    pub fn set_settings(&mut self, settings: SolverSettings) {
        self.core.settings = settings;
    }

    pub fn stats(&self) -> SolverStats {
        self.core.stats
    }

    /// f(t, y) at the current point when the last step left it.
    pub fn current_derivative(&self) -> Option<&State> {
        self.core
            .first_stage_valid
            .then_some(&self.core.first_stage)
    }

    /// The inputs or the state changed outside the solver, so f(t, y) must
    /// be evaluated afresh. L depends on the parameters only: the cached
    /// operators stay.
    pub fn invalidate(&mut self) {
        self.core.first_stage_valid = false;
    }

    /// The parameters changed: L, and so every cached operator, may too.
    pub fn system_changed(&mut self) {
        self.invalidate();
        self.operators = std::array::from_fn(|_| StepOperators::empty());
    }

    /// Integrates from `*t` to exactly `t_end`, updating `*t` and `*y`.
    /// On error, `*t` and `*y` hold the last accepted point. (The scheme
    /// has no continuous extension, so its steps always land on `t_end`.)
    pub fn advance<S: SplitSystem>(
        &mut self,
        system: &S,
        t: &mut f64,
        y: &mut State,
        t_end: f64,
    ) -> Result<(), SolverError> {
        step_planner::advance(self, system, t, y, t_end, Landing::Exact)
    }

    /// The operators for step size h, computed unless cached.
    fn operators_for(&mut self, linear: &LinearPart, h: f64, slot: usize) -> usize {
        // Steps to equally spaced communication points differ in the last
        // bits of t_end − t; the operators of a step that close are exact to
        // |Δh| ρ(L) ≤ 1e-9, a phase error of 1e-9 rad of the fastest mode.
        let limit = (STEP_MATCH / linear.spectral_radius()).max(1e-13 * h);
        let close = |o: &StepOperators| (o.step() - h).abs() <= limit;
        if let Some(k) = self.operators.iter().position(close) {
            return k;
        }
        linear.operators(h, &mut self.operators[slot]);
        if slot < TARGET_SLOTS {
            self.next_target_slot = (slot + 1) % TARGET_SLOTS;
        }
        slot
    }

    /// One ETDRK4 step of size h from (t, y): the solution and its
    /// difference from the embedded second-order one.
    fn etdrk4_step<S: SplitSystem>(
        &mut self,
        system: &S,
        t: f64,
        y: &State,
        h: f64,
        slot: usize,
    ) -> (State, State) {
        use Operator::*;
        let linear = system.linear_part();
        let k = self.operators_for(linear, h, slot);
        let ops = &self.operators[k];
        let nonlinear = |t: f64, y: &State| {
            let mut f = State::zeros();
            system.derivatives(t, y, &mut f);
            f - linear.apply(y)
        };
        let n_u = self.core.first_stage - linear.apply(y);
        let a = linear.combine(ops, &[(HalfExponential, y), (HalfPhi1, &n_u)]);
        let n_a = nonlinear(t + h / 2.0, &a);
        let b = linear.combine(ops, &[(HalfExponential, y), (HalfPhi1, &n_a)]);
        let n_b = nonlinear(t + h / 2.0, &b);
        let c = linear.combine(
            ops,
            &[(HalfExponential, &a), (HalfPhi1, &(2.0 * n_b - n_u))],
        );
        let n_c = nonlinear(t + h, &c);
        self.core.stats.derivative_evaluations += 3;
        let y_new = linear.combine(
            ops,
            &[
                (Exponential, y),
                (Weight1, &n_u),
                (Weight2, &(n_a + n_b)),
                (Weight3, &n_c),
            ],
        );
        let difference = linear.combine(ops, &[(ErrorWeight, &(n_u - n_a - n_b + n_c))]);
        (y_new, difference)
    }
}

impl<S: SplitSystem> AdaptiveMethod<S> for Exponential {
    type Pending = ();

    fn core(&mut self) -> &mut StepperCore {
        &mut self.core
    }

    fn attempt(
        &mut self,
        system: &S,
        t: f64,
        y: &State,
        step: &PlannedStep,
        scale: &ErrorScale,
    ) -> (State, f64, ()) {
        let h = step.h;
        let slot = match step.end {
            StepEnd::Target => self.next_target_slot,
            StepEnd::Edge(_) => EDGE_SLOT,
            StepEnd::Free => {
                FIRST_LADDER_SLOT
                    + ((LADDER * h.log2()).round() as i64).rem_euclid(LADDER_SLOTS as i64) as usize
            }
        };
        let (y_new, difference) = self.etdrk4_step(system, t, y, h, slot);
        let error = scale.norm(&difference, y, &y_new, self.core.settings.tolerance);
        (y_new, error, ())
    }

    /// The scheme is not FSAL: f at the new point is one more evaluation,
    /// which the next step and the outputs share.
    fn accept(&mut self, system: &S, t: f64, y: &State, _: ()) {
        system.derivatives(t, y, &mut self.core.first_stage);
        self.core.stats.derivative_evaluations += 1;
    }

    fn growth(&mut self, error: f64) -> f64 {
        (SAFETY * error.max(1e-12).powf(-EXPONENT)).clamp(MIN_FACTOR, MAX_FACTOR)
    }

    fn shrink(&self, error: f64) -> f64 {
        SAFETY * error.powf(-EXPONENT)
    }

    fn quantize(&self, h: f64) -> f64 {
        on_ladder(h)
    }

    fn error_scale<'s>(&self, system: &'s S) -> &'s ErrorScale {
        system.split_error_scale()
    }
}

/// The largest 2^(k/LADDER) not above h.
fn on_ladder(h: f64) -> f64 {
    ((LADDER * h.log2()).floor() / LADDER).exp2()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::EdgeCrossing;
    use crate::solver::system::OdeSystem;
    use nalgebra::DMatrix;

    /// A manufactured problem: states 0 (x) and 8 (v) form the linear block
    /// [[0, 1], [−k, −c]]; N adds the forcing that makes (sin t, cos t) the
    /// exact solution plus a cubic that vanishes on it, and state 1 is
    /// outside L with y₁' = cos t + (sin t − y₁)², exact solution sin t.
    struct Manufactured {
        k: f64,
        c: f64,
        linear: LinearPart,
        scale: ErrorScale,
    }

    impl Manufactured {
        fn new(k: f64, c: f64) -> Self {
            let block = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k, -c]);
            Manufactured {
                k,
                c,
                linear: LinearPart::from_blocks(&[(&[0, 8], block)]),
                scale: ErrorScale::mixed(State::from_element(1.0)),
            }
        }
    }

    impl OdeSystem for Manufactured {
        fn derivatives(&self, t: f64, y: &State, dy: &mut State) {
            let (s, c) = t.sin_cos();
            *dy = State::zeros();
            dy[0] = y[8];
            dy[8] = -self.k * y[0] - self.c * y[8] + (self.k - 1.0) * s + self.c * c
                - (y[0].powi(3) - s.powi(3));
            dy[1] = c + (s - y[1]).powi(2);
        }
        fn next_discontinuity(&self, _: f64, _: &State, _: f64) -> Option<(f64, EdgeCrossing)> {
            None
        }
        fn error_scale(&self) -> &ErrorScale {
            &self.scale
        }
    }

    impl SplitSystem for Manufactured {
        fn linear_part(&self) -> &LinearPart {
            &self.linear
        }
    }

    /// The error at t = 1 with steps bounded by h (error control off).
    fn error_at_one(system: &Manufactured, h: f64) -> f64 {
        let mut solver = Exponential::new(SolverSettings {
            tolerance: 1e10,
            max_step: h,
        });
        let (mut t, mut y) = (0.0, State::zeros());
        y[8] = 1.0;
        solver.advance(system, &mut t, &mut y, 1.0).unwrap();
        let exact = [1f64.sin(), 1f64.sin(), 1f64.cos()];
        [y[0], y[1], y[8]]
            .iter()
            .zip(exact)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn fourth_order_on_a_non_stiff_problem() {
        let system = Manufactured::new(4.0, 0.5);
        assert_eq!(system.linear.rejected_blocks(), 0);
        let coarse = error_at_one(&system, 1.0 / 16.0);
        let fine = error_at_one(&system, 1.0 / 32.0);
        let order = (coarse / fine).log2();
        assert!(
            order > 3.7 && order < 4.5,
            "order {order}: {coarse:e}, {fine:e}"
        );
        assert!(fine < 1e-6, "{fine:e}");
    }

    #[test]
    fn stable_and_accurate_far_beyond_the_explicit_limit() {
        // The resonator's eigenvalues (−5100 ± 92800i): explicit RK4 needs
        // h < 3e-5 s; here h = 1/64 s, |hλ| ≈ 1450.
        let (k, c) = (5100.0f64.powi(2) + 92800.0f64.powi(2), 2.0 * 5100.0);
        let system = Manufactured::new(k, c);
        let coarse = error_at_one(&system, 1.0 / 64.0);
        let fine = error_at_one(&system, 1.0 / 128.0);
        eprintln!("{coarse:e} → {fine:e}");
        assert!(coarse < 1e-5, "{coarse:e}");
        assert!(fine < coarse / 3.0, "{coarse:e} → {fine:e}");
    }

    #[test]
    fn without_a_linear_part_it_is_classical_rk4() {
        // L = 0 everywhere: compare one step with RK4 written out.
        let mut system = Manufactured::new(4.0, 0.5);
        system.linear = LinearPart::from_blocks(&[]);
        let h = 0.1;
        let mut y0 = State::zeros();
        y0[8] = 1.0;
        let f = |t: f64, y: &State| {
            let mut dy = State::zeros();
            system.derivatives(t, y, &mut dy);
            dy
        };
        let k1 = f(0.0, &y0);
        let k2 = f(h / 2.0, &(y0 + h / 2.0 * k1));
        let k3 = f(h / 2.0, &(y0 + h / 2.0 * k2));
        let k4 = f(h, &(y0 + h * k3));
        let rk4 = y0 + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        let mut solver = Exponential::new(SolverSettings {
            tolerance: 1e10,
            max_step: 0.0,
        });
        solver.core.step = h;
        let (mut t, mut y) = (0.0, y0);
        solver.advance(&system, &mut t, &mut y, h).unwrap();
        assert_eq!(solver.stats().accepted_steps, 1);
        assert!((y - rk4).amax() < 1e-15, "{:e}", (y - rk4).amax());
    }
}
