//! FMI 3.0 (Model Exchange and Co-Simulation) on the layer written for
//! FMI 2.0: the instance, its state machine, the guard, logging, FMU
//! states and the value kinds are shared; what the versions do apart is
//! here. [`export_fmi3!`](crate::export_fmi3) defines the exported
//! symbols.
//!
//! * [`types`]: the C types of 3.0 (no bindgen);
//! * [`allowed`]: which 3.0 function may be called in which state;
//! * [`values`]: `Float64`, `Int32`, `Boolean`, `String` on the model's
//!   getters and setters;
//! * [`exports`]: the generic functions behind the symbols.
//!
//! The 3.0 modelDescription.xml that `fmu-build` writes from the same
//! variable table adds two variables the table does not hold: `time`, the
//! independent variable 3.0 requires, and the Float64 array
//! `eventIndicators` with one element per event indicator
//! (`crate::variables::FMI3_TIME_VALUE_REFERENCE`,
//! `fmi3_event_indicators_value_reference`); `fmi3GetFloat64` reads both.

pub mod allowed;
pub mod exports;
pub mod types;
pub mod values;

mod export_macro;
