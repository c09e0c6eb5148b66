//! Envelope diagnosis of a bearing signal (paper Section 3, NOTES.md).
//!
//! The chain, one module per step:
//! 1. [`record`]: a checked, uniformly sampled signal; the start-up
//!    transient (NOTES.md: the first 0.5 s) is dropped.
//! 2. [`kurtogram`]: the band where the impacts ring, by spectral kurtosis.
//! 3. [`butterworth`]: a 4th-order Butterworth band-pass over that band,
//!    applied forward and backward.
//! 4. [`envelope`]: |analytic signal| of the band-passed signal.
//! 5. [`envelope_spectrum`]: mean removed, Hann window, amplitude spectrum.
//! 6. [`peaks`]: its lines; [`families`]: each labelled |n f_b + m f_s|.
//! 7. [`decision`]: defect (outer / inner / none) and load (stationary /
//!    rotating) from the evidence.
//!
//! [`order_analysis`] runs the same chain on the envelope resampled to
//! uniform shaft angle ([`order_tracking`]): lines at fault orders, for
//! records whose speed changes (a run-up).
//!
//! Everything here is pure computation on slices: no files, no printing.
//! Reading CSV is [`crate::result_csv`]'s job, pictures are [`crate::plot`]'s.

pub mod analysis;
pub mod butterworth;
pub mod decision;
pub mod envelope;
pub mod envelope_spectrum;
pub mod families;
pub mod kurtogram;
pub mod order_analysis;
pub mod order_tracking;
pub mod peaks;
pub mod record;

pub use analysis::{analyse, Analysis, AnalysisError, BandChoice, Settings};
pub use decision::{Decision, Defect, Evidence, Load};
pub use order_analysis::{analyse_orders, OrderAnalysis};
pub use record::{Record, RecordError};
