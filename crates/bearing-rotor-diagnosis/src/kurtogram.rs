//! Band selection by spectral kurtosis: a fast kurtogram (Antoni, "Fast
//! computation of the kurtogram for the detection of transient faults",
//! MSSP 21, 2007) on the 1/3-binary tree of bands.
//!
//! Impacts of balls on a defect ring the structure's resonance; within the
//! band of that resonance the signal is a train of short bursts, whose
//! complex envelope has a large kurtosis, while bands holding steady
//! vibration (shaft and compliance harmonics) or noise have a kurtosis near
//! −1 (a steady tone) or 0 (Gaussian noise). The band of largest spectral
//! kurtosis is therefore the band to demodulate.
//!
//! Antoni's tree splits 0..fs/2 into 2^k bands of width fs/2^(k+1) at level
//! k and into 3·2^k bands at the intermediate level k + log2 3 (≈ k + 1.6).
//! Where Antoni builds the tree with quasi-analytic FIR filters and
//! decimation, this implementation takes each band's bins from one FFT of
//! the record and inverse-transforms them: the result is the band's complex
//! envelope at its own (decimated) rate, with ideal band edges, at a cost of
//! one FFT per level.

use rustfft::num_complex::Complex;

use crate::fourier::Fourier;

/// One cell of the kurtogram: a band and the kurtosis of its envelope.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandKurtosis {
    /// Level in the 1/3-binary tree (0, 1, 1.6, 2, 2.6, …); bandwidth is fs / 2^(level+1).
    pub level: f64,
    pub low_hz: f64,
    pub high_hz: f64,
    /// Spectral kurtosis E|c|⁴ / (E|c|²)² − 2 of the band's complex envelope c.
    pub kurtosis: f64,
    /// Ratio of the band's power to the reference floor's power in the band
    /// (see [`fast_kurtogram`]).
    pub snr: f64,
    /// The kurtosis the band would show over the reference floor:
    /// `kurtosis · (snr / (1 + snr))²`. The best cell maximizes this.
    pub weighted_kurtosis: f64,
}

impl BandKurtosis {
    pub fn centre_hz(&self) -> f64 {
        0.5 * (self.low_hz + self.high_hz)
    }
    pub fn bandwidth_hz(&self) -> f64 {
        self.high_hz - self.low_hz
    }
}

/// Which bands the kurtogram may choose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandLimits {
    /// Narrowest band [Hz]: the band must be wide enough to carry the
    /// modulation frequencies to be read from the envelope.
    pub min_bandwidth_hz: f64,
    /// Lowest allowed lower edge [Hz]: the carrier band must lie above the
    /// envelope frequencies, or the steady low-frequency vibration leaks
    /// into the envelope.
    pub min_low_edge_hz: f64,
}

/// The evaluated cells and the chosen one.
#[derive(Debug, Clone, PartialEq)]
pub struct Kurtogram {
    /// Every evaluated cell within the limits, by level then frequency.
    pub cells: Vec<BandKurtosis>,
    /// The cell of largest weighted kurtosis.
    pub best: BandKurtosis,
}

/// Fewest envelope samples in a band for its kurtosis to be meaningful.
const MIN_BAND_SAMPLES: usize = 32;

/// Kurtosis E|c|⁴ / (E|c|²)² − 2 of a complex signal (0 for circular
/// Gaussian noise, −1 for a constant-amplitude tone). `None` for a zero signal.
pub fn complex_kurtosis(c: &[Complex<f64>]) -> Option<f64> {
    let (mut m2, mut m4) = (0.0, 0.0);
    for z in c {
        let p = z.norm_sqr();
        m2 += p;
        m4 += p * p;
    }
    let n = c.len() as f64;
    if n == 0.0 || m2 <= 0.0 {
        return None;
    }
    let (m2, m4) = (m2 / n, m4 / n);
    Some(m4 / (m2 * m2) - 2.0)
}

/// The fast kurtogram of `x` sampled at `sample_rate_hz`, limited to the
/// bands allowed by `limits`. `None` when no band fits the limits (or the
/// signal is identically zero).
///
/// ```
/// use bearing_rotor_diagnosis::fourier::Fourier;
/// use bearing_rotor_diagnosis::kurtogram::{fast_kurtogram, BandLimits};
/// // Bursts of a 3 kHz tone every 10 ms, plus a steady 500 Hz tone.
/// let fs = 16000.0;
/// let x: Vec<f64> = (0..16000).map(|k| {
///     let t = k as f64 / fs;
///     let since = t % 0.01;
///     (-since * 2000.0).exp() * (2.0 * std::f64::consts::PI * 3000.0 * t).sin()
///         + (2.0 * std::f64::consts::PI * 500.0 * t).sin()
/// }).collect();
/// let limits = BandLimits { min_bandwidth_hz: 400.0, min_low_edge_hz: 100.0 };
/// let k = fast_kurtogram(&mut Fourier::new(), &x, fs, limits).unwrap();
/// assert!(k.best.low_hz <= 3000.0 && 3000.0 <= k.best.high_hz);
/// ```
pub fn fast_kurtogram(
    fourier: &mut Fourier,
    x: &[f64],
    sample_rate_hz: f64,
    limits: BandLimits,
) -> Option<Kurtogram> {
    let n = x.len();
    if n < 2 * MIN_BAND_SAMPLES {
        return None;
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut input: Vec<f64> = x.iter().map(|v| v - mean).collect();
    // The FFT joins the record's end to its start; without a taper that
    // jump is an impulse in every band, and dominates the kurtosis of weak
    // bands. A cosine taper over the first and last 2 % removes it.
    let taper = (n / 50).max(1);
    for k in 0..taper {
        let w = 0.5 - 0.5 * (std::f64::consts::PI * (k as f64 + 0.5) / taper as f64).cos();
        input[k] *= w;
        input[n - 1 - k] *= w;
    }
    let spectrum = fourier.spectrum_of(&mut input);
    let bin_hz = sample_rate_hz / n as f64;
    // The reference floor: white, at the mean power per bin of the signal
    // above the lowest allowed band edge.
    let first_allowed = ((limits.min_low_edge_hz / bin_hz).ceil() as usize).min(spectrum.len());
    let allowed = &spectrum[first_allowed..];
    if allowed.is_empty() {
        return None;
    }
    let floor_per_bin = allowed.iter().map(|z| z.norm_sqr()).sum::<f64>() / allowed.len() as f64;
    let nyquist = sample_rate_hz / 2.0;
    let mut cells = Vec::new();
    // Level k (2^k bands) and level k + log2 3 (3·2^k bands).
    for k in 0.. {
        let mut any_wide_enough = false;
        for (bands, level) in [
            (1usize << k, k as f64),
            (3usize << k, k as f64 + 3f64.log2()),
        ] {
            let width = nyquist / bands as f64;
            let samples = (width / bin_hz).floor() as usize;
            if width < limits.min_bandwidth_hz || samples < MIN_BAND_SAMPLES {
                continue;
            }
            any_wide_enough = true;
            for j in 0..bands {
                let low = j as f64 * width;
                let high = low + width;
                if low < limits.min_low_edge_hz {
                    continue;
                }
                let first = (low / bin_hz).ceil() as usize;
                let end = ((high / bin_hz).ceil() as usize).min(spectrum.len());
                if end <= first + 1 {
                    continue;
                }
                let mut band = spectrum[first..end].to_vec();
                let power: f64 = band.iter().map(|z| z.norm_sqr()).sum();
                let snr = power / (floor_per_bin * band.len() as f64);
                fourier.complex_inverse(band.len()).process(&mut band);
                if let Some(kurtosis) = complex_kurtosis(&band) {
                    let weight = snr / (1.0 + snr);
                    cells.push(BandKurtosis {
                        level,
                        low_hz: low,
                        high_hz: high,
                        kurtosis,
                        snr,
                        weighted_kurtosis: kurtosis * weight * weight,
                    });
                }
            }
        }
        if !any_wide_enough {
            break;
        }
    }
    let best = *cells
        .iter()
        .max_by(|a, b| a.weighted_kurtosis.total_cmp(&b.weighted_kurtosis))?;
    Some(Kurtogram { cells, best })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kurtosis_of_a_tone_is_minus_one() {
        let c: Vec<Complex<f64>> = (0..100)
            .map(|k| Complex::from_polar(2.0, 0.1 * k as f64))
            .collect();
        assert!((complex_kurtosis(&c).unwrap() + 1.0).abs() < 1e-12);
        assert_eq!(complex_kurtosis(&[Complex::new(0.0, 0.0); 4]), None);
    }

    #[test]
    fn white_noise_has_no_impulsive_band() {
        // xorshift64* noise: every band's kurtosis is near 0.
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let x: Vec<f64> = (0..65536)
            .map(|_| {
                state ^= state >> 12;
                state ^= state << 25;
                state ^= state >> 27;
                (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .collect();
        let limits = BandLimits {
            min_bandwidth_hz: 1000.0,
            min_low_edge_hz: 10.0,
        };
        let k = fast_kurtogram(&mut Fourier::new(), &x, 50_000.0, limits).unwrap();
        assert!(k.best.kurtosis < 0.5, "{:?}", k.best);
        assert!(k
            .cells
            .iter()
            .all(|c| c.bandwidth_hz() >= 1000.0 && c.low_hz >= 10.0));
    }
}
