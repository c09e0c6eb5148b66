//! The envelope-analysis chain from a record to labelled lines and a decision.

use std::fmt;

use crate::butterworth::{BandPass, DesignError};
use crate::comb::{search_combs, CombEvidence, CombFamily, Uncertainty};
use crate::decision::{decide, Decision, Evidence};
use crate::envelope::analytic_signal;
use crate::envelope_spectrum::{amplitude_spectrum, AmplitudeSpectrum};
use crate::families::{combinations, label, LabelledLine};
use crate::fourier::Fourier;
use crate::kurtogram::{fast_kurtogram, BandLimits, Kurtogram};
use crate::peaks::find_peaks;
use crate::prewhiten::cepstral_prewhitening;
use crate::record::{Record, RecordError};
use crate::significance::PowerSpectrum;
use crate::skip::Skip;
use bearing_rotor::model::FaultFrequencies;

/// How the analysis is run. [`Settings::default`] is the recipe of
/// `docs/design/MODEL.md#envelope-analysis` with
/// the band chosen by the kurtogram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// How much of the record's start to drop [s], when the caller says
    /// (`--skip`); `None`: the start-up transient for a simulated record
    /// ([`crate::simulated`]), nothing for a measured one ([`Skip`]).
    pub skip_s: Option<f64>,
    /// Prototype order of the Butterworth band-pass (`docs/design/MODEL.md#envelope-analysis`: 4).
    pub filter_order: usize,
    /// The band to demodulate; `None` lets the kurtogram choose.
    pub band_hz: Option<(f64, f64)>,
    /// The envelope spectrum is examined up to this many times the larger
    /// of f_o and f_i.
    pub harmonics_examined: f64,
    /// Lowest lower band edge the kurtogram may choose [Hz]. The impacts
    /// also ring the rotor-pedestal modes (pedestal ≈ 170 Hz, rotor on its
    /// contacts some hundreds of Hz with Table 1); those bands are impulsive
    /// but carry the rotor's own dynamics, and the sensor resonance the
    /// paper adds for diagnosis (Section 2.1) lies far above them.
    pub min_carrier_hz: f64,
    /// Highest |m| of the combinations n f_b + m f_s used as labels.
    pub max_m: i32,
    /// How far a real bearing may depart from its nominal frequencies:
    /// the windows the families' fundamentals are searched in.
    pub uncertainty: Uncertainty,
    /// Pre-whiten a record analysed without a baseline (cepstral
    /// pre-whitening, [`crate::prewhiten`]); with a baseline the record is
    /// never whitened.
    pub prewhiten: bool,
    /// The probability per record that noise alone names a defect, when
    /// the decision rests on the combs' significance (no baseline).
    pub false_alarm_probability: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            skip_s: None,
            filter_order: 4,
            band_hz: None,
            harmonics_examined: 5.0,
            min_carrier_hz: 1000.0,
            max_m: 4,
            uncertainty: Uncertainty::default(),
            prewhiten: true,
            false_alarm_probability: DEFAULT_FALSE_ALARM_PROBABILITY,
        }
    }
}

/// The per-record false-alarm probability of [`Settings::default`]: one
/// healthy record in a thousand may be called faulty by noise alone.
pub const DEFAULT_FALSE_ALARM_PROBABILITY: f64 = 1e-3;

/// What the band energy was compared with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Baseline {
    /// The same scenario simulated without defects. `difference_ratio`:
    /// the rms of the record minus this twin over the twin's rms, after the
    /// start-up drop — how much the defect changed the signal (0 when it
    /// never met a loaded ball, so that nothing can show it).
    SimulatedTwin { difference_ratio: f64 },
    /// A record of the healthy machine the caller gave.
    Given,
    /// Nothing: the decision rests on the envelope evidence alone.
    None,
}

impl Baseline {
    /// [`Baseline::Given`] when the caller gave a baseline record, else
    /// [`Baseline::None`].
    pub fn given_or_none(baseline: Option<&Record>) -> Baseline {
        if baseline.is_some() {
            Baseline::Given
        } else {
            Baseline::None
        }
    }

    /// The baseline in words, for the reports.
    pub fn describe(self) -> &'static str {
        match self {
            Baseline::SimulatedTwin { .. } => "a defect-free simulation of the same scenario",
            Baseline::Given => "the given healthy record (--baseline)",
            Baseline::None => "none: the decision rests on the envelope evidence alone",
        }
    }

    /// The twin's `difference_ratio`, if the baseline is the simulated twin.
    pub fn twin_difference_ratio(self) -> Option<f64> {
        match self {
            Baseline::SimulatedTwin { difference_ratio } => Some(difference_ratio),
            _ => None,
        }
    }
}

/// How the band was chosen.
#[derive(Debug, Clone, PartialEq)]
pub enum BandChoice {
    /// The kurtogram's best cell.
    Kurtogram(Kurtogram),
    /// Given by the caller.
    Given,
}

/// Everything the analysis computed, for reports and plots.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    pub frequencies: FaultFrequencies,
    /// What was dropped from the record's start, and why.
    pub skipped: Skip,
    /// What the band energy was compared with.
    pub baseline: Baseline,
    /// The analysed part of the record (after `skipped`).
    pub sample_rate_hz: f64,
    pub start_time_s: f64,
    pub duration_s: f64,
    /// The demodulated band [Hz] and how it was chosen.
    pub band_hz: (f64, f64),
    pub band_choice: BandChoice,
    /// Whether the record was pre-whitened before the band choice (without
    /// a baseline).
    pub prewhitened: bool,
    /// The band-passed signal (of the pre-whitened record when
    /// `prewhitened`).
    pub band_passed: Vec<f64>,
    pub spectrum: AmplitudeSpectrum,
    /// Lines within the examined range, strongest first.
    pub lines: Vec<LabelledLine>,
    /// Labels are given within this distance of a combination [Hz].
    pub label_tolerance_hz: f64,
    pub evidence: Evidence,
    pub decision: Decision,
    /// Against a simulated twin the record differs from beyond rounding:
    /// the combs of the record minus its twin (the decision rests on them
    /// when neither the band energy nor the lines showed the defect, and
    /// they tell a ball defect from a race when they did).
    pub residual_combs: Option<CombEvidence>,
}

/// Why the analysis could not be done.
#[derive(Debug, Clone, PartialEq)]
pub enum AnalysisError {
    Record(RecordError),
    /// The given band cannot be realized as a filter.
    Band(DesignError),
    /// The shaft does not turn: there are no fault frequencies.
    NoSpeed,
    /// The signal is zero in every allowed band.
    NoBand(String),
    /// The baseline does not match the record.
    BaselineMismatch(String),
    /// The shaft angle cannot be used for order tracking.
    Tracking(String),
    /// The time to drop from the start is negative or not a number.
    BadSkip(f64),
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::Record(e) => e.fmt(f),
            AnalysisError::Band(e) => e.fmt(f),
            AnalysisError::NoSpeed => write!(
                f,
                "the shaft speed is zero: fault frequencies need a turning shaft"
            ),
            AnalysisError::NoBand(reason) => f.write_str(reason),
            AnalysisError::BaselineMismatch(reason) => f.write_str(reason),
            AnalysisError::Tracking(reason) => f.write_str(reason),
            AnalysisError::BadSkip(seconds) => write!(
                f,
                "--skip {seconds}: the time to drop from the start must be a number of seconds, 0 or more"
            ),
        }
    }
}

impl std::error::Error for AnalysisError {}

impl From<RecordError> for AnalysisError {
    fn from(e: RecordError) -> Self {
        AnalysisError::Record(e)
    }
}

/// Refuses a skip that is negative or not a number.
pub(super) fn check_skip(skip: &Skip) -> Result<(), AnalysisError> {
    if skip.seconds.is_finite() && skip.seconds >= 0.0 {
        Ok(())
    } else {
        Err(AnalysisError::BadSkip(skip.seconds))
    }
}

/// The record length the decision needs [s] and why.
///
/// The load decision reads the sidebands at f_b ± f_s next to the carrier
/// f_b. With a Hann window, a line leaks less than 1 % of itself beyond
/// 3.5 resolution bins, so f_s must span at least 4 bins: T ≥ 4 / f_s.
pub fn needed_duration_s(frequencies: &FaultFrequencies) -> (f64, String) {
    (
        4.0 / frequencies.shaft_hz,
        format!(
            "the sidebands f_b ± f_s must lie 4 frequency bins (4/T) from their carrier; f_s = {:.3} Hz",
            frequencies.shaft_hz
        ),
    )
}

/// Runs the envelope analysis of `record` for a bearing with fault
/// frequencies `frequencies`, and decides. `baseline` is the same signal of
/// the same machine without defects (same sample rate); without it the
/// defect decision rests on impulsiveness alone and cannot tell a healthy
/// bearing's compliance ticks from impacts (see [`super::decision`]).
pub fn analyse(
    record: &Record,
    baseline: Option<&Record>,
    frequencies: &FaultFrequencies,
    settings: &Settings,
) -> Result<Analysis, AnalysisError> {
    let skip = settings.skip_s.map_or_else(Skip::measured, Skip::given);
    analyse_skipping(record, baseline, frequencies, settings, skip)
}

/// [`analyse`] dropping `skip` from the start of the record and of the
/// baseline (the caller decided it, e.g. from the model's start-up
/// transient).
pub fn analyse_skipping(
    record: &Record,
    baseline: Option<&Record>,
    frequencies: &FaultFrequencies,
    settings: &Settings,
    skip: Skip,
) -> Result<Analysis, AnalysisError> {
    analyse_with(
        &mut Fourier::new(),
        record,
        baseline,
        frequencies,
        settings,
        skip,
    )
}

/// [`analyse_skipping`] with the transforms planned by `fourier`: a caller
/// that analyses several records of one length (a record and its residual)
/// plans each transform once.
pub fn analyse_with(
    fourier: &mut Fourier,
    record: &Record,
    baseline: Option<&Record>,
    frequencies: &FaultFrequencies,
    settings: &Settings,
    skip: Skip,
) -> Result<Analysis, AnalysisError> {
    if frequencies.shaft_hz.is_nan() || frequencies.shaft_hz <= 0.0 {
        return Err(AnalysisError::NoSpeed);
    }
    check_skip(&skip)?;
    // Cut to a length with a fast FFT (at most a fraction of a percent).
    let analysed = record.without_first(skip.seconds);
    let fast = super::record::fast_fft_length(analysed.samples.len());
    let analysed = analysed.truncated(fast);
    let (needed_s, reason) = needed_duration_s(frequencies);
    if analysed.duration_s() < needed_s {
        return Err(RecordError::TooShort {
            analysed_s: analysed.duration_s(),
            needed_s,
            reason: format!("{reason}; dropped from the start: {skip}"),
        }
        .into());
    }
    let fs = analysed.sample_rate_hz;
    let max_hz =
        settings.harmonics_examined * frequencies.outer_race_hz.max(frequencies.inner_race_hz);
    let x = &analysed.samples;
    // Without a baseline nothing cancels the machine's own lines: the
    // record is pre-whitened (docs/design/DIAGNOSIS.md#pre-whitening). With one,
    // the same lines are in the baseline and the band energies are
    // compared in the signal's own units.
    let prewhitened = baseline.is_none() && settings.prewhiten;
    let whitened;
    let demodulated_record = if prewhitened {
        whitened = Record {
            samples: cepstral_prewhitening(fourier, x),
            ..analysed.clone()
        };
        &whitened
    } else {
        &analysed
    };
    let Demodulated {
        band_hz,
        band_choice,
        band_passed,
        band_analytic,
        baseline_band_mean_square,
        baseline_envelope,
    } = demodulate(
        fourier,
        demodulated_record,
        baseline,
        settings,
        skip.seconds,
        max_hz,
    )?;
    let envelope: Vec<f64> = band_analytic.iter().map(|z| z.norm()).collect();
    let spectrum = amplitude_spectrum(fourier, &envelope, fs, max_hz);
    let baseline_spectrum = baseline_envelope.map(|e| amplitude_spectrum(fourier, &e, fs, max_hz));
    let combs = comb_evidence(
        fourier,
        &envelope,
        &spectrum,
        fs,
        frequencies,
        settings,
        max_hz,
    );
    let label_tolerance_hz = 0.5 * spectrum.resolution_hz;
    // Without a baseline the lines are labelled at the observed
    // fundamentals of the families whose combs stand out.
    let labelling = if baseline.is_none() {
        observed_frequencies(frequencies, &combs)
    } else {
        *frequencies
    };
    let candidates = combinations(&labelling, settings.max_m, max_hz);
    let peaks = find_peaks(&spectrum, 0.5 * frequencies.shaft_hz, max_hz);
    let lines: Vec<LabelledLine> = peaks
        .iter()
        .map(|&peak| LabelledLine {
            peak,
            combination: label(peak.frequency_hz, &candidates, label_tolerance_hz),
        })
        .collect();
    let evidence = Evidence::gather(
        x,
        &band_analytic,
        baseline_band_mean_square,
        baseline_spectrum.as_ref(),
        &spectrum,
        &lines,
        &labelling,
        label_tolerance_hz,
        combs,
    );
    let decision = decide(&evidence);
    Ok(Analysis {
        frequencies: *frequencies,
        skipped: skip,
        baseline: Baseline::given_or_none(baseline),
        sample_rate_hz: fs,
        start_time_s: analysed.start_time_s,
        duration_s: analysed.duration_s(),
        band_hz,
        band_choice,
        prewhitened,
        band_passed,
        spectrum,
        lines,
        label_tolerance_hz,
        evidence,
        decision,
        residual_combs: None,
    })
}

/// The combs of the families in the squared envelope spectrum of
/// `envelope` (sampled at `rate`, in Hz or in samples per revolution).
pub(super) fn comb_evidence(
    fourier: &mut Fourier,
    envelope: &[f64],
    envelope_spectrum: &AmplitudeSpectrum,
    rate: f64,
    frequencies: &FaultFrequencies,
    settings: &Settings,
    max_hz: f64,
) -> CombEvidence {
    let squared: Vec<f64> = envelope.iter().map(|a| a * a).collect();
    let spectrum = amplitude_spectrum(fourier, &squared, rate, max_hz * 1.05);
    // The background is judged over +- half a shaft order (at least 20
    // resolution bins): wide against one line, narrow against the
    // background's slope.
    let half_width = (0.5 * frequencies.shaft_hz).max(20.0 * spectrum.resolution_hz);
    let power = PowerSpectrum::new(&spectrum, half_width);
    search_combs(
        &power,
        envelope_spectrum,
        frequencies,
        &settings.uncertainty,
        settings.false_alarm_probability,
        max_hz,
    )
}

/// `nominal` with the races' frequencies moved to the observed
/// fundamentals of the combs that stand out.
pub(super) fn observed_frequencies(
    nominal: &FaultFrequencies,
    combs: &CombEvidence,
) -> FaultFrequencies {
    let mut f = *nominal;
    for m in &combs.matches {
        if m.log10_p >= combs.log10_threshold() {
            continue;
        }
        match m.family {
            CombFamily::Outer => f.outer_race_hz = m.observed_hz,
            CombFamily::Inner => f.inner_race_hz = m.observed_hz,
            CombFamily::Ball => f.ball_spin_hz = 0.5 * m.observed_hz,
        }
    }
    f
}

/// The band-passed signal and what the decision needs of it.
pub(super) struct Demodulated {
    pub band_hz: (f64, f64),
    pub band_choice: BandChoice,
    pub band_passed: Vec<f64>,
    pub band_analytic: Vec<rustfft::num_complex::Complex<f64>>,
    /// Mean square of the baseline through the same filter.
    pub baseline_band_mean_square: Option<f64>,
    /// The baseline's envelope through the same filter, as long as the
    /// record's (shorter if the baseline is).
    pub baseline_envelope: Option<Vec<f64>>,
}

/// Chooses the band (the kurtogram, for modulation up to `max_hz`, unless
/// the settings give it), band-passes `analysed` and the `baseline` (less
/// its first `skip_s`) through it, and takes the analytic signal.
pub(super) fn demodulate(
    fourier: &mut Fourier,
    analysed: &Record,
    baseline: Option<&Record>,
    settings: &Settings,
    skip_s: f64,
    max_hz: f64,
) -> Result<Demodulated, AnalysisError> {
    let fs = analysed.sample_rate_hz;
    let nyquist = fs / 2.0;
    let x = &analysed.samples;
    let (band_hz, band_choice) = match settings.band_hz {
        Some(band) => (band, BandChoice::Given),
        None => {
            // The band must carry the modulation up to max_hz on both sides
            // of its carrier and lie above it (see kurtogram::BandLimits).
            let limits = BandLimits {
                min_bandwidth_hz: 2.0 * max_hz,
                min_low_edge_hz: max_hz.max(settings.min_carrier_hz),
            };
            let kurtogram = fast_kurtogram(fourier, x, fs, limits).ok_or_else(|| {
                AnalysisError::NoBand(format!(
                    "no band of at least {:.0} Hz above {:.0} Hz carries any signal; \
                     check the signal column and the sample rate ({fs} Hz)",
                    limits.min_bandwidth_hz, limits.min_low_edge_hz
                ))
            })?;
            let best = kurtogram.best;
            // A band reaching Nyquist is cut at 95 % of it: the bilinear
            // transform maps Nyquist to infinite analog frequency.
            let band = (best.low_hz, best.high_hz.min(0.95 * nyquist));
            (band, BandChoice::Kurtogram(kurtogram))
        }
    };
    let filter = BandPass::butterworth(settings.filter_order, band_hz.0, band_hz.1, fs)
        .map_err(AnalysisError::Band)?;
    let band_passed = filter.filtfilt(x);
    let (baseline_band_mean_square, baseline_envelope) = match baseline {
        None => (None, None),
        Some(baseline) => {
            if (baseline.sample_rate_hz - fs).abs() > 1e-6 * fs {
                return Err(AnalysisError::BaselineMismatch(format!(
                    "the baseline is sampled at {} Hz, the record at {fs} Hz",
                    baseline.sample_rate_hz
                )));
            }
            let settled = baseline.without_first(skip_s);
            if settled.samples.len() < super::record::MIN_SAMPLES {
                return Err(AnalysisError::BaselineMismatch(format!(
                    "the baseline is too short: {} samples after the first {skip_s} s",
                    settled.samples.len()
                )));
            }
            let y = filter.filtfilt(&settled.samples);
            let mean_square = y.iter().map(|v| v * v).sum::<f64>() / y.len() as f64;
            let same_length = &y[..y.len().min(x.len())];
            let envelope = analytic_signal(fourier, same_length)
                .iter()
                .map(|z| z.norm())
                .collect();
            (Some(mean_square), Some(envelope))
        }
    };
    let band_analytic = analytic_signal(fourier, &band_passed);
    Ok(Demodulated {
        band_hz,
        band_choice,
        band_passed,
        band_analytic,
        baseline_band_mean_square,
        baseline_envelope,
    })
}
