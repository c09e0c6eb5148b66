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

/// The 75 functions of FMI 3.0 (`fmi3FunctionTypes.h`), which the same
/// library exports for the FMI 3.0 FMU; the names differ from 2.0's.
pub const FMI3_FUNCTIONS: [&str; 75] = [
    "fmi3ActivateModelPartition",
    "fmi3CompletedIntegratorStep",
    "fmi3DeserializeFMUState",
    "fmi3DoStep",
    "fmi3EnterConfigurationMode",
    "fmi3EnterContinuousTimeMode",
    "fmi3EnterEventMode",
    "fmi3EnterInitializationMode",
    "fmi3EnterStepMode",
    "fmi3EvaluateDiscreteStates",
    "fmi3ExitConfigurationMode",
    "fmi3ExitInitializationMode",
    "fmi3FreeFMUState",
    "fmi3FreeInstance",
    "fmi3GetAdjointDerivative",
    "fmi3GetBinary",
    "fmi3GetBoolean",
    "fmi3GetClock",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetContinuousStates",
    "fmi3GetDirectionalDerivative",
    "fmi3GetEventIndicators",
    "fmi3GetFMUState",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt16",
    "fmi3GetInt32",
    "fmi3GetInt64",
    "fmi3GetInt8",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetOutputDerivatives",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3GetString",
    "fmi3GetUInt16",
    "fmi3GetUInt32",
    "fmi3GetUInt64",
    "fmi3GetUInt8",
    "fmi3GetVariableDependencies",
    "fmi3GetVersion",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateScheduledExecution",
    "fmi3Reset",
    "fmi3SerializeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SetBinary",
    "fmi3SetBoolean",
    "fmi3SetClock",
    "fmi3SetContinuousStates",
    "fmi3SetDebugLogging",
    "fmi3SetFMUState",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt16",
    "fmi3SetInt32",
    "fmi3SetInt64",
    "fmi3SetInt8",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3SetString",
    "fmi3SetTime",
    "fmi3SetUInt16",
    "fmi3SetUInt32",
    "fmi3SetUInt64",
    "fmi3SetUInt8",
    "fmi3Terminate",
    "fmi3UpdateDiscreteStates",
];

/// The FMU's shared library inside the importer's unpacked copy of the
/// packed FMU (valid while `import` lives).
pub fn shared_library(import: &Fmi2Import) -> PathBuf {
    import
        .archive_path()
        .join("binaries/linux64/BearingRotor.so")
}
