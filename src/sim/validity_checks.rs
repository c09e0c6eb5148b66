//! Checking the bearings against the model's range while stepping
//! ([`crate::model::validity`]): a bearing loaded far past what the model
//! describes is found within [`VALIDITY_CHECK_INTERVAL_S`] and reported
//! once (the FMU returns fmi2Warning, the command line warns).

use crate::model::Overload;

use super::Simulation;

/// How often the bearings are checked against the model's range [s of
/// simulated time]. A check computes every ball's load, which at every
/// output sample would cost as much as a good part of a step; an overload
/// the inputs cause lasts much longer than this interval.
pub const VALIDITY_CHECK_INTERVAL_S: f64 = 0.01;

impl Simulation {
    /// Checks the bearings against the model's range every
    /// [`VALIDITY_CHECK_INTERVAL_S`] until the first overload.
    pub(super) fn check_validity(&mut self) {
        if self.first_overload.is_some() || self.time < self.next_validity_check {
            return;
        }
        self.next_validity_check = self.time + VALIDITY_CHECK_INTERVAL_S;
        if let Some(overload) = self.system.model.overload(self.time, &self.state) {
            self.first_overload = Some(overload);
            self.overload_unreported = true;
        }
    }

    /// The first time since the start that a bearing was found past the
    /// model's range (a ball deformed by more than 1 % of its diameter, see
    /// [`crate::model::validity`]); the bearings are checked every 10 ms of
    /// simulated time.
    pub fn first_overload(&self) -> Option<Overload> {
        self.first_overload
    }

    /// [`Simulation::first_overload`] once, at the first call after it was
    /// found: what the FMU reports with fmi2Warning.
    pub fn take_overload(&mut self) -> Option<Overload> {
        if !self.overload_unreported {
            return None;
        }
        self.overload_unreported = false;
        self.first_overload
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::test_cases::weight_outer;

    #[test]
    fn an_overloaded_bearing_is_found_within_the_check_interval_and_reported_once() {
        let mut sim = weight_outer();
        for _ in 0..50 {
            sim.do_step(1e-3).unwrap();
        }
        assert_eq!(sim.first_overload(), None);
        assert_eq!(sim.take_overload(), None);
        sim.set_by_name("load.Fy", -1e7).unwrap();
        let mut reported = Vec::new();
        for _ in 0..30 {
            sim.do_step(1e-3).unwrap();
            reported.extend(sim.take_overload());
        }
        let [overload] = reported[..] else {
            panic!("reported once, not {reported:?}");
        };
        assert!(
            overload.time > 0.05 && overload.time <= 0.05 + VALIDITY_CHECK_INTERVAL_S + 1e-3 + 1e-9,
            "{overload:?}"
        );
        assert_eq!(overload.bearing, 0);
        assert!(overload.deformation_m > overload.limit_m);
        assert_eq!(sim.first_overload(), Some(overload));
        sim.initialize(0.0).unwrap();
        assert_eq!(sim.first_overload(), None);
    }
}
