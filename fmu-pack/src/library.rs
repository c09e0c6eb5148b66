//! Builds the FMUs' shared libraries for the glibc baseline.
//!
//! Linked by the host's toolchain, a library needs the symbol versions of
//! the glibc it was built on (2.35 and up on a current distribution), and
//! fails to load on anything older. So the libraries are linked with
//! cargo-zigbuild instead: `zig cc` links against stub libraries of glibc
//! 2.17 (the `.2.17` suffix of the target), with zig's own LLVM libunwind
//! standing in for GCC's `libgcc_eh.a`, statically (see
//! `fmu_build::link_unwinder_statically`). The target is the host's own
//! triple, so rustup needs no other standard library, but naming it puts
//! the libraries in `target/x86_64-unknown-linux-gnu/release/`, apart from
//! the host build's `target/release/` that `cargo test` writes.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::build_env;
use crate::error::PackError;
use crate::fmus::FmuSpec;
use crate::glibc_baseline;

/// The FMI platform `linux64`.
pub const TARGET: &str = "x86_64-unknown-linux-gnu";

/// Runs `cargo-zigbuild zigbuild --release --lib --target
/// x86_64-unknown-linux-gnu.2.17 -p <package>…` once for all `fmus` and
/// returns the path of each cdylib, in the order of `fmus`.
pub fn build_release_cdylibs(
    root: &Path,
    target: &Path,
    fmus: &[&FmuSpec],
) -> Result<Vec<PathBuf>, PackError> {
    let tools = build_env::ensure(target)?;
    let triple = glibc_baseline::zigbuild_target(TARGET);
    let mut args = vec!["zigbuild", "--release", "--lib", "--target", &triple];
    for fmu in fmus {
        args.extend(["-p", fmu.package]);
    }
    let mut command = Command::new(&tools.cargo_zigbuild);
    command
        .current_dir(root)
        .args(&args)
        .env("CARGO_ZIGBUILD_PYTHON_PATH", &tools.python);
    eprintln!("fmu-pack: cargo-zigbuild {}", args.join(" "));
    let status = command.status().map_err(|source| PackError::Spawn {
        program: tools.cargo_zigbuild.clone(),
        source,
    })?;
    if !status.success() {
        return Err(PackError::BuildFailed {
            arguments: args.join(" "),
            status,
        });
    }
    fmus.iter()
        .map(|fmu| {
            let library = target
                .join(TARGET)
                .join("release")
                .join(format!("lib{}.so", fmu.library));
            if library.is_file() {
                Ok(library)
            } else {
                Err(PackError::MissingLibrary { library })
            }
        })
        .collect()
}
