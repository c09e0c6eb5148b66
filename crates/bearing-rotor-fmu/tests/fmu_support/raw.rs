//! One instance of the packed FMU driven through the raw C functions of
//! its shared library (loaded with dlopen by fmi-sys), for the calls the
//! `fmi` crate's safe API does not offer or checks itself (input
//! derivatives, FMU-state handles, bad pointers).
#![allow(dead_code, non_camel_case_types)]
// The raw C functions of the loaded library.
#![allow(unsafe_code)]

use std::ffi::CString;

use fmi::fmi2::binding as c;
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

pub type Component = c::fmi2Component;
pub type fmi2FMUstate = c::fmi2FMUstate;
pub type fmi2Status = c::fmi2Status;

pub const OK: fmi2Status = c::fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = c::fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = c::fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = c::fmi2Status_fmi2Error;

/// The packed FMU's library, loaded once per `Library`.
pub struct Library {
    // Keeps the unpacked archive alive while the library is in use.
    _import: Fmi2Import,
    pub binding: c::Fmi2Binding,
}

impl Library {
    pub fn load() -> Library {
        let import = super::import();
        let binding = import.binding("BearingRotor").unwrap();
        Library {
            _import: import,
            binding,
        }
    }
}

/// The callbacks of fmi-sys: log messages reach the `log` facade, where
/// `fmu_support::logged` finds them.
fn callbacks() -> Box<c::fmi2CallbackFunctions> {
    Box::new(c::fmi2CallbackFunctions {
        logger: Some(c::logger::callback_logger_handler),
        allocateMemory: Some(libc::calloc),
        freeMemory: Some(libc::free),
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    })
}

/// A co-simulation instance, freed on drop.
pub struct RawFmu<'a> {
    pub lib: &'a Library,
    pub component: Component,
    // The FMU keeps a pointer to its callbacks.
    _callbacks: Box<c::fmi2CallbackFunctions>,
}

impl<'a> RawFmu<'a> {
    /// Instantiates with logging on; the log goes under `name`.
    pub fn new(lib: &'a Library, name: &str) -> RawFmu<'a> {
        RawFmu::instantiate(lib, name, true, c::fmi2Type_fmi2CoSimulation)
    }

    /// Instantiates with every log category off, errors included, so that
    /// a long test does not fill the captured log (which keeps every
    /// message).
    pub fn quiet(lib: &'a Library, name: &str) -> RawFmu<'a> {
        let fmu = RawFmu::instantiate(lib, name, false, c::fmi2Type_fmi2CoSimulation);
        fmu.logging_off();
        fmu
    }

    /// A quiet Model Exchange instance.
    pub fn quiet_model_exchange(lib: &'a Library, name: &str) -> RawFmu<'a> {
        let fmu = RawFmu::instantiate(lib, name, false, c::fmi2Type_fmi2ModelExchange);
        fmu.logging_off();
        fmu
    }

    fn instantiate(
        lib: &'a Library,
        name: &str,
        logging_on: bool,
        fmu_type: c::fmi2Type,
    ) -> RawFmu<'a> {
        let callbacks = callbacks();
        let name = CString::new(name).unwrap();
        let guid = CString::new(bearing_rotor::generated::GUID).unwrap();
        let resources = CString::new("file:///tmp").unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance.
        let component = unsafe {
            lib.binding.fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                logging_on as c::fmi2Boolean,
            )
        };
        assert!(!component.is_null());
        RawFmu {
            lib,
            component,
            _callbacks: callbacks,
        }
    }

    /// Switches every log category off, errors included.
    pub fn logging_off(&self) {
        // SAFETY: a live instance, no categories.
        let status = unsafe {
            self.b()
                .fmi2SetDebugLogging(self.component, 0, 0, std::ptr::null())
        };
        assert_eq!(status, OK);
    }

    fn b(&self) -> &c::Fmi2Binding {
        &self.lib.binding
    }

    /// Setup (start 0, no stop time), enter and exit initialization.
    pub fn initialize(&self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                self.b()
                    .fmi2SetupExperiment(self.component, 0, 0.0, 0.0, 0, 0.0),
                OK
            );
            assert_eq!(self.b().fmi2EnterInitializationMode(self.component), OK);
            assert_eq!(self.b().fmi2ExitInitializationMode(self.component), OK);
        }
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of nvr elements.
        unsafe {
            self.b()
                .fmi2SetReal(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        }
    }

    pub fn get_real(&self, vrs: &[u32]) -> Vec<f64> {
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of nvr elements.
        let status = unsafe {
            self.b()
                .fmi2GetReal(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        assert_eq!(status, OK);
        values
    }

    pub fn set_input_derivatives(&self, vrs: &[u32], orders: &[i32], values: &[f64]) -> fmi2Status {
        assert!(vrs.len() == orders.len() && vrs.len() == values.len());
        // SAFETY: arrays of nvr elements.
        unsafe {
            self.b().fmi2SetRealInputDerivatives(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        }
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { self.b().fmi2DoStep(self.component, t, h, 0) }
    }

    pub fn reset(&self) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { self.b().fmi2Reset(self.component) }
    }

    /// `fmi2GetFMUstate` into `*state` (NULL for a new one).
    pub fn get_state(&self, state: &mut fmi2FMUstate) -> fmi2Status {
        // SAFETY: a live instance and a writable handle.
        unsafe { self.b().fmi2GetFMUstate(self.component, state) }
    }

    pub fn set_state(&self, state: fmi2FMUstate) -> fmi2Status {
        // SAFETY: the FMU compares the handle, never dereferences it.
        unsafe { self.b().fmi2SetFMUstate(self.component, state) }
    }

    pub fn free_state(&self, state: &mut fmi2FMUstate) -> fmi2Status {
        // SAFETY: a live instance and a writable handle.
        unsafe { self.b().fmi2FreeFMUstate(self.component, state) }
    }
}

impl Drop for RawFmu<'_> {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { self.lib.binding.fmi2FreeInstance(self.component) };
    }
}
