//! # fmu-build: an FMU's artefacts from its variable table
//!
//! Used from a model crate's `build.rs`: reads the one variable table
//! (`modelDescription/variables.json`) and writes into `OUT_DIR`
//!
//! * `variables.rs`: value-reference constants and the `VARIABLES` table
//!   (to `include!` where the `fmu_model_types::variables` types are in scope);
//! * `modelDescription.xml` and `guid.rs` with its GUID (the FMU checks it in
//!   `fmi2Instantiate`);
//! * `modelDescription3.xml`, the FMI 3.0 model description of the same
//!   table, and in `guid.rs` its `instantiationToken` (checked by
//!   `fmi3Instantiate…`);
//! * `index.html` (the FMU's documentation) and `VARIABLES.md`;
//! * with [`FieldAccess`], `fields.rs`: where the model keeps each Real
//!   parameter, input and output (the rows' `field`), so that the model's
//!   value-reference look-ups are generated rather than written beside the
//!   table.
//!
//! What differs between FMUs beyond the table (default experiment,
//! capabilities, the generating crate's name) is a [`Settings`].

mod documentation;
mod field_access;
mod guid;
mod model_description;
mod model_description3;
mod rust_constants;
mod table;
mod xml_parts;

use std::{env, fs, path::Path};

pub use table::Table;

/// `DefaultExperiment` (FMI 2.0 section 2.2.5), as written in the XML.
#[derive(Debug, Clone, Copy)]
pub struct DefaultExperiment {
    pub start_time: &'static str,
    pub stop_time: &'static str,
    pub step_size: &'static str,
}

/// A model that offers Model Exchange (FMI 2.0 section 3) as well. Its
/// continuous states are the table's rows with `"state": k` (position k in
/// the state vector), each with a local `der(name)` row with
/// `"derivativeOf": name`.
#[derive(Debug, Clone, Copy)]
pub struct ModelExchange {
    /// `numberOfEventIndicators`.
    pub event_indicators: usize,
    /// `providesDirectionalDerivative`.
    pub provides_directional_derivative: bool,
    /// The names of the knowns (inputs and continuous states) that the
    /// output or derivative variable of the given name depends on, for
    /// `ModelStructure`; `None` for a name the model does not know, which
    /// fails the build.
    pub dependencies: fn(&str) -> Option<Vec<String>>,
}

/// The Rust types whose fields hold a model's Real variables, as the
/// module that includes `fields.rs` names them. Every Real parameter,
/// input and output row must then name its `field` (a place below one of
/// these types), or the build fails.
#[derive(Debug, Clone, Copy)]
pub struct FieldAccess {
    /// Holds the parameters and inputs.
    pub settable: &'static str,
    /// Holds the outputs.
    pub outputs: &'static str,
}

/// What the generated files say beyond the variable table.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    pub default_experiment: DefaultExperiment,
    /// `canInterpolateInputs`: the model accepts first input derivatives.
    pub can_interpolate_inputs: bool,
    /// Model Exchange, if offered besides Co-Simulation.
    pub model_exchange: Option<ModelExchange>,
    /// Generate `fields.rs` for these types.
    pub fields: Option<FieldAccess>,
}

/// Generates every artefact of the table at `table_path` (relative to the
/// crate's manifest directory) into `OUT_DIR`, for the crate that runs the
/// build script; panics, failing the build, on a malformed table.
pub fn generate(table_path: &str, settings: &Settings) {
    println!("cargo:rerun-if-changed={table_path}");
    let json = fs::read_to_string(table_path).unwrap_or_else(|e| panic!("read {table_path}: {e}"));
    let table = Table::parse(&json);
    let version = env::var("CARGO_PKG_VERSION").expect("CARGO_PKG_VERSION");
    let tool = format!(
        "{} {version}",
        env::var("CARGO_PKG_NAME").expect("CARGO_PKG_NAME")
    );
    let out_dir = env::var("OUT_DIR").expect("OUT_DIR");
    let out = Path::new(&out_dir);
    let (xml, guid) = model_description::model_description(&table, &version, &tool, settings);
    let write = |name: &str, text: String| {
        fs::write(out.join(name), text).unwrap_or_else(|e| panic!("write {name}: {e}"))
    };
    let (xml3, token) = model_description3::model_description(&table, &version, &tool, settings);
    write("variables.rs", rust_constants::variables_rs(&table));
    write("guid.rs", rust_constants::guid_rs(&guid, &token));
    write("modelDescription.xml", xml);
    write("modelDescription3.xml", xml3);
    write(
        "index.html",
        documentation::index_html(&table, &guid, &tool),
    );
    write("VARIABLES.md", documentation::variables_markdown(&table));
    if let Some(fields) = &settings.fields {
        write("fields.rs", field_access::fields_rs(&table, fields));
    }
}

/// The FMU's shared library must need nothing beyond glibc, but Rust's
/// unwinder (panics are caught at the FMI boundary, so unwinding must work)
/// comes from GCC's `libgcc_s.so.1`. Linking GCC's static unwinder
/// `libgcc_eh.a` first resolves those symbols inside the library, and the
/// linker's `--as-needed` then drops `libgcc_s`. No unwinding ever crosses
/// the library's boundary, so having a private unwinder copy is safe.
///
/// `fmu-pack` links the shipped libraries with cargo-zigbuild, where `zig
/// cc` takes `-lgcc_eh` (and `-lgcc_s`, which cargo-zigbuild turns into
/// `-lunwind`) for its own LLVM libunwind, built for the target and linked
/// statically: the same effect, and GCC's archive (whose unwinder would
/// need `_dl_find_object` of glibc 2.35) is not linked. The probe below
/// still runs the host's `cc`.
pub fn link_unwinder_statically() {
    if env::var("CARGO_CFG_TARGET_OS").as_deref() != Ok("linux")
        || env::var("CARGO_CFG_TARGET_ENV").as_deref() != Ok("gnu")
    {
        return;
    }
    let compiler = env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let output = std::process::Command::new(&compiler)
        .arg("-print-file-name=libgcc_eh.a")
        .output()
        .unwrap_or_else(|e| panic!("run {compiler} -print-file-name=libgcc_eh.a: {e}"));
    let path = std::path::PathBuf::from(String::from_utf8_lossy(&output.stdout).trim());
    let dir = path
        .parent()
        .filter(|_| path.is_absolute() && path.exists())
        .unwrap_or_else(|| panic!("{compiler} does not know libgcc_eh.a (got {path:?})"));
    println!("cargo:rustc-link-search=native={}", dir.display());
    println!("cargo:rustc-link-lib=static:-bundle=gcc_eh");
}
