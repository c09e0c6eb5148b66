//! Report figures of an envelope analysis: the envelope spectrum with the
//! expected fault families marked and the found lines labelled, above the
//! band-passed time signal. [`svg`] draws the figure as SVG text (no
//! dependencies); [`png`] rasterizes that SVG; [`file`] writes either.

pub mod axis;
pub mod figure;
pub mod file;
pub mod png;
pub mod svg;

pub use figure::diagnosis_figure;
