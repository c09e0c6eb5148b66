//! How far a line of the squared envelope spectrum stands out of the
//! spectrum's own background, as a probability under noise.
//!
//! The squared envelope of band-limited Gaussian noise has, at every
//! frequency away from 0, a Fourier coefficient that is a sum of many
//! weakly dependent terms: a complex Gaussian. Its power |X(f)|² is then
//! χ² with 2 degrees of freedom, i.e. exponential: P(|X|² > y·μ) = e^(−y),
//! μ the local mean power. μ is estimated from the spectrum itself, as the
//! median of the power around f divided by ln 2 (the median of an
//! exponential variable), which lines do not move as long as they cover
//! less than half of the neighbourhood.
//!
//! A line found as the largest value within a window of m independent
//! bins has p = 1 − (1 − e^(−y))^m. Independent p-values of a comb's K
//! lines are combined by Fisher's method: −2 Σ ln p_k is χ² with 2K
//! degrees of freedom under noise.

use crate::envelope_spectrum::AmplitudeSpectrum;

/// The power of the squared envelope spectrum on its grid and the local
/// background level, both per grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct PowerSpectrum {
    /// Grid spacing [Hz].
    pub bin_hz: f64,
    /// Frequency resolution of the record, 1/T [Hz].
    pub resolution_hz: f64,
    /// Power at `k * bin_hz`.
    pub power: Vec<f64>,
    /// The local mean power of the background at `k * bin_hz`.
    pub background: Vec<f64>,
}

impl PowerSpectrum {
    /// The power of `spectrum` (squared amplitudes), with the background
    /// from the median within ± `half_width_hz`.
    pub fn new(spectrum: &AmplitudeSpectrum, half_width_hz: f64) -> PowerSpectrum {
        let power: Vec<f64> = spectrum.amplitude.iter().map(|a| a * a).collect();
        let background = running_background(&power, spectrum.bin_hz, half_width_hz);
        PowerSpectrum {
            bin_hz: spectrum.bin_hz,
            resolution_hz: spectrum.resolution_hz,
            power,
            background,
        }
    }

    fn bin(&self, frequency_hz: f64) -> usize {
        ((frequency_hz / self.bin_hz).round().max(0.0) as usize).min(self.power.len() - 1)
    }

    /// The largest power over background within ± `tolerance_hz` of
    /// `frequency_hz`, and where it is [Hz].
    pub fn strongest_near(&self, frequency_hz: f64, tolerance_hz: f64) -> (f64, f64) {
        let low = self.bin(frequency_hz - tolerance_hz);
        let high = self.bin(frequency_hz + tolerance_hz);
        let mut best = (0.0, frequency_hz);
        for k in low..=high {
            let ratio = self.ratio(k);
            if ratio > best.0 {
                best = (ratio, k as f64 * self.bin_hz);
            }
        }
        best
    }

    /// Power over background at grid point k.
    pub fn ratio(&self, k: usize) -> f64 {
        let background = self.background[k];
        if background > 0.0 {
            self.power[k] / background
        } else {
            0.0
        }
    }

    /// The highest frequency on the grid [Hz].
    pub fn max_frequency(&self) -> f64 {
        (self.power.len() - 1) as f64 * self.bin_hz
    }
}

/// The background mean power at every point: the median of `power`
/// within ± `half_width_hz`, over ln 2. Evaluated on a coarser grid
/// (an eighth of the window) and held in between: the background changes
/// slowly by construction.
fn running_background(power: &[f64], bin_hz: f64, half_width_hz: f64) -> Vec<f64> {
    let n = power.len();
    let half = ((half_width_hz / bin_hz).round() as usize).max(4);
    let step = (half / 4).max(1);
    let mut out = vec![0.0; n];
    let mut scratch = Vec::with_capacity(2 * half + 1);
    let mut start = 0;
    while start < n {
        let centre = (start + step / 2).min(n - 1);
        let low = centre.saturating_sub(half);
        let high = (centre + half).min(n - 1);
        scratch.clear();
        scratch.extend_from_slice(&power[low..=high]);
        let middle = scratch.len() / 2;
        let (_, median, _) = scratch.select_nth_unstable_by(middle, f64::total_cmp);
        let level = *median / std::f64::consts::LN_2;
        let end = (start + step).min(n);
        out[start..end].iter_mut().for_each(|v| *v = level);
        start = end;
    }
    out
}

/// P(max of `independent` exponential variables of unit mean > `ratio`).
pub fn line_p_value(ratio: f64, independent: f64) -> f64 {
    let single = (-ratio).exp();
    // 1 − (1 − p)^m without cancellation for small p.
    -(independent.max(1.0) * (-single).ln_1p()).exp_m1()
}

/// log10 of [`line_p_value`], without underflow for strong lines (where
/// p ≈ m e^(−ratio)).
pub fn log10_line_p_value(ratio: f64, independent: f64) -> f64 {
    let p = line_p_value(ratio, independent);
    if p > 1e-250 {
        p.log10()
    } else {
        (independent.max(1.0).ln() - ratio) / std::f64::consts::LN_10
    }
}

/// P(χ² with 2k degrees of freedom > `statistic`): for even degrees of
/// freedom the survival function is e^(−x/2) Σ_{j<k} (x/2)^j / j!.
pub fn chi_square_even_survival(statistic: f64, k: usize) -> f64 {
    let half = 0.5 * statistic.max(0.0);
    let mut term = 1.0;
    let mut sum = 1.0;
    for j in 1..k {
        term *= half / j as f64;
        sum += term;
    }
    ((-half).exp() * sum).min(1.0)
}

/// Fisher's combination of independent p-values: the probability under
/// noise of a product of p-values as small as theirs.
pub fn fisher_combined(p_values: &[f64]) -> f64 {
    if p_values.is_empty() {
        return 1.0;
    }
    let statistic: f64 = p_values
        .iter()
        .map(|p| -2.0 * p.max(f64::MIN_POSITIVE).ln())
        .sum();
    chi_square_even_survival(statistic, p_values.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chi_square_survival_known_values() {
        // χ²₂ is exponential with mean 2; χ²₄ at 9.488 is the 5 % point.
        assert!((chi_square_even_survival(2.0, 1) - (-1.0f64).exp()).abs() < 1e-15);
        assert!((chi_square_even_survival(9.4877, 2) - 0.05).abs() < 1e-4);
        // Fisher with one p-value gives it back.
        assert!((fisher_combined(&[0.03]) - 0.03).abs() < 1e-12);
        assert!((line_p_value(3.0, 1.0) - (-3.0f64).exp()).abs() < 1e-15);
        assert!(line_p_value(20.0, 10.0) < 1e-7);
        assert!((log10_line_p_value(20.0, 10.0) - line_p_value(20.0, 10.0).log10()).abs() < 1e-9);
        assert!(
            (log10_line_p_value(2000.0, 10.0) - (10f64.ln() - 2000.0) / 10f64.ln()).abs() < 1e-9
        );
    }

    #[test]
    fn the_background_of_exponential_noise_is_its_mean() {
        // Exponential variables of mean 2 from xorshift uniforms.
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let power: Vec<f64> = (0..20_000)
            .map(|_| {
                state ^= state >> 12;
                state ^= state << 25;
                state ^= state >> 27;
                let u =
                    (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
                -2.0 * (1.0 - u).ln()
            })
            .collect();
        let background = running_background(&power, 0.1, 50.0);
        let mean = background.iter().sum::<f64>() / background.len() as f64;
        assert!((mean - 2.0).abs() < 0.1, "{mean}");
    }
}
