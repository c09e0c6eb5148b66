//! # bearing-rotor-diagnosis
//!
//! Envelope diagnosis of a bearing signal (the paper's Section 3;
//! `docs/design/DIAGNOSIS.md` for the method and its thresholds).
//!
//! The chain, one module per step:
//! 1. [`record`]: a checked, uniformly sampled signal; [`skip`]: what
//!    is dropped from its start (a simulation's start-up transient, from
//!    the model's decay times). Without a baseline, [`prewhiten`]:
//!    cepstral pre-whitening, so that discrete lines neither hide nor
//!    fake the impacts.
//! 2. [`kurtogram`]: the band where the impacts ring, by spectral kurtosis.
//! 3. [`butterworth`]: a 4th-order Butterworth band-pass over that band,
//!    applied forward and backward.
//! 4. [`envelope`]: |analytic signal| of the band-passed signal.
//! 5. [`envelope_spectrum`]: mean removed, Hann window, amplitude spectrum.
//! 6. [`peaks`]: its lines; [`families`]: each labelled |n f_b + m f_s|;
//!    [`comb`]: each family's fundamental searched in the window its
//!    physics allows and its multiples tested against the squared
//!    envelope spectrum's own background ([`significance`]).
//! 7. [`decision`]: defect (outer / inner / ball / none) and load (stationary /
//!    rotating) from the evidence.
//!
//! [`order_analysis`] runs the same chain on the envelope resampled to
//! uniform shaft angle ([`order_tracking`]): lines at fault orders, for
//! records whose speed changes (a run-up).
//!
//! [`report`] and [`order_report`] turn an analysis into JSON and text;
//! [`simulated`] diagnoses a record of a simulated scenario against the
//! same scenario simulated without defects; [`measured`] diagnoses a
//! measured record from the bearing's geometry and the shaft speed.
//!
//! [`measurement`] is the one record type every caller builds once (from
//! a file, or from arrays): samples, rate, unit and the shaft's speed;
//! [`input_error`] says which input is refused and why, by field, so
//! that the command line and Python name their own options;
//! [`shaft_line`] refines a given speed from the signal's shaft line.
//!
//! [`fourier`] plans each transform length once per analysis.
//!
//! Everything here is computation on slices and simulations: no files, no
//! printing. Reading result files is `bearing-rotor-scenario`'s job,
//! pictures are the command line's.

pub mod analysis;
pub mod butterworth;
pub mod comb;
pub mod decision;
pub mod envelope;
pub mod envelope_spectrum;
pub mod families;
pub mod fourier;
pub mod input_error;
pub mod kurtogram;
pub mod measured;
pub mod measurement;
pub mod order_analysis;
pub mod order_report;
pub mod order_tracking;
pub mod peaks;
pub mod prewhiten;
pub mod record;
pub mod report;
pub mod shaft_line;
pub mod significance;
pub mod simulated;
pub mod skip;

pub use analysis::{
    analyse, analyse_skipping, analyse_with, Analysis, AnalysisError, BandChoice, Baseline,
    Settings,
};
pub use decision::{Decision, Defect, Evidence, Load};
pub use input_error::{Field, InputError, Problem};
pub use measured::{Geometry, MeasuredError};
pub use measurement::{Measurement, Speed, DEFAULT_UNIT};
pub use order_analysis::{analyse_orders, analyse_orders_skipping, OrderAnalysis};
pub use record::{Record, RecordError};
pub use skip::Skip;
