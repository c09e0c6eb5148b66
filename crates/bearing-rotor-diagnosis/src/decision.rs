//! The evidence read from an envelope analysis, and the decision.
//!
//! The rules (all at [`decide`]) follow the paper's result (Sections
//! 3.1–3.2, as settled in `docs/design/MODEL.md`):
//!
//! * **Is there a defect?** Impacts on a defect ring the sensor resonance;
//!   a healthy bearing's varying compliance also puts lines into the
//!   envelope (n f_o under a fixed load, n f_i under a load turning with
//!   the shaft: `docs/design/MODEL.md#case-4-no-defect`), so lines alone prove
//!   nothing. Two kinds of evidence count, each against a defect-free
//!   baseline of the same machine (simulated with the same parameters, or a
//!   healthy record the caller gives):
//!   - the band's energy: at least [`MIN_EXCESS_DB`] over the baseline's,
//!     in a band that is impulsive ([`MIN_BAND_KURTOSIS`]), which noise and
//!     steady tones are not;
//!   - the family's lines: a defect adds a periodic impact train, so the
//!     lines of its family rise at least [`MIN_LINE_EXCESS_DB`] over the
//!     baseline's envelope spectrum at the same frequencies, even where
//!     noise or the healthy vibration fill the band and its energy barely
//!     changes (a strong healthy signature at high speed, a small defect,
//!     noise as strong as the impacts).
//!
//!   Without a baseline only the impulsiveness of the band can be tested.
//! * **Which race?** The family (|n f_o + m f_s| or |n f_i + m f_s|) whose
//!   labelled lines gained more amplitude over the baseline (without a
//!   baseline: whose labelled lines carry more amplitude).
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

use crate::comb::{CombEvidence, CombFamily, CombMatch};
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
    /// A rolling element (ball) defect: the comb at 2 BSF (and BSF).
    Ball,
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
            Defect::Ball => "ball",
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
    /// The baseline's envelope spectrum at the same lines (the largest
    /// value within the label tolerance of each), summed; `None` without a
    /// baseline.
    pub baseline_total: Option<f64>,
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
    /// 20 log10 of the labelled lines' amplitude over the baseline's at the
    /// same frequencies [dB]: 0 when the lines are the healthy machine's
    /// own; `None` without a baseline or without labelled lines.
    pub fn line_excess_db(&self) -> Option<f64> {
        let baseline = self.baseline_total?;
        if self.labelled_total <= 0.0 {
            return None;
        }
        Some(if baseline > 0.0 {
            20.0 * (self.labelled_total / baseline).log10()
        } else {
            f64::INFINITY
        })
    }
    /// The amplitude the labelled lines gained over the baseline (the
    /// labelled total without a baseline).
    pub fn added_amplitude(&self) -> f64 {
        self.labelled_total - self.baseline_total.unwrap_or(0.0)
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
    /// The families' combs in the squared envelope spectrum and their
    /// significance ([`crate::comb`]).
    pub combs: CombEvidence,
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
    /// analytic signal, the envelope spectrum and its labelled lines; the
    /// baseline's band mean square and envelope spectrum (on the same grid
    /// of frequencies or orders) when there is a baseline.
    #[allow(clippy::too_many_arguments)]
    pub fn gather(
        x: &[f64],
        band_analytic: &[Complex<f64>],
        baseline_band_mean_square: Option<f64>,
        baseline_spectrum: Option<&AmplitudeSpectrum>,
        spectrum: &AmplitudeSpectrum,
        lines: &[LabelledLine],
        frequencies: &FaultFrequencies,
        tolerance_hz: f64,
        combs: CombEvidence,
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
            let labelled = || {
                lines
                    .iter()
                    .filter(move |l| l.combination.is_some_and(|c| c.family == family))
            };
            FamilyLines {
                carrier: at(0),
                sidebands: [at(-2), at(-1), at(1), at(2)],
                labelled_total: labelled().map(|l| l.peak.amplitude).sum::<f64>() + 0.0, // an empty f64 sum is −0.0
                baseline_total: baseline_spectrum.map(|b| {
                    labelled()
                        .map(|l| b.max_near(l.peak.frequency_hz, tolerance_hz))
                        .sum::<f64>()
                        + 0.0
                }),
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
            combs,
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
    /// What showed the defect; `None` for no defect.
    pub grounds: Option<Grounds>,
}

/// A defect must raise the band's energy over the defect-free baseline by
/// at least this much [dB]: a factor 10, far above the variation between
/// runs of a healthy machine and far below what impacts add (the six
/// scenarios of `docs/design/MODEL.md` add 20–90 dB).
pub const MIN_EXCESS_DB: f64 = 10.0;

/// The band must be impulsive: Gaussian noise has kurtosis 0 and a steady
/// tone −1 (the estimate's spread is ≈ 2/√N, N the number of samples,
/// under 0.01 for a second at 50 kHz).
pub const MIN_BAND_KURTOSIS: f64 = 1.0;

/// A defect's lines must rise at least this much [dB] over the baseline's
/// envelope spectrum at the same frequencies: a factor 3.2 in amplitude.
/// Against a simulated twin (the same noise and slip, no defect) a healthy
/// record gives exactly 0 dB; two records of a healthy machine differ by
/// the spread of a noise floor's spectrum estimate (a few dB) at most.
pub const MIN_LINE_EXCESS_DB: f64 = 10.0;

/// Defined beside the sidebands it judges, so that the comb search need
/// not import this module.
pub use crate::comb::SIDEBAND_THRESHOLD;

/// Which kind of evidence showed the defect.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Grounds {
    /// The band's energy rose over the baseline's, in an impulsive band
    /// (without a baseline: the band is impulsive).
    BandEnergy,
    /// The family's lines rose over the baseline's.
    Lines,
    /// Both.
    BandEnergyAndLines,
    /// Without a baseline: the family's comb stands out of the squared
    /// envelope spectrum's background beyond the false-alarm threshold.
    CombSignificance,
    /// Against a simulated twin that neither the band energy nor the lines
    /// showed: the comb of the record's difference from its twin.
    TwinResidual,
}

impl Grounds {
    pub fn name(self) -> &'static str {
        match self {
            Grounds::BandEnergy => "band energy",
            Grounds::Lines => "family lines",
            Grounds::BandEnergyAndLines => "band energy and family lines",
            Grounds::CombSignificance => "comb significance",
            Grounds::TwinResidual => "comb of the residual from the simulated twin",
        }
    }
}

/// Decides from the evidence (rules in the module documentation).
pub fn decide(evidence: &Evidence) -> Decision {
    if evidence.excess_band_energy_db.is_none() {
        return decide_by_combs(&evidence.combs, Grounds::CombSignificance);
    }
    let outer = &evidence.outer;
    let inner = &evidence.inner;
    let energy = evidence.band_kurtosis >= MIN_BAND_KURTOSIS
        && evidence
            .excess_band_energy_db
            .is_none_or(|db| db >= MIN_EXCESS_DB);
    if outer.labelled_total <= 0.0 && inner.labelled_total <= 0.0 {
        // No line carries a family label. Band energy alone may still show
        // a defect; its family is then the most regular comb.
        return match (energy, evidence.combs.most_regular()) {
            (true, Some(comb)) => Decision {
                defect: comb_defect(comb),
                load: Some(comb_load(comb)),
                grounds: Some(Grounds::BandEnergy),
            },
            _ => Decision {
                defect: Defect::None,
                load: None,
                grounds: None,
            },
        };
    }
    // The family that gained more: the defect's, when there is one.
    let (defect, lines) = if outer.added_amplitude() >= inner.added_amplitude() {
        (Defect::Outer, outer)
    } else {
        (Defect::Inner, inner)
    };
    let risen = lines
        .line_excess_db()
        .is_some_and(|db| db >= MIN_LINE_EXCESS_DB);
    let grounds = match (energy, risen) {
        (true, true) => Grounds::BandEnergyAndLines,
        (true, false) => Grounds::BandEnergy,
        (false, true) => Grounds::Lines,
        (false, false) => {
            // No defect; the compliance lines still tell the load: balls
            // pass a fixed load zone at n f_o, one turning with the shaft
            // at n f_i.
            return Decision {
                defect: Defect::None,
                load: Some(if outer.labelled_total >= inner.labelled_total {
                    Load::Stationary
                } else {
                    Load::Rotating
                }),
                grounds: None,
            };
        }
    };
    let modulated = lines.first_sideband_ratio() > SIDEBAND_THRESHOLD;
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
        grounds: Some(grounds),
    }
}

/// The decision from the combs alone: the most significant family below
/// the false-alarm threshold, or none.
pub fn decide_by_combs(combs: &CombEvidence, grounds: Grounds) -> Decision {
    match combs.significant() {
        Some(comb) => Decision {
            defect: comb_defect(comb),
            load: Some(comb_load(comb)),
            grounds: Some(grounds),
        },
        None => Decision {
            defect: Defect::None,
            load: None,
            grounds: None,
        },
    }
}

fn comb_defect(comb: &CombMatch) -> Defect {
    match comb.family {
        CombFamily::Outer => Defect::Outer,
        CombFamily::Inner => Defect::Inner,
        CombFamily::Ball => Defect::Ball,
    }
}

/// The load from the comb's modulation sidebands (module documentation):
/// modulation means the load moves relative to the defect. An outer
/// defect is fixed, so modulation at f_s means a rotating load: it counts
/// when significant and at least [`SIDEBAND_THRESHOLD`] of the carrier
/// (a turning load dominates). An inner defect turns with the shaft: a
/// load turning with it gives no f_s modulation at all, so significant
/// f_s sidebands of any height mean a fixed load part the defect passes
/// through once per revolution, and the load is read as stationary. A
/// ball turns with the cage, and passes a fixed load zone at f_c and one
/// turning with the shaft at f_s − f_c: modulation at f_c is looked for
/// first; without it the load is rotating only if modulation at f_s − f_c
/// shows, else the evidence is silent and the load is taken as
/// stationary (a weight-like load, the common case).
fn comb_load(comb: &CombMatch) -> Load {
    let modulated = |m: Option<crate::comb::Modulation>| m.is_some_and(|m| m.modulated());
    let rotating = match comb.family {
        CombFamily::Outer => modulated(comb.modulation),
        CombFamily::Inner => !comb.modulation.is_some_and(|m| m.significant()),
        CombFamily::Ball => !modulated(comb.modulation) && modulated(comb.counter_modulation),
    };
    if rotating {
        Load::Rotating
    } else {
        Load::Stationary
    }
}
