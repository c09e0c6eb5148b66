//! The Fourier transforms of one analysis, each length planned once.
//!
//! Planning a transform computes its twiddle factors: for the long,
//! zero-padded envelope spectra that costs about as much as the transform
//! itself. One analysis transforms the same lengths several times (the
//! record in the kurtogram, the pre-whitening and the analytic signal; the
//! envelope, the baseline's envelope and the squared envelope in their
//! spectra), so an analysis owns one [`Fourier`] and hands it to every step.
//! Each analysis has its own: nothing is shared between threads.

use std::sync::Arc;

use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

/// A cache of planned FFTs by length and direction.
///
/// ```
/// use bearing_rotor_diagnosis::fourier::Fourier;
/// let mut fourier = Fourier::new();
/// let first = fourier.real_forward(1000);
/// let again = fourier.real_forward(1000);
/// assert!(std::sync::Arc::ptr_eq(&first, &again)); // planned once
/// ```
pub struct Fourier {
    real: RealFftPlanner<f64>,
    complex: FftPlanner<f64>,
}

impl Fourier {
    /// A planner that has planned nothing yet.
    pub fn new() -> Self {
        Fourier {
            real: RealFftPlanner::new(),
            complex: FftPlanner::new(),
        }
    }

    /// The real-to-complex transform of `n` samples.
    pub fn real_forward(&mut self, n: usize) -> Arc<dyn RealToComplex<f64>> {
        self.real.plan_fft_forward(n)
    }

    /// The complex-to-real transform back to `n` samples.
    pub fn real_inverse(&mut self, n: usize) -> Arc<dyn ComplexToReal<f64>> {
        self.real.plan_fft_inverse(n)
    }

    /// The half spectrum (n/2 + 1 bins, unnormalized) of the real signal
    /// `x`; `x` serves as scratch and is left changed.
    pub fn spectrum_of(&mut self, x: &mut [f64]) -> Vec<Complex<f64>> {
        let forward = self.real_forward(x.len());
        let mut spectrum = forward.make_output_vec();
        forward
            .process(x, &mut spectrum)
            .expect("buffer lengths come from the plan");
        spectrum
    }

    /// The real signal of `n` samples whose half spectrum is `spectrum`
    /// (n/2 + 1 bins, real at DC and, for even n, at Nyquist), unnormalized:
    /// n times the signal. `spectrum` serves as scratch.
    pub fn signal_of(&mut self, spectrum: &mut [Complex<f64>], n: usize) -> Vec<f64> {
        let inverse = self.real_inverse(n);
        let mut out = inverse.make_output_vec();
        inverse
            .process(spectrum, &mut out)
            .expect("buffer lengths come from the plan");
        out
    }

    /// The complex inverse transform of `n` points (unnormalized).
    pub fn complex_inverse(&mut self, n: usize) -> Arc<dyn Fft<f64>> {
        self.complex.plan_fft_inverse(n)
    }
}

impl Default for Fourier {
    fn default() -> Self {
        Fourier::new()
    }
}

impl std::fmt::Debug for Fourier {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Fourier")
    }
}
