//! The library in a long-lived master process: instantiating and freeing
//! does not leak (resident memory from /proc/self/statm), and unloading and
//! reloading the library (dlclose, as fmpy does) gives the same results.
// These tests call the loaded library's C functions directly.
#![allow(unsafe_code)]

mod fmu_support;

use std::sync::{Mutex, MutexGuard};

use bearing_rotor::variables as var;
use fmu_support::raw::{self, RawFmu};

/// Resident memory is the whole process's: the tests of this file run one
/// at a time, so that no other test's threads and buffers count.
fn one_at_a_time() -> MutexGuard<'static, ()> {
    static LOCK: Mutex<()> = Mutex::new(());
    LOCK.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Resident pages of this process (second field of /proc/self/statm).
fn resident_bytes() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: usize = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    // SAFETY: sysconf has no preconditions.
    let page_size = unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as usize;
    pages * page_size
}

/// One instance's life: initialize, a few steps, an FMU state taken and
/// serialized and one left for fmi2FreeInstance to free, an error.
fn life(lib: &raw::Library) {
    let fmu = RawFmu::quiet(lib, "cycle");
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-4), raw::OK);
    let mut kept: raw::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmu.get_state(&mut kept), raw::OK);
    let mut freed: raw::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmu.get_state(&mut freed), raw::OK);
    assert_eq!(fmu.free_state(&mut freed), raw::OK);
    assert_eq!(fmu.set_real(&[9999], &[1.0]), raw::ERROR);
}

#[test]
fn instantiate_free_cycles_do_not_grow_resident_memory() {
    let _serial = one_at_a_time();
    let lib = raw::Library::load();
    // Warm up: allocator pools, the logger's first messages, lazy symbols.
    for _ in 0..200 {
        life(&lib);
    }
    let before = resident_bytes();
    for _ in 0..2000 {
        life(&lib);
    }
    let after = resident_bytes();
    // One leaked instance is several kilobytes (state, solver, saved
    // state): 2000 of them would be megabytes.
    let growth = after.saturating_sub(before);
    eprintln!("resident memory {before} -> {after} bytes over 2000 cycles");
    assert!(
        growth < 256 * 1024,
        "resident memory grew by {growth} bytes over 2000 cycles ({before} -> {after})"
    );
}

/// A short run of the weight-dominant case, as output bits.
fn run(lib: &raw::Library) -> Vec<u64> {
    let fmu = RawFmu::quiet(lib, "reload");
    assert_eq!(fmu.set_real(&[var::BEARING1_OUTER_DEPTH], &[5e-4]), raw::OK);
    fmu.initialize();
    let outputs: Vec<u32> = var::outputs().map(|v| v.value_reference).collect();
    let mut bits = Vec::new();
    let mut t = 0.0;
    for _ in 0..100 {
        assert_eq!(fmu.do_step(t, 2e-5), raw::OK);
        t += 2e-5;
        bits.extend(fmu.get_real(&outputs).iter().map(|x| x.to_bits()));
    }
    bits
}

#[test]
fn unloading_and_reloading_the_library_gives_the_same_results() {
    let _serial = one_at_a_time();
    let first = {
        let lib = raw::Library::load();
        run(&lib)
    };
    for _ in 0..10 {
        // Each Library is a fresh dlopen of a fresh unpacked copy, closed
        // (dlclose) when dropped.
        let lib = raw::Library::load();
        assert_eq!(run(&lib), first);
    }
}

/// `run`, but every 20 steps the state is saved and serialized, 10 steps
/// later deserialized and restored, and the 10 steps done again.
fn run_with_rollbacks(lib: &raw::Library) -> Vec<u64> {
    let fmu = RawFmu::quiet(lib, "rollbacks");
    assert_eq!(fmu.set_real(&[var::BEARING1_OUTER_DEPTH], &[5e-4]), raw::OK);
    fmu.initialize();
    let outputs: Vec<u32> = var::outputs().map(|v| v.value_reference).collect();
    let mut bits = Vec::new();
    let mut t = 0.0;
    let mut state: raw::fmi2FMUstate = std::ptr::null_mut();
    let mut blob = Vec::new();
    let mut saved_time = 0.0;
    for k in 0..100 {
        if k % 20 == 0 {
            assert_eq!(fmu.get_state(&mut state), raw::OK);
            blob = serialize(&fmu, state);
            saved_time = t;
        }
        assert_eq!(fmu.do_step(t, 2e-5), raw::OK);
        t += 2e-5;
        if k % 20 == 10 {
            // Throw the last 10 steps away and redo them from the bytes.
            let mut restored: raw::fmi2FMUstate = std::ptr::null_mut();
            // SAFETY: a live instance, a blob of its length.
            let status = unsafe {
                lib.binding.fmi2DeSerializeFMUstate(
                    fmu.component,
                    blob.as_ptr().cast(),
                    blob.len(),
                    &mut restored,
                )
            };
            assert_eq!(status, raw::OK);
            assert_eq!(fmu.set_state(restored), raw::OK);
            assert_eq!(fmu.free_state(&mut restored), raw::OK);
            t = saved_time;
            for _ in 0..11 {
                assert_eq!(fmu.do_step(t, 2e-5), raw::OK);
                t += 2e-5;
            }
        }
        bits.extend(fmu.get_real(&outputs).iter().map(|x| x.to_bits()));
    }
    bits
}

fn serialize(fmu: &RawFmu, state: raw::fmi2FMUstate) -> Vec<u8> {
    let b = &fmu.lib.binding;
    let mut size = 0usize;
    // SAFETY: a state of this instance, a writable size and a buffer of it.
    unsafe {
        assert_eq!(
            b.fmi2SerializedFMUstateSize(fmu.component, state, &mut size),
            raw::OK
        );
        let mut blob = vec![0u8; size];
        assert_eq!(
            b.fmi2SerializeFMUstate(fmu.component, state, blob.as_mut_ptr().cast(), size),
            raw::OK
        );
        blob
    }
}

#[test]
fn rollbacks_give_the_run_without_them_in_every_thread() {
    let _serial = one_at_a_time();
    let lib = raw::Library::load();
    let alone = run(&lib);
    let with_rollbacks = run_with_rollbacks(&lib);
    assert_eq!(with_rollbacks, alone);
    std::thread::scope(|scope| {
        let threads: Vec<_> = (0..4)
            .map(|_| scope.spawn(|| run_with_rollbacks(&lib)))
            .collect();
        for thread in threads {
            assert_eq!(thread.join().unwrap(), alone);
        }
    });
}

/// A long run for memcheck, outside CI (it is slow under valgrind):
///
/// ```sh
/// valgrind --leak-check=full --errors-for-leak-kinds=definite --error-exitcode=1 \
///     target/release/deps/fmu_robustness-<hash> --ignored --exact long_run_for_memcheck
/// ```
///
/// 0.5 s of the weight-dominant case with an outer-race defect (25 000
/// steps of 2e-5 s), an FMU state saved, serialized, restored every 1000
/// steps, and input derivatives in effect. (libtest's own main thread
/// leaves a "possibly lost" block of 48 bytes, hence the leak kinds.)
#[test]
#[ignore = "run by hand under valgrind"]
fn long_run_for_memcheck() {
    let lib = raw::Library::load();
    let fmu = RawFmu::quiet(&lib, "memcheck");
    assert_eq!(fmu.set_real(&[var::BEARING1_OUTER_DEPTH], &[5e-4]), raw::OK);
    fmu.initialize();
    let outputs: Vec<u32> = var::outputs().map(|v| v.value_reference).collect();
    let mut t = 0.0;
    let mut state: raw::fmi2FMUstate = std::ptr::null_mut();
    for k in 0..25_000 {
        if k % 1000 == 500 {
            assert_eq!(fmu.get_state(&mut state), raw::OK);
            let mut size = 0usize;
            // SAFETY: a state of this instance, a writable size and buffer.
            unsafe {
                let b = &lib.binding;
                assert_eq!(
                    b.fmi2SerializedFMUstateSize(fmu.component, state, &mut size),
                    raw::OK
                );
                let mut blob = vec![0u8; size];
                assert_eq!(
                    b.fmi2SerializeFMUstate(fmu.component, state, blob.as_mut_ptr().cast(), size),
                    raw::OK
                );
                assert_eq!(
                    b.fmi2DeSerializeFMUstate(
                        fmu.component,
                        blob.as_ptr().cast(),
                        size,
                        &mut state
                    ),
                    raw::OK
                );
            }
            assert_eq!(fmu.set_state(state), raw::OK);
            assert_eq!(
                fmu.set_input_derivatives(&[var::SHAFT_SPEED], &[1], &[10.0]),
                raw::OK
            );
        }
        assert_eq!(fmu.do_step(t, 2e-5), raw::OK);
        t += 2e-5;
        assert!(fmu.get_real(&outputs).iter().all(|x| x.is_finite()));
    }
}
