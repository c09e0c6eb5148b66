//! Cepstral pre-whitening: the signal's spectrum divided by its own
//! magnitude, so that every frequency keeps its phase and gets unit
//! amplitude.
//!
//! Setting the real cepstrum to zero everywhere except at quefrency 0 and
//! going back is the same as X(f) / |X(f)| (Sawalhi & Randall; the method
//! of Smith & Randall's benchmark of the Case Western Reserve records).
//! Discrete lines — shaft harmonics, gear mesh, electrical lines — lose
//! their height, and so does the colouring of the structure's transfer
//! path, while a train of impacts keeps its periodicity: the impacts' phase
//! is aligned across the bands they excite, and that is what the envelope
//! reads. After whitening, no tone can dominate a band and the kurtogram
//! and the envelope see the impulsiveness alone.
//!
//! It is chosen over the alternatives because it needs no parameter:
//! an autoregressive whitening filter needs its order, and removing lines
//! by discrete/random separation needs a delay and a filter length, both
//! tied to the machine.

use crate::fourier::Fourier;

/// `x` whitened: Fourier transform, every bin divided by its magnitude
/// (bins of zero magnitude stay zero), inverse transform. The mean is
/// removed and the result has unit mean square (Parseval), whatever the
/// scale of `x`.
pub fn cepstral_prewhitening(fourier: &mut Fourier, x: &[f64]) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return vec![0.0; n];
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut buffer: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let mut spectrum = fourier.spectrum_of(&mut buffer);
    let largest = spectrum.iter().map(|z| z.norm()).fold(0.0, f64::max);
    // Bins at rounding level of the largest carry no signal: dividing by
    // their magnitude would lift rounding noise to full height.
    let negligible = largest * 1e-13;
    for (k, z) in spectrum.iter_mut().enumerate() {
        let magnitude = z.norm();
        // The mean (bin 0) and, for even n, the Nyquist bin must stay real.
        *z = if k == 0 || magnitude <= negligible {
            rustfft::num_complex::Complex::new(0.0, 0.0)
        } else {
            *z / magnitude
        };
    }
    if n.is_multiple_of(2) {
        let last = spectrum.len() - 1;
        spectrum[last].im = 0.0;
    }
    let mut out = fourier.signal_of(&mut spectrum, n);
    let scale = 1.0 / (n as f64).sqrt();
    for v in &mut out {
        *v *= scale;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_strong_tone_no_longer_hides_impacts() {
        // Impacts every 10 ms ± 1 % (slip) ringing at 3 kHz, under a tone
        // 100 times stronger, in weak noise: after whitening the impacts
        // dominate the kurtosis.
        let fs = 20_000.0;
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut uniform = move || {
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
        };
        let n = 20_000;
        let mut x: Vec<f64> = (0..n)
            .map(|k| 100.0 * (2.0 * PI * 50.0 * k as f64 / fs).sin())
            .collect();
        for impact in 0..100 {
            let t0 = 0.01 * (impact as f64 + 0.02 * (uniform() - 0.5));
            let first = (t0 * fs).ceil().max(0.0) as usize;
            for (k, v) in x.iter_mut().enumerate().skip(first).take(100) {
                let tau = k as f64 / fs - t0;
                *v += (-tau * 3000.0).exp() * (2.0 * PI * 3000.0 * tau).sin();
            }
        }
        for v in &mut x {
            *v += 0.001 * (uniform() - 0.5);
        }
        let kurtosis = |y: &[f64]| {
            let m2 = y.iter().map(|v| v * v).sum::<f64>() / y.len() as f64;
            let m4 = y.iter().map(|v| v.powi(4)).sum::<f64>() / y.len() as f64;
            m4 / (m2 * m2) - 3.0
        };
        let w = cepstral_prewhitening(&mut Fourier::new(), &x);
        assert!(kurtosis(&x) < 0.0, "a tone: {}", kurtosis(&x));
        assert!(kurtosis(&w) > 3.0, "whitened: {}", kurtosis(&w));
        let mean_square = w.iter().map(|v| v * v).sum::<f64>() / w.len() as f64;
        assert!((mean_square - 1.0).abs() < 1e-3, "{mean_square}");
    }
}
