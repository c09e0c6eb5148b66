//! The whole packing run, for the binary and for the tests that load the
//! FMUs: builds the release cdylibs for the glibc baseline, checks what
//! each needs from the system, packs the FMI 2.0 and FMI 3.0 archives and
//! the run-up's SSP package, and reopens each to check it.

use std::path::{Path, PathBuf};

use crate::error::PackError;
use crate::repository_file::{write_if_changed, Written};
use crate::{archive, fmus, glibc_baseline, library, ssp, verify};
use bearing_rotor::generated;

/// The repository root (this crate sits one level below it).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-pack lives inside the workspace")
        .to_path_buf()
}

/// Cargo's target directory, honouring `CARGO_TARGET_DIR`.
pub fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) => root.join(dir),
        None => root.join("target"),
    }
}

/// Writes `text` to `path` (relative to the workspace root) if it
/// changed, saying so.
fn write_doc(root: &Path, path: &str, text: &str) -> Result<(), PackError> {
    let path = root.join(path);
    if write_if_changed(&path, text)? == Written::Changed {
        eprintln!("fmu-pack: wrote {}", path.display());
    }
    Ok(())
}

/// Refuses a library that would not load on every glibc of the baseline,
/// and says what it needs.
fn check_library(library: &Path) -> Result<(), PackError> {
    let bytes = std::fs::read(library).map_err(PackError::io("read", library))?;
    let requirements = glibc_baseline::check_baseline(&library.display().to_string(), &bytes)?;
    eprintln!(
        "fmu-pack: {} needs {} (up to {})",
        library.display(),
        requirements.needed.join(", "),
        glibc_baseline::highest_glibc(&requirements).unwrap_or("no versioned symbol")
    );
    Ok(())
}

/// Everything `cargo run --release -p fmu-pack` does; returns the paths
/// written. With `write_docs` the generated variable pages of the
/// repository are refreshed too.
pub fn pack_all(write_docs: bool) -> Result<Vec<PathBuf>, PackError> {
    let root = workspace_root();
    let target = target_dir(&root);
    let libraries = library::build_release_cdylibs(&root, &target, &fmus::ALL)?;
    let mut written = Vec::new();
    for (spec, shared_library) in fmus::ALL.iter().zip(&libraries) {
        check_library(shared_library)?;
        let fmu = target.join("fmu").join(spec.file_name());
        archive::write_fmu(spec, &fmu, shared_library)?;
        verify::check_fmu(spec, &fmu)?;
        written.push(fmu);
        if spec.fmi3.is_some() {
            // The same library, which exports the fmi3 functions too.
            let fmu3 = target.join("fmu").join("fmi3").join(spec.file_name());
            archive::write_fmu3(spec, &fmu3, shared_library)?;
            verify::check_fmu3(spec, &fmu3)?;
            written.push(fmu3);
        }
    }
    let ssd = ssp::runup_ssd()?;
    write_doc(&root, ssp::SSD_IN_REPOSITORY, &ssd)?;
    let package = target.join("fmu").join(ssp::SSP_FILE);
    ssp::write_ssp(&package, &ssd, &target.join("fmu"))?;
    written.push(package);
    if write_docs {
        write_doc(
            &root,
            "crates/drivetrain/VARIABLES.md",
            drivetrain::generated::VARIABLES_MARKDOWN,
        )?;
        write_doc(
            &root,
            "docs/reference/VARIABLES.md",
            generated::VARIABLES_MARKDOWN,
        )?;
    }
    Ok(written)
}
