//! Random sequences of FMI calls with random arguments on the packed FMU's
//! library, loaded with dlopen, on a co-simulation and a Model Exchange
//! instance: every call returns a legal status
//! (fmi2OK, fmi2Warning, fmi2Discard or fmi2Error, never fmi2Fatal or
//! fmi2Pending), every output read with fmi2OK is finite, and the process
//! survives. Seeded and bounded in time, so a failure is reproducible from
//! the seed in its message and CI stays short.
// These tests call the loaded library's C functions directly.
#![allow(unsafe_code)]

mod fmu_support;

use std::collections::BTreeMap;
use std::ffi::CString;
use std::time::{Duration, Instant};

use bearing_rotor::model::{EVENT_INDICATOR_COUNT, STATE_COUNT};
use bearing_rotor::variables::{self as var, Causality, ValueType};
use fmu_support::raw::{self, RawFmu};

/// How long each seed runs.
const BUDGET: Duration = Duration::from_millis(1500);
const SEEDS: [u64; 3] = [0x5eed_0001, 0xdead_beef_cafe, 42];

/// xorshift64* (Vigna 2016): small, fast, reproducible.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng(seed.max(1))
    }

    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn chance(&mut self, percent: usize) -> bool {
        self.below(100) < percent
    }

    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// In [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A value reference: mostly one of the table, sometimes not.
fn value_reference(rng: &mut Rng) -> u32 {
    if rng.chance(85) {
        rng.pick(var::VARIABLES).value_reference
    } else {
        let random = rng.next() as u32;
        rng.pick(&[0, 4, 9999, u32::MAX, random])
    }
}

/// A value for `vr`: mostly near its start value (so that integration
/// stays affordable), sometimes invalid.
fn value_for(rng: &mut Rng, vr: u32) -> f64 {
    if rng.chance(15) {
        return rng.pick(&[
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -1.0,
            -1e300,
        ]);
    }
    let Some(v) = var::by_value_reference(vr) else {
        return rng.unit();
    };
    match (v.causality, v.name) {
        (_, "shaft.speed") => 200.0 * rng.unit(),
        (Causality::Input, _) => 2e3 * (rng.unit() - 0.5),
        _ => {
            let start = v.start.unwrap_or(1.0);
            let value = start * rng.pick(&[0.5, 1.0, 1.0, 2.0]);
            if v.value_type == ValueType::Integer {
                value.round()
            } else {
                value
            }
        }
    }
}

fn step_size(rng: &mut Rng) -> f64 {
    if rng.chance(85) {
        1e-6 + 5e-4 * rng.unit()
    } else {
        rng.pick(&[0.0, -1e-4, f64::NAN, f64::INFINITY, f64::MIN_POSITIVE])
    }
}

/// What one instance has: its handles, including some freed ones.
struct Fuzzed<'a> {
    fmu: RawFmu<'a>,
    states: Vec<raw::fmi2FMUstate>,
    blobs: Vec<Vec<u8>>,
}

struct Fuzzer<'a> {
    lib: &'a raw::Library,
    rng: Rng,
    trace: Vec<String>,
    /// Per function: how many calls returned fmi2OK, and how many did not.
    outcomes: BTreeMap<String, [usize; 2]>,
}

impl Fuzzer<'_> {
    fn check(&self, call: &str, status: raw::fmi2Status) {
        assert!(
            matches!(status, raw::OK | raw::WARNING | raw::DISCARD | raw::ERROR),
            "{call} returned {status}; last calls:\n{}",
            self.trace.join("\n")
        );
    }

    fn record(&mut self, call: String) {
        if self.trace.len() == 40 {
            self.trace.remove(0);
        }
        self.trace.push(call);
    }

    /// The instance time as the FMU reports it, or a random time.
    fn communication_point(&mut self, f: &Fuzzed) -> f64 {
        let mut time = 0.0;
        // SAFETY: a live instance and a writable value.
        let status = unsafe {
            self.lib.binding.fmi2GetRealStatus(
                f.fmu.component,
                raw_kind::LAST_SUCCESSFUL_TIME,
                &mut time,
            )
        };
        self.check("fmi2GetRealStatus", status);
        if status == raw::OK && self.rng.chance(90) {
            time
        } else {
            self.rng.pick(&[0.0, 1.0, -1.0, f64::NAN])
        }
    }

    /// One random call on `f`; `other` supplies foreign handles.
    fn call(&mut self, f: &mut Fuzzed, other_states: &[raw::fmi2FMUstate]) {
        let lib = self.lib;
        let b = &lib.binding;
        let c = f.fmu.component;
        let rng = &mut self.rng;
        let (name, status): (String, raw::fmi2Status) = match rng.below(26) {
            0 => {
                let tolerance = rng.pick(&[0, 1]);
                let stop = rng.pick(&[0, 1]);
                let (tol, start, stop_time) = (
                    rng.pick(&[1e-6, 1e-4, 0.5, f64::NAN]),
                    rng.pick(&[0.0, 0.0, 1.0, f64::NAN]),
                    rng.pick(&[0.01, 1.0, -1.0]),
                );
                // SAFETY: a live instance.
                let s = unsafe { b.fmi2SetupExperiment(c, tolerance, tol, start, stop, stop_time) };
                (
                    format!("SetupExperiment({tolerance}, {tol}, {start}, {stop}, {stop_time})"),
                    s,
                )
            }
            // SAFETY (all arms): a live instance and arrays of the lengths passed.
            1 => ("EnterInitializationMode".into(), unsafe {
                b.fmi2EnterInitializationMode(c)
            }),
            2 => ("ExitInitializationMode".into(), unsafe {
                b.fmi2ExitInitializationMode(c)
            }),
            3 if rng.chance(30) => ("Terminate".into(), unsafe { b.fmi2Terminate(c) }),
            4 if rng.chance(30) => ("Reset".into(), unsafe { b.fmi2Reset(c) }),
            5 | 6 => {
                let n = rng.below(4);
                let vrs: Vec<u32> = (0..n).map(|_| value_reference(rng)).collect();
                let values: Vec<f64> = vrs.iter().map(|&vr| value_for(rng, vr)).collect();
                let s = unsafe { b.fmi2SetReal(c, vrs.as_ptr(), n, values.as_ptr()) };
                (format!("SetReal({vrs:?}, {values:?})"), s)
            }
            7 => {
                let vr = value_reference(rng);
                let value = rng.pick(&[2, 3, 8, 9, 64, 65, -1, i32::MAX]);
                let s = unsafe { b.fmi2SetInteger(c, &vr, 1, &value) };
                (format!("SetInteger({vr}, {value})"), s)
            }
            8 | 9 => {
                let n = rng.below(5);
                let vrs: Vec<u32> = (0..n).map(|_| value_reference(rng)).collect();
                let mut values = vec![f64::NAN; n];
                let s = unsafe { b.fmi2GetReal(c, vrs.as_ptr(), n, values.as_mut_ptr()) };
                if s == raw::OK {
                    for (&vr, &x) in vrs.iter().zip(&values) {
                        assert!(
                            x.is_finite(),
                            "vr {vr} read as {x}; last calls:\n{}",
                            self.trace.join("\n")
                        );
                    }
                }
                (format!("GetReal({vrs:?})"), s)
            }
            10 => {
                let vr = value_reference(rng);
                let mut value = 0;
                let s = match rng.below(3) {
                    0 => unsafe { b.fmi2GetInteger(c, &vr, 1, &mut value) },
                    1 => unsafe { b.fmi2SetBoolean(c, &vr, 1, &1) },
                    _ => {
                        let text = CString::new("x%s").unwrap();
                        unsafe { b.fmi2SetString(c, &vr, 1, &text.as_ptr()) }
                    }
                };
                (format!("Integer/Boolean/String({vr})"), s)
            }
            11..=13 => {
                let t = self.communication_point(f);
                let rng = &mut self.rng;
                let h = step_size(rng);
                let s = unsafe { b.fmi2DoStep(c, t, h, rng.pick(&[0, 1])) };
                (format!("DoStep({t}, {h})"), s)
            }
            14 => {
                let vr = value_reference(rng);
                let order = rng.pick(&[1, 1, 1, 0, 2, -1]);
                let value = if rng.chance(80) {
                    1e3 * (rng.unit() - 0.5)
                } else {
                    f64::NAN
                };
                let s = unsafe { b.fmi2SetRealInputDerivatives(c, &vr, 1, &order, &value) };
                (
                    format!("SetRealInputDerivatives({vr}, {order}, {value})"),
                    s,
                )
            }
            15 => {
                let mut handle = if rng.chance(50) || f.states.is_empty() {
                    std::ptr::null_mut()
                } else {
                    rng.pick(&f.states)
                };
                let s = unsafe { b.fmi2GetFMUstate(c, &mut handle) };
                if s == raw::OK && !f.states.contains(&handle) {
                    f.states.push(handle);
                }
                ("GetFMUstate".into(), s)
            }
            16 => {
                let handle = match rng.below(4) {
                    0 if !other_states.is_empty() => rng.pick(other_states),
                    1 => rng.next() as usize as raw::fmi2FMUstate,
                    _ if !f.states.is_empty() => rng.pick(&f.states),
                    _ => std::ptr::null_mut(),
                };
                let s = unsafe { b.fmi2SetFMUstate(c, handle) };
                (format!("SetFMUstate({handle:p})"), s)
            }
            17 if !f.states.is_empty() => {
                let i = rng.below(f.states.len());
                let mut handle = f.states[i];
                let s = unsafe { b.fmi2FreeFMUstate(c, &mut handle) };
                if s == raw::OK {
                    // Kept in the list on purpose: a freed handle must be refused later.
                    assert!(handle.is_null());
                }
                ("FreeFMUstate".into(), s)
            }
            18 if !f.states.is_empty() => {
                let handle = rng.pick(&f.states);
                let mut size = 0usize;
                let s = unsafe { b.fmi2SerializedFMUstateSize(c, handle, &mut size) };
                self.check("fmi2SerializedFMUstateSize", s);
                if s == raw::OK {
                    assert!(size < 1 << 20);
                    let mut blob = vec![0u8; size];
                    let s = unsafe {
                        b.fmi2SerializeFMUstate(c, handle, blob.as_mut_ptr().cast(), size)
                    };
                    if s == raw::OK {
                        f.blobs.push(blob);
                    }
                    ("SerializeFMUstate".into(), s)
                } else {
                    ("SerializedFMUstateSize".into(), s)
                }
            }
            19 if !f.blobs.is_empty() => {
                let mut blob = f.blobs[rng.below(f.blobs.len())].clone();
                match rng.below(4) {
                    0 => {
                        let i = rng.below(blob.len());
                        blob[i] ^= 1 << rng.below(8);
                    }
                    1 => blob.truncate(rng.below(blob.len())),
                    _ => {}
                }
                let mut handle = std::ptr::null_mut();
                let s = unsafe {
                    b.fmi2DeSerializeFMUstate(c, blob.as_ptr().cast(), blob.len(), &mut handle)
                };
                if s == raw::OK {
                    f.states.push(handle);
                }
                ("DeSerializeFMUstate".into(), s)
            }
            // Model Exchange: on the ME instance mostly, refused by state on
            // the co-simulation one.
            20 => {
                let t = rng.pick(&[0.0, 1e-4, 0.01, -1.0, f64::NAN, f64::INFINITY]);
                ("SetTime".into(), unsafe { b.fmi2SetTime(c, t) })
            }
            21 | 22 => {
                let nx = rng.pick(&[18, 18, 18, 17, 0, 19]);
                let x: Vec<f64> = (0..nx)
                    .map(|k| match k {
                        _ if rng.chance(3) => rng.pick(&[f64::NAN, f64::INFINITY, 1e300]),
                        16 | 17 => 10.0 * rng.unit(),
                        1 => -1.3e-5 * (1.0 + 0.1 * rng.unit()),
                        _ => 1e-7 * (rng.unit() - 0.5),
                    })
                    .collect();
                let ptr = if rng.chance(5) {
                    std::ptr::null()
                } else {
                    x.as_ptr()
                };
                let s = unsafe { b.fmi2SetContinuousStates(c, ptr, nx) };
                (format!("SetContinuousStates({nx})"), s)
            }
            23 => {
                let which = rng.below(4);
                let expected = if which == 1 {
                    EVENT_INDICATOR_COUNT
                } else {
                    STATE_COUNT
                };
                let n = rng.pick(&[expected, expected, expected, expected - 1, 0]);
                let mut values = vec![f64::NAN; n];
                let ptr = if rng.chance(5) {
                    std::ptr::null_mut()
                } else {
                    values.as_mut_ptr()
                };
                let (function, s) = match which {
                    0 => ("GetDerivatives", unsafe { b.fmi2GetDerivatives(c, ptr, n) }),
                    1 => ("GetEventIndicators", unsafe {
                        b.fmi2GetEventIndicators(c, ptr, n)
                    }),
                    2 => ("GetContinuousStates", unsafe {
                        b.fmi2GetContinuousStates(c, ptr, n)
                    }),
                    _ => ("GetNominalsOfContinuousStates", unsafe {
                        b.fmi2GetNominalsOfContinuousStates(c, ptr, n)
                    }),
                };
                if s == raw::OK {
                    assert!(
                        values.iter().all(|x| x.is_finite()),
                        "{function} gave {values:?}; last calls:\n{}",
                        self.trace.join("\n")
                    );
                }
                (format!("{function}({n})"), s)
            }
            24 => {
                let s = match rng.below(4) {
                    0 => unsafe { b.fmi2EnterEventMode(c) },
                    1 => {
                        let mut info: fmi::fmi2::binding::fmi2EventInfo =
                            unsafe { std::mem::zeroed() };
                        unsafe { b.fmi2NewDiscreteStates(c, &mut info) }
                    }
                    2 => unsafe { b.fmi2EnterContinuousTimeMode(c) },
                    _ => {
                        let (mut enter, mut terminate) = (0, 0);
                        unsafe { b.fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate) }
                    }
                };
                (
                    "EventMode/NewDiscreteStates/ContinuousTimeMode/CompletedIntegratorStep".into(),
                    s,
                )
            }
            25 => {
                let unknowns: Vec<u32> = (0..rng.below(4)).map(|_| value_reference(rng)).collect();
                let knowns: Vec<u32> = (0..rng.below(3)).map(|_| value_reference(rng)).collect();
                let seed: Vec<f64> = knowns
                    .iter()
                    .map(|_| if rng.chance(10) { f64::NAN } else { rng.unit() })
                    .collect();
                let mut out = vec![0.0; unknowns.len()];
                let s = unsafe {
                    b.fmi2GetDirectionalDerivative(
                        c,
                        unknowns.as_ptr(),
                        unknowns.len(),
                        knowns.as_ptr(),
                        knowns.len(),
                        seed.as_ptr(),
                        out.as_mut_ptr(),
                    )
                };
                (
                    format!("GetDirectionalDerivative({unknowns:?}, {knowns:?})"),
                    s,
                )
            }
            _ => {
                // NULL arrays with a length, status queries, logging.
                let s = match rng.below(4) {
                    0 => unsafe { b.fmi2GetReal(c, std::ptr::null(), 2, std::ptr::null_mut()) },
                    1 => {
                        let mut status = 0;
                        unsafe { b.fmi2GetStatus(c, rng.pick(&[0, 1, 2, 3, 99]), &mut status) }
                    }
                    2 => {
                        let category =
                            CString::new(rng.pick(&["logCalls", "logSolver", "bogus%"])).unwrap();
                        unsafe {
                            b.fmi2SetDebugLogging(c, rng.pick(&[0, 1]), 1, &category.as_ptr())
                        }
                    }
                    _ => unsafe { b.fmi2CancelStep(c) },
                };
                ("NULL arrays / status / logging / cancel".into(), s)
            }
        };
        self.record(name.clone());
        self.check(&name, status);
        let function = name.split('(').next().unwrap_or(&name).to_string();
        self.outcomes.entry(function).or_default()[(status != raw::OK) as usize] += 1;
        if status == raw::ERROR && self.rng.chance(70) {
            self.recover(f);
        }
    }

    /// What a master does after fmi2Error: fmi2Reset, and mostly a valid
    /// initialization, so that the sequences keep reaching stepComplete
    /// instead of piling up calls in the error state.
    fn recover(&mut self, f: &Fuzzed) {
        let b = &self.lib.binding;
        let c = f.fmu.component;
        // SAFETY: a live instance.
        let status = unsafe { b.fmi2Reset(c) };
        self.record("Reset (recovery)".into());
        self.check("fmi2Reset", status);
        assert_eq!(status, raw::OK, "fmi2Reset must always succeed");
        if self.rng.chance(80) {
            // SAFETY: a live instance.
            let statuses = unsafe {
                [
                    b.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                    b.fmi2EnterInitializationMode(c),
                    b.fmi2ExitInitializationMode(c),
                ]
            };
            self.record("valid initialization (recovery)".into());
            assert_eq!(
                statuses,
                [raw::OK; 3],
                "a valid initialization after fmi2Reset"
            );
        }
    }
}

/// The `fmi2StatusKind` values.
mod raw_kind {
    pub const LAST_SUCCESSFUL_TIME: u32 = 2;
}

#[test]
fn random_call_sequences_return_legal_statuses_and_never_crash() {
    let lib = raw::Library::load();
    let mut total_calls = 0;
    let mut outcomes = BTreeMap::new();
    for seed in SEEDS {
        let mut fuzzer = Fuzzer {
            lib: &lib,
            rng: Rng::new(seed),
            trace: vec![format!("seed {seed:#x}")],
            outcomes: BTreeMap::new(),
        };
        // Logging off: the captured messages would only fill memory.
        let mut instances = [
            Fuzzed {
                fmu: RawFmu::quiet(&lib, "fuzz-a"),
                states: Vec::new(),
                blobs: Vec::new(),
            },
            Fuzzed {
                fmu: RawFmu::quiet_model_exchange(&lib, "fuzz-b"),
                states: Vec::new(),
                blobs: Vec::new(),
            },
        ];
        let deadline = Instant::now() + BUDGET;
        while Instant::now() < deadline {
            let which = fuzzer.rng.below(2);
            let [a, b] = &mut instances;
            let (f, other) = if which == 0 { (a, &*b) } else { (b, &*a) };
            let other_states = other.states.clone();
            fuzzer.call(f, &other_states);
            total_calls += 1;
        }
        // Blobs move between instances: b's serialized states in a.
        let [a, b] = &mut instances;
        for blob in &b.blobs {
            let mut handle = std::ptr::null_mut();
            // SAFETY: a live instance and a blob of blob.len() bytes.
            let s = unsafe {
                lib.binding.fmi2DeSerializeFMUstate(
                    a.fmu.component,
                    blob.as_ptr().cast(),
                    blob.len(),
                    &mut handle,
                )
            };
            assert_eq!(s, raw::OK, "an intact blob of instance b is accepted by a");
        }
        for (function, [ok, not_ok]) in fuzzer.outcomes {
            let total: &mut [usize; 2] = outcomes.entry(function).or_default();
            total[0] += ok;
            total[1] += not_ok;
        }
    }
    eprintln!("{total_calls} calls; per function [fmi2OK, other]: {outcomes:?}");
    assert!(total_calls > 1000, "only {total_calls} calls");
    // The sequences got past the error state into the interesting places,
    // and the refusals came from every kind of bad argument.
    let count = |function: &str| outcomes.get(function).copied().unwrap_or_default();
    for function in [
        "ExitInitializationMode",
        "GetFMUstate",
        "SerializeFMUstate",
        "GetDerivatives",
        "GetEventIndicators",
    ] {
        assert!(count(function)[0] > 0, "{function}: {:?}", count(function));
    }
    for function in [
        "SetReal",
        "DoStep",
        "SetRealInputDerivatives",
        "SetFMUstate",
        "DeSerializeFMUstate",
        "SetContinuousStates",
        "SetTime",
    ] {
        let [ok, not_ok] = count(function);
        assert!(
            ok > 0 && not_ok > 0,
            "{function}: {ok} fmi2OK, {not_ok} other"
        );
    }
}
