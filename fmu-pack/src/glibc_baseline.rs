//! The glibc baseline the FMUs and the Python wheel promise, in one place:
//! the oldest glibc their libraries load with and the only libraries they
//! may need, and the check of an ELF file's [`Requirements`] against both.

use crate::elf::{self, Requirements};
use crate::error::PackError;

/// The oldest glibc the FMUs' libraries load with: every versioned symbol
/// they import must be at most `GLIBC_2.17` (CentOS 7, RHEL 7, Ubuntu 14.04,
/// Debian 8 and everything newer).
pub const GLIBC_BASELINE: [u32; 2] = [2, 17];

/// The only libraries a library may need: glibc's C library, math
/// library, threads, `dlopen` and the dynamic loader itself (up to 2.33
/// glibc kept threads and `dlopen` in libraries of their own).
pub const ALLOWED_LIBRARIES: [&str; 5] = [
    "libc.so.6",
    "libm.so.6",
    "libpthread.so.0",
    "libdl.so.2",
    "ld-linux-x86-64.so.2",
];

/// The cargo-zigbuild target that links against glibc's stubs of the
/// baseline: `x86_64-unknown-linux-gnu.2.17`.
pub fn zigbuild_target(triple: &str) -> String {
    format!("{triple}.{}.{}", GLIBC_BASELINE[0], GLIBC_BASELINE[1])
}

/// `GLIBC_2.2.5` -> `[2, 2, 5]`; `None` for other names (`GLIBC_PRIVATE`).
fn glibc_version(name: &str) -> Option<Vec<u32>> {
    name.strip_prefix("GLIBC_")?
        .split('.')
        .map(|n| n.parse().ok())
        .collect()
}

/// The highest `GLIBC_x.y` version the library needs, as written.
pub fn highest_glibc(requirements: &Requirements) -> Option<&str> {
    requirements
        .versions
        .iter()
        .filter_map(|v| Some((glibc_version(&v.name)?, v.name.as_str())))
        .max()
        .map(|(_, name)| name)
}

/// Every way the library fails the baseline, one line each: a needed
/// library outside glibc, a symbol version above `GLIBC_2.17` (with the
/// symbols bound to it) or of no glibc release, a strong import without a
/// version (the linker found it in none of glibc 2.17's libraries).
pub fn baseline_violations(requirements: &Requirements) -> Vec<String> {
    let baseline = format!("GLIBC_{}.{}", GLIBC_BASELINE[0], GLIBC_BASELINE[1]);
    let mut problems = Vec::new();
    for library in &requirements.needed {
        if !ALLOWED_LIBRARIES.contains(&library.as_str()) {
            problems.push(format!(
                "needs {library}, which is not part of glibc (allowed: {})",
                ALLOWED_LIBRARIES.join(", ")
            ));
        }
    }
    for version in &requirements.versions {
        let too_new = match glibc_version(&version.name) {
            Some(v) => v.as_slice() > GLIBC_BASELINE.as_slice(),
            None => true,
        };
        if too_new {
            let symbols: Vec<&str> = requirements
                .imports
                .iter()
                .filter(|i| i.index == version.index)
                .map(|i| i.name.as_str())
                .collect();
            problems.push(format!(
                "needs {} of {} (above the baseline {baseline}){} for {}",
                version.name,
                version.file,
                if version.weak { ", weakly," } else { "" },
                symbols.join(", ")
            ));
        }
    }
    for import in &requirements.imports {
        if import.version.is_none() && !import.weak {
            problems.push(format!(
                "imports {} without a symbol version (no glibc {}.{} library defines it)",
                import.name, GLIBC_BASELINE[0], GLIBC_BASELINE[1]
            ));
        }
    }
    problems
}

/// [`baseline_violations`] of the library `bytes` as one error naming
/// `what`.
pub fn check_baseline(what: &str, bytes: &[u8]) -> Result<Requirements, PackError> {
    check(what, bytes, |_| false)
}

/// [`check_baseline`] for a Python extension module: the interpreter that
/// loads it defines Python's C API (`Py…`, `_Py…`), unversioned and
/// without a library to name, so those imports are expected; everything
/// else is held to the baseline. (Used by `tests/shared_library_baseline.rs`
/// for the Python wheel.)
pub fn check_extension_module_baseline(
    what: &str,
    bytes: &[u8],
) -> Result<Requirements, PackError> {
    check(what, bytes, |name| {
        name.starts_with("Py") || name.starts_with("_Py")
    })
}

fn check(
    what: &str,
    bytes: &[u8],
    from_the_host: impl Fn(&str) -> bool,
) -> Result<Requirements, PackError> {
    let mut requirements = elf::read(bytes).map_err(|source| PackError::Elf {
        file: what.to_string(),
        source,
    })?;
    requirements
        .imports
        .retain(|i| !(i.version.is_none() && from_the_host(&i.name)));
    let problems = baseline_violations(&requirements);
    if problems.is_empty() {
        Ok(requirements)
    } else {
        Err(PackError::Baseline {
            file: what.to_string(),
            baseline: GLIBC_BASELINE,
            problems,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::elf::{Import, NeededVersion};

    fn version(file: &str, name: &str, index: u16) -> NeededVersion {
        NeededVersion {
            file: file.into(),
            name: name.into(),
            weak: false,
            index,
        }
    }

    fn import(name: &str, version: Option<(&str, u16)>, weak: bool) -> Import {
        Import {
            name: name.into(),
            version: version.map(|(name, _)| name.into()),
            weak,
            index: version.map_or(1, |(_, index)| index),
        }
    }

    /// What the libraries built against glibc 2.35+ needed.
    fn too_new() -> Requirements {
        Requirements {
            needed: vec!["libm.so.6".into(), "libc.so.6".into()],
            versions: vec![
                version("libm.so.6", "GLIBC_2.2.5", 2),
                version("libm.so.6", "GLIBC_2.35", 3),
                version("libc.so.6", "GLIBC_2.17", 4),
                version("libc.so.6", "GLIBC_2.35", 5),
            ],
            imports: vec![
                import("sin", Some(("GLIBC_2.2.5", 2)), false),
                import("hypot", Some(("GLIBC_2.35", 3)), false),
                import("clock_gettime", Some(("GLIBC_2.17", 4)), false),
                import("_dl_find_object", Some(("GLIBC_2.35", 5)), false),
                import("gettid", None, true),
            ],
        }
    }

    #[test]
    fn a_version_above_the_baseline_is_named_with_its_symbols() {
        let problems = baseline_violations(&too_new());
        assert_eq!(
            problems,
            [
                "needs GLIBC_2.35 of libm.so.6 (above the baseline GLIBC_2.17) for hypot",
                "needs GLIBC_2.35 of libc.so.6 (above the baseline GLIBC_2.17) for _dl_find_object"
            ]
        );
        assert_eq!(highest_glibc(&too_new()), Some("GLIBC_2.35"));
    }

    #[test]
    fn the_baseline_itself_and_weak_unversioned_imports_pass() {
        let mut requirements = too_new();
        requirements.versions.retain(|v| v.name != "GLIBC_2.35");
        requirements
            .imports
            .retain(|i| i.version.as_deref() != Some("GLIBC_2.35"));
        assert_eq!(baseline_violations(&requirements), Vec::<String>::new());
        assert_eq!(highest_glibc(&requirements), Some("GLIBC_2.17"));
    }

    #[test]
    fn a_library_outside_glibc_and_an_unversioned_strong_import_fail() {
        let mut requirements = too_new();
        requirements.versions.retain(|v| v.name != "GLIBC_2.35");
        requirements
            .imports
            .retain(|i| i.version.as_deref() != Some("GLIBC_2.35"));
        requirements.needed.push("libgcc_s.so.1".into());
        requirements
            .versions
            .push(version("libc.so.6", "GLIBC_PRIVATE", 6));
        requirements
            .imports
            .push(import("_dl_find_object", None, false));
        let problems = baseline_violations(&requirements);
        assert_eq!(problems.len(), 3, "{problems:?}");
        assert!(
            problems[0].starts_with("needs libgcc_s.so.1,"),
            "{problems:?}"
        );
        assert!(
            problems[1].starts_with("needs GLIBC_PRIVATE"),
            "{problems:?}"
        );
        assert!(
            problems[2].contains("_dl_find_object without"),
            "{problems:?}"
        );
    }

    #[test]
    fn versions_compare_as_numbers() {
        assert!(glibc_version("GLIBC_2.2.5").unwrap() < glibc_version("GLIBC_2.17").unwrap());
        assert!(glibc_version("GLIBC_2.17").unwrap() < glibc_version("GLIBC_2.17.1").unwrap());
        assert!(glibc_version("GLIBC_2.3.4").unwrap() < glibc_version("GLIBC_2.14").unwrap());
        assert_eq!(glibc_version("GLIBC_PRIVATE"), None);
    }
}
