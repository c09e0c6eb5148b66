//! The envelope of a band-passed signal: the magnitude of its analytic
//! signal, computed with one forward and one inverse FFT.
//!
//! The analytic signal `x + i H{x}` has the spectrum of `x` with the
//! negative frequencies removed and the positive ones doubled; its
//! magnitude is the instantaneous amplitude of the resonance ringing, whose
//! repetition rate carries the fault frequencies (the "|Hilbert| envelope"
//! of `docs/design/MODEL.md#envelope-analysis`). The FFT treats the record as periodic, so the first and
//! last few carrier periods are slightly distorted; the diagnosis works on
//! records thousands of periods long.

use rustfft::num_complex::Complex;

use crate::fourier::Fourier;

/// The analytic signal of `x` (same length). Empty input gives empty output.
///
/// ```
/// use bearing_rotor_diagnosis::envelope::analytic_signal;
/// use bearing_rotor_diagnosis::fourier::Fourier;
/// let n = 256;
/// let x: Vec<f64> = (0..n).map(|k| (2.0 * std::f64::consts::PI * 8.0 * k as f64 / n as f64).cos()).collect();
/// let z = analytic_signal(&mut Fourier::new(), &x);
/// // cos becomes cos + i sin: unit magnitude everywhere.
/// assert!(z.iter().all(|c| (c.norm() - 1.0).abs() < 1e-9));
/// ```
pub fn analytic_signal(fourier: &mut Fourier, x: &[f64]) -> Vec<Complex<f64>> {
    let n = x.len();
    if n == 0 {
        return Vec::new();
    }
    let half = fourier.spectrum_of(&mut x.to_vec());
    // Keep DC (and Nyquist for even n) once, double the positive
    // frequencies, drop the negative ones; 1/n normalizes the inverse FFT.
    let scale = 1.0 / n as f64;
    let mut spectrum = vec![Complex::new(0.0, 0.0); n];
    for (k, value) in half.iter().enumerate() {
        let weight = if k == 0 || (n.is_multiple_of(2) && k == n / 2) {
            1.0
        } else {
            2.0
        };
        spectrum[k] = value * (weight * scale);
    }
    fourier.complex_inverse(n).process(&mut spectrum);
    spectrum
}

/// The envelope |x + i H{x}| of `x`.
pub fn envelope(fourier: &mut Fourier, x: &[f64]) -> Vec<f64> {
    analytic_signal(fourier, x)
        .iter()
        .map(|z| z.norm())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn amplitude_modulation_is_recovered() {
        // (1 + 0.5 cos 2π·10 t) cos 2π·1000 t sampled at 8 kHz for 1 s:
        // the envelope is the modulating term.
        let fs = 8000.0;
        let x: Vec<f64> = (0..8000)
            .map(|k| {
                let t = k as f64 / fs;
                (1.0 + 0.5 * (2.0 * PI * 10.0 * t).cos()) * (2.0 * PI * 1000.0 * t).cos()
            })
            .collect();
        let e = envelope(&mut Fourier::new(), &x);
        for (k, &value) in e.iter().enumerate() {
            let t = k as f64 / fs;
            let expected = 1.0 + 0.5 * (2.0 * PI * 10.0 * t).cos();
            assert!(
                (value - expected).abs() < 1e-9,
                "k = {k}: {value} vs {expected}"
            );
        }
    }

    #[test]
    fn odd_lengths_work() {
        let n = 999;
        let x: Vec<f64> = (0..n)
            .map(|k| (2.0 * PI * 50.0 * k as f64 / n as f64).sin())
            .collect();
        assert!(envelope(&mut Fourier::new(), &x)
            .iter()
            .all(|e| (e - 1.0).abs() < 1e-9));
    }
}
