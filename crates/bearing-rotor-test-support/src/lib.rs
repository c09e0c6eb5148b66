//! What the tests and benchmarks of several crates share: the
//! workspace's files, running a command line there, signal recording, error measures, an FFT-free
//! band-pass and a fixed-step RK4 reference. It depends on the model
//! library alone, so that every crate above it (the scenario crate
//! included) can use it without a dependency cycle.

pub mod rk4;
pub use rk4::rk4_sampled;

use std::path::{Path, PathBuf};

use bearing_rotor::variables::ValueReference;
use bearing_rotor::Simulation;

/// The repository root (this crate sits in `crates/`, two levels below it).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("the crate lives in the workspace's crates/ folder")
        .to_path_buf()
}

/// Runs `program` with `args` in the repository root (where the paths the
/// tests give, such as `scenarios/…`, are relative to): whether it
/// succeeded, its stdout and its stderr.
pub fn run_in_workspace(program: &str, args: &[&str]) -> (bool, String, String) {
    let output = std::process::Command::new(program)
        .args(args)
        .current_dir(workspace_root())
        .output()
        .unwrap_or_else(|e| panic!("cannot run {program}: {e}"));
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// The path of `scenarios/NAME.json`.
pub fn scenario_file(name: &str) -> PathBuf {
    workspace_root()
        .join("scenarios")
        .join(format!("{name}.json"))
}

/// Steps `sim` `count` times by `h`, recording the variables `vrs` after each step.
pub fn record(sim: &mut Simulation, h: f64, count: usize, vrs: &[ValueReference]) -> Vec<Vec<f64>> {
    let mut columns = vec![Vec::with_capacity(count); vrs.len()];
    let start = sim.time();
    for k in 1..=count {
        let target = start + k as f64 * h;
        sim.do_step(target - sim.time()).unwrap();
        for (column, &vr) in columns.iter_mut().zip(vrs) {
            column.push(sim.get_real(vr).unwrap());
        }
    }
    columns
}

/// rms(a − b) / rms(b).
pub fn relative_rms_error(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let diff: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    let norm: f64 = b.iter().map(|y| y * y).sum();
    (diff / norm).sqrt()
}

/// An ideal band-pass: the signal's discrete Fourier transform with every
/// bin outside [lo, hi] Hz set to zero, transformed back. O(n²), for short
/// test windows only; independent of the diagnosis code on purpose.
pub fn ideal_band_pass(signal: &[f64], sample_rate: f64, lo: f64, hi: f64) -> Vec<f64> {
    let n = signal.len();
    let bin_hz = sample_rate / n as f64;
    let first = (lo / bin_hz).ceil() as usize;
    let last = ((hi / bin_hz).floor() as usize).min(n / 2);
    let mut out = vec![0.0; n];
    for k in first..=last {
        let w = std::f64::consts::TAU * k as f64 / n as f64;
        let (mut re, mut im) = (0.0, 0.0);
        for (j, &x) in signal.iter().enumerate() {
            let (s, c) = (w * j as f64).sin_cos();
            re += x * c;
            im -= x * s;
        }
        let weight = if k == 0 || 2 * k == n { 1.0 } else { 2.0 } / n as f64;
        for (j, y) in out.iter_mut().enumerate() {
            let (s, c) = (w * j as f64).sin_cos();
            *y += weight * (re * c - im * s);
        }
    }
    out
}
