//! Dormand–Prince 5(4) with FSAL and a PI step-size controller
//! (Hairer, Nørsett & Wanner, Solving ODEs I, II.4–II.5), extended so that
//! steps end exactly at communication points and at defect edges.

use crate::model::State;

use super::dense_output::{DenseOutput, Stages};
use super::error_scale::ErrorScale;
use super::step_planner::{self, AdaptiveMethod, Landing, PlannedStep, StepperCore};
use super::system::OdeSystem;
use super::types::{SolverError, SolverMemory, SolverSettings, SolverStats};

// Butcher tableau of Dormand–Prince 5(4).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error weights: 5th-order minus embedded 4th-order solution.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

// Step-size control (PI controller, Hairer II.4 eq. 4.13 and IV.2).
const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 5.0;
/// The error estimate is of order h⁵.
const SHRINK_EXPONENT: f64 = 0.2;
const ALPHA: f64 = 0.7 / 5.0;
const BETA: f64 = 0.4 / 5.0;
/// First step when nothing is known yet [s]: well below the resonator period.
const INITIAL_STEP: f64 = 1e-7;

/// The integrator and its workspace. Holds no heap memory; one per instance.
#[derive(Debug, Clone)]
pub struct DormandPrince {
    core: StepperCore,
    /// Error norm of the last accepted step (PI controller memory).
    previous_error: f64,
    /// The continuous extension of the last accepted step
    /// (`dense[accepted]`) and of the attempt in progress (the other one):
    /// an attempt builds its extension in place, and accepting it flips
    /// the index instead of copying five states.
    dense: [DenseOutput; 2],
    accepted: usize,
}

impl DormandPrince {
    pub fn new(settings: SolverSettings) -> Self {
        DormandPrince {
            core: StepperCore::new(settings, INITIAL_STEP),
            previous_error: 1e-4,
            dense: [DenseOutput::none(); 2],
            accepted: 0,
        }
    }

    /// The solver as it was when `memory` was taken.
    pub fn from_memory(memory: SolverMemory) -> Self {
        DormandPrince {
            core: StepperCore {
                settings: memory.settings,
                step: memory.step,
                first_stage: memory.first_stage,
                first_stage_valid: memory.first_stage_valid,
                stats: memory.stats,
            },
            previous_error: memory.previous_error,
            dense: [memory.dense, DenseOutput::none()],
            accepted: 0,
        }
    }

    /// What the next steps depend on.
    pub fn memory(&self) -> SolverMemory {
        SolverMemory {
            settings: self.core.settings,
            step: self.core.step,
            previous_error: self.previous_error,
            first_stage: self.core.first_stage,
            first_stage_valid: self.core.first_stage_valid,
            dense: self.dense[self.accepted],
            stats: self.core.stats,
        }
    }

    /// Forgets the step history and the counters.
    pub fn reset(&mut self) {
        *self = DormandPrince::new(self.core.settings);
    }

    pub fn settings(&self) -> SolverSettings {
        self.core.settings
    }

    pub fn set_settings(&mut self, settings: SolverSettings) {
        self.core.settings = settings;
    }

    pub fn stats(&self) -> SolverStats {
        self.core.stats
    }

    /// The step size the controller will try next.
    pub fn next_step(&self) -> f64 {
        self.core.step
    }

    /// f(t, y) at the current point when the last step left it (FSAL).
    pub fn current_derivative(&self) -> Option<&State> {
        self.core
            .first_stage_valid
            .then_some(&self.core.first_stage)
    }

    /// The continuous extension of the last accepted step.
    pub fn dense_output(&self) -> &DenseOutput {
        &self.dense[self.accepted]
    }

    /// Tells the solver that the system or the state changed outside it
    /// (new inputs or parameters), so f(t, y) must be evaluated afresh.
    pub fn invalidate(&mut self) {
        self.core.first_stage_valid = false;
    }

    /// Integrates from `*t` to `t_end` (exactly, or to the first step end
    /// past it, as `landing` says), updating `*t` and `*y`. On error, `*t`
    /// and `*y` hold the last accepted point.
    pub fn advance<S: OdeSystem>(
        &mut self,
        system: &S,
        t: &mut f64,
        y: &mut State,
        t_end: f64,
        landing: Landing,
    ) -> Result<(), SolverError> {
        step_planner::advance(self, system, t, y, t_end, landing)
    }

    /// One Dormand–Prince step of size h from (t, y): the 5th-order solution,
    /// f at its end (the next step's first stage, FSAL) and the error norm;
    /// the step's continuous extension goes to the attempt's slot.
    #[inline]
    fn dormand_prince_step<S: OdeSystem>(
        &mut self,
        system: &S,
        t: f64,
        y: &State,
        h: f64,
        scale: &ErrorScale,
        tolerance: f64,
    ) -> (State, State, f64) {
        let k1 = self.core.first_stage;
        let mut k2 = State::zeros();
        let mut k3 = State::zeros();
        let mut k4 = State::zeros();
        let mut k5 = State::zeros();
        let mut k6 = State::zeros();
        let mut k7 = State::zeros();
        system.derivatives(t + C2 * h, &(y + (h * A21) * k1), &mut k2);
        system.derivatives(t + C3 * h, &(y + h * (A31 * k1 + A32 * k2)), &mut k3);
        system.derivatives(
            t + C4 * h,
            &(y + h * (A41 * k1 + A42 * k2 + A43 * k3)),
            &mut k4,
        );
        system.derivatives(
            t + C5 * h,
            &(y + h * (A51 * k1 + A52 * k2 + A53 * k3 + A54 * k4)),
            &mut k5,
        );
        system.derivatives(
            t + h,
            &(y + h * (A61 * k1 + A62 * k2 + A63 * k3 + A64 * k4 + A65 * k5)),
            &mut k6,
        );
        let y_new = y + h * (A71 * k1 + A73 * k3 + A74 * k4 + A75 * k5 + A76 * k6);
        system.derivatives(t + h, &y_new, &mut k7);
        self.core.stats.derivative_evaluations += 6;
        let error_vector = h * (E1 * k1 + E3 * k3 + E4 * k4 + E5 * k5 + E6 * k6 + E7 * k7);
        let error = scale.norm(&error_vector, y, &y_new, tolerance);
        let stages = Stages {
            k1: &k1,
            k3: &k3,
            k4: &k4,
            k5: &k5,
            k6: &k6,
            k7: &k7,
        };
        self.dense[1 - self.accepted] = DenseOutput::dormand_prince(t, h, y, &y_new, stages);
        (y_new, k7, error)
    }
}

impl<S: OdeSystem> AdaptiveMethod<S> for DormandPrince {
    /// f at the candidate (the next step's first stage, FSAL) and the
    /// step's continuous extension.
    type Pending = State;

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
    ) -> (State, f64, State) {
        let tolerance = self.core.settings.tolerance;
        let (y_new, k7, error) = self.dormand_prince_step(system, t, y, step.h, scale, tolerance);
        (y_new, error, k7)
    }

    fn accept(&mut self, _: &S, _: f64, _: &State, last_stage: State) {
        self.core.first_stage = last_stage;
        self.accepted = 1 - self.accepted;
    }

    fn growth(&mut self, error: f64) -> f64 {
        let error = error.max(1e-10);
        // e^(−α ln err + β ln prev): two logarithms and one exponential
        // cost about half of two general powers, on every step.
        let factor = SAFETY * (BETA * self.previous_error.ln() - ALPHA * error.ln()).exp();
        self.previous_error = error;
        factor.clamp(MIN_FACTOR, MAX_FACTOR)
    }

    fn shrink(&self, error: f64) -> f64 {
        SAFETY * error.powf(-SHRINK_EXPONENT)
    }
}

/// The continuous extension of Dormand–Prince's steps (the dense output
/// of [`DenseOutput`]), on an oscillator with a known solution.
#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{EdgeCrossing, State};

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
}
