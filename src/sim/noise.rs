//! Measurement noise on the acceleration outputs: what an accelerometer and
//! its amplifier add to the signal. Not physics: the states never see it.
//!
//! Each sample is white Gaussian noise of rms σ (`noise.acceleration`), a
//! pure function of (seed, output, communication time) through a
//! counter-based hash, so it needs no generator state: a run is reproduced
//! by its seed, an FMU state restored mid-run continues the same noise, and
//! reading the outputs twice at one communication point gives one sample.

use crate::model::slip::splitmix64;
use crate::model::Outputs;

/// White Gaussian noise on the six acceleration outputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeasurementNoise {
    /// rms [m/s²]; 0 adds nothing.
    pub rms: f64,
    pub seed: u64,
}

impl MeasurementNoise {
    /// A standard normal number for output `channel` at `time`
    /// (Box–Muller on two 53-bit uniforms, the first in (0, 1]).
    pub fn standard_normal(&self, channel: u64, time: f64) -> f64 {
        let key = splitmix64(splitmix64(self.seed) ^ channel);
        let first = splitmix64(key ^ time.to_bits());
        let second = splitmix64(first);
        let u1 = ((first >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64);
        let u2 = (second >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// Adds the noise of `time` to the acceleration outputs (pedestal x and
    /// y of both bearings, then both resonators). Nothing when σ = 0.
    pub fn apply(&self, outputs: &mut Outputs, time: f64) {
        if self.rms == 0.0 {
            return;
        }
        let [[a, b], [c, d]] = &mut outputs.pedestal_acceleration;
        let [e, f] = &mut outputs.resonator_acceleration;
        for (channel, value) in [a, b, c, d, e, f].into_iter().enumerate() {
            *value += self.rms * self.standard_normal(channel as u64, time);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_is_standard_normal_and_reproducible() {
        let noise = MeasurementNoise { rms: 1.0, seed: 42 };
        let n = 100_000;
        let x: Vec<f64> = (0..n)
            .map(|k| noise.standard_normal(4, k as f64 * 2e-5))
            .collect();
        let mean = x.iter().sum::<f64>() / n as f64;
        let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n as f64;
        assert!(
            mean.abs() < 0.01 && (var - 1.0).abs() < 0.02,
            "{mean} {var}"
        );
        assert!(x.iter().all(|v| v.is_finite()));
        // Neighbouring samples are uncorrelated.
        let lag1 = x.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / n as f64;
        assert!(lag1.abs() < 0.01, "{lag1}");
        assert_eq!(noise.standard_normal(4, 0.5), noise.standard_normal(4, 0.5));
        assert_ne!(noise.standard_normal(4, 0.5), noise.standard_normal(5, 0.5));
        let other = MeasurementNoise { rms: 1.0, seed: 43 };
        assert_ne!(noise.standard_normal(4, 0.5), other.standard_normal(4, 0.5));
    }

    #[test]
    fn only_accelerations_change() {
        let mut out = Outputs {
            shaft_angle: 3.0,
            bearing_force: [[1.0, 2.0], [3.0, 4.0]],
            ..Outputs::default()
        };
        let clean = out;
        MeasurementNoise { rms: 0.0, seed: 1 }.apply(&mut out, 0.1);
        assert_eq!(out, clean);
        MeasurementNoise { rms: 2.0, seed: 1 }.apply(&mut out, 0.1);
        assert_eq!(out.bearing_force, clean.bearing_force);
        assert_eq!(out.shaft_angle, clean.shaft_angle);
        assert!(out.resonator_acceleration.iter().all(|v| *v != 0.0));
        assert!(out
            .pedestal_acceleration
            .iter()
            .flatten()
            .all(|v| *v != 0.0));
    }
}
