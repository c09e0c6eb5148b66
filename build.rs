//! Generates everything that follows from the one variable table
//! `modelDescription/variables.json`, into `OUT_DIR`:
//!
//! * `variables.rs`: value-reference constants and the `VARIABLES` table
//!   (included by `src/variables.rs`);
//! * `modelDescription.xml` and `guid.rs` with its GUID (the FMU checks it in
//!   `fmi2Instantiate`);
//! * `index.html` (the FMU's documentation) and `VARIABLES.md`.
//!
//! `src/generated.rs` includes the text artefacts so that `fmu-pack` takes
//! them from the library instead of running a second generator.

use std::{env, fs, path::Path};

#[path = "build/documentation.rs"]
mod documentation;
#[path = "build/guid.rs"]
mod guid;
#[allow(dead_code)]
#[path = "src/fmi2/log_category.rs"]
mod log_category;
#[path = "build/model_description.rs"]
mod model_description;
#[path = "build/rust_constants.rs"]
mod rust_constants;
#[allow(dead_code)]
#[path = "src/model/state_layout.rs"]
mod state_layout;
#[allow(dead_code)]
#[path = "src/model/structure.rs"]
mod structure;
#[path = "build/table.rs"]
mod table;

fn main() {
    let table_path = Path::new("modelDescription/variables.json");
    println!("cargo:rerun-if-changed={}", table_path.display());
    println!("cargo:rerun-if-changed=build");
    println!("cargo:rerun-if-changed=src/fmi2/log_category.rs");
    println!("cargo:rerun-if-changed=src/model/state_layout.rs");
    println!("cargo:rerun-if-changed=src/model/structure.rs");
    let json = fs::read_to_string(table_path).expect("read modelDescription/variables.json");
    let table = table::Table::parse(&json);
    let version = env::var("CARGO_PKG_VERSION").expect("CARGO_PKG_VERSION");
    let out_dir = env::var("OUT_DIR").expect("OUT_DIR");
    let out = Path::new(&out_dir);
    let (xml, guid) = model_description::model_description(&table, &version);
    let write = |name: &str, text: String| {
        fs::write(out.join(name), text).unwrap_or_else(|e| panic!("write {name}: {e}"))
    };
    write("variables.rs", rust_constants::variables_rs(&table));
    write("guid.rs", rust_constants::guid_rs(&guid));
    write("modelDescription.xml", xml);
    write(
        "index.html",
        documentation::index_html(&table, &guid, &version),
    );
    write("VARIABLES.md", documentation::variables_markdown(&table));
    link_unwinder_statically();
}

/// The FMU's shared library must need nothing beyond glibc, but Rust's
/// unwinder (panics are caught at the FMI boundary, so unwinding must work)
/// comes from GCC's `libgcc_s.so.1`. Linking GCC's static unwinder
/// `libgcc_eh.a` first resolves those symbols inside the library, and the
/// linker's `--as-needed` then drops `libgcc_s`. No unwinding ever crosses
/// the library's boundary, so having a private unwinder copy is safe.
fn link_unwinder_statically() {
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
