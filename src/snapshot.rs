//! The byte format of saved simulation states: the self-checking envelope
//! of [`fmu_model_types::snapshot`] (magic, layout version, GUID, body,
//! checksum), shared with the FMI layer of the FMU, and the layout version of this
//! model's bodies.

pub use fmu_model_types::snapshot::*;

/// The layout version of the bodies this crate writes (a serialized
/// [`crate::Simulation`] and the BearingRotor FMU state); raise it whenever
/// a field is added, removed or reordered.
pub const FORMAT_VERSION: u32 = 4;
