//! The log categories of the FMU (FMI 2.0 section 2.2.4, `LogCategories`).
//!
//! One definition for the `LogCategories` element that `fmu-build` writes
//! and for `fmi2SetDebugLogging`.

/// One log category. The status categories carry the names the standard
/// recommends, so that masters that know them can filter on them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogCategory {
    StatusWarning,
    StatusDiscard,
    StatusError,
    StatusFatal,
    Calls,
    Solver,
}

impl LogCategory {
    /// Every category, in the order of the XML.
    pub const ALL: [LogCategory; 6] = [
        LogCategory::StatusWarning,
        LogCategory::StatusDiscard,
        LogCategory::StatusError,
        LogCategory::StatusFatal,
        LogCategory::Calls,
        LogCategory::Solver,
    ];

    /// The name in the XML and in `fmi2SetDebugLogging`.
    pub const fn name(self) -> &'static str {
        match self {
            LogCategory::StatusWarning => "logStatusWarning",
            LogCategory::StatusDiscard => "logStatusDiscard",
            LogCategory::StatusError => "logStatusError",
            LogCategory::StatusFatal => "logStatusFatal",
            LogCategory::Calls => "logCalls",
            LogCategory::Solver => "logSolver",
        }
    }

    /// The description in the XML.
    pub const fn description(self) -> &'static str {
        match self {
            LogCategory::StatusWarning => {
                "Calls that return fmi2Warning, and why (on from fmi2Instantiate even when loggingOn is false)"
            }
            LogCategory::StatusDiscard => "Calls that return fmi2Discard, and why",
            LogCategory::StatusError => {
                "Calls that return fmi2Error, and why (on from fmi2Instantiate even when loggingOn is false)"
            }
            LogCategory::StatusFatal => {
                "Calls that return fmi2Fatal, and why (on from fmi2Instantiate even when loggingOn is false)"
            }
            LogCategory::Calls => "Every FMI function call with its arguments",
            LogCategory::Solver => "Integrator work counters after each fmi2DoStep",
        }
    }

    /// Whether the category is on right after `fmi2Instantiate`: errors
    /// and warnings always (a master must learn why a call failed, and
    /// when a step succeeded with results it should not trust), the rest
    /// when the master asked for logging.
    pub const fn on_at_instantiation(self, logging_on: bool) -> bool {
        match self {
            LogCategory::StatusWarning | LogCategory::StatusError | LogCategory::StatusFatal => {
                true
            }
            _ => logging_on,
        }
    }

    /// The category of the given name, if any.
    pub fn from_name(name: &str) -> Option<LogCategory> {
        LogCategory::ALL.into_iter().find(|c| c.name() == name)
    }

    /// Position in [`LogCategory::ALL`] (a bit in the instance's mask).
    pub const fn index(self) -> usize {
        self as usize
    }
}
