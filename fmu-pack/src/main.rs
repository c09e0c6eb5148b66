//! `cargo run --release -p fmu-pack [-- --write-docs]`: builds the release
//! cdylibs for glibc 2.17 (with the pinned cargo-zigbuild and zig, which it
//! installs into `target/build-env` when missing; see `library`), checks
//! what each needs from the system (`glibc_baseline`), packs
//! `target/fmu/BearingRotor.fmu` and `target/fmu/Drivetrain.fmu` (FMI 2.0)
//! and `target/fmu/fmi3/BearingRotor.fmu`, `target/fmu/fmi3/Drivetrain.fmu`
//! (FMI 3.0, the same libraries), reopens and checks them, writes the run-up
//! example's `examples/runup/SystemStructure.ssd` and packs it with both
//! FMUs into `target/fmu/RunUp.ssp`, and prints the paths. With `--write-docs` it also refreshes `docs/reference/VARIABLES.md` and
//! `crates/drivetrain/VARIABLES.md` from the variable tables.
//!
//! Everything an archive holds besides the library comes from the model
//! crate's `generated` module, i.e. from its build script (`fmu-build`).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use bearing_rotor::generated;
use fmu_pack::repository_file::{write_if_changed, Written};
use fmu_pack::{archive, fmus, glibc_baseline, library, ssp, verify};

/// The repository root (this crate sits one level below it).
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-pack lives inside the workspace")
        .to_path_buf()
}

/// Cargo's target directory, honouring `CARGO_TARGET_DIR`.
fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) => root.join(dir),
        None => root.join("target"),
    }
}

/// Writes `text` to `path` (relative to the workspace root) if it
/// changed, saying so.
fn write_doc(root: &Path, path: &str, text: &str) -> Result<(), String> {
    let path = root.join(path);
    if write_if_changed(&path, text)? == Written::Changed {
        eprintln!("fmu-pack: wrote {}", path.display());
    }
    Ok(())
}

/// Refuses a library that would not load on every glibc of the baseline,
/// and says what it needs.
fn check_library(library: &Path) -> Result<(), String> {
    let bytes =
        std::fs::read(library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
    let requirements = glibc_baseline::check_baseline(&library.display().to_string(), &bytes)?;
    eprintln!(
        "fmu-pack: {} needs {} (up to {})",
        library.display(),
        requirements.needed.join(", "),
        glibc_baseline::highest_glibc(&requirements).unwrap_or("no versioned symbol")
    );
    Ok(())
}

fn run(write_docs: bool) -> Result<Vec<PathBuf>, String> {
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

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let write_docs = match args.as_slice() {
        [] => false,
        [flag] if flag == "--write-docs" => true,
        _ => {
            eprintln!("usage: cargo run --release -p fmu-pack [-- --write-docs]");
            return ExitCode::from(2);
        }
    };
    match run(write_docs) {
        Ok(paths) => {
            for path in paths {
                println!("{}", path.display());
            }
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("fmu-pack: {message}");
            ExitCode::FAILURE
        }
    }
}
