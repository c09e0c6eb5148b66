//! The envelope spectrum: mean removed, Hann window, one-sided amplitude
//! spectrum (`docs/design/MODEL.md#envelope-analysis`), zero-padded so that lines between bins are
//! read at their true height.
//!
//! Amplitudes are scaled so that a sinusoid `A cos(2π f t)` in the envelope
//! shows a line of height `A` at `f`. The Hann window's main lobe is 4 bins
//! (4/T Hz) wide and its leakage beyond 3 bins stays below 1 %, which sets
//! the record length the decision needs (see [`super::decision`]). Padding
//! by 4 keeps the scalloping error below 1 %.

use crate::fourier::Fourier;

/// A one-sided amplitude spectrum on a uniform frequency grid from 0 Hz.
#[derive(Debug, Clone, PartialEq)]
pub struct AmplitudeSpectrum {
    /// Grid spacing [Hz] (the padded FFT's bin width).
    pub bin_hz: f64,
    /// Frequency resolution of the record, 1/T [Hz] (the unpadded bin width).
    pub resolution_hz: f64,
    /// Amplitude at `k * bin_hz` [unit of the signal].
    pub amplitude: Vec<f64>,
}

impl AmplitudeSpectrum {
    /// The frequency of grid point k [Hz].
    pub fn frequency(&self, k: usize) -> f64 {
        k as f64 * self.bin_hz
    }

    /// The highest frequency on the grid [Hz].
    pub fn max_frequency(&self) -> f64 {
        self.frequency(self.amplitude.len().saturating_sub(1))
    }

    /// The grid point nearest to `frequency_hz` (clamped to the grid).
    pub fn nearest_bin(&self, frequency_hz: f64) -> usize {
        let k = (frequency_hz / self.bin_hz).round().max(0.0) as usize;
        k.min(self.amplitude.len().saturating_sub(1))
    }

    /// The largest amplitude within `tolerance_hz` of `frequency_hz` (the
    /// nearest grid point's if the window holds none).
    pub fn max_near(&self, frequency_hz: f64, tolerance_hz: f64) -> f64 {
        let low = self.nearest_bin(frequency_hz - tolerance_hz);
        let high = self.nearest_bin(frequency_hz + tolerance_hz);
        self.amplitude[low..=high]
            .iter()
            .copied()
            .fold(self.amplitude[self.nearest_bin(frequency_hz)], f64::max)
    }
}

/// Zero-padding factor of [`amplitude_spectrum`]'s FFT.
pub const ZERO_PADDING: usize = 4;

/// The Hann-windowed amplitude spectrum of `x` (sampled at
/// `sample_rate_hz`) up to `max_frequency_hz`, after removing its mean.
///
/// ```
/// use bearing_rotor_diagnosis::envelope_spectrum::amplitude_spectrum;
/// use bearing_rotor_diagnosis::fourier::Fourier;
/// let fs = 1000.0;
/// let x: Vec<f64> = (0..2000).map(|k| 3.0 + 0.2 * (2.0 * std::f64::consts::PI * 12.3 * k as f64 / fs).cos()).collect();
/// let s = amplitude_spectrum(&mut Fourier::new(), &x, fs, 100.0);
/// let k = s.nearest_bin(12.3);
/// assert!((s.amplitude[k] - 0.2).abs() < 0.002);
/// assert!(s.amplitude[0] < 0.01); // the mean (3.0) is removed
/// ```
pub fn amplitude_spectrum(
    fourier: &mut Fourier,
    x: &[f64],
    sample_rate_hz: f64,
    max_frequency_hz: f64,
) -> AmplitudeSpectrum {
    let n = x.len();
    assert!(n >= 2, "a spectrum needs at least two samples");
    let mean = x.iter().sum::<f64>() / n as f64;
    let padded = (ZERO_PADDING * n).next_power_of_two();
    let mut buffer = vec![0.0; padded];
    let mut window_sum = 0.0;
    for (k, (&value, slot)) in x.iter().zip(buffer.iter_mut()).enumerate() {
        let w = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / n as f64).cos();
        window_sum += w;
        *slot = (value - mean) * w;
    }
    let fft = fourier.real_forward(padded);
    let mut spectrum = fft.make_output_vec();
    fft.process(&mut buffer, &mut spectrum)
        .expect("buffer lengths come from the plan");
    let bin_hz = sample_rate_hz / padded as f64;
    let keep = ((max_frequency_hz / bin_hz).ceil() as usize + 1).min(spectrum.len());
    let scale = 2.0 / window_sum;
    AmplitudeSpectrum {
        bin_hz,
        resolution_hz: sample_rate_hz / n as f64,
        amplitude: spectrum[..keep].iter().map(|z| z.norm() * scale).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn two_lines_read_at_their_heights() {
        let fs = 2000.0;
        let x: Vec<f64> = (0..3000)
            .map(|k| {
                let t = k as f64 / fs;
                1.0 * (2.0 * PI * 10.69 * t).cos() + 0.05 * (2.0 * PI * 13.87 * t + 1.0).cos()
            })
            .collect();
        let s = amplitude_spectrum(&mut Fourier::new(), &x, fs, 50.0);
        let peak_near = |f: f64| {
            let lo = s.nearest_bin(f - 0.2);
            let hi = s.nearest_bin(f + 0.2);
            s.amplitude[lo..=hi].iter().cloned().fold(0.0, f64::max)
        };
        assert!((peak_near(10.69) - 1.0).abs() < 0.01);
        // 4.8 bins from a line 20 times stronger, the weak line is read
        // to within 10 % of itself.
        assert!((peak_near(13.87) - 0.05).abs() < 0.005);
        assert!(s.max_frequency() >= 50.0);
    }
}
