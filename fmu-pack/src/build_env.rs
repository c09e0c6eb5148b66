//! The pinned linker toolchain: cargo-zigbuild and zig, the PyPI packages
//! of `fmu-pack/build-requirements.txt`, installed into a venv of their own
//! under cargo's target directory (`target/build-env`) the first time they
//! are needed and again whenever the pins change.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::error::PackError;

/// The pins, compiled in: the venv is stamped with them.
const REQUIREMENTS: &str = include_str!("../build-requirements.txt");

/// The venv's tools.
pub struct Zigbuild {
    /// `cargo-zigbuild` (run as `cargo-zigbuild zigbuild …`).
    pub cargo_zigbuild: PathBuf,
    /// The venv's Python, which has the `ziglang` module (`python -m
    /// ziglang` is zig; cargo-zigbuild is pointed at it with
    /// `CARGO_ZIGBUILD_PYTHON_PATH`, so no other zig on the machine is used).
    pub python: PathBuf,
}

/// `name==version` of each pin, for messages.
fn pins() -> Vec<&'static str> {
    REQUIREMENTS
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .collect()
}

const SET_UP: &str = "bash scripts/setup-build-env.sh";

/// Runs `command`, failing with `what` and a hint on a bad exit.
fn run(mut command: Command, what: &str) -> Result<(), PackError> {
    let status = command.status().map_err(|source| PackError::SetupSpawn {
        what: what.to_string(),
        command: format!("{command:?}"),
        hint: SET_UP,
        source,
    })?;
    if status.success() {
        Ok(())
    } else {
        Err(PackError::SetupFailed {
            what: what.to_string(),
            status,
            hint: SET_UP,
        })
    }
}

/// The venv under `target`, created or refreshed if its stamp differs from
/// the pins.
pub fn ensure(target: &Path) -> Result<Zigbuild, PackError> {
    let venv = target.join("build-env");
    let tools = Zigbuild {
        cargo_zigbuild: venv.join("bin/cargo-zigbuild"),
        python: venv.join("bin/python"),
    };
    let stamp = venv.join("build-requirements.txt");
    let installed = std::fs::read_to_string(&stamp).ok();
    if installed.as_deref() == Some(REQUIREMENTS)
        && tools.cargo_zigbuild.is_file()
        && tools.python.is_file()
    {
        return Ok(tools);
    }
    eprintln!(
        "fmu-pack: installing the pinned linker toolchain ({}) from PyPI into {}",
        pins().join(", "),
        venv.display()
    );
    if venv.exists() {
        std::fs::remove_dir_all(&venv).map_err(PackError::io("remove the stale", &venv))?;
    }
    let mut create = Command::new("python3");
    create.args(["-m", "venv"]).arg(&venv);
    run(create, &format!("python3 -m venv {}", venv.display()))?;
    let requirements = venv.join("requirements.partial");
    std::fs::write(&requirements, REQUIREMENTS).map_err(PackError::io("write", &requirements))?;
    let mut install = Command::new(&tools.python);
    install
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
        ])
        .arg("--requirement")
        .arg(&requirements);
    run(install, "pip install of the linker toolchain")?;
    std::fs::rename(&requirements, &stamp).map_err(PackError::io("write", &stamp))?;
    Ok(tools)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pins_are_exact_versions_of_zig_and_cargo_zigbuild() {
        let pins = pins();
        assert_eq!(pins.len(), 2, "{pins:?}");
        for (pin, package) in pins.iter().zip(["ziglang==", "cargo-zigbuild=="]) {
            let version = pin.strip_prefix(package).unwrap_or_else(|| panic!("{pin}"));
            assert!(
                version.split('.').all(|n| n.parse::<u32>().is_ok()),
                "{pin} is no exact version"
            );
        }
    }
}
