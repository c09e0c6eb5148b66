//! Wrong calls on the packed FMU come back as errors with a message in the
//! master's log, never as crashes or NaN outputs.
// These tests call the loaded library's C functions directly.
#![allow(unsafe_code)]

mod fmu_support;

use std::ffi::CString;

use bearing_rotor::variables as var;
use fmi::fmi2::binding as c;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::Fmi2Res;
use fmi::traits::FmiImport;
use fmu_support::{logged, messages_of};

fn new_instance(name: &str, logging_on: bool) -> InstanceCS {
    fmu_support::import()
        .instantiate_cs(name, false, logging_on)
        .unwrap()
}

fn initialize(instance: &mut InstanceCS) {
    Common::setup_experiment(instance, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(instance).unwrap();
    Common::exit_initialization_mode(instance).unwrap();
}

/// Calls the raw fmi2Instantiate of the packed library.
fn raw_instantiate(
    name: &str,
    fmu_type: c::fmi2Type,
    guid: &str,
    callbacks: Option<&c::fmi2CallbackFunctions>,
) -> bool {
    let import = fmu_support::import();
    let binding = import.binding("BearingRotor").unwrap();
    let name = CString::new(name).unwrap();
    let guid = CString::new(guid).unwrap();
    let resources = CString::new("file:///tmp").unwrap();
    let callbacks = callbacks.map_or(std::ptr::null(), |c| c as *const _);
    // SAFETY: every pointer is valid or NULL where the test means NULL.
    let component = unsafe {
        binding.fmi2Instantiate(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            resources.as_ptr(),
            callbacks,
            0,
            1,
        )
    };
    if !component.is_null() {
        // SAFETY: a live instance, freed once.
        unsafe { binding.fmi2FreeInstance(component) };
    }
    !component.is_null()
}

fn callbacks() -> c::fmi2CallbackFunctions {
    c::fmi2CallbackFunctions {
        logger: Some(c::logger::callback_logger_handler),
        allocateMemory: Some(libc::calloc),
        freeMemory: Some(libc::free),
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

#[test]
fn instantiate_refuses_wrong_guid_and_incomplete_callbacks() {
    let guid = bearing_rotor::generated::GUID;
    let good = callbacks();
    assert!(raw_instantiate(
        "good",
        c::fmi2Type_fmi2CoSimulation,
        guid,
        Some(&good)
    ));

    assert!(!raw_instantiate(
        "wrong-guid",
        c::fmi2Type_fmi2CoSimulation,
        "{not-this-one}",
        Some(&good)
    ));
    assert!(logged(
        "wrong-guid",
        &["fmuGUID {not-this-one} does not match", guid]
    ));

    // Model Exchange is offered too (tests/fmu_model_exchange.rs).
    assert!(raw_instantiate(
        "model-exchange",
        c::fmi2Type_fmi2ModelExchange,
        guid,
        Some(&good)
    ));

    assert!(!raw_instantiate("bad-type", 7, guid, Some(&good)));
    assert!(logged("bad-type", &["fmuType 7"]));

    let no_memory = c::fmi2CallbackFunctions {
        freeMemory: None,
        ..good
    };
    assert!(!raw_instantiate(
        "no-free",
        c::fmi2Type_fmi2CoSimulation,
        guid,
        Some(&no_memory)
    ));
    assert!(logged(
        "no-free",
        &["allocateMemory and freeMemory must not be NULL"]
    ));

    assert!(!raw_instantiate(
        "",
        c::fmi2Type_fmi2CoSimulation,
        guid,
        Some(&good)
    ));

    // Nobody to log to: NULL, quietly.
    let no_logger = c::fmi2CallbackFunctions {
        logger: None,
        ..good
    };
    assert!(!raw_instantiate(
        "no-logger",
        c::fmi2Type_fmi2CoSimulation,
        guid,
        Some(&no_logger)
    ));
    assert!(!raw_instantiate(
        "no-callbacks",
        c::fmi2Type_fmi2CoSimulation,
        guid,
        None
    ));
    assert!(messages_of("no-logger").is_empty());
}

#[test]
fn bad_values_and_references_are_errors_naming_them() {
    let name = "bad-values";
    let mut fmu = new_instance(name, false);

    assert!(fmu.set_real(&[var::ROTOR_MASS], &[-1.0]).is_err());
    assert!(logged(
        name,
        &["fmi2SetReal", "rotor.mass must be > 0, got -1"]
    ));
    Common::reset(&mut fmu).unwrap();

    assert!(fmu.set_real(&[9999], &[1.0]).is_err());
    assert!(logged(
        name,
        &["fmi2SetReal", "unknown value reference 9999"]
    ));
    Common::reset(&mut fmu).unwrap();

    assert!(fmu.set_real(&[var::LOAD_FX], &[f64::NAN]).is_err());
    assert!(logged(name, &["load.Fx must be a finite number, got NaN"]));
    Common::reset(&mut fmu).unwrap();

    assert!(fmu.set_integer(&[var::BEARING_BALL_COUNT], &[2]).is_err());
    assert!(logged(name, &["bearing.ballCount must be >= 3, got 2"]));
    Common::reset(&mut fmu).unwrap();

    assert!(fmu.set_real(&[var::BEARING_BALL_COUNT], &[8.0]).is_err());
    assert!(logged(
        name,
        &["bearing.ballCount (value reference 109) is of type Integer, not Real"]
    ));
    Common::reset(&mut fmu).unwrap();

    assert!(fmu.set_real(&[var::RESONATOR1_AY], &[1.0]).is_err());
    assert!(logged(
        name,
        &["resonator1.ay is an output and cannot be set"]
    ));
    Common::reset(&mut fmu).unwrap();

    assert!(fmu.set_boolean(&[var::SHAFT_SPEED], &[1]).is_err());
    assert!(logged(
        name,
        &["shaft.speed (value reference 1) is of type Real, not Boolean"]
    ));
    Common::reset(&mut fmu).unwrap();

    // Each value is fine alone; together the balls do not fit the bearing.
    fmu.set_real(&[var::BEARING_BALL_DIAMETER], &[0.05])
        .unwrap();
    Common::setup_experiment(&mut fmu, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut fmu).unwrap();
    assert!(Common::exit_initialization_mode(&mut fmu).is_err());
    assert!(logged(
        name,
        &["fmi2ExitInitializationMode", "bearing.ballDiameter"]
    ));
}

#[test]
fn the_call_sequence_is_checked_and_an_error_is_final_until_reset() {
    let name = "sequence";
    let mut fmu = new_instance(name, false);
    assert!(fmu.do_step(0.0, 1e-4, true).is_err());
    assert!(logged(
        name,
        &["fmi2DoStep: not allowed in state Instantiated"]
    ));
    // In the error state only reading, reset and free are allowed.
    assert!(Common::setup_experiment(&mut fmu, None, 0.0, None).is_err());
    assert!(logged(
        name,
        &["fmi2SetupExperiment: not allowed in state Error"]
    ));
    Common::reset(&mut fmu).unwrap();

    initialize(&mut fmu);
    assert!(fmu.set_real(&[var::ROTOR_MASS], &[4.0]).is_err());
    assert!(logged(
        name,
        &["rotor.mass is a fixed parameter and can only be set before fmi2ExitInitializationMode"]
    ));
    let mut value = [f64::NAN];
    fmu.get_real(&[var::RESONATOR1_AY], &mut value).unwrap();
    assert!(value[0].is_finite());
    Common::reset(&mut fmu).unwrap();

    initialize(&mut fmu);
    fmu.set_real(
        &[var::BEARING1_OUTER_DEPTH, var::SHAFT_SPEED],
        &[5e-4, 30.0],
    )
    .unwrap();
    fmu.do_step(0.0, 1e-4, true).unwrap();
    assert!(fmu.do_step(0.0, 1e-4, true).is_err());
    assert!(logged(
        name,
        &["currentCommunicationPoint 0 is not the time of the FMU, 0.0001"]
    ));
    Common::reset(&mut fmu).unwrap();

    Common::setup_experiment(&mut fmu, None, 0.0, Some(1e-3)).unwrap();
    Common::enter_initialization_mode(&mut fmu).unwrap();
    Common::exit_initialization_mode(&mut fmu).unwrap();
    fmu.do_step(0.0, 1e-3, true).unwrap();
    assert!(fmu.do_step(1e-3, 1e-4, true).is_err());
    assert!(logged(
        name,
        &["would pass the stopTime 0.001 of fmi2SetupExperiment"]
    ));
    Common::reset(&mut fmu).unwrap();

    initialize(&mut fmu);
    assert!(fmu.do_step(0.0, 0.0, true).is_err());
    assert!(logged(
        name,
        &["communication step size must be a positive finite number, got 0"]
    ));
    Common::reset(&mut fmu).unwrap();

    initialize(&mut fmu);
    fmu.do_step(0.0, 1e-4, true).unwrap();
    fmu.do_step(1e-4, 2e-4, true).unwrap();
    assert_eq!(fmu.last_successful_time().unwrap(), 1e-4 + 2e-4);
    assert!(!fmu.terminated().unwrap());
    Common::terminate(&mut fmu).unwrap();
    assert!(fmu.do_step(3e-4, 1e-4, true).is_err());
    assert!(logged(
        name,
        &["fmi2DoStep: not allowed in state Terminated"]
    ));
}

#[test]
fn capabilities_not_offered_are_errors_with_the_reason() {
    let name = "not-offered";
    let mut fmu = new_instance(name, false);
    initialize(&mut fmu);
    let mut unknown = [0.0];
    assert!(Common::get_directional_derivative(
        &fmu,
        &[var::RESONATOR1_AY],
        &[var::SHAFT_SPEED],
        &[1.0],
        &mut unknown
    )
    .is_err());
    assert!(logged(
        name,
        &[
            "fmi2GetDirectionalDerivative: not supported",
            "providesDirectionalDerivative=\"false\""
        ]
    ));
    Common::reset(&mut fmu).unwrap();
    initialize(&mut fmu);
    assert!(fmu.cancel_step().is_err());
    assert!(logged(
        name,
        &["fmi2CancelStep: not allowed in state StepComplete"]
    ));
}

#[test]
fn a_numerical_failure_is_an_error_and_the_outputs_stay_finite() {
    let name = "blow-up";
    let mut fmu = new_instance(name, false);
    initialize(&mut fmu);
    // A load no bearing survives: the state overflows within the step.
    fmu.set_real(&[var::LOAD_FY], &[-1e300]).unwrap();
    assert!(fmu.do_step(0.0, 1e-3, true).is_err());
    assert!(logged(name, &["fmi2DoStep", "integration failed at t = "]));
    let vrs: Vec<u32> = var::outputs().map(|v| v.value_reference).collect();
    let mut values = vec![f64::NAN; vrs.len()];
    fmu.get_real(&vrs, &mut values).unwrap();
    assert!(values.iter().all(|x| x.is_finite()), "{values:?}");
}

#[test]
fn a_bearing_past_the_models_range_is_one_warning_logged_with_logging_off() {
    let name = "overload";
    let mut fmu = new_instance(name, false);
    initialize(&mut fmu);
    let ok = |result: Result<Fmi2Res, _>| matches!(result, Ok(Fmi2Res::OK));
    assert!(ok(fmu.do_step(0.0, 1e-3, true)));
    // −1e7 N deforms the lowest balls by millimetres: no bearing's load.
    fmu.set_real(&[var::LOAD_FY], &[-1e7]).unwrap();
    let mut warnings = 0;
    for k in 1..=30 {
        match fmu.do_step(k as f64 * 1e-3, 1e-3, true) {
            Ok(Fmi2Res::Warning) => warnings += 1,
            other => assert!(ok(other), "step {k}"),
        }
    }
    assert_eq!(warnings, 1, "reported once");
    assert!(logged(
        name,
        &[
            "fmi2DoStep: at t = ",
            "a ball of bearing 1 is deformed by",
            "more than 1 % of the ball diameter (7.200e-5 m)",
            "load.Fy"
        ]
    ));
    let vrs: Vec<u32> = var::outputs().map(|v| v.value_reference).collect();
    let mut values = vec![f64::NAN; vrs.len()];
    fmu.get_real(&vrs, &mut values).unwrap();
    assert!(values.iter().all(|x| x.is_finite()), "{values:?}");
}

#[test]
fn debug_logging_honours_the_categories() {
    let name = "categories";
    let mut fmu = new_instance(name, false);
    initialize(&mut fmu);
    let mut value = [0.0];
    fmu.get_real(&[var::ROTOR_X], &mut value).unwrap();
    assert!(
        !logged(name, &["fmi2GetReal"]),
        "logCalls is off: {:?}",
        messages_of(name)
    );

    fmu.set_debug_logging(true, &["logCalls"]).unwrap();
    fmu.get_real(&[var::ROTOR_X], &mut value).unwrap();
    assert!(
        logged(name, &["fmi2GetReal(vr = [20])"]),
        "{:?}",
        messages_of(name)
    );
    fmu.do_step(0.0, 1e-4, true).unwrap();
    assert!(!logged(name, &["Stats"]), "logSolver is off");

    fmu.set_debug_logging(true, &["logSolver"]).unwrap();
    fmu.do_step(1e-4, 1e-4, true).unwrap();
    assert!(
        logged(name, &["t = 0.0002: SolverStats"]),
        "{:?}",
        messages_of(name)
    );

    // An unknown category is refused, and its name (with a % that the
    // master's printf-style logger must not interpret) reaches the log.
    assert!(fmu.set_debug_logging(true, &["100%s"]).is_err());
    assert!(
        logged(name, &["unknown log category '100%s'"]),
        "{:?}",
        messages_of(name)
    );
    Common::reset(&mut fmu).unwrap();

    // Everything off: not even errors are reported.
    fmu.set_debug_logging(false, &[]).unwrap();
    let before = messages_of(name).len();
    assert!(fmu.set_real(&[9999], &[1.0]).is_err());
    assert_eq!(messages_of(name).len(), before);
}

#[test]
fn setup_experiment_tolerance_sets_the_solver_tolerance() {
    let name = "tolerance";
    let mut fmu = new_instance(name, false);
    Common::setup_experiment(&mut fmu, Some(1e-7), 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut fmu).unwrap();
    let mut value = [0.0];
    fmu.get_real(&[var::SOLVER_TOLERANCE], &mut value).unwrap();
    assert_eq!(value[0], 1e-7);
    Common::reset(&mut fmu).unwrap();
    assert!(Common::setup_experiment(&mut fmu, Some(0.5), 0.0, None).is_err());
    assert!(logged(
        name,
        &["tolerance: solver.tolerance must be <= 0.01, got 0.5"]
    ));
}

#[test]
fn reset_restores_the_start_values() {
    let mut fmu = new_instance("reset", false);
    fmu.set_real(&[var::UNBALANCE_MASS, var::SHAFT_SPEED], &[0.2, 90.0])
        .unwrap();
    fmu.set_integer(&[var::BEARING_BALL_COUNT], &[11]).unwrap();
    initialize(&mut fmu);
    fmu.do_step(0.0, 1e-3, true).unwrap();
    Common::reset(&mut fmu).unwrap();
    initialize(&mut fmu);
    let start = |name: &str| var::by_name(name).unwrap().start.unwrap();
    let mut reals = [0.0; 3];
    fmu.get_real(
        &[var::UNBALANCE_MASS, var::SHAFT_SPEED, var::SHAFT_ANGLE],
        &mut reals,
    )
    .unwrap();
    assert_eq!(reals, [start("unbalance.mass"), start("shaft.speed"), 0.0]);
    let mut balls = [0];
    fmu.get_integer(&[var::BEARING_BALL_COUNT], &mut balls)
        .unwrap();
    assert_eq!(balls[0] as f64, start("bearing.ballCount"));
    assert_eq!(fmu.last_successful_time().unwrap(), 0.0);
}
