//! Helpers for the tests that load `target/fmu/BearingRotor.fmu`. The
//! first test of a test binary that needs it packs it (`fmu_pack::pack`,
//! what `cargo run --release -p fmu-pack` runs: the release library for the
//! glibc baseline, then the archives), so the tests load what this source
//! tree builds; when the packed files are up to date that takes a second.
#![allow(dead_code)]

pub mod raw;

use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

/// The packed FMU, packed by this test binary once, and checked to come
/// from this very source tree (same GUID).
pub fn packed_fmu() -> PathBuf {
    static PACKED: OnceLock<Result<(), String>> = OnceLock::new();
    if let Err(e) = PACKED.get_or_init(|| {
        fmu_pack::pack::pack_all(false)
            .map(|_| ())
            .map_err(|e| e.to_string())
    }) {
        panic!("packing the FMUs failed: {e}");
    }
    let root = fmu_pack::pack::workspace_root();
    let path = fmu_pack::pack::target_dir(&root).join("fmu/BearingRotor.fmu");
    let import = fmi::import::from_path::<Fmi2Import>(&path).unwrap();
    assert_eq!(
        import.model_description().guid,
        bearing_rotor::generated::GUID,
        "{} does not come from this source tree",
        path.display()
    );
    path
}

/// The FMU unpacked by the `fmi` crate's importer.
pub fn import() -> Fmi2Import {
    capture_log();
    fmi::import::from_path::<Fmi2Import>(packed_fmu()).unwrap()
}

/// One message the FMU sent to the master's logger.
#[derive(Debug, Clone)]
pub struct LogLine {
    pub instance: String,
    pub level: log::Level,
    pub message: String,
}

struct Capture(Mutex<Vec<LogLine>>);

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        // fmi-sys formats the FMU's printf-style message and passes it on
        // with the instance name as target.
        if record.module_path() == Some("logger") {
            self.0.lock().unwrap().push(LogLine {
                instance: record.target().to_string(),
                level: record.level(),
                message: record.args().to_string(),
            });
        }
    }
    fn flush(&self) {}
}

static CAPTURE: OnceLock<&'static Capture> = OnceLock::new();

/// Routes the FMU's log messages (through fmi-sys and the `log` facade)
/// into a list the tests can read.
pub fn capture_log() {
    CAPTURE.get_or_init(|| {
        let capture: &'static Capture = Box::leak(Box::new(Capture(Mutex::new(Vec::new()))));
        log::set_logger(capture).expect("no other logger in this test binary");
        log::set_max_level(log::LevelFilter::Trace);
        capture
    });
}

/// The messages logged so far by the instance named `instance`.
pub fn messages_of(instance: &str) -> Vec<String> {
    let capture = CAPTURE.get().expect("capture_log() was called");
    capture
        .0
        .lock()
        .unwrap()
        .iter()
        .filter(|l| l.instance == instance)
        .map(|l| l.message.clone())
        .collect()
}

/// Whether some message of `instance` contains every one of `needles`.
pub fn logged(instance: &str, needles: &[&str]) -> bool {
    messages_of(instance)
        .iter()
        .any(|m| needles.iter().all(|n| m.contains(n)))
}

/// The function names of each standard, as `fmi2-export` exports them
/// (not every test binary names them).
#[allow(unused_imports)]
pub use fmi2_export::function_names::{
    FMI2_CO_SIMULATION_FUNCTIONS, FMI2_MODEL_EXCHANGE_FUNCTIONS, FMI3_FUNCTIONS,
};

/// The FMU's shared library inside the importer's unpacked copy of the
/// packed FMU (valid while `import` lives).
pub fn shared_library(import: &Fmi2Import) -> PathBuf {
    import
        .archive_path()
        .join("binaries/linux64/BearingRotor.so")
}
