//! What the analysis drops from the start of a record, and why: the
//! `--skip` the user gave; for a simulated record, the model's start-up
//! transient (the system starts concentric and at rest, falls into its
//! load zone and rings, `docs/design/MODEL.md#initial-state-and-start-up-transient`),
//! computed from the model's own decay times; for a measured record of a
//! machine already running, nothing.

use std::fmt;

/// The start-up transient lasts this many slowest time constants: the
/// ringing has fallen to e^-10 (5e-5) of its start, far below the steady
/// signal.
pub const TIME_CONSTANTS: f64 = 10.0;

/// Why the start of a record is dropped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SkipReason {
    /// The user's `--skip` (the `skip` argument in Python).
    Given,
    /// The start-up transient of a simulation: [`TIME_CONSTANTS`] times
    /// the slowest decay time 2m/c of the pedestals and the rotor.
    StartupTransient { time_constant_s: f64 },
    /// A part of the model has no damping, so its transient never decays
    /// by itself: the paper's recipe of 0.5 s is kept.
    UndampedFallback,
    /// A measured record: the machine was running before it started.
    Measured,
}

/// The seconds dropped and why.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skip {
    pub seconds: f64,
    pub reason: SkipReason,
}

/// The paper's fixed start-up drop, kept where the model cannot say more.
pub const UNDAMPED_FALLBACK_S: f64 = 0.5;

impl Skip {
    /// What the user gave.
    pub fn given(seconds: f64) -> Skip {
        Skip {
            seconds,
            reason: SkipReason::Given,
        }
    }

    /// Nothing, for a measured record.
    pub fn measured() -> Skip {
        Skip {
            seconds: 0.0,
            reason: SkipReason::Measured,
        }
    }

    /// The start-up transient of a model whose slowest decay time is
    /// `time_constant_s` (infinite for an undamped part).
    pub fn startup(time_constant_s: f64) -> Skip {
        if time_constant_s.is_finite() {
            Skip {
                seconds: TIME_CONSTANTS * time_constant_s,
                reason: SkipReason::StartupTransient { time_constant_s },
            }
        } else {
            Skip {
                seconds: UNDAMPED_FALLBACK_S,
                reason: SkipReason::UndampedFallback,
            }
        }
    }

    /// The reason in words, for the reports.
    pub fn describe(&self) -> String {
        match self.reason {
            SkipReason::Given => "given (--skip)".to_string(),
            SkipReason::StartupTransient { time_constant_s } => format!(
                "the start-up transient: {TIME_CONSTANTS} x the model's slowest decay time {:.4} s",
                time_constant_s
            ),
            SkipReason::UndampedFallback => format!(
                "the start-up transient: a part of the model is undamped, so {UNDAMPED_FALLBACK_S} s"
            ),
            SkipReason::Measured => {
                "nothing: a measured record (the machine was already running)".to_string()
            }
        }
    }
}

impl fmt::Display for Skip {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:.4} s ({})", self.seconds, self.describe())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_startup_drop_is_ten_time_constants_or_the_fallback() {
        let s = Skip::startup(0.0114);
        assert!((s.seconds - 0.114).abs() < 1e-12);
        assert!(s.describe().contains("0.0114"));
        let s = Skip::startup(f64::INFINITY);
        assert_eq!(s.seconds, UNDAMPED_FALLBACK_S);
        assert_eq!(Skip::measured().seconds, 0.0);
        assert_eq!(Skip::given(0.2).to_string(), "0.2000 s (given (--skip))");
    }
}
