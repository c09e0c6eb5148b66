//! Model Exchange through the packed FMU's C functions (dlopen via
//! fmi-sys): the FMI 2.0 state machine of section 3.2.3, the checks of
//! every argument (NULL arrays, nx and ni, non-finite states), and that the
//! derivatives, event indicators and directional derivatives are those of
//! the library's model.
// These tests call the loaded library's C functions directly.
#![allow(unsafe_code)]

mod fmu_support;

use std::ffi::CString;

use bearing_rotor::model::state::{ROTOR_Y, STATE_COUNT};
use bearing_rotor::model::EVENT_INDICATOR_COUNT;
use bearing_rotor::variables as var;
use bearing_rotor::Simulation;
use fmi::fmi2::binding as c;
use fmu_support::logged;
use fmu_support::raw::{Library, ERROR, OK};

/// A Model Exchange instance, freed on drop.
struct Me<'a> {
    lib: &'a Library,
    c: c::fmi2Component,
    _callbacks: Box<c::fmi2CallbackFunctions>,
}

impl<'a> Me<'a> {
    fn new(lib: &'a Library, name: &str) -> Me<'a> {
        let callbacks = Box::new(c::fmi2CallbackFunctions {
            logger: Some(c::logger::callback_logger_handler),
            allocateMemory: Some(libc::calloc),
            freeMemory: Some(libc::free),
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        let name = CString::new(name).unwrap();
        let guid = CString::new(bearing_rotor::generated::GUID).unwrap();
        let resources = CString::new("file:///tmp").unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance.
        let component = unsafe {
            lib.binding.fmi2Instantiate(
                name.as_ptr(),
                c::fmi2Type_fmi2ModelExchange,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                1,
            )
        };
        assert!(!component.is_null());
        Me {
            lib,
            c: component,
            _callbacks: callbacks,
        }
    }

    fn b(&self) -> &c::Fmi2Binding {
        &self.lib.binding
    }

    /// Setup, initialization, one event iteration; ends in event mode.
    fn initialize(&self) {
        // SAFETY: a live instance and a writable event info.
        unsafe {
            assert_eq!(
                self.b().fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0),
                OK
            );
            assert_eq!(self.b().fmi2EnterInitializationMode(self.c), OK);
            assert_eq!(self.b().fmi2ExitInitializationMode(self.c), OK);
            let mut info: c::fmi2EventInfo = std::mem::zeroed();
            info.newDiscreteStatesNeeded = 1;
            assert_eq!(self.b().fmi2NewDiscreteStates(self.c, &mut info), OK);
            assert_eq!(info.newDiscreteStatesNeeded, 0);
            assert_eq!(info.terminateSimulation, 0);
            assert_eq!(info.nextEventTimeDefined, 0);
        }
    }

    /// In continuous-time mode.
    fn continuous(lib: &'a Library, name: &str) -> Me<'a> {
        let me = Me::new(lib, name);
        me.initialize();
        // SAFETY: a live instance.
        assert_eq!(unsafe { me.b().fmi2EnterContinuousTimeMode(me.c) }, OK);
        me
    }

    fn set_states(&self, x: &[f64]) -> c::fmi2Status {
        // SAFETY: x.len() readable values.
        unsafe {
            self.b()
                .fmi2SetContinuousStates(self.c, x.as_ptr(), x.len())
        }
    }

    fn derivatives(&self) -> Vec<f64> {
        let mut dx = vec![f64::NAN; STATE_COUNT];
        // SAFETY: nx writable values.
        let status = unsafe {
            self.b()
                .fmi2GetDerivatives(self.c, dx.as_mut_ptr(), dx.len())
        };
        assert_eq!(status, OK);
        dx
    }

    fn indicators(&self) -> Vec<f64> {
        let mut z = vec![f64::NAN; EVENT_INDICATOR_COUNT];
        // SAFETY: ni writable values.
        let status = unsafe {
            self.b()
                .fmi2GetEventIndicators(self.c, z.as_mut_ptr(), z.len())
        };
        assert_eq!(status, OK);
        z
    }
}

impl Drop for Me<'_> {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { self.lib.binding.fmi2FreeInstance(self.c) };
    }
}

/// A loaded state with the ball over bearing 1's defect near the load zone.
fn loaded_state() -> [f64; STATE_COUNT] {
    let mut x = [0.0; STATE_COUNT];
    x[0] = 1e-6;
    x[1] = -1.35e-5;
    x[3] = -1e-6;
    x[4] = 2e-10;
    x[12] = 3e-6;
    x[16] = 0.6;
    x[17] = 4.8124 + 0.0004;
    x
}

#[test]
fn the_model_exchange_sequence_gives_the_models_derivatives_and_indicators() {
    let lib = Library::load();
    let me = Me::new(&lib, "me-sequence");
    // SAFETY (whole test): a live instance, arrays of the sizes passed.
    unsafe {
        let mut nominals = vec![0.0; STATE_COUNT];
        assert_eq!(
            me.b()
                .fmi2GetNominalsOfContinuousStates(me.c, nominals.as_mut_ptr(), STATE_COUNT),
            OK,
            "allowed right after fmi2Instantiate"
        );
        assert!(nominals.iter().all(|&n| n > 0.0 && n.is_finite()));
        me.initialize();
        let mut x0 = vec![f64::NAN; STATE_COUNT];
        assert_eq!(
            me.b()
                .fmi2GetContinuousStates(me.c, x0.as_mut_ptr(), STATE_COUNT),
            OK
        );
        assert!(
            x0.iter().all(|&v| v == 0.0),
            "at rest, concentric (docs/design/MODEL.md)"
        );
        assert_eq!(me.b().fmi2EnterContinuousTimeMode(me.c), OK);
        assert_eq!(me.b().fmi2SetTime(me.c, 0.125), OK);
        let x = loaded_state();
        assert_eq!(me.set_states(&x), OK);
        let speed = [23.0];
        assert_eq!(
            me.b()
                .fmi2SetReal(me.c, [var::SHAFT_SPEED].as_ptr(), 1, speed.as_ptr()),
            OK,
            "inputs may be set in continuous-time mode"
        );
        let dx = me.derivatives();
        let z = me.indicators();
        let (mut enter, mut terminate) = (1, 1);
        assert_eq!(
            me.b()
                .fmi2CompletedIntegratorStep(me.c, 1, &mut enter, &mut terminate),
            OK
        );
        assert_eq!((enter, terminate), (0, 0));

        // The library's model at the same point.
        let mut sim = Simulation::new();
        sim.initialize(0.0).unwrap();
        sim.set_real(var::SHAFT_SPEED, 23.0).unwrap();
        sim.set_time(0.125).unwrap();
        sim.set_continuous_states(&x).unwrap();
        assert_eq!(dx.as_slice(), sim.state_derivatives().unwrap().as_slice());
        assert_eq!(z.as_slice(), &sim.event_indicators().unwrap());
        assert_eq!(
            nominals.as_slice(),
            sim.state_nominals().unwrap().as_slice()
        );
        // Outputs follow the states: der(rotor.vy) and resonator1.ay by reference.
        let mut values = [0.0; 2];
        let vrs = [var::DER_ROTOR_VY, var::ROTOR_Y];
        assert_eq!(
            me.b()
                .fmi2GetReal(me.c, vrs.as_ptr(), 2, values.as_mut_ptr()),
            OK
        );
        assert_eq!(values, [dx[9], x[ROTOR_Y]]);

        assert_eq!(me.b().fmi2EnterEventMode(me.c), OK);
        let mut info: c::fmi2EventInfo = std::mem::zeroed();
        assert_eq!(me.b().fmi2NewDiscreteStates(me.c, &mut info), OK);
        // A tunable parameter changes in event mode, not in continuous time.
        let depth = [1e-6];
        let vr = [var::BEARING1_OUTER_DEPTH];
        assert_eq!(me.b().fmi2SetReal(me.c, vr.as_ptr(), 1, depth.as_ptr()), OK);
        assert_eq!(me.b().fmi2EnterContinuousTimeMode(me.c), OK);
        assert_ne!(
            me.derivatives(),
            dx,
            "the shallower defect changes the force"
        );
        assert_eq!(
            me.b().fmi2SetReal(me.c, vr.as_ptr(), 1, depth.as_ptr()),
            ERROR
        );
        assert!(logged(
            "me-sequence",
            &["bearing1.outer.depth", "continuous-time mode"]
        ));
    }
}

#[test]
fn calls_in_the_wrong_state_are_refused() {
    let lib = Library::load();
    let me = Me::new(&lib, "me-states");
    // SAFETY (whole test): live instances, arrays of the sizes passed.
    unsafe {
        let x = [0.0; STATE_COUNT];
        let mut dx = [0.0; STATE_COUNT];
        // Instantiated: no states, no derivatives yet.
        assert_eq!(
            me.b()
                .fmi2GetDerivatives(me.c, dx.as_mut_ptr(), STATE_COUNT),
            ERROR
        );
        assert!(logged(
            "me-states",
            &[
                "fmi2GetDerivatives",
                "not allowed in state Instantiated",
                "3.2.3"
            ]
        ));
        assert_eq!(me.b().fmi2Reset(me.c), OK);
        me.initialize();
        // Event mode: states are set in continuous-time mode only.
        assert_eq!(me.set_states(&x), ERROR);
        assert!(logged(
            "me-states",
            &["fmi2SetContinuousStates", "not allowed in state EventMode"]
        ));
        assert_eq!(me.b().fmi2Reset(me.c), OK);
        me.initialize();
        assert_eq!(me.b().fmi2EnterContinuousTimeMode(me.c), OK);
        let mut info: c::fmi2EventInfo = std::mem::zeroed();
        assert_eq!(me.b().fmi2NewDiscreteStates(me.c, &mut info), ERROR);
        assert!(logged(
            "me-states",
            &[
                "fmi2NewDiscreteStates",
                "not allowed in state ContinuousTimeMode"
            ]
        ));
        // A Model Exchange instance does not step.
        assert_eq!(me.b().fmi2Reset(me.c), OK);
        me.initialize();
        assert_eq!(me.b().fmi2DoStep(me.c, 0.0, 1e-4, 0), ERROR);
        assert!(logged(
            "me-states",
            &["fmi2DoStep", "not allowed in state EventMode"]
        ));
        assert_eq!(me.b().fmi2Reset(me.c), OK);
        let orders = [1];
        let rate = [1.0];
        assert_eq!(
            me.b().fmi2SetRealInputDerivatives(
                me.c,
                [var::SHAFT_SPEED].as_ptr(),
                1,
                orders.as_ptr(),
                rate.as_ptr()
            ),
            ERROR
        );
        assert!(logged(
            "me-states",
            &["fmi2SetRealInputDerivatives", "Model Exchange instance"]
        ));
        // After terminate nothing but getters.
        assert_eq!(me.b().fmi2Reset(me.c), OK);
        me.initialize();
        assert_eq!(me.b().fmi2Terminate(me.c), OK);
        assert_eq!(me.b().fmi2SetTime(me.c, 1.0), ERROR);
        assert!(logged(
            "me-states",
            &["fmi2SetTime", "not allowed in state Terminated"]
        ));

        // A co-simulation instance refuses the Model Exchange functions.
        let cs = fmu_support::raw::RawFmu::new(&lib, "cs-refuses-me");
        cs.initialize();
        assert_eq!(
            me.b()
                .fmi2GetDerivatives(cs.component, dx.as_mut_ptr(), STATE_COUNT),
            ERROR
        );
        assert!(logged(
            "cs-refuses-me",
            &["fmi2GetDerivatives", "not allowed in state StepComplete"]
        ));
    }
}

#[test]
fn bad_arguments_are_refused_with_a_message() {
    let lib = Library::load();
    // SAFETY (whole test): live instances; the bad pointers are NULL.
    unsafe {
        let me = Me::continuous(&lib, "me-null");
        assert_eq!(
            me.b()
                .fmi2GetDerivatives(me.c, std::ptr::null_mut(), STATE_COUNT),
            ERROR
        );
        assert!(logged(
            "me-null",
            &["fmi2GetDerivatives", "derivatives is NULL"]
        ));

        let me = Me::continuous(&lib, "me-nx");
        let mut dx = [0.0; STATE_COUNT];
        assert_eq!(
            me.b()
                .fmi2GetDerivatives(me.c, dx.as_mut_ptr(), STATE_COUNT - 1),
            ERROR
        );
        assert!(logged("me-nx", &["nx = 17", "18"]));

        let me = Me::continuous(&lib, "me-ni");
        let mut z = [0.0; EVENT_INDICATOR_COUNT + 2];
        assert_eq!(
            me.b()
                .fmi2GetEventIndicators(me.c, z.as_mut_ptr(), EVENT_INDICATOR_COUNT + 2),
            ERROR
        );
        let asked = format!("ni = {}", EVENT_INDICATOR_COUNT + 2);
        let offered = EVENT_INDICATOR_COUNT.to_string();
        assert!(logged("me-ni", &[asked.as_str(), offered.as_str()]));

        let me = Me::continuous(&lib, "me-set-null");
        assert_eq!(
            me.b()
                .fmi2SetContinuousStates(me.c, std::ptr::null(), STATE_COUNT),
            ERROR
        );
        assert!(logged("me-set-null", &["x is NULL"]));

        let me = Me::continuous(&lib, "me-nan");
        let mut x = loaded_state();
        x[13] = f64::INFINITY;
        assert_eq!(me.set_states(&x), ERROR);
        assert!(logged("me-nan", &["pedestal2.vx", "inf"]));

        let me = Me::continuous(&lib, "me-time");
        assert_eq!(me.b().fmi2SetTime(me.c, f64::NAN), ERROR);
        assert!(logged("me-time", &["fmi2SetTime", "NaN"]));

        let me = Me::continuous(&lib, "me-flags");
        assert_eq!(
            me.b()
                .fmi2CompletedIntegratorStep(me.c, 0, std::ptr::null_mut(), std::ptr::null_mut()),
            ERROR
        );
        assert!(logged("me-flags", &["enterEventMode is NULL"]));

        let me = Me::continuous(&lib, "me-dd");
        let unknown = [var::DER_ROTOR_VY];
        let known = [var::ROTOR_MASS];
        let seed = [1.0];
        let mut out = [0.0];
        assert_eq!(
            me.b().fmi2GetDirectionalDerivative(
                me.c,
                unknown.as_ptr(),
                1,
                known.as_ptr(),
                1,
                seed.as_ptr(),
                out.as_mut_ptr()
            ),
            ERROR
        );
        assert!(logged("me-dd", &["rotor.mass", "not a known"]));
    }
}

/// fmi2GetDirectionalDerivative with every state as the known, one at a
/// time, against central differences of fmi2GetDerivatives.
#[test]
fn directional_derivatives_match_differences_of_the_derivatives() {
    let lib = Library::load();
    let me = Me::continuous(&lib, "me-jacobian");
    let x = loaded_state();
    assert_eq!(me.set_states(&x), OK);
    let unknowns: Vec<u32> = (0..STATE_COUNT)
        .map(|k| var::derivative_of_state(k).value_reference)
        .collect();
    let mut worst: f64 = 0.0;
    for k in 0..STATE_COUNT {
        let known = [var::of_state(k).value_reference];
        let seed = [1.0];
        let mut column = vec![f64::NAN; STATE_COUNT];
        // SAFETY: arrays of the sizes passed.
        let status = unsafe {
            me.b().fmi2GetDirectionalDerivative(
                me.c,
                unknowns.as_ptr(),
                STATE_COUNT,
                known.as_ptr(),
                1,
                seed.as_ptr(),
                column.as_mut_ptr(),
            )
        };
        assert_eq!(status, OK);
        let h = match k {
            16 | 17 => 1e-7,
            k if k >= 8 => 1e-6,
            _ => 1e-11,
        };
        let at = |delta: f64| {
            let mut shifted = x;
            shifted[k] += delta;
            assert_eq!(me.set_states(&shifted), OK);
            me.derivatives()
        };
        let (plus, minus) = (at(h), at(-h));
        assert_eq!(me.set_states(&x), OK);
        for row in 0..STATE_COUNT {
            let fd = (plus[row] - minus[row]) / (2.0 * h);
            let noise = 1e4 * f64::EPSILON * plus[row].abs().max(minus[row].abs()) / h;
            let error = (fd - column[row]).abs();
            assert!(
                error <= 1e-5 * column[row].abs() + noise,
                "d der[{row}] / d x[{k}]: {} vs differences {fd}",
                column[row]
            );
            if column[row].abs() > 1e3 * noise {
                worst = worst.max(error / column[row].abs());
            }
        }
    }
    println!("fmi2GetDirectionalDerivative vs central differences: worst relative error {worst:e}");
}
