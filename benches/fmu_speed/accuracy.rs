//! Relative rms error of a record against the reference, raw and in the
//! resonance band.

use bearing_rotor::diagnosis::butterworth::BandPass;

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

/// Per signal: the rms of its reference after the 8–20 kHz band-pass of
/// [`worst_errors`] and the relative rms error of the record there; None
/// where the sampling rate cannot carry the band. It shows which signal
/// the worst band error comes from, and how large that signal's band is.
pub fn band_by_signal(
    record: &[Vec<f64>],
    reference: &[Vec<f64>],
    sample_rate: f64,
    skip: usize,
) -> Option<Vec<(f64, f64)>> {
    let filter = BandPass::butterworth(4, 8_000.0, 20_000.0, sample_rate).ok()?;
    Some(
        record
            .iter()
            .zip(reference)
            .map(|(a, b)| {
                let band = filter.filtfilt(b);
                let tail = &band[skip..];
                let rms = (tail.iter().map(|y| y * y).sum::<f64>() / tail.len() as f64).sqrt();
                (rms, relative_rms(&filter.filtfilt(a), &band, skip))
            })
            .collect(),
    )
}

/// The worst relative rms error over the signals `which`, raw and after an
/// 8–20 kHz 4th-order Butterworth band-pass applied forward and backward
/// (None where the sampling rate cannot carry the band).
pub fn worst_errors(
    record: &[Vec<f64>],
    reference: &[Vec<f64>],
    which: &[usize],
    sample_rate: f64,
    skip: usize,
) -> (f64, Option<f64>) {
    let raw = which
        .iter()
        .map(|&s| relative_rms(&record[s], &reference[s], skip))
        .fold(0.0, f64::max);
    let band = BandPass::butterworth(4, 8_000.0, 20_000.0, sample_rate)
        .ok()
        .map(|filter| {
            which
                .iter()
                .map(|&s| {
                    relative_rms(
                        &filter.filtfilt(&record[s]),
                        &filter.filtfilt(&reference[s]),
                        skip,
                    )
                })
                .fold(0.0, f64::max)
        });
    (raw, band)
}
