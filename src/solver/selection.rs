//! Which integrator steps a communication step: the one `solver.method`
//! names, or, for `Auto` (the default), the faster of the two at the
//! accuracy each is documented for (docs/design/SOLVER.md#the-integrator-a-master-gets):
//!
//! * a communication step of at least [`COARSE_STEP_S`] (outputs at
//!   10 kHz or less, such as a drivetrain coupling at 1 kHz): ETDRK4, at
//!   [`EXPONENTIAL_TOLERANCE_FACTOR`] × `solver.tolerance` (its error
//!   estimate is of second order). At 1 kHz it takes about a tenth of
//!   Dormand–Prince's steps for 0.1–0.4 % raw error;
//! * finer steps (envelope analysis reads the 8–20 kHz band, which needs
//!   40 kHz output or more): Dormand–Prince, whose steps pass the
//!   communication points and which keeps the band within 0.5 %, where
//!   ETDRK4 would need a tolerance that makes it slower.
//!
//! The choice is made again at each step, so a master that changes its
//! step size gets the right integrator for each; a switch restarts the
//! integration at the reported point, as a changed input does. Both
//! integrators are built with the model (never while stepping) and only
//! the active one's memory goes into a saved state; the other restarts
//! fresh when it is next chosen.

use crate::model::State;

use super::dense_output::DenseOutput;
use super::integrator::{Integrator, SolverMethod};
use super::step_planner::Landing;
use super::system::RotorBearingSystem;
use super::types::{SolverError, SolverMemory, SolverSettings, SolverStats};

/// Communication steps at least this long [s] go to ETDRK4 under `Auto`.
pub const COARSE_STEP_S: f64 = 1e-4;

/// ETDRK4's tolerance under `Auto`, in units of `solver.tolerance` (which
/// is Dormand–Prince's): 1e-5 becomes 3e-3.
pub const EXPONENTIAL_TOLERANCE_FACTOR: f64 = 300.0;

/// The loosest tolerance an integrator is given.
const LOOSEST_TOLERANCE: f64 = 1e-2;

/// The integrator of a `solver.method` setting, and under `Auto` the other
/// one, ready for a switch.
#[derive(Debug, Clone)]
pub struct SelectedIntegrator {
    method: SolverMethod,
    settings: SolverSettings,
    active: Integrator,
    spare: Option<Integrator>,
}

/// The settings the integrator of `kind` runs with under `method`.
fn settings_for(
    method: SolverMethod,
    kind: SolverMethod,
    settings: SolverSettings,
) -> SolverSettings {
    match (method, kind) {
        (SolverMethod::Auto, SolverMethod::Exponential) => SolverSettings {
            tolerance: (settings.tolerance * EXPONENTIAL_TOLERANCE_FACTOR).min(LOOSEST_TOLERANCE),
            ..settings
        },
        _ => settings,
    }
}

impl SelectedIntegrator {
    /// The integrator(s) of `method`; `Auto` starts with Dormand–Prince.
    pub fn new(method: SolverMethod, settings: SolverSettings) -> SelectedIntegrator {
        let fixed = |kind| Integrator::new(kind, settings_for(method, kind, settings));
        match method {
            SolverMethod::Auto => SelectedIntegrator {
                method,
                settings,
                active: fixed(SolverMethod::DormandPrince),
                spare: Some(fixed(SolverMethod::Exponential)),
            },
            kind => SelectedIntegrator {
                method,
                settings,
                active: fixed(kind),
                spare: None,
            },
        }
    }

    /// The integrator of `active` (Dormand–Prince or ETDRK4) continuing
    /// from `memory` under `method` (what a saved state holds).
    pub fn from_memory(
        method: SolverMethod,
        active: SolverMethod,
        memory: SolverMemory,
    ) -> Option<SelectedIntegrator> {
        let mut selected = SelectedIntegrator::new(method, memory.settings);
        if active == SolverMethod::Auto || (method != SolverMethod::Auto && active != method) {
            return None;
        }
        if selected.active.method() != active {
            std::mem::swap(
                &mut selected.active,
                selected.spare.as_mut().expect("Auto has both"),
            );
        }
        let memory = SolverMemory {
            settings: settings_for(method, active, memory.settings),
            ..memory
        };
        selected.active = Integrator::from_memory(active, memory);
        Some(selected)
    }

    /// The `solver.method` setting.
    pub fn method(&self) -> SolverMethod {
        self.method
    }

    /// The integrator that takes the steps now.
    pub fn active_method(&self) -> SolverMethod {
        self.active.method()
    }

    /// Makes the right integrator active for a communication step of `h`
    /// seconds; true when it switched (the caller restarts the
    /// integration at the reported point).
    pub fn select_for_step(&mut self, h: f64) -> bool {
        if self.method != SolverMethod::Auto {
            return false;
        }
        let wanted = if h >= COARSE_STEP_S {
            SolverMethod::Exponential
        } else {
            SolverMethod::DormandPrince
        };
        if self.active.method() == wanted {
            return false;
        }
        let spare = self.spare.as_mut().expect("Auto has both");
        std::mem::swap(&mut self.active, spare);
        true
    }

    /// What the next steps depend on: the active integrator's memory, in
    /// `solver.tolerance` terms.
    pub fn memory(&self) -> SolverMemory {
        SolverMemory {
            settings: self.settings,
            ..self.active.memory()
        }
    }

    pub fn reset(&mut self) {
        self.active.reset();
        if let Some(spare) = &mut self.spare {
            spare.reset();
        }
    }

    pub fn set_settings(&mut self, settings: SolverSettings) {
        self.settings = settings;
        let method = self.method;
        for integrator in std::iter::once(&mut self.active).chain(self.spare.as_mut()) {
            let kind = integrator.method();
            integrator.set_settings(settings_for(method, kind, settings));
        }
    }

    /// The work of both integrators since they were built or reset.
    pub fn stats(&self) -> SolverStats {
        let mut total = self.active.stats();
        if let Some(spare) = &self.spare {
            let s = spare.stats();
            total.accepted_steps += s.accepted_steps;
            total.rejected_steps += s.rejected_steps;
            total.derivative_evaluations += s.derivative_evaluations;
            total.defect_entries += s.defect_entries;
            total.defect_exits += s.defect_exits;
            total.contact_switches += s.contact_switches;
        }
        total
    }

    pub fn current_derivative(&self) -> Option<&State> {
        self.active.current_derivative()
    }

    pub fn invalidate(&mut self) {
        self.active.invalidate();
    }

    /// The parameters changed (the system was rebuilt).
    pub fn system_changed(&mut self) {
        self.active.system_changed();
        if let Some(spare) = &mut self.spare {
            spare.system_changed();
        }
    }

    /// See [`Integrator::advance`].
    pub fn advance(
        &mut self,
        system: &RotorBearingSystem,
        t: &mut f64,
        y: &mut State,
        t_end: f64,
        landing: Landing,
    ) -> Result<(), SolverError> {
        self.active.advance(system, t, y, t_end, landing)
    }

    pub fn has_dense_output(&self) -> bool {
        self.active.has_dense_output()
    }

    pub fn dense_output(&self) -> Option<&DenseOutput> {
        self.active.dense_output()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings() -> SolverSettings {
        SolverSettings {
            tolerance: 1e-5,
            max_step: 0.0,
        }
    }

    #[test]
    fn auto_switches_by_the_step_size_and_fixed_methods_never() {
        let mut auto = SelectedIntegrator::new(SolverMethod::Auto, settings());
        assert_eq!(auto.active_method(), SolverMethod::DormandPrince);
        assert!(!auto.select_for_step(2e-5));
        assert!(auto.select_for_step(1e-3));
        assert_eq!(auto.active_method(), SolverMethod::Exponential);
        assert!(!auto.select_for_step(COARSE_STEP_S));
        assert!(auto.select_for_step(5e-5));
        assert_eq!(auto.active_method(), SolverMethod::DormandPrince);
        for kind in [SolverMethod::DormandPrince, SolverMethod::Exponential] {
            let mut fixed = SelectedIntegrator::new(kind, settings());
            assert!(!fixed.select_for_step(1e-3) && !fixed.select_for_step(1e-6));
            assert_eq!(fixed.active_method(), kind);
        }
    }

    #[test]
    fn under_auto_etdrk4_runs_at_its_own_tolerance() {
        let mut auto = SelectedIntegrator::new(SolverMethod::Auto, settings());
        auto.select_for_step(1e-3);
        assert_eq!(auto.active.memory().settings.tolerance, 3e-3);
        // A saved state speaks in solver.tolerance terms.
        assert_eq!(auto.memory().settings.tolerance, 1e-5);
        auto.set_settings(SolverSettings {
            tolerance: 1e-3,
            max_step: 0.0,
        });
        assert_eq!(auto.active.memory().settings.tolerance, LOOSEST_TOLERANCE);
        let by_hand = SelectedIntegrator::new(SolverMethod::Exponential, settings());
        assert_eq!(by_hand.active.memory().settings.tolerance, 1e-5);
    }

    #[test]
    fn a_saved_state_restores_the_active_integrator() {
        let mut auto = SelectedIntegrator::new(SolverMethod::Auto, settings());
        auto.select_for_step(1e-3);
        let restored = SelectedIntegrator::from_memory(
            SolverMethod::Auto,
            auto.active_method(),
            auto.memory(),
        )
        .unwrap();
        assert_eq!(restored.active_method(), SolverMethod::Exponential);
        assert_eq!(restored.active.memory().settings.tolerance, 3e-3);
        assert!(SelectedIntegrator::from_memory(
            SolverMethod::DormandPrince,
            SolverMethod::Exponential,
            auto.memory()
        )
        .is_none());
    }
}
