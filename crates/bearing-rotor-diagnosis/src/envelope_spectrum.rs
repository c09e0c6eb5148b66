//! The envelope spectrum: mean removed, Hann window, one-sided amplitude
//! spectrum (`docs/design/MODEL.md#envelope-analysis`), zero-padded so that lines between bins are
//! read at their true height.
//!
//! Amplitudes are scaled so that a sinusoid `A cos(2π f t)` in the envelope
//! shows a line of height `A` at `f`. The Hann window's main lobe is 4 bins
//! (4/T Hz) wide and its leakage beyond 3 bins stays below 1 %, which sets
//! the record length the decision needs (see [`super::decision`]). Padding
//! by 4 keeps the scalloping error below 1 %.

use rustfft::num_complex::Complex;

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
/// When `max_frequency_hz` lies far below the Nyquist frequency (an
/// envelope spectrum read to a few fault harmonics), `x` is first reduced
/// to a lower rate by [`decimated`], and the windowed, zero-padded FFT runs
/// on that: the grid, the resolution and the amplitudes are those of the
/// full-rate spectrum, at a fraction of its cost.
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
    let padded = (ZERO_PADDING * n).next_power_of_two();
    let factor = decimation_factor(n, sample_rate_hz, max_frequency_hz);
    if factor > 1 {
        let reduced = decimated(fourier, x, sample_rate_hz, factor, max_frequency_hz);
        windowed_spectrum(
            fourier,
            &reduced,
            sample_rate_hz / factor as f64,
            padded / factor,
            max_frequency_hz,
        )
    } else {
        windowed_spectrum(fourier, x, sample_rate_hz, padded, max_frequency_hz)
    }
}

/// How far above the highest frequency read the decimated signal keeps
/// every component: the Hann window spreads each line over ±2 resolution
/// bins, and what lies beyond this margin reaches the lines read only
/// through the window's far side lobes (falling as the cube of the
/// distance), i.e. by less than 1e-9 of itself.
pub const DECIMATION_MARGIN: f64 = 1.25;

/// The power of two by which `x` (n samples at `sample_rate_hz`) is
/// decimated before its spectrum up to `max_frequency_hz` is taken: the
/// largest that divides n and keeps [`DECIMATION_MARGIN`] ×
/// `max_frequency_hz` plus 16 resolution bins below the new Nyquist
/// frequency. A power of two keeps the padded grid of the full rate
/// (its padded length is a power of two), and dividing n keeps the
/// resolution.
fn decimation_factor(n: usize, sample_rate_hz: f64, max_frequency_hz: f64) -> usize {
    let kept_hz = kept_frequency_hz(n, sample_rate_hz, max_frequency_hz);
    let mut factor = 1;
    while n.is_multiple_of(2 * factor) && sample_rate_hz / (2 * factor) as f64 >= 2.0 * kept_hz {
        factor *= 2;
    }
    factor
}

/// The highest frequency the decimated signal keeps [Hz]:
/// [`DECIMATION_MARGIN`] × `max_frequency_hz` plus 16 resolution bins of
/// the n samples at `sample_rate_hz`.
fn kept_frequency_hz(n: usize, sample_rate_hz: f64, max_frequency_hz: f64) -> f64 {
    DECIMATION_MARGIN * max_frequency_hz + 16.0 * sample_rate_hz / n as f64
}

/// `x` low-passed and taken at every `factor`-th sample: its Fourier
/// transform with the bins from [`DECIMATION_MARGIN`] × `max_frequency_hz`
/// (plus 16 bins) up removed, the mean (bin 0) as well, transformed back
/// at 1/`factor` of the length. The removed bins are zero, so the shorter
/// signal holds exactly the kept components, without aliasing.
pub fn decimated(
    fourier: &mut Fourier,
    x: &[f64],
    sample_rate_hz: f64,
    factor: usize,
    max_frequency_hz: f64,
) -> Vec<f64> {
    let n = x.len();
    let m = n / factor;
    let spectrum = fourier.spectrum_of(&mut x.to_vec());
    let bin_hz = sample_rate_hz / n as f64;
    let kept_hz = kept_frequency_hz(n, sample_rate_hz, max_frequency_hz);
    let kept = ((kept_hz / bin_hz).ceil() as usize + 1).min(m / 2);
    let mut reduced_spectrum = vec![Complex::new(0.0, 0.0); m / 2 + 1];
    // Bin 0 (the mean) stays zero; 1/n undoes the forward transform's scale.
    for (slot, value) in reduced_spectrum[1..kept].iter_mut().zip(&spectrum[1..kept]) {
        *slot = value / n as f64;
    }
    fourier.signal_of(&mut reduced_spectrum, m)
}

/// The Hann-windowed spectrum of `x` zero-padded to `padded` samples, read
/// up to `max_frequency_hz` (the mean removed first).
fn windowed_spectrum(
    fourier: &mut Fourier,
    x: &[f64],
    sample_rate_hz: f64,
    padded: usize,
    max_frequency_hz: f64,
) -> AmplitudeSpectrum {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut buffer = vec![0.0; padded];
    let mut window_sum = 0.0;
    for (k, (&value, slot)) in x.iter().zip(buffer.iter_mut()).enumerate() {
        let w = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / n as f64).cos();
        window_sum += w;
        *slot = (value - mean) * w;
    }
    let spectrum = fourier.spectrum_of(&mut buffer);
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

    #[test]
    fn the_decimated_spectrum_is_the_full_rate_spectrum() {
        // An envelope-like signal at 50 kHz: a train of decaying bursts at
        // 107.3 Hz (broadband, with harmonics far above the range read), a
        // 29.9 Hz modulation, an offset and pseudo-random noise.
        let fs = 50_000.0;
        let n = 500_000;
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let x: Vec<f64> = (0..n)
            .map(|k| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                let noise = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                let t = k as f64 / fs;
                let since = t % (1.0 / 107.3);
                2.0 + (1.0 + 0.4 * (2.0 * PI * 29.9 * t).cos()) * (-since * 3000.0).exp()
                    + 0.3 * noise
            })
            .collect();
        let max_hz = 600.0;
        let mut fourier = Fourier::new();
        assert_eq!(decimation_factor(n, fs, max_hz), 32);
        let fast = amplitude_spectrum(&mut fourier, &x, fs, max_hz);
        let full = windowed_spectrum(
            &mut fourier,
            &x,
            fs,
            (ZERO_PADDING * n).next_power_of_two(),
            max_hz,
        );
        assert_eq!(fast.bin_hz, full.bin_hz);
        assert_eq!(fast.resolution_hz, full.resolution_hz);
        assert_eq!(fast.amplitude.len(), full.amplitude.len());
        let largest = full.amplitude.iter().copied().fold(0.0, f64::max);
        let worst = fast
            .amplitude
            .iter()
            .zip(&full.amplitude)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-9 * largest,
            "largest difference {worst} against a largest line {largest}"
        );
    }

    #[test]
    fn a_range_near_nyquist_or_an_odd_length_is_not_decimated() {
        assert_eq!(decimation_factor(500_000, 50_000.0, 20_000.0), 1);
        assert_eq!(decimation_factor(499_999, 50_000.0, 100.0), 1);
        // 75 000 = 2^3 · 3 · 5^5: at most 8.
        assert_eq!(decimation_factor(75_000, 50_000.0, 100.0), 8);
    }
}
