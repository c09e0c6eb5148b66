//! Log messages to the master through its `fmi2CallbackLogger` (FMI 2.0
//! section 2.1.5) or `fmi3LogMessageCallback` (FMI 3.0 section 2.3.1),
//! filtered by the categories `fmi2SetDebugLogging`/`fmi3SetDebugLogging`
//! enabled. The two versions differ only in the callback's signature.

use std::ffi::CString;

use crate::error::ArgumentError;
use crate::fmi3::types::{fmi3LogMessageCallback, fmi3Status};
use crate::log_category::LogCategory;
use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};

/// The master's callback, as the instance's version of the standard has it.
#[derive(Clone, Copy)]
enum Callback {
    /// printf-like, with the instance name.
    Fmi2(fmi2CallbackLogger),
    /// The message as it is, without the instance name.
    Fmi3(fmi3LogMessageCallback),
}

/// The master's logger, bound to one instance.
pub struct Logger {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; LogCategory::ALL.len()],
}

/// The message as a C format string: the logger is printf-like and masters
/// such as fmpy format the message, so a literal `%` must be `%%`; a NUL byte
/// would cut the message short and is written as `\0`.
pub fn as_format_string(message: &str) -> CString {
    let escaped = message.replace('%', "%%").replace('\0', "\\0");
    CString::new(escaped).expect("NUL bytes were replaced")
}

impl Logger {
    /// A logger for the instance `instance_name`. `callback` may be `None`
    /// (the master gave none), in which case messages go nowhere.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        Logger {
            callback: Callback::Fmi2(callback),
            environment,
            instance_name: as_format_string(instance_name),
            enabled: LogCategory::ALL.map(|c| c.on_at_instantiation(logging_on)),
        }
    }

    /// A logger of an FMI 3.0 instance: `callback` may be `None` (the
    /// master gave none), in which case messages go nowhere.
    pub fn new_fmi3(
        callback: fmi3LogMessageCallback,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        Logger {
            callback: Callback::Fmi3(callback),
            environment,
            instance_name: as_format_string(instance_name),
            enabled: LogCategory::ALL.map(|c| c.on_at_instantiation(logging_on)),
        }
    }

    /// The instance name the master gave.
    pub fn instance_name(&self) -> String {
        self.instance_name.to_string_lossy().into_owned()
    }

    pub fn is_enabled(&self, category: LogCategory) -> bool {
        self.enabled[category.index()]
    }

    /// `fmi2SetDebugLogging`: with no categories `logging_on` applies to all
    /// of them, otherwise to the named ones only (FMI 2.0 section 2.1.5).
    /// An unknown name is refused before anything changes.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        names: &[String],
    ) -> Result<(), ArgumentError> {
        if names.is_empty() {
            self.enabled = [logging_on; LogCategory::ALL.len()];
            return Ok(());
        }
        let mut categories = Vec::with_capacity(names.len());
        for name in names {
            let category = LogCategory::from_name(name)
                .ok_or_else(|| ArgumentError::UnknownLogCategory { name: name.clone() })?;
            categories.push(category);
        }
        for category in categories {
            self.enabled[category.index()] = logging_on;
        }
        Ok(())
    }

    /// Sends `message` if `category` is enabled.
    pub fn log(&self, status: fmi2Status, category: LogCategory, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        match self.callback {
            Callback::Fmi2(Some(callback)) => {
                let category_name = as_format_string(category.name());
                let message = as_format_string(message);
                // SAFETY: `callback` is the master's logger, given to
                // fmi2Instantiate and valid until fmi2FreeInstance (FMI 2.0
                // section 2.1.5); every string is NUL-terminated and
                // outlives the call, and the message has no conversion
                // specifications left, so no variadic argument is read.
                unsafe {
                    callback(
                        self.environment,
                        self.instance_name.as_ptr(),
                        status,
                        category_name.as_ptr(),
                        message.as_ptr(),
                    )
                }
            }
            Callback::Fmi3(Some(callback)) => {
                let category_name = plain_string(category.name());
                let message = plain_string(message);
                // SAFETY: `callback` is the master's logMessage, given to
                // fmi3Instantiate… and valid until fmi3FreeInstance (FMI 3.0
                // section 2.3.1); both strings are NUL-terminated and
                // outlive the call.
                unsafe {
                    callback(
                        self.environment,
                        status as fmi3Status,
                        category_name.as_ptr(),
                        message.as_ptr(),
                    )
                }
            }
            Callback::Fmi2(None) | Callback::Fmi3(None) => {}
        }
    }
}

/// The message as a C string for FMI 3.0's logger, which formats nothing:
/// only a NUL byte, which would cut it short, is written as `\0`.
fn plain_string(message: &str) -> CString {
    CString::new(message.replace('\0', "\\0")).expect("NUL bytes were replaced")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_signs_and_nul_bytes_are_escaped() {
        assert_eq!(
            as_format_string("100% of %s\0x").to_str().unwrap(),
            "100%% of %%s\\0x"
        );
    }

    #[test]
    fn categories_follow_set_debug_logging() {
        let mut logger = Logger::new(None, std::ptr::null_mut(), "a", false);
        assert!(logger.is_enabled(LogCategory::StatusError));
        assert!(!logger.is_enabled(LogCategory::Calls));
        logger
            .set_debug_logging(true, &["logCalls".to_string()])
            .unwrap();
        assert!(logger.is_enabled(LogCategory::Calls));
        assert!(!logger.is_enabled(LogCategory::Solver));
        let e = logger
            .set_debug_logging(false, &["logCalls".into(), "nope".into()])
            .unwrap_err();
        assert_eq!(
            e,
            ArgumentError::UnknownLogCategory {
                name: "nope".to_string()
            }
        );
        assert!(e.to_string().contains("'nope' (known: "), "{e}");
        assert!(
            logger.is_enabled(LogCategory::Calls),
            "a refused call changes nothing"
        );
        logger.set_debug_logging(false, &[]).unwrap();
        assert!(LogCategory::ALL.iter().all(|&c| !logger.is_enabled(c)));
    }
}
