//! Envelope order analysis: the envelope chain of [`super::analysis`] with
//! the envelope resampled to uniform shaft angle ([`super::order_tracking`])
//! before its spectrum, so that the lines sit at fault *orders* (cycles per
//! revolution: BPFO/f_s = N_b ω_bc/ω_s, BPFI/f_s, their harmonics and the
//! ±1-order sidebands) even while the speed changes. During a run-up the
//! plain envelope spectrum smears each fault line over the whole swept
//! frequency range; the order spectrum keeps it one line.
//!
//! Steps: the band is chosen and demodulated in time as in
//! [`super::analysis`] (the resonance does not move with the speed), with
//! the modulation range set by the highest speed; the envelope is
//! low-passed (anti-alias), resampled to angle, and its Hann-windowed
//! amplitude spectrum taken over orders. Lines, labels and the decision
//! are those of the frequency analysis with f_s = 1 order.

use std::f64::consts::TAU;

use crate::analysis::{
    check_skip, comb_evidence, demodulate, AnalysisError, BandChoice, Baseline, Demodulated,
    Settings,
};
use crate::decision::{decide, Decision, Evidence};
use crate::envelope_spectrum::{amplitude_spectrum, AmplitudeSpectrum};
use crate::families::{combinations, label, LabelledLine};
use crate::fourier::Fourier;
use crate::order_tracking::{check_angle, low_pass, resample_to_angle, samples_per_revolution};
use crate::peaks::find_peaks;
use crate::record::{fast_fft_length, Record, RecordError};
use crate::skip::Skip;
use bearing_rotor::model::FaultFrequencies;

/// The anti-alias cutoff keeps orders up to this multiple of the highest
/// order examined at the highest speed.
pub const CUTOFF_MARGIN: f64 = 1.25;

/// What the order analysis computed.
#[derive(Debug, Clone, PartialEq)]
pub struct OrderAnalysis {
    /// The fault orders: the characteristic frequencies at f_s = 1, so
    /// `shaft_hz` = 1, `outer_race_hz` = BPFO/f_s, `inner_race_hz` = BPFI/f_s.
    pub orders: FaultFrequencies,
    /// What was dropped from the record's start, and why.
    pub skipped: Skip,
    /// What the band energy was compared with.
    pub baseline: Baseline,
    pub sample_rate_hz: f64,
    pub start_time_s: f64,
    pub duration_s: f64,
    /// Slowest and fastest shaft speed in the analysed part [Hz].
    pub shaft_hz_range: (f64, f64),
    pub revolutions: f64,
    pub samples_per_revolution: usize,
    /// Anti-alias low-pass of the envelope before resampling [Hz].
    pub anti_alias_cutoff_hz: f64,
    pub band_hz: (f64, f64),
    pub band_choice: BandChoice,
    /// The order spectrum of the envelope: `bin_hz` and `resolution_hz`
    /// are in orders (1 / revolutions).
    pub spectrum: AmplitudeSpectrum,
    /// Lines within the examined orders, strongest first (`frequency_hz`
    /// is the order).
    pub lines: Vec<LabelledLine>,
    /// Labels are given within this many orders of a combination.
    pub label_tolerance_orders: f64,
    pub evidence: Evidence,
    pub decision: Decision,
}

/// The slowest and fastest shaft speed [Hz] of an angle record, from the
/// angle advance over blocks of about a millisecond.
fn speed_range(angle: &[f64], sample_rate_hz: f64) -> (f64, f64) {
    let block = ((sample_rate_hz * 1e-3).round() as usize).clamp(1, angle.len() - 1);
    let mut range = (f64::INFINITY, 0.0f64);
    for start in (0..angle.len() - block).step_by(block) {
        let hz = (angle[start + block] - angle[start]) / TAU * sample_rate_hz / block as f64;
        range = (range.0.min(hz), range.1.max(hz));
    }
    range
}

/// Runs the envelope order analysis of `record` with its shaft angle
/// `angle` [rad] (same samples), for a bearing whose fault orders are
/// `orders` (its fault frequencies at one revolution per second, e.g.
/// `FaultFrequencies::new(&geometry, TAU)`). `baseline` as in
/// [`super::analysis::analyse`].
pub fn analyse_orders(
    record: &Record,
    angle: &[f64],
    baseline: Option<&Record>,
    orders: &FaultFrequencies,
    settings: &Settings,
) -> Result<OrderAnalysis, AnalysisError> {
    let skip = settings.skip_s.map_or_else(Skip::measured, Skip::given);
    analyse_orders_skipping(record, angle, baseline, orders, settings, skip)
}

/// [`analyse_orders`] dropping `skip` from the start (see
/// [`crate::analysis::analyse_skipping`]).
pub fn analyse_orders_skipping(
    record: &Record,
    angle: &[f64],
    baseline: Option<&Record>,
    orders: &FaultFrequencies,
    settings: &Settings,
    skip: Skip,
) -> Result<OrderAnalysis, AnalysisError> {
    check_angle(angle, record.samples.len()).map_err(|e| AnalysisError::Tracking(e.to_string()))?;
    check_skip(&skip)?;
    let analysed = record.without_first(skip.seconds);
    let skipped_samples = record.samples.len() - analysed.samples.len();
    let analysed = analysed.truncated(fast_fft_length(record.samples.len() - skipped_samples));
    let angle = &angle[skipped_samples..skipped_samples + analysed.samples.len()];
    let fs = analysed.sample_rate_hz;
    let orders = *orders;
    let revolutions = (angle[angle.len() - 1] - angle[0]) / TAU;
    // The sidebands at ±1 order must lie 4 order bins from their carrier.
    if revolutions < 4.0 {
        return Err(RecordError::TooShort {
            analysed_s: analysed.duration_s(),
            needed_s: analysed.duration_s() * 4.0 / revolutions.max(1e-9),
            reason: format!(
                "the order spectrum needs 4 shaft revolutions to separate the ±1-order \
                 sidebands, the record has {revolutions:.2}; dropped from the start: {skip}"
            ),
        }
        .into());
    }
    let shaft_hz_range = speed_range(angle, fs);
    let mut fourier = Fourier::new();
    let max_order = settings.harmonics_examined * orders.outer_race_hz.max(orders.inner_race_hz);
    let Demodulated {
        band_hz,
        band_choice,
        band_analytic,
        baseline_band_mean_square,
        baseline_envelope,
        ..
    } = demodulate(
        &mut fourier,
        &analysed,
        baseline,
        settings,
        skip.seconds,
        max_order * shaft_hz_range.1,
    )?;
    let envelope: Vec<f64> = band_analytic.iter().map(|z| z.norm()).collect();
    let anti_alias_cutoff_hz = (CUTOFF_MARGIN * max_order * shaft_hz_range.1).min(0.4 * fs);
    let spr = samples_per_revolution(anti_alias_cutoff_hz, shaft_hz_range.0);
    let smooth = low_pass(&envelope, fs, anti_alias_cutoff_hz);
    let resampled = resample_to_angle(&smooth, angle, spr);
    let spectrum = amplitude_spectrum(&mut fourier, &resampled, spr as f64, max_order);
    // The baseline is tracked with the record's angle: exact for a
    // simulated twin (the same speed input), an approximation for a given
    // healthy record at the same speed.
    let baseline_spectrum = baseline_envelope
        .filter(|e| e.len() == envelope.len())
        .map(|e| {
            let smooth = low_pass(&e, fs, anti_alias_cutoff_hz);
            amplitude_spectrum(
                &mut fourier,
                &resample_to_angle(&smooth, angle, spr),
                spr as f64,
                max_order,
            )
        });
    let label_tolerance_orders = 0.5 * spectrum.resolution_hz;
    let candidates = combinations(&orders, settings.max_m, max_order);
    let lines: Vec<LabelledLine> = find_peaks(&spectrum, 0.5, max_order)
        .iter()
        .map(|&peak| LabelledLine {
            peak,
            combination: label(peak.frequency_hz, &candidates, label_tolerance_orders),
        })
        .collect();
    let combs = comb_evidence(
        &mut fourier,
        &resampled,
        &spectrum,
        spr as f64,
        &orders,
        settings,
        max_order,
    );
    let evidence = Evidence::gather(
        &analysed.samples,
        &band_analytic,
        baseline_band_mean_square,
        baseline_spectrum.as_ref(),
        &spectrum,
        &lines,
        &orders,
        label_tolerance_orders,
        combs,
    );
    let decision = decide(&evidence);
    Ok(OrderAnalysis {
        orders,
        skipped: skip,
        baseline: Baseline::given_or_none(baseline),
        sample_rate_hz: fs,
        start_time_s: analysed.start_time_s,
        duration_s: analysed.duration_s(),
        shaft_hz_range,
        revolutions,
        samples_per_revolution: spr,
        anti_alias_cutoff_hz,
        band_hz,
        band_choice,
        spectrum,
        lines,
        label_tolerance_orders,
        evidence,
        decision,
    })
}
