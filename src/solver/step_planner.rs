//! The step loop both adaptive integrators share: where a step may end
//! (the next communication point, the next defect edge or contact switch,
//! the largest step allowed), when a step is too small to be resolved, what
//! an accepted step counts, and how the proposed next step survives a step
//! that was cut short. The methods themselves ([`super::DormandPrince`],
//! [`super::Exponential`]) supply only the attempt and their controller's
//! growth and shrink factors.

use crate::model::{EdgeCrossing, State};

use super::error_scale::ErrorScale;
use super::system::OdeSystem;
use super::types::{SolverError, SolverSettings, SolverStats};

/// Whether the steps must end on the target time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Landing {
    /// The last step ends exactly on it.
    Exact,
    /// Steps are not cut at it: integration stops at the first step that
    /// reaches or passes it, and the caller reads the state at the target
    /// from the step's continuous extension.
    Past,
}

/// Where a planned step ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepEnd {
    /// Exactly on the target time of [`advance`].
    Target,
    /// On a point where the right-hand side stops being smooth.
    Edge(EdgeCrossing),
    /// Where the step-size controller put it.
    Free,
}

/// One step about to be attempted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlannedStep {
    pub h: f64,
    pub end: StepEnd,
}

impl PlannedStep {
    /// A step cut short by a communication point or an edge says nothing
    /// about how large the next step may be.
    fn cut_short(&self) -> bool {
        self.end != StepEnd::Free
    }
}

/// What both methods keep from step to step in the same way.
#[derive(Debug, Clone, PartialEq)]
pub struct StepperCore {
    pub settings: SolverSettings,
    /// The step size the controller will try next [s].
    pub step: f64,
    /// f(t, y) at the current point, meaningful when `first_stage_valid`.
    pub first_stage: State,
    pub first_stage_valid: bool,
    pub stats: SolverStats,
}

impl StepperCore {
    /// Nothing known yet: the first step will be `initial_step`.
    pub fn new(settings: SolverSettings, initial_step: f64) -> Self {
        StepperCore {
            settings,
            step: initial_step,
            first_stage: State::zeros(),
            first_stage_valid: false,
            stats: SolverStats::default(),
        }
    }

    /// Makes f(t, y) available to the next attempt, evaluating it if the
    /// last step did not leave it behind.
    fn prepare<S: OdeSystem>(&mut self, system: &S, t: f64, y: &State) {
        if !self.first_stage_valid {
            system.derivatives(t, y, &mut self.first_stage);
            self.stats.derivative_evaluations += 1;
            self.first_stage_valid = true;
        }
    }
}

/// What an adaptive one-step method gives the shared loop.
pub trait AdaptiveMethod<S: OdeSystem> {
    /// What an attempt computes beyond the candidate and keeps only if the
    /// step is accepted (f at the candidate for an FSAL method).
    type Pending;

    fn core(&mut self) -> &mut StepperCore;
    /// Tries `step` from (t, y): the candidate, its error norm (accepted
    /// when ≤ 1; infinite when not a number) and what to keep on acceptance.
    fn attempt(
        &mut self,
        system: &S,
        t: f64,
        y: &State,
        step: &PlannedStep,
        scale: &ErrorScale,
    ) -> (State, f64, Self::Pending);
    /// The candidate was accepted and is now (t, y).
    fn accept(&mut self, system: &S, t: f64, y: &State, pending: Self::Pending);
    /// The factor on h after an accepted step of this error norm.
    fn growth(&mut self, error: f64) -> f64;
    /// The factor on h after a rejected step of this (finite) error norm.
    fn shrink(&self, error: f64) -> f64;
    /// The step size the controller actually uses for a wanted one.
    fn quantize(&self, h: f64) -> f64 {
        h
    }

    /// How this method measures the error of each state.
    fn error_scale<'s>(&self, system: &'s S) -> &'s ErrorScale {
        system.error_scale()
    }
}

/// The smallest factor a rejected step may shrink by.
const MIN_FACTOR: f64 = 0.2;

/// Integrates from `*t` to `t_end`, exactly or past it as `landing` says,
/// updating `*t` and `*y`. On error, `*t` and `*y` hold the last accepted
/// point.
pub fn advance<S: OdeSystem, M: AdaptiveMethod<S>>(
    method: &mut M,
    system: &S,
    t: &mut f64,
    y: &mut State,
    t_end: f64,
    landing: Landing,
) -> Result<(), SolverError> {
    // A reference: the scale is two states, and this runs once per
    // communication point.
    let scale = method.error_scale(system);
    let max_step = largest_step(method.core().settings);
    let mut rejected_last = false;
    while *t < t_end {
        method.core().prepare(system, *t, y);
        let wanted = method.core().step.min(max_step);
        let planned = match landing {
            Landing::Exact => plan(system, *t, y, t_end, wanted),
            Landing::Past => plan(system, *t, y, f64::INFINITY, wanted),
        };
        let min_step = smallest_step(*t, t_end);
        if planned.h < min_step && planned.end != StepEnd::Target {
            return Err(SolverError::StepSizeTooSmall {
                time: *t,
                step: planned.h,
            });
        }

        let h = planned.h;
        let (y_new, error, pending) = method.attempt(system, *t, y, &planned, scale);
        if error <= 1.0 {
            *t = if planned.end == StepEnd::Target {
                t_end
            } else {
                *t + h
            };
            *y = y_new;
            method.accept(system, *t, y, pending);
            count(&mut method.core().stats, planned.end);
            let mut factor = method.growth(error);
            if rejected_last {
                factor = factor.min(1.0);
            }
            let proposed = method.quantize(h * factor);
            let next = if planned.cut_short() {
                method.core().step.max(proposed)
            } else {
                proposed
            };
            method.core().step = next;
            rejected_last = false;
        } else {
            method.core().stats.rejected_steps += 1;
            let factor = if error.is_finite() {
                method.shrink(error).max(MIN_FACTOR)
            } else {
                MIN_FACTOR
            };
            let next = method.quantize(h * factor);
            method.core().step = next;
            rejected_last = true;
            if next < min_step {
                return Err(if error.is_finite() {
                    SolverError::StepSizeTooSmall {
                        time: *t,
                        step: next,
                    }
                } else {
                    SolverError::NonFiniteState { time: *t }
                });
            }
        }
    }
    Ok(())
}

/// The step that ends at the target, at the next edge, or where the
/// controller wants, whichever comes first.
fn plan<S: OdeSystem>(system: &S, t: f64, y: &State, t_end: f64, wanted: f64) -> PlannedStep {
    let remaining = t_end - t;
    let mut step = if wanted >= remaining {
        PlannedStep {
            h: remaining,
            end: StepEnd::Target,
        }
    } else {
        PlannedStep {
            h: wanted,
            end: StepEnd::Free,
        }
    };
    if let Some((tau, kind)) = system.next_discontinuity(t, y, step.h) {
        if tau < step.h {
            step = PlannedStep {
                h: tau,
                end: StepEnd::Edge(kind),
            };
        }
    }
    step
}

/// The settings' largest step; 0 means none.
fn largest_step(settings: SolverSettings) -> f64 {
    if settings.max_step > 0.0 {
        settings.max_step
    } else {
        f64::INFINITY
    }
}

/// Below this a step no longer advances the time resolvably.
fn smallest_step(t: f64, t_end: f64) -> f64 {
    16.0 * f64::EPSILON * t.abs().max(t_end.abs()).max(1e-3)
}

/// The counters of an accepted step.
fn count(stats: &mut SolverStats, end: StepEnd) {
    stats.accepted_steps += 1;
    match end {
        StepEnd::Edge(EdgeCrossing::Entry) => stats.defect_entries += 1,
        StepEnd::Edge(EdgeCrossing::Exit) => stats.defect_exits += 1,
        StepEnd::Edge(EdgeCrossing::ContactSwitch) => stats.contact_switches += 1,
        // A slip knot changes the cage speed, not a force: not counted.
        StepEnd::Edge(EdgeCrossing::SlipKnot) | StepEnd::Target | StepEnd::Free => {}
    }
}
