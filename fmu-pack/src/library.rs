//! Builds the FMUs' shared libraries with the same cargo that runs us.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::fmus::FmuSpec;

/// Runs `cargo build --release --lib -p <package>…` once for all `fmus`
/// and returns the path of each cdylib, in the order of `fmus`.
pub fn build_release_cdylibs(
    root: &Path,
    target: &Path,
    fmus: &[&FmuSpec],
) -> Result<Vec<PathBuf>, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let mut args = vec!["build", "--release", "--lib"];
    for fmu in fmus {
        args.extend(["-p", fmu.package]);
    }
    let status = Command::new(&cargo)
        .current_dir(root)
        .args(&args)
        .status()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!("cargo {} failed ({status})", args.join(" ")));
    }
    fmus.iter()
        .map(|fmu| {
            let library = target.join("release").join(format!(
                "{}{}{}",
                std::env::consts::DLL_PREFIX,
                fmu.library,
                std::env::consts::DLL_SUFFIX
            ));
            if library.is_file() {
                Ok(library)
            } else {
                Err(format!("the build did not produce {}", library.display()))
            }
        })
        .collect()
}
