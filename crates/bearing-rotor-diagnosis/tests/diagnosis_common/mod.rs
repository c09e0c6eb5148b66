//! Helpers shared by the diagnosis tests: scenarios, simulation, noise.
#![allow(dead_code)]

use bearing_rotor_diagnosis::butterworth::BandPass;
use bearing_rotor_diagnosis::simulated::{diagnose_record, simulate_signal};
use bearing_rotor_diagnosis::{Analysis, Record, Settings};
use bearing_rotor_scenario::Scenario;

/// Loads `scenarios/NAME.json`.
pub fn scenario(name: &str) -> Scenario {
    Scenario::load(&bearing_rotor_test_support::scenario_file(name)).unwrap()
}

/// Simulates `scenario`, reads `signal`, diagnoses it against the simulated
/// defect-free baseline; `noise` (if any) is added to the record first.
pub fn diagnose(scenario: &Scenario, signal: &str, noise: Option<u64>) -> Analysis {
    let mut record = simulate_signal(scenario, signal).unwrap();
    if let Some(seed) = noise {
        add_band_noise(&mut record, seed);
    }
    diagnose_record(scenario, &record, None, &Settings::default(), signal).unwrap()
}

/// xorshift64*: a tiny seeded generator, enough for test noise.
pub struct XorShift(u64);

impl XorShift {
    pub fn new(seed: u64) -> Self {
        XorShift(seed.max(1))
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(1e-300);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

/// Adds white Gaussian noise whose power in the band of docs/design/MODEL.md#envelope-analysis (8–20 kHz,
/// after the 0.5 s settle time) equals the signal's there: 0 dB SNR in the
/// band. Both powers are measured through the same Butterworth band-pass.
pub fn add_band_noise(record: &mut Record, seed: u64) {
    let fs = record.sample_rate_hz;
    let filter = BandPass::butterworth(4, 8000.0, 20000.0, fs).unwrap();
    let settled = record.without_first(0.5).samples;
    let mean_square = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
    let signal_power = mean_square(&filter.filtfilt(&settled));
    let mut rng = XorShift::new(seed);
    let noise: Vec<f64> = (0..record.samples.len()).map(|_| rng.normal()).collect();
    let skip = record.samples.len() - settled.len();
    let noise_power = mean_square(&filter.filtfilt(&noise[skip..]));
    let scale = (signal_power / noise_power).sqrt();
    for (x, n) in record.samples.iter_mut().zip(noise) {
        *x += scale * n;
    }
}
