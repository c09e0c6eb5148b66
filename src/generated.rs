//! The artefacts `build.rs` generates from the variable table, as text, so
//! that `fmu-pack` and the tests use exactly what the build produced.

include!(concat!(env!("OUT_DIR"), "/guid.rs"));

/// The FMU's `modelDescription.xml`.
pub const MODEL_DESCRIPTION_XML: &str =
    include_str!(concat!(env!("OUT_DIR"), "/modelDescription.xml"));

/// The FMI 3.0 FMU's `modelDescription.xml`, from the same table.
pub const MODEL_DESCRIPTION3_XML: &str =
    include_str!(concat!(env!("OUT_DIR"), "/modelDescription3.xml"));

/// The FMU's `documentation/index.html`.
pub const DOCUMENTATION_HTML: &str = include_str!(concat!(env!("OUT_DIR"), "/index.html"));

/// `docs/reference/VARIABLES.md` as it must be in the repository.
pub const VARIABLES_MARKDOWN: &str = include_str!(concat!(env!("OUT_DIR"), "/VARIABLES.md"));
