//! Finding the lines of an amplitude spectrum.
//!
//! A line is a local maximum that dominates its neighbourhood of ± half a
//! resolution bin (1/2T), stands above a fraction of the strongest line (the
//! Hann window's first side lobe is −31 dB, 2.8 %, so weaker maxima next to
//! a strong line are its side lobes, not lines), and falls by 3 dB on each
//! side within ± two resolution bins, where the Hann main lobe has fallen
//! to zero. Fault spectra are dense (a line every f_s, and pairs of lines of
//! one family 1.1 f_s/3 apart), so the floor is judged locally, not from a
//! percentile of the whole spectrum.

use crate::envelope_spectrum::AmplitudeSpectrum;

/// A spectral line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    pub frequency_hz: f64,
    pub amplitude: f64,
}

/// Lines weaker than this fraction of the strongest one are not reported.
pub const RELATIVE_FLOOR: f64 = 0.03;
/// Lines must rise by this factor above the lowest level on each side.
pub const PROMINENCE_FACTOR: f64 = std::f64::consts::SQRT_2;

/// The lines of `spectrum` between `min_hz` and `max_hz`, strongest first.
/// The frequency of each is refined by a parabola through the three grid
/// points around the maximum.
pub fn find_peaks(spectrum: &AmplitudeSpectrum, min_hz: f64, max_hz: f64) -> Vec<Peak> {
    let a = &spectrum.amplitude;
    let first = spectrum.nearest_bin(min_hz).max(1);
    let last = spectrum.nearest_bin(max_hz).min(a.len().saturating_sub(2));
    if last <= first {
        return Vec::new();
    }
    let bins_per_resolution = (spectrum.resolution_hz / spectrum.bin_hz).round() as usize;
    let reach = (bins_per_resolution / 2).max(1);
    let strongest = a[first..=last].iter().cloned().fold(0.0, f64::max);
    let floor = RELATIVE_FLOOR * strongest;
    let mut peaks = Vec::new();
    for k in first..=last {
        if a[k] < floor || a[k] <= a[k - 1] || a[k] < a[k + 1] {
            continue;
        }
        let lo = k.saturating_sub(reach);
        let hi = (k + reach).min(a.len() - 1);
        if a[lo..=hi].iter().any(|&v| v > a[k]) {
            continue;
        }
        let valley_lo = k.saturating_sub(2 * bins_per_resolution.max(1));
        let valley_hi = (k + 2 * bins_per_resolution.max(1)).min(a.len() - 1);
        let left = a[valley_lo..k]
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min);
        let right = a[k + 1..=valley_hi]
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min);
        if a[k] < PROMINENCE_FACTOR * left.max(right) {
            continue;
        }
        let (left, centre, right) = (a[k - 1], a[k], a[k + 1]);
        let curvature = left - 2.0 * centre + right;
        let offset = if curvature < 0.0 {
            (0.5 * (left - right) / curvature).clamp(-0.5, 0.5)
        } else {
            0.0
        };
        peaks.push(Peak {
            frequency_hz: (k as f64 + offset) * spectrum.bin_hz,
            amplitude: centre - 0.25 * (left - right) * offset,
        });
    }
    peaks.sort_by(|p, q| q.amplitude.total_cmp(&p.amplitude));
    peaks
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::envelope_spectrum::amplitude_spectrum;
    use std::f64::consts::PI;

    #[test]
    fn finds_lines_and_not_their_side_lobes() {
        let fs = 1000.0;
        let x: Vec<f64> = (0..4000)
            .map(|k| {
                let t = k as f64 / fs;
                (2.0 * PI * 10.7 * t).cos() + 0.3 * (2.0 * PI * 21.4 * t).cos()
            })
            .collect();
        let s = amplitude_spectrum(&mut crate::fourier::Fourier::new(), &x, fs, 60.0);
        let peaks = find_peaks(&s, 1.0, 60.0);
        assert_eq!(peaks.len(), 2, "{peaks:?}");
        assert!((peaks[0].frequency_hz - 10.7).abs() < 0.01);
        assert!((peaks[1].frequency_hz - 21.4).abs() < 0.01);
        assert!((peaks[1].amplitude - 0.3).abs() < 0.005);
    }
}
