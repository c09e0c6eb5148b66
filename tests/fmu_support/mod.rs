//! Helpers for the tests that load the packed `target/fmu/BearingRotor.fmu`
//! (written by `cargo run --release -p fmu-pack`, which `scripts/test.sh`
//! runs before `cargo test`).
#![allow(dead_code)]

pub mod raw;

use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

/// The packed FMU, checked to come from this very source tree (same GUID).
pub fn packed_fmu() -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/BearingRotor.fmu");
    assert!(
        path.is_file(),
        "{} is missing: run `cargo run --release -p fmu-pack` first",
        path.display()
    );
    let import = fmi::import::from_path::<Fmi2Import>(&path).unwrap();
    assert_eq!(
        import.model_description().guid,
        bearing_rotor::generated::GUID,
        "{} is stale: run `cargo run --release -p fmu-pack` again",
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

/// The functions an FMI 2.0 co-simulation FMU exports: the common ones
/// (FMI 2.0 section 2.1) and those of Co-Simulation (section 4.2).
pub const FMI2_CO_SIMULATION_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The functions of Model Exchange (FMI 2.0 section 3.2) that the FMU
/// exports besides.
pub const FMI2_MODEL_EXCHANGE_FUNCTIONS: [&str; 10] = [
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// The FMU's shared library inside the importer's unpacked copy of the
/// packed FMU (valid while `import` lives).
pub fn shared_library(import: &Fmi2Import) -> PathBuf {
    import
        .archive_path()
        .join("binaries/linux64/BearingRotor.so")
}
