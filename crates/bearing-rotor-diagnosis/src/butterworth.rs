//! Butterworth band-pass design (analog prototype, low-pass to band-pass
//! transform, bilinear transform with pre-warped edges) as cascaded
//! second-order sections, and zero-phase (forward-backward) filtering.
//!
//! The recipe of `docs/design/MODEL.md#envelope-analysis` filters with a 4th-order Butterworth band-pass applied
//! forward and backward. "4th order" is the prototype order, as in the usual
//! `butter(4, [f1, f2], "bandpass")`: 8 poles, 4 sections; forward-backward
//! squares the magnitude response and cancels the phase, so the impacts are
//! not shifted in time relative to each other.

use std::f64::consts::PI;

use rustfft::num_complex::Complex;

/// One biquad `(b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    pub b: [f64; 3],
    pub a: [f64; 2],
}

impl Section {
    /// The complex response at normalized angular frequency `w` [rad/sample].
    pub fn response(&self, w: f64) -> Complex<f64> {
        let z1 = Complex::from_polar(1.0, -w);
        let z2 = z1 * z1;
        (self.b[0] + z1 * self.b[1] + z2 * self.b[2]) / (1.0 + z1 * self.a[0] + z2 * self.a[1])
    }
}

/// A band-pass filter as a cascade of second-order sections.
#[derive(Debug, Clone, PartialEq)]
pub struct BandPass {
    pub sections: Vec<Section>,
    /// The slowest pole's decay rate [1/sample]: how fast start-up
    /// transients die out, used to size the edge padding.
    pub slowest_decay_per_sample: f64,
}

/// Why a band-pass cannot be designed.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignError {
    /// The edges are not 0 < low < high < Nyquist.
    InvalidBand {
        low_hz: f64,
        high_hz: f64,
        nyquist_hz: f64,
    },
    /// Only even prototype orders (complex pole pairs only) are supported.
    OddOrder(usize),
}

impl std::fmt::Display for DesignError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DesignError::InvalidBand {
                low_hz,
                high_hz,
                nyquist_hz,
            } => write!(
                f,
                "band {low_hz}-{high_hz} Hz must satisfy 0 < low < high < {nyquist_hz} Hz (Nyquist)"
            ),
            DesignError::OddOrder(order) => {
                write!(f, "prototype order {order} is odd; use an even order")
            }
        }
    }
}

impl std::error::Error for DesignError {}

impl BandPass {
    /// A Butterworth band-pass of prototype order `order` (even) passing
    /// `low_hz..high_hz` (−3 dB edges) at `sample_rate_hz`, with unit gain
    /// at the geometric centre of the band.
    ///
    /// ```
    /// use bearing_rotor_diagnosis::butterworth::BandPass;
    /// let f = BandPass::butterworth(4, 8000.0, 20000.0, 50000.0).unwrap();
    /// assert_eq!(f.sections.len(), 4);
    /// let gain = |hz: f64| f.response(2.0 * std::f64::consts::PI * hz / 50000.0).norm();
    /// assert!((gain(8000.0) - 0.5f64.sqrt()).abs() < 1e-6);   // -3 dB edges
    /// assert!((gain(20000.0) - 0.5f64.sqrt()).abs() < 1e-6);
    /// assert!(gain(1000.0) < 1e-3);
    /// ```
    pub fn butterworth(
        order: usize,
        low_hz: f64,
        high_hz: f64,
        sample_rate_hz: f64,
    ) -> Result<BandPass, DesignError> {
        let nyquist_hz = sample_rate_hz / 2.0;
        if !(low_hz > 0.0 && low_hz < high_hz && high_hz < nyquist_hz) {
            return Err(DesignError::InvalidBand {
                low_hz,
                high_hz,
                nyquist_hz,
            });
        }
        if order == 0 || order % 2 == 1 {
            return Err(DesignError::OddOrder(order));
        }
        let fs2 = 2.0 * sample_rate_hz;
        // Pre-warp so that the digital edges land exactly on low/high.
        let warp = |hz: f64| fs2 * (PI * hz / sample_rate_hz).tan();
        let (w1, w2) = (warp(low_hz), warp(high_hz));
        let centre = (w1 * w2).sqrt();
        let width = w2 - w1;
        let mut sections = Vec::with_capacity(order);
        let mut slowest = f64::INFINITY;
        // Prototype poles in the upper-left quadrant; each conjugate pair
        // becomes two band-pass pole pairs, i.e. two sections.
        for k in 0..order / 2 {
            let angle = PI * (2 * k + order + 1) as f64 / (2 * order) as f64;
            let prototype = Complex::from_polar(1.0, angle);
            let half = prototype * (width / 2.0);
            let root = (half * half - centre * centre).sqrt();
            for analog in [half + root, half - root] {
                let digital = (fs2 + analog) / (fs2 - analog);
                slowest = slowest.min(-digital.norm().ln());
                // Zeros at z = 1 and z = −1 (from s = 0 and s = ∞).
                sections.push(Section {
                    b: [1.0, 0.0, -1.0],
                    a: [-2.0 * digital.re, digital.norm_sqr()],
                });
            }
        }
        // Normalize each section to unit gain at the centre frequency.
        let centre_digital = 2.0 * (centre / fs2).atan();
        for section in &mut sections {
            let gain = section.response(centre_digital).norm();
            for b in &mut section.b {
                *b /= gain;
            }
        }
        Ok(BandPass {
            sections,
            slowest_decay_per_sample: slowest,
        })
    }

    /// The cascade's response at normalized angular frequency `w` [rad/sample].
    pub fn response(&self, w: f64) -> Complex<f64> {
        self.sections.iter().map(|s| s.response(w)).product()
    }

    /// Filters `x` in place, causally, from rest.
    pub fn filter_in_place(&self, x: &mut [f64]) {
        for s in &self.sections {
            // Transposed direct form II.
            let (mut z1, mut z2) = (0.0, 0.0);
            for v in x.iter_mut() {
                let input = *v;
                let output = s.b[0] * input + z1;
                z1 = s.b[1] * input - s.a[0] * output + z2;
                z2 = s.b[2] * input - s.a[1] * output;
                *v = output;
            }
        }
    }

    /// Number of samples after which a start-up transient has decayed by
    /// 1e-6 (at least 1).
    pub fn settling_samples(&self) -> usize {
        ((1e6f64).ln() / self.slowest_decay_per_sample)
            .ceil()
            .max(1.0) as usize
    }

    /// Zero-phase filtering: forward, then backward over the reversed
    /// output. The record is extended at both ends by its point-symmetric
    /// (odd) reflection, as long as the filter's settling time, so that the
    /// start-up transients fall in the padding and are cut off.
    pub fn filtfilt(&self, x: &[f64]) -> Vec<f64> {
        let n = x.len();
        if n < 2 {
            return x.to_vec();
        }
        let pad = self.settling_samples().min(n - 1);
        let mut extended = Vec::with_capacity(n + 2 * pad);
        extended.extend((1..=pad).rev().map(|k| 2.0 * x[0] - x[k]));
        extended.extend_from_slice(x);
        extended.extend((1..=pad).map(|k| 2.0 * x[n - 1] - x[n - 1 - k]));
        self.filter_in_place(&mut extended);
        extended.reverse();
        self.filter_in_place(&mut extended);
        extended.reverse();
        extended[pad..pad + n].to_vec()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_the_band_and_rejects_the_rest_without_delay() {
        let fs = 50_000.0;
        let filter = BandPass::butterworth(4, 8000.0, 20000.0, fs).unwrap();
        let n = 20_000;
        let tone = |hz: f64| -> Vec<f64> {
            (0..n)
                .map(|k| (2.0 * PI * hz * k as f64 / fs).sin())
                .collect()
        };
        let inside = tone(14_800.0);
        let y = filter.filtfilt(&inside);
        // Zero phase: the output is the input, sample by sample, away from the ends.
        let worst = (1000..n - 1000)
            .map(|k| (y[k] - inside[k]).abs())
            .fold(0.0, f64::max);
        // |H|^2 at 14.8 kHz is just below 1 for the 8-20 kHz band.
        assert!(worst < 0.05, "worst {worst}");
        let outside = filter.filtfilt(&tone(100.0));
        assert!(outside.iter().all(|v| v.abs() < 1e-6));
    }

    #[test]
    fn bad_bands_and_odd_orders_are_refused() {
        assert!(BandPass::butterworth(4, 8000.0, 26000.0, 50000.0).is_err());
        assert!(BandPass::butterworth(4, 9000.0, 8000.0, 50000.0).is_err());
        assert_eq!(
            BandPass::butterworth(3, 8000.0, 9000.0, 50000.0),
            Err(DesignError::OddOrder(3))
        );
    }
}
