//! FMU state through the packed FMU (FMI 2.0 section 2.1.8): a restored
//! state continues bit for bit in the same instance, in another instance
//! and in another process; corrupted, truncated and foreign blobs and
//! handles are refused with a message.
// These tests call the loaded library's C functions directly.
#![allow(unsafe_code)]

mod fmu_support;

use std::process::Command;

use bearing_rotor::snapshot::{fnv1a_64, FORMAT_VERSION};
use bearing_rotor::variables as var;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiStatus};
use fmu_support::logged;
use fmu_support::raw::{self, RawFmu};

const H: f64 = 2e-5;

fn new_instance(name: &str) -> InstanceCS {
    fmu_support::import()
        .instantiate_cs(name, false, true)
        .unwrap()
}

/// The weight-dominant case with an outer-race defect, initialized and
/// stepped to t = 40 h, with an input ramp in effect.
fn running(name: &str) -> InstanceCS {
    let mut fmu = new_instance(name);
    fmu.set_real(
        &[var::BEARING1_OUTER_DEPTH, var::SHAFT_SPEED],
        &[5e-4, 60.0],
    )
    .unwrap();
    Common::setup_experiment(&mut fmu, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut fmu).unwrap();
    Common::exit_initialization_mode(&mut fmu).unwrap();
    for k in 0..40 {
        fmu.do_step(k as f64 * H, H, false).unwrap();
    }
    fmu
}

fn output_references() -> Vec<u32> {
    var::outputs().map(|v| v.value_reference).collect()
}

/// The bits of every output over `steps` steps from the instance time,
/// with a load change half-way.
fn continuation(fmu: &mut InstanceCS, steps: usize) -> Vec<u64> {
    let vrs = output_references();
    let mut values = vec![0.0; vrs.len()];
    let mut bits = Vec::new();
    let mut t = fmu.last_successful_time().unwrap();
    for k in 0..steps {
        if k == steps / 2 {
            fmu.set_real(&[var::LOAD_FY], &[-40.0]).unwrap();
        }
        fmu.do_step(t, H, false).unwrap();
        t += H;
        fmu.get_real(&vrs, &mut values).unwrap();
        bits.extend(values.iter().map(|x| x.to_bits()));
    }
    bits.push(t.to_bits());
    bits
}

#[test]
fn a_restored_state_continues_bit_for_bit_in_the_same_instance() {
    let mut fmu = running("state-same");
    let saved_time = fmu.last_successful_time().unwrap();
    let state = fmu.get_fmu_state().unwrap();
    let first = continuation(&mut fmu, 200);
    fmu.set_fmu_state(&state).ok().unwrap();
    assert_eq!(fmu.last_successful_time().unwrap(), saved_time);
    let second = continuation(&mut fmu, 200);
    assert_eq!(first, second);
    // A state can be set again, and overwritten in place.
    fmu.set_fmu_state(&state).ok().unwrap();
    fmu.update_fmu_state(&state).ok().unwrap();
    fmu.set_fmu_state(&state).ok().unwrap();
    assert_eq!(continuation(&mut fmu, 200), first);
}

#[test]
fn a_serialized_state_continues_bit_for_bit_in_another_instance() {
    let mut source = running("state-source");
    let state = source.get_fmu_state().unwrap();
    let bytes = source.serialize_fmu_state(&state).unwrap();
    let expected = continuation(&mut source, 200);

    // A fresh instance, not even initialized: the state carries the
    // state-machine state (stepComplete) with it.
    let mut target = new_instance("state-target");
    let restored = target.deserialize_fmu_state(&bytes).unwrap();
    target.set_fmu_state(&restored).ok().unwrap();
    assert_eq!(continuation(&mut target, 200), expected);
    // Serializing the restored state gives the same bytes.
    let again = target.deserialize_fmu_state(&bytes).unwrap();
    assert_eq!(target.serialize_fmu_state(&again).unwrap(), bytes);
}

/// Where the other-process test hands over its files.
const CHILD_DIRECTORY: &str = "BEARING_ROTOR_STATE_CHILD_DIR";

#[test]
fn a_serialized_state_continues_bit_for_bit_in_another_process() {
    if let Ok(dir) = std::env::var(CHILD_DIRECTORY) {
        // The child: restore the state in a fresh process and record.
        let dir = std::path::PathBuf::from(dir);
        let bytes = std::fs::read(dir.join("state.bin")).unwrap();
        let mut fmu = new_instance("state-child");
        let state = fmu.deserialize_fmu_state(&bytes).unwrap();
        fmu.set_fmu_state(&state).ok().unwrap();
        let bits = continuation(&mut fmu, 200);
        let text: Vec<String> = bits.iter().map(|b| format!("{b:016x}")).collect();
        std::fs::write(dir.join("continuation.txt"), text.join("\n")).unwrap();
        return;
    }
    let dir = std::env::temp_dir().join(format!("bearing-rotor-state-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut fmu = running("state-parent");
    let state = fmu.get_fmu_state().unwrap();
    std::fs::write(
        dir.join("state.bin"),
        fmu.serialize_fmu_state(&state).unwrap(),
    )
    .unwrap();
    let expected = continuation(&mut fmu, 200);

    let status = Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "a_serialized_state_continues_bit_for_bit_in_another_process",
            "--test-threads=1",
        ])
        .env(CHILD_DIRECTORY, &dir)
        .status()
        .unwrap();
    assert!(status.success());
    let text = std::fs::read_to_string(dir.join("continuation.txt")).unwrap();
    let child: Vec<u64> = text
        .lines()
        .map(|l| u64::from_str_radix(l, 16).unwrap())
        .collect();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(child, expected);
}

/// Replaces the bytes at `range` and re-seals the checksum, making a
/// well-formed blob that differs in one field.
fn resealed(bytes: &[u8], at: usize, replacement: &[u8]) -> Vec<u8> {
    let mut out = bytes.to_vec();
    out[at..at + replacement.len()].copy_from_slice(replacement);
    let n = out.len() - 8;
    let checksum = fnv1a_64(&out[..n]);
    out[n..].copy_from_slice(&checksum.to_le_bytes());
    out
}

#[test]
fn corrupted_truncated_and_foreign_states_are_refused_with_a_message() {
    let mut source = running("state-blob");
    let saved_time = source.last_successful_time().unwrap();
    let state = source.get_fmu_state().unwrap();
    let bytes = source.serialize_fmu_state(&state).unwrap();
    let name = "state-refusals";
    let mut fmu = new_instance(name);

    let mut flipped = bytes.clone();
    flipped[bytes.len() / 2] ^= 0x01;
    assert!(fmu.deserialize_fmu_state(&flipped).is_err());
    assert!(logged(
        name,
        &["fmi2DeSerializeFMUstate", "corrupted (checksum mismatch)"]
    ));
    Common::reset(&mut fmu).unwrap();

    assert!(fmu
        .deserialize_fmu_state(&bytes[..bytes.len() - 3])
        .is_err());
    assert!(logged(name, &["fmi2DeSerializeFMUstate", "truncated"]));
    Common::reset(&mut fmu).unwrap();

    assert!(fmu.deserialize_fmu_state(&[]).is_err());
    Common::reset(&mut fmu).unwrap();

    // Layout: magic (8), version (4), GUID length (4), GUID.
    let guid = bearing_rotor::generated::GUID;
    let other_guid = guid.replace(&guid[1..9], "00000000");
    assert_ne!(other_guid, guid);
    let foreign = resealed(&bytes, 16, other_guid.as_bytes());
    assert!(fmu.deserialize_fmu_state(&foreign).is_err());
    assert!(logged(
        name,
        &["comes from the FMU with GUID", &other_guid, guid]
    ));
    Common::reset(&mut fmu).unwrap();

    let future = resealed(&bytes, 8, &(FORMAT_VERSION + 1).to_le_bytes());
    assert!(fmu.deserialize_fmu_state(&future).is_err());
    assert!(logged(
        name,
        &[&format!("format version {}", FORMAT_VERSION + 1)]
    ));
    Common::reset(&mut fmu).unwrap();

    let mut not_a_state = bytes.clone();
    not_a_state[0] ^= 0xff;
    assert!(fmu.deserialize_fmu_state(&not_a_state).is_err());
    assert!(logged(name, &["wrong magic"]));
    Common::reset(&mut fmu).unwrap();

    // After all the refusals the good blob still works.
    let good = fmu.deserialize_fmu_state(&bytes).unwrap();
    fmu.set_fmu_state(&good).ok().unwrap();
    assert_eq!(fmu.last_successful_time().unwrap(), saved_time);
}

#[test]
fn a_state_restores_an_instance_after_an_error() {
    let name = "state-after-error";
    let mut fmu = running(name);
    let saved_time = fmu.last_successful_time().unwrap();
    let state = fmu.get_fmu_state().unwrap();
    let expected = continuation(&mut fmu, 50);
    fmu.set_fmu_state(&state).ok().unwrap();
    // A load no bearing survives: fmi2Error, the error state.
    fmu.set_real(&[var::LOAD_FY], &[-1e300]).unwrap();
    assert!(fmu.do_step(saved_time, 1e-3, false).is_err());
    assert!(logged(name, &["fmi2DoStep", "integration failed"]));
    assert!(Common::setup_experiment(&mut fmu, None, 0.0, None).is_err());
    // Section 2.1.3: after fmi2Error a previous state may be restored.
    fmu.set_fmu_state(&state).ok().unwrap();
    assert_eq!(continuation(&mut fmu, 50), expected);
}

#[test]
fn handles_that_are_not_states_of_the_instance_are_refused() {
    let lib = raw::Library::load();
    let name = "state-handles";
    let a = RawFmu::new(&lib, name);
    let b = RawFmu::new(&lib, "state-handles-other");
    a.initialize();
    b.initialize();
    let mut state: raw::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut state), raw::OK);
    assert!(!state.is_null());
    // Reusing the handle returns the same one.
    let first = state;
    assert_eq!(a.get_state(&mut state), raw::OK);
    assert_eq!(state, first);

    // Another instance's state, a made-up handle, NULL.
    assert_eq!(b.set_state(state), raw::ERROR);
    assert!(logged(
        "state-handles-other",
        &["fmi2SetFMUstate", "is not a state of this instance"]
    ));
    assert_eq!(a.reset(), raw::OK);
    a.initialize();
    assert_eq!(a.set_state(0x1234 as raw::fmi2FMUstate), raw::ERROR);
    assert!(logged(
        name,
        &["FMUstate 0x1234 is not a state of this instance"]
    ));
    assert_eq!(a.set_state(std::ptr::null_mut()), raw::ERROR);
    assert!(logged(name, &["fmi2SetFMUstate", "FMUstate is NULL"]));

    // Freed states are gone; freeing NULL is ignored; a NULL argument is not.
    assert_eq!(a.set_state(state), raw::OK);
    assert_eq!(a.free_state(&mut state), raw::OK);
    assert!(state.is_null());
    assert_eq!(a.free_state(&mut state), raw::OK);
    assert_eq!(a.set_state(first), raw::ERROR);
    // SAFETY: a NULL argument, which the FMU must refuse.
    let status = unsafe {
        lib.binding
            .fmi2FreeFMUstate(a.component, std::ptr::null_mut())
    };
    assert_eq!(status, raw::ERROR);
    assert!(logged(name, &["fmi2FreeFMUstate", "FMUstate is NULL"]));

    // A buffer of the wrong size for serialization.
    assert_eq!(a.reset(), raw::OK);
    let mut fresh: raw::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut fresh), raw::OK);
    let mut size = 0usize;
    // SAFETY: a state of `a` and a writable size.
    let status = unsafe {
        lib.binding
            .fmi2SerializedFMUstateSize(a.component, fresh, &mut size)
    };
    assert_eq!(status, raw::OK);
    let mut buffer = vec![0u8; size + 1];
    // SAFETY: a buffer of size + 1 bytes.
    let status = unsafe {
        lib.binding
            .fmi2SerializeFMUstate(a.component, fresh, buffer.as_mut_ptr().cast(), size + 1)
    };
    assert_eq!(status, raw::ERROR);
    assert!(logged(
        name,
        &["fmi2SerializeFMUstate", &format!("size is {}", size + 1)]
    ));
}

#[test]
fn the_packed_fmu_declares_the_capabilities() {
    let import = fmu_support::import();
    let cs = import.model_description().co_simulation.as_ref().unwrap();
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));
    assert_eq!(cs.can_interpolate_inputs, Some(true));
}
