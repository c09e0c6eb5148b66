//! The evidence read from an envelope analysis, and the decision.
//!
//! The rules (all at [`decide`]) follow the paper's result (Sections
//! 3.1–3.2, as settled in `docs/MODEL.md`):
//!
//! * **Is there a defect?** Impacts on a defect ring the sensor resonance;
//!   a healthy bearing's varying compliance also puts lines at n f_o into
//!   the envelope (`docs/MODEL.md#case-4-no-defect`), so lines prove nothing. The measure is
//!   the energy reaching the demodulated band compared with a defect-free
//!   baseline of the same machine (simulated with the same parameters):
//!   a defect needs at least [`MIN_EXCESS_DB`] more, and the band must be
//!   impulsive ([`MIN_BAND_KURTOSIS`]), which noise and steady tones are not.
//! * **Which race?** The family (|n f_o + m f_s| or |n f_i + m f_s|) whose
//!   labelled lines carry more amplitude.
//! * **Which load?** Lines at f_b ± f_s (odd m) come from a load zone that
//!   moves relative to the defect once per revolution: a stationary load
//!   over an inner defect (turning with the shaft), or a rotating load over
//!   an outer defect (fixed). A stationary load over an outer defect, or a
//!   load turning with an inner defect, gives no f_s modulation (the inner
//!   case keeps only even m). So the load is rotating when the outer
//!   family shows f_o ± f_s, or the inner family lacks f_i ± f_s.
//!   Without a defect the varying compliance tells the load: the balls
//!   pass a fixed load zone at f_o and a zone turning with the shaft at
//!   f_n = N_b (f_s − f_c) = f_i, so the lines are n f_o (stationary) or
//!   n f_i (rotating).

use crate::envelope_spectrum::AmplitudeSpectrum;
use crate::families::{Combination, Family, LabelledLine};
use crate::kurtogram::complex_kurtosis;
use bearing_rotor::model::FaultFrequencies;
use rustfft::num_complex::Complex;

/// Which race is defective.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Defect {
    Outer,
    Inner,
    None,
}

/// Whether the load zone is fixed in space or turns with the shaft.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Load {
    Stationary,
    Rotating,
}

impl Defect {
    pub fn name(self) -> &'static str {
        match self {
            Defect::Outer => "outer",
            Defect::Inner => "inner",
            Defect::None => "none",
        }
    }
}

impl Load {
    pub fn name(self) -> &'static str {
        match self {
            Load::Stationary => "stationary",
            Load::Rotating => "rotating",
        }
    }
}

/// The lines of one family around its carrier f_b.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FamilyLines {
    /// Amplitude at f_b.
    pub carrier: f64,
    /// Amplitudes at f_b − 2f_s, f_b − f_s, f_b + f_s, f_b + 2f_s.
    pub sidebands: [f64; 4],
    /// Sum of the amplitudes of all lines labelled with this family.
    pub labelled_total: f64,
}

impl FamilyLines {
    /// max(A(f_b ± f_s)) / A(f_b): modulation at the shaft frequency.
    pub fn first_sideband_ratio(&self) -> f64 {
        self.sidebands[1].max(self.sidebands[2]) / self.carrier
    }
    /// min(A(f_b ± f_s)) / A(f_b).
    pub fn first_sideband_ratio_min(&self) -> f64 {
        self.sidebands[1].min(self.sidebands[2]) / self.carrier
    }
    /// max(A(f_b ± 2f_s)) / A(f_b).
    pub fn second_sideband_ratio(&self) -> f64 {
        self.sidebands[0].max(self.sidebands[3]) / self.carrier
    }
}

/// What the decision is made from.
#[derive(Debug, Clone, PartialEq)]
pub struct Evidence {
    /// Spectral kurtosis of the demodulated band (0 for Gaussian noise,
    /// −1 for a steady tone, large for impacts).
    pub band_kurtosis: f64,
    /// Energy of the band-passed signal / energy of the signal (mean removed).
    pub band_energy_fraction: f64,
    /// 10 log10 of the band-passed signal's mean square over the
    /// defect-free baseline's, through the same filter; `None` without a
    /// baseline.
    pub excess_band_energy_db: Option<f64>,
    pub outer: FamilyLines,
    pub inner: FamilyLines,
    /// Sum of the amplitudes of the lines no family explains.
    pub unexplained_total: f64,
}

/// The amplitude of the line at `frequency_hz`: the found line within
/// `tolerance_hz` if there is one, else the spectrum's value there (an
/// upper bound for a line hidden in leakage or noise).
pub fn line_amplitude(
    spectrum: &AmplitudeSpectrum,
    lines: &[LabelledLine],
    frequency_hz: f64,
    tolerance_hz: f64,
) -> f64 {
    lines
        .iter()
        .filter(|l| (l.peak.frequency_hz - frequency_hz).abs() <= tolerance_hz)
        .map(|l| l.peak.amplitude)
        .fold(None, |best: Option<f64>, a| {
            Some(best.map_or(a, |b| b.max(a)))
        })
        .unwrap_or_else(|| spectrum.amplitude[spectrum.nearest_bin(frequency_hz)])
}

impl Evidence {
    /// Reads the evidence from the analysed signal `x`, its band-passed
    /// analytic signal, the envelope spectrum and its labelled lines.
    #[allow(clippy::too_many_arguments)]
    pub fn gather(
        x: &[f64],
        band_analytic: &[Complex<f64>],
        baseline_band_mean_square: Option<f64>,
        spectrum: &AmplitudeSpectrum,
        lines: &[LabelledLine],
        frequencies: &FaultFrequencies,
        tolerance_hz: f64,
    ) -> Evidence {
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let total: f64 = x.iter().map(|v| (v - mean) * (v - mean)).sum();
        let band: f64 = band_analytic.iter().map(|z| z.re * z.re).sum();
        let band_mean_square = band / band_analytic.len().max(1) as f64;
        let excess_band_energy_db = baseline_band_mean_square.map(|baseline| {
            if baseline > 0.0 {
                10.0 * (band_mean_square / baseline).log10()
            } else if band_mean_square > 0.0 {
                f64::INFINITY
            } else {
                0.0
            }
        });
        let family = |family: Family| {
            let at = |m: i32| {
                let c = Combination::new(family, 1, m, frequencies);
                line_amplitude(spectrum, lines, c.frequency_hz, tolerance_hz)
            };
            FamilyLines {
                carrier: at(0),
                sidebands: [at(-2), at(-1), at(1), at(2)],
                labelled_total: lines
                    .iter()
                    .filter(|l| l.combination.is_some_and(|c| c.family == family))
                    .map(|l| l.peak.amplitude)
                    .sum::<f64>()
                    + 0.0, // an empty f64 sum is −0.0
            }
        };
        Evidence {
            band_kurtosis: complex_kurtosis(band_analytic).unwrap_or(0.0),
            band_energy_fraction: if total > 0.0 { band / total } else { 0.0 },
            excess_band_energy_db,
            outer: family(Family::Outer),
            inner: family(Family::Inner),
            unexplained_total: lines
                .iter()
                .filter(|l| l.combination.is_none())
                .map(|l| l.peak.amplitude)
                .sum::<f64>()
                + 0.0,
        }
    }
}

/// The outcome.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decision {
    pub defect: Defect,
    /// The load the lines indicate; `None` when the envelope has no line
    /// of either family.
    pub load: Option<Load>,
}

/// A defect must raise the band's energy over the defect-free baseline by
/// at least this much [dB]: a factor 10, far above the variation between
/// runs of a healthy machine and far below what impacts add (the six
/// scenarios of `docs/MODEL.md` add 20–90 dB).
pub const MIN_EXCESS_DB: f64 = 10.0;

/// The band must be impulsive: Gaussian noise has kurtosis 0 and a steady
/// tone −1 (the estimate's spread is ≈ 2/√N, N the number of samples,
/// under 0.01 for a second at 50 kHz).
pub const MIN_BAND_KURTOSIS: f64 = 1.0;

/// Modulation at f_s is present when the stronger of f_b ± f_s exceeds this
/// fraction of f_b. Sidebands below 5 % of the carrier count as absent and
/// above 30 % as present; the threshold is their geometric mean, 0.12.
pub const SIDEBAND_THRESHOLD: f64 = 0.12;

/// Decides from the evidence (rules in the module documentation).
pub fn decide(evidence: &Evidence) -> Decision {
    let impacts = evidence.band_kurtosis >= MIN_BAND_KURTOSIS
        && evidence
            .excess_band_energy_db
            .is_none_or(|db| db >= MIN_EXCESS_DB);
    let outer = evidence.outer.labelled_total;
    let inner = evidence.inner.labelled_total;
    if outer <= 0.0 && inner <= 0.0 {
        return Decision {
            defect: Defect::None,
            load: None,
        };
    }
    if !impacts {
        // No defect; the compliance lines still tell the load: balls pass
        // a fixed load zone at n f_o, one turning with the shaft at n f_i.
        return Decision {
            defect: Defect::None,
            load: Some(if outer >= inner {
                Load::Stationary
            } else {
                Load::Rotating
            }),
        };
    }
    let (defect, modulated) = if outer >= inner {
        (
            Defect::Outer,
            evidence.outer.first_sideband_ratio() > SIDEBAND_THRESHOLD,
        )
    } else {
        (
            Defect::Inner,
            evidence.inner.first_sideband_ratio() > SIDEBAND_THRESHOLD,
        )
    };
    // Modulation at f_s means the load moves relative to the defect.
    let rotating = match defect {
        Defect::Outer => modulated,
        _ => !modulated,
    };
    Decision {
        defect,
        load: Some(if rotating {
            Load::Rotating
        } else {
            Load::Stationary
        }),
    }
}
