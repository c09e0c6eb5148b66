//! Relative rms error of a record against the reference, raw and in the
//! resonance band.

use bearing_rotor_diagnosis::butterworth::BandPass;

/// rms(a − b) / rms(b) over the samples from `skip` on.
pub fn relative_rms(a: &[f64], b: &[f64], skip: usize) -> f64 {
    let (a, b) = (&a[skip..], &b[skip..]);
    let difference: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    let norm: f64 = b.iter().map(|y| y * y).sum();
    if norm == 0.0 {
        return if difference == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
    }
    (difference / norm).sqrt()
}

/// The errors of every signal of a record against its reference, each
/// signal filtered once.
pub struct SignalErrors {
    /// Relative rms error per signal.
    pub raw: Vec<f64>,
    /// Per signal after an 8–20 kHz 4th-order Butterworth band-pass applied
    /// forward and backward: the reference's rms there [m/s²] and the
    /// relative rms error; None where the sampling rate cannot carry the
    /// band. It shows which signal the worst band error comes from, and how
    /// large that signal's band is.
    pub band: Option<Vec<(f64, f64)>>,
}

pub fn signal_errors(
    record: &[Vec<f64>],
    reference: &[Vec<f64>],
    sample_rate: f64,
    skip: usize,
) -> SignalErrors {
    let raw = record
        .iter()
        .zip(reference)
        .map(|(a, b)| relative_rms(a, b, skip))
        .collect();
    let band = BandPass::butterworth(4, 8_000.0, 20_000.0, sample_rate)
        .ok()
        .map(|filter| {
            record
                .iter()
                .zip(reference)
                .map(|(a, b)| {
                    let band = filter.filtfilt(b);
                    let tail = &band[skip..];
                    let rms = (tail.iter().map(|y| y * y).sum::<f64>() / tail.len() as f64).sqrt();
                    (rms, relative_rms(&filter.filtfilt(a), &band, skip))
                })
                .collect()
        });
    SignalErrors { raw, band }
}

impl SignalErrors {
    /// The worst error over the signals `which`: raw, and in the band.
    pub fn worst(&self, which: &[usize]) -> (f64, Option<f64>) {
        let raw = which.iter().map(|&s| self.raw[s]).fold(0.0, f64::max);
        let band = self
            .band
            .as_ref()
            .map(|band| which.iter().map(|&s| band[s].1).fold(0.0, f64::max));
        (raw, band)
    }
}
