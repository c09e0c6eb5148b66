//! Computed order tracking: a signal sampled uniformly in time, resampled
//! to uniform shaft angle with the tachometer's angle (the FMU's
//! `shaft.angle`), so that a component locked to the shaft (a fault order
//! b f_s) becomes a fixed "frequency" in cycles per revolution however the
//! speed changes.
//!
//! Anti-aliasing: the resampled signal has samples_per_revolution / 2 as
//! its highest order, which at the lowest speed f_s,min is
//! spr f_s,min / 2 Hz. The signal is low-passed in time at `cutoff_hz`
//! first (zero-phase, by FFT), and spr is chosen so that the whole
//! transition band lies below that limit at the lowest speed. The cutoff
//! itself keeps every order of interest at the highest speed.

use crate::fourier::Fourier;

/// The transition band of [`low_pass`] ends at this multiple of the cutoff.
pub const TRANSITION: f64 = 1.2;

/// Zero-phase low-pass by FFT: bins below `cutoff_hz` pass, bins above
/// `TRANSITION` × `cutoff_hz` are removed, a raised cosine between.
pub fn low_pass(x: &[f64], sample_rate_hz: f64, cutoff_hz: f64) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return x.to_vec();
    }
    let mut fourier = Fourier::new();
    let mut spectrum = fourier.spectrum_of(&mut x.to_vec());
    let stop_hz = TRANSITION * cutoff_hz;
    for (k, z) in spectrum.iter_mut().enumerate() {
        let f = k as f64 * sample_rate_hz / n as f64;
        let gain = if f <= cutoff_hz {
            1.0
        } else if f >= stop_hz {
            0.0
        } else {
            0.5 + 0.5 * (std::f64::consts::PI * (f - cutoff_hz) / (stop_hz - cutoff_hz)).cos()
        };
        *z *= gain / n as f64;
    }
    // The inverse real FFT needs real DC and Nyquist bins.
    spectrum[0].im = 0.0;
    if n.is_multiple_of(2) {
        spectrum[n / 2].im = 0.0;
    }
    fourier.signal_of(&mut spectrum, n)
}

/// The samples per revolution for a signal low-passed at `cutoff_hz` whose
/// shaft turns at `min_shaft_hz` at the slowest: a power of two with the
/// transition band's end below the order Nyquist at that speed, with 5 %
/// margin (and at least 64).
pub fn samples_per_revolution(cutoff_hz: f64, min_shaft_hz: f64) -> usize {
    let needed = 2.0 * 1.05 * TRANSITION * cutoff_hz / min_shaft_hz;
    (needed.ceil().max(64.0) as usize).next_power_of_two()
}

/// Why a signal cannot be order tracked.
#[derive(Debug, Clone, PartialEq)]
pub enum TrackingError {
    /// The angle does not increase from one sample to the next.
    NotIncreasing { row: usize },
    /// The angle and the signal have different lengths.
    LengthMismatch { angle: usize, signal: usize },
}

impl std::fmt::Display for TrackingError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TrackingError::NotIncreasing { row } => write!(
                f,
                "shaft.angle does not increase at analysed sample {row}: order tracking needs a \
                 shaft that turns one way throughout (check the column, or drop the part where \
                 the shaft stands or turns back)"
            ),
            TrackingError::LengthMismatch { angle, signal } => {
                write!(f, "shaft.angle has {angle} samples but the signal {signal}")
            }
        }
    }
}

/// Checks that `angle` increases strictly and matches `signal` in length.
pub fn check_angle(angle: &[f64], signal_len: usize) -> Result<(), TrackingError> {
    if angle.len() != signal_len {
        return Err(TrackingError::LengthMismatch {
            angle: angle.len(),
            signal: signal_len,
        });
    }
    // NaN fails the comparison too.
    match angle
        .windows(2)
        .position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
    {
        Some(row) => Err(TrackingError::NotIncreasing { row: row + 1 }),
        None => Ok(()),
    }
}

/// Catmull–Rom cubic through x at fractional index `u` (ends clamped).
fn cubic_at(x: &[f64], u: f64) -> f64 {
    let last = x.len() - 1;
    let i = (u.floor() as usize).min(last);
    let s = u - i as f64;
    let at = |k: isize| x[(i as isize + k).clamp(0, last as isize) as usize];
    let (p0, p1, p2, p3) = (at(-1), at(0), at(1), at(2));
    p1 + 0.5
        * s
        * (p2 - p0 + s * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + s * (3.0 * (p1 - p2) + p3 - p0)))
}

/// `x` (uniform in time, already low-passed) at the instants where the
/// shaft angle, `angle` at the same samples and strictly increasing, is a
/// whole number of 1/`samples_per_revolution` turns past its first value.
/// The angle is interpolated linearly between samples (its curvature over
/// one sample is below 1e-8 rad at the speeds and rates here).
pub fn resample_to_angle(x: &[f64], angle: &[f64], samples_per_revolution: usize) -> Vec<f64> {
    let step = std::f64::consts::TAU / samples_per_revolution as f64;
    let start = angle[0];
    let count = ((angle[angle.len() - 1] - start) / step).floor() as usize + 1;
    let mut out = Vec::with_capacity(count);
    let mut i = 0;
    for k in 0..count {
        let target = start + k as f64 * step;
        while i + 2 < angle.len() && angle[i + 1] <= target {
            i += 1;
        }
        let fraction = ((target - angle[i]) / (angle[i + 1] - angle[i])).clamp(0.0, 1.0);
        out.push(cubic_at(x, i as f64 + fraction));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn an_order_locked_tone_becomes_one_line_under_a_run_up() {
        // φ(t) = 2π (f0 t + r t²/2): 5 → 25 Hz in 2 s, sampled at 20 kHz;
        // x = cos(3.4 φ), an order 3.4 tone sweeping 17 → 85 Hz.
        let (fs, f0, r) = (20_000.0, 5.0, 10.0);
        let n = 40_000;
        let angle: Vec<f64> = (0..n)
            .map(|k| {
                let t = k as f64 / fs;
                TAU * (f0 * t + 0.5 * r * t * t)
            })
            .collect();
        let x: Vec<f64> = angle.iter().map(|p| (3.4 * p).cos()).collect();
        check_angle(&angle, x.len()).unwrap();
        let spr = samples_per_revolution(200.0, f0);
        assert_eq!(spr, 128);
        let y = resample_to_angle(&low_pass(&x, fs, 200.0), &angle, spr);
        // Every resampled value is cos(3.4 · 2π k / spr).
        let worst = y
            .iter()
            .enumerate()
            .skip(50)
            .take(y.len() - 100)
            .map(|(k, v)| (v - (3.4 * TAU * k as f64 / spr as f64).cos()).abs())
            .fold(0.0, f64::max);
        assert!(worst < 2e-3, "{worst}");
    }

    #[test]
    fn low_pass_keeps_the_passband_and_removes_the_stopband() {
        let fs = 1000.0;
        let n = 4000;
        let x: Vec<f64> = (0..n)
            .map(|k| {
                let t = k as f64 / fs;
                (TAU * 20.0 * t).sin() + (TAU * 200.0 * t).sin()
            })
            .collect();
        let y = low_pass(&x, fs, 50.0);
        for (k, v) in y.iter().enumerate() {
            let t = k as f64 / fs;
            assert!((v - (TAU * 20.0 * t).sin()).abs() < 1e-9);
        }
    }

    #[test]
    fn a_shaft_that_stops_is_refused_with_the_row() {
        let e = check_angle(&[0.0, 1.0, 1.0, 2.0], 4).unwrap_err();
        assert_eq!(e, TrackingError::NotIncreasing { row: 2 });
        assert!(e.to_string().contains("shaft.angle"));
        assert!(check_angle(&[0.0, 1.0], 3).is_err());
    }
}
