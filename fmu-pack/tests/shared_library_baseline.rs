//! Every shared library that `cargo run --release -p fmu-pack` packed —
//! in each `target/fmu/<model>.fmu`, each `target/fmu/fmi3/<model>.fmu` and in each FMU inside
//! `target/fmu/RunUp.ssp` — loads on glibc 2.17 and later: it needs no
//! library beyond glibc's and no symbol version above `GLIBC_2.17`
//! (`fmu_pack::elf` reads both from the ELF file, `fmu_pack::glibc_baseline`
//! holds them to the baseline).

use std::io::{Cursor, Read, Seek};
use std::path::{Path, PathBuf};

use fmu_pack::{elf, fmus, glibc_baseline};
use zip::ZipArchive;

/// `target/fmu`, honouring `CARGO_TARGET_DIR` as fmu-pack does.
fn fmu_dir() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let target = match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) => root.join(dir),
        None => root.join("target"),
    };
    target.join("fmu")
}

fn read_archive(path: &Path) -> ZipArchive<Cursor<Vec<u8>>> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| {
        panic!(
            "cannot read {}: {e} (run `cargo run --release -p fmu-pack` first)",
            path.display()
        )
    });
    ZipArchive::new(Cursor::new(bytes)).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn entry<R: Read + Seek>(archive: &mut ZipArchive<R>, name: &str) -> Vec<u8> {
    let mut bytes = Vec::new();
    archive
        .by_name(name)
        .unwrap()
        .read_to_end(&mut bytes)
        .unwrap();
    bytes
}

fn names<R: Read + Seek>(archive: &ZipArchive<R>) -> Vec<String> {
    archive
        .file_names()
        .map(|n| n.unwrap().into_owned())
        .collect()
}

/// The libraries under `binaries/` of the FMU `archive` (named `what`):
/// exactly `binaries/<platform>/<model>.so` (`linux64` in FMI 2.0,
/// `x86_64-linux` in 3.0), whose requirements are checked. Returns the
/// problems found, each naming the library.
fn check_fmu<R: Read + Seek>(
    what: &str,
    archive: &mut ZipArchive<R>,
    spec: &fmus::FmuSpec,
    platform: &str,
) -> Vec<String> {
    let binaries: Vec<String> = names(archive)
        .into_iter()
        .filter(|n| n.starts_with("binaries/") && !n.ends_with('/'))
        .collect();
    let expected = format!("binaries/{platform}/{}.so", spec.model_identifier);
    assert_eq!(
        binaries,
        std::slice::from_ref(&expected),
        "the binaries of {what}"
    );
    let library = entry(archive, &expected);
    match glibc_baseline::check_baseline(&format!("{what}: {expected}"), &library) {
        Ok(requirements) => {
            eprintln!(
                "{what}: {expected} needs {} (up to {})",
                requirements.needed.join(", "),
                glibc_baseline::highest_glibc(&requirements).unwrap_or("no versioned symbol")
            );
            Vec::new()
        }
        Err(e) => vec![e.to_string()],
    }
}

fn spec_named(file_name: &str) -> &'static fmus::FmuSpec {
    fmus::ALL
        .iter()
        .copied()
        .find(|spec| spec.file_name() == file_name)
        .unwrap_or_else(|| panic!("{file_name} is none of fmu-pack's FMUs"))
}

#[test]
fn every_packed_library_needs_at_most_glibc_2_17() {
    let dir = fmu_dir();
    let mut problems = Vec::new();
    let mut checked = 0;
    for spec in fmus::ALL {
        let path = dir.join(spec.file_name());
        let mut archive = read_archive(&path);
        problems.extend(check_fmu(
            &path.display().to_string(),
            &mut archive,
            spec,
            "linux64",
        ));
        checked += 1;
        if spec.fmi3.is_some() {
            let path = dir.join("fmi3").join(spec.file_name());
            let mut archive = read_archive(&path);
            problems.extend(check_fmu(
                &path.display().to_string(),
                &mut archive,
                spec,
                "x86_64-linux",
            ));
            checked += 1;
        }
    }
    let ssp = dir.join("RunUp.ssp");
    let mut package = read_archive(&ssp);
    let mut inside: Vec<String> = names(&package)
        .into_iter()
        .filter(|n| n.ends_with(".fmu"))
        .collect();
    inside.sort();
    let mut expected: Vec<String> = fmus::ALL
        .iter()
        .map(|s| format!("resources/{}", s.file_name()))
        .collect();
    expected.sort();
    assert_eq!(inside, expected, "the FMUs inside {}", ssp.display());
    for name in &inside {
        let spec = spec_named(name.strip_prefix("resources/").unwrap());
        let mut archive = ZipArchive::new(Cursor::new(entry(&mut package, name))).unwrap();
        let what = format!("{}!{name}", ssp.display());
        problems.extend(check_fmu(&what, &mut archive, spec, "linux64"));
        checked += 1;
    }
    let fmi3 = fmus::ALL.iter().filter(|s| s.fmi3.is_some()).count();
    assert_eq!(checked, 2 * fmus::ALL.len() + fmi3);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// The reader on a file the toolchain linked: this test program, which
/// needs the host's libc with versioned symbols.
#[test]
fn the_reader_reads_what_a_linker_wrote() {
    let exe = std::fs::read(std::env::current_exe().unwrap()).unwrap();
    let requirements = elf::read(&exe).unwrap();
    assert!(
        requirements.needed.iter().any(|l| l == "libc.so.6"),
        "{:?}",
        requirements.needed
    );
    assert!(requirements
        .versions
        .iter()
        .any(|v| v.file == "libc.so.6" && v.name == "GLIBC_2.2.5"));
    let write = requirements
        .imports
        .iter()
        .find(|i| i.name == "write")
        .expect("the test program imports write");
    assert_eq!(write.version.as_deref(), Some("GLIBC_2.2.5"));
    assert!(!write.weak);
    assert!(glibc_baseline::highest_glibc(&requirements).is_some());
}

/// The Python wheel that `scripts/test.sh` builds (`maturin build --zig
/// --compatibility manylinux2014`) carries the manylinux 2.17 tag, and its
/// extension module needs what the FMUs may need, nothing more, besides
/// the Python C API its interpreter provides (libpython is not linked).
///
/// Building the wheel takes maturin and zig from the test venv, which a
/// plain `cargo test` on a fresh clone does not have: `scripts/test.sh`
/// builds the wheel and then runs this test by name.
#[test]
#[ignore = "needs the wheel that scripts/test.sh builds; the script runs it"]
fn the_python_wheel_needs_at_most_glibc_2_17() {
    let wheels = fmu_dir().with_file_name("wheels");
    let found: Vec<PathBuf> = std::fs::read_dir(&wheels)
        .unwrap_or_else(|e| {
            panic!(
                "{}: {e} (the wheel is built by `bash scripts/test.sh`)",
                wheels.display()
            )
        })
        .map(|entry| entry.unwrap().path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("bearing_rotor-") && n.ends_with(".whl"))
        })
        .collect();
    let [wheel] = found.as_slice() else {
        panic!(
            "expected one bearing_rotor wheel in {}, found {found:?}",
            wheels.display()
        );
    };
    let name = wheel.file_name().unwrap().to_string_lossy().into_owned();
    assert!(
        name.contains("manylinux_2_17_x86_64") && name.contains("manylinux2014_x86_64"),
        "{name} does not carry the manylinux 2.17 tags"
    );
    let mut archive = read_archive(wheel);
    let modules: Vec<String> = names(&archive)
        .into_iter()
        .filter(|n| n.starts_with("bearing_rotor/") && n.ends_with(".so"))
        .collect();
    assert_eq!(
        modules.len(),
        1,
        "the extension modules of {name}: {modules:?}"
    );
    let library = entry(&mut archive, &modules[0]);
    let requirements = glibc_baseline::check_extension_module_baseline(
        &format!("{name}!{}", modules[0]),
        &library,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    eprintln!(
        "{name}: {} needs {} (up to {})",
        modules[0],
        requirements.needed.join(", "),
        glibc_baseline::highest_glibc(&requirements).unwrap_or("no versioned symbol")
    );
}
