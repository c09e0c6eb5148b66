//! The packed `target/fmu/Drivetrain.fmu` (packed by the first test that
//! needs it, as `cargo run --release -p fmu-pack` does) through the `fmi` crate's importer: it reproduces the
//! native model bit for bit, follows the closed-form ramp, refuses bad
//! parameters with a logged message naming them, and its library needs
//! glibc only and exports exactly the FMI functions.

use std::path::PathBuf;
use std::process::Command;
use std::sync::{Mutex, OnceLock};

use drivetrain::variables as var;
use drivetrain::Drivetrain;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;

/// The packed FMU, packed once per test binary by `fmu_pack::pack` (what
/// `cargo run --release -p fmu-pack` runs), so the tests load what this
/// source tree builds.
fn packed_fmu() -> PathBuf {
    static PACKED: OnceLock<Result<(), String>> = OnceLock::new();
    if let Err(e) = PACKED.get_or_init(|| {
        fmu_pack::pack::pack_all(false)
            .map(|_| ())
            .map_err(|e| e.to_string())
    }) {
        panic!("packing the FMUs failed: {e}");
    }
    let root = fmu_pack::pack::workspace_root();
    fmu_pack::pack::target_dir(&root).join("fmu/Drivetrain.fmu")
}

/// The FMU's log messages, collected from the `log` facade (fmi-sys passes
/// them on with the instance name as target).
struct Capture(Mutex<Vec<(String, String)>>);

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        if record.module_path() == Some("logger") {
            self.0
                .lock()
                .unwrap()
                .push((record.target().to_string(), record.args().to_string()));
        }
    }
    fn flush(&self) {}
}

static CAPTURE: OnceLock<&'static Capture> = OnceLock::new();

fn import() -> Fmi2Import {
    CAPTURE.get_or_init(|| {
        let capture: &'static Capture = Box::leak(Box::new(Capture(Mutex::new(Vec::new()))));
        log::set_logger(capture).unwrap();
        log::set_max_level(log::LevelFilter::Trace);
        capture
    });
    let import = fmi::import::from_path::<Fmi2Import>(packed_fmu()).unwrap();
    assert_eq!(
        import.model_description().guid,
        drivetrain::generated::GUID,
        "Drivetrain.fmu is stale: run `cargo run --release -p fmu-pack` again"
    );
    import
}

/// Whether a message of `instance` contains every needle.
fn logged(instance: &str, needles: &[&str]) -> bool {
    CAPTURE
        .get()
        .unwrap()
        .0
        .lock()
        .unwrap()
        .iter()
        .any(|(i, m)| i == instance && needles.iter().all(|n| m.contains(n)))
}

fn initialize(instance: &mut InstanceCS, start_time: f64) {
    Common::setup_experiment(instance, None, start_time, None).unwrap();
    Common::enter_initialization_mode(instance).unwrap();
    Common::exit_initialization_mode(instance).unwrap();
}

const OUTPUTS: [u32; 4] = [
    var::SHAFT_SPEED,
    var::SHAFT_ANGLE,
    var::MESH_FX,
    var::MESH_FY,
];

#[test]
fn the_fmu_is_the_native_model_and_follows_the_closed_form() {
    let import = import();
    let mut fmu = import.instantiate_cs("run-up", false, true).unwrap();
    let mut native = Drivetrain::new();
    fmu.set_integer(&[var::GEAR_TEETH], &[31]).unwrap();
    native.set_integer(var::GEAR_TEETH, 31).unwrap();
    fmu.set_real(&[var::MOTOR_RAMP_START, var::MOTOR_RAMP_TIME], &[0.5, 2.0])
        .unwrap();
    native.set_real(var::MOTOR_RAMP_START, 0.5).unwrap();
    native.set_real(var::MOTOR_RAMP_TIME, 2.0).unwrap();
    initialize(&mut fmu, 0.25);
    native.initialize(0.25).unwrap();
    let mut values = [f64::NAN; 4];
    let mut t = 0.25;
    // Uneven steps: the outputs are closed forms of the time.
    for k in 0..4000 {
        let h = if k % 3 == 0 { 1e-3 } else { 2.5e-4 };
        fmu.do_step(t, h, true).unwrap();
        native.do_step(h).unwrap();
        t += h;
        fmu.get_real(&OUTPUTS, &mut values).unwrap();
        for (vr, value) in OUTPUTS.iter().zip(values) {
            assert_eq!(value.to_bits(), native.get_real(*vr).unwrap().to_bits());
        }
    }
    // t = 0.25 + 1334 * 1e-3 + 2666 * 2.5e-4 = 2.2505, inside the ramp (0.5 to 2.5 s).
    assert!((t - 2.2505).abs() < 1e-9);
    let expected_speed = 20.0 + 280.0 * (t - 0.5) / 2.0;
    assert!((values[0] - expected_speed).abs() < 1e-9, "{values:?}");
    // 20 rad/s from 0.25 to 0.5, then the ramp's trapezoid up to t.
    let expected_angle = 20.0 * 0.25 + (20.0 + expected_speed) / 2.0 * (t - 0.5);
    assert!((values[1] - expected_angle).abs() < 1e-9, "{values:?}");
    let force = 50.0 + 10.0 * (31.0 * expected_angle).sin();
    let angle = -1.2217304763960306f64;
    assert!((values[2] - force * angle.cos()).abs() < 1e-6);
    assert!((values[3] - force * angle.sin()).abs() < 1e-6);
}

#[test]
fn bad_parameters_are_refused_with_a_logged_message() {
    let import = import();
    let mut fmu = import.instantiate_cs("bad", false, true).unwrap();
    assert!(fmu.set_integer(&[var::GEAR_TEETH], &[0]).is_err());
    assert!(logged("bad", &["gear.teeth must be >= 1, got 0"]));

    let mut fmu = import.instantiate_cs("bad-ramp", false, true).unwrap();
    assert!(fmu.set_real(&[var::MOTOR_RAMP_TIME], &[0.0]).is_err());
    assert!(logged("bad-ramp", &["motor.rampTime must be > 0, got 0"]));

    let mut fmu = import.instantiate_cs("nan", false, true).unwrap();
    assert!(fmu.set_real(&[var::GEAR_MEAN_FORCE], &[f64::NAN]).is_err());
    assert!(logged("nan", &["gear.meanForce must be a finite number"]));

    let mut fmu = import.instantiate_cs("output", false, true).unwrap();
    assert!(fmu.set_real(&[var::MESH_FX], &[1.0]).is_err());
    assert!(logged("output", &["mesh.Fx is an output"]));

    let mut fmu = import.instantiate_cs("fixed", false, true).unwrap();
    initialize(&mut fmu, 0.0);
    assert!(fmu.set_real(&[var::MOTOR_END_SPEED], &[100.0]).is_err());
    assert!(logged("fixed", &["motor.endSpeed is a fixed parameter"]));

    let mut fmu = import.instantiate_cs("step", false, true).unwrap();
    initialize(&mut fmu, 0.0);
    assert!(fmu.do_step(0.0, -1.0, true).is_err());
    assert!(logged(
        "step",
        &["communication step size must be a positive finite number"]
    ));
}

fn tool_output(tool: &str, args: &[&str]) -> String {
    let output = Command::new(tool).args(args).output().unwrap();
    assert!(output.status.success(), "{tool} {args:?}");
    String::from_utf8(output.stdout).unwrap()
}

#[test]
fn the_library_needs_glibc_only_and_exports_the_fmi_functions() {
    let import = import();
    let library = import.archive_path().join("binaries/linux64/Drivetrain.so");
    let library = library.to_str().unwrap();
    let ldd = tool_output("ldd", &[library]);
    for needed in ldd.lines().filter_map(|l| l.split_whitespace().next()) {
        assert!(
            [
                "linux-vdso.so",
                "libc.so.",
                "libm.so.",
                "libdl.so.",
                "libpthread.so.",
                "librt.so."
            ]
            .iter()
            .any(|p| needed.starts_with(p))
                || needed.contains("ld-linux"),
            "Drivetrain.so needs {needed}:\n{ldd}"
        );
    }
    let nm = tool_output("nm", &["-D", "--defined-only", library]);
    let exported: Vec<&str> = nm
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .collect();
    // The shared FMI layer exports the whole FMI 2.0 API, Model Exchange
    // functions included (44), and the 75 functions of FMI 3.0 for the 3.0
    // FMU, which holds the same library; a Co-Simulation-only model
    // refuses Model Exchange when instantiated.
    let fmi2 = exported.iter().filter(|s| s.starts_with("fmi2")).count();
    let fmi3 = exported.iter().filter(|s| s.starts_with("fmi3")).count();
    assert_eq!((fmi2, fmi3, exported.len()), (44, 75, 119), "{exported:?}");
    for name in [
        "fmi3InstantiateCoSimulation",
        "fmi3DoStep",
        "fmi2Instantiate",
        "fmi2DoStep",
        "fmi2SerializeFMUstate",
        "fmi2GetString",
        "fmi2GetDerivatives",
    ] {
        assert!(exported.contains(&name), "{name}");
    }
}

#[test]
fn the_committed_variable_table_is_the_generated_one() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../drivetrain/VARIABLES.md");
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == drivetrain::generated::VARIABLES_MARKDOWN,
        "{} is stale: run `cargo run --release -p fmu-pack -- --write-docs`",
        path.display()
    );
}
