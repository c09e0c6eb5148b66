//! The frequency analysis as a report: one JSON object (what `diagnose
//! --json` prints and the Python package returns as a dict) and the same
//! in words.

use std::fmt::Write as _;

use bearing_rotor::model::FaultFrequencies;
use serde_json::{json, Value};

use crate::comb::{CombEvidence, CombMatch, Modulation};
use crate::decision::{
    Decision, FamilyLines, MIN_BAND_KURTOSIS, MIN_EXCESS_DB, MIN_LINE_EXCESS_DB, SIDEBAND_THRESHOLD,
};
use crate::families::LabelledLine;
use crate::{Analysis, BandChoice};

/// The frequencies as a JSON object (Hz).
pub fn frequencies_json(f: &FaultFrequencies) -> serde_json::Value {
    serde_json::json!({
        "shaft_hz": f.shaft_hz,
        "cage_hz": f.cage_hz,
        "bpfo_hz": f.outer_race_hz,
        "bpfi_hz": f.inner_race_hz,
        "bsf_hz": f.ball_spin_hz,
    })
}

fn family_json(lines: &FamilyLines, carrier: &str) -> Value {
    json!({
        "carrier": lines.carrier,
        format!("{carrier}-2f_s"): lines.sidebands[0],
        format!("{carrier}-f_s"): lines.sidebands[1],
        format!("{carrier}+f_s"): lines.sidebands[2],
        format!("{carrier}+2f_s"): lines.sidebands[3],
        "first_sideband_ratio": lines.first_sideband_ratio(),
        "second_sideband_ratio": lines.second_sideband_ratio(),
        "labelled_total": lines.labelled_total,
        "baseline_total": lines.baseline_total,
        "line_excess_db": lines.line_excess_db(),
    })
}

fn modulation_json(m: &Option<Modulation>) -> Value {
    match m {
        Some(m) => json!({
            "frequency_hz": m.frequency_hz,
            "amplitude_ratio": m.amplitude_ratio,
            "p_value": m.p_value,
            "modulated": m.modulated(),
        }),
        None => Value::Null,
    }
}

fn comb_json(m: &CombMatch, log10_threshold: f64) -> Value {
    json!({
        "family": m.family.name(),
        "fundamental": m.family.symbol(),
        "nominal_hz": m.window.nominal_hz,
        "window_hz": [m.window.low_hz, m.window.high_hz],
        "observed_hz": m.observed_hz,
        "offset_percent": m.offset_percent(),
        "members_used": m.members_used,
        "lines": m.lines.iter().map(|l| json!({
            "order": l.order,
            "frequency_hz": l.frequency_hz,
            "offset_from_nominal_hz": l.frequency_hz - l.order * m.window.nominal_hz,
            "power_over_background": l.power_ratio,
            "log10_p_value": l.log10_p,
        })).collect::<Vec<_>>(),
        "log10_comb_p_value": m.log10_comb_p,
        "trials": m.trials,
        "log10_p_value": m.log10_p,
        "significant": m.log10_p < log10_threshold,
        "modulation": modulation_json(&m.modulation),
        "counter_modulation": modulation_json(&m.counter_modulation),
    })
}

/// The combs and their significance as JSON.
pub fn combs_json(c: &CombEvidence) -> Value {
    json!({
        "false_alarm_probability": c.false_alarm_probability,
        "searches": c.searches,
        "threshold_p_value": c.threshold(),
        "log10_threshold_p_value": c.log10_threshold(),
        "uncertainty": {
            "max_slip": c.uncertainty.max_slip,
            "speed": c.uncertainty.speed,
            "contact_angle_deg": c.uncertainty.contact_angle_rad.to_degrees(),
        },
        "families": c.matches.iter().map(|m| comb_json(m, c.log10_threshold())).collect::<Vec<_>>(),
    })
}

/// The diagnosis as one JSON object.
pub fn diagnosis_json(analysis: &Analysis, signal: &str) -> Value {
    let evidence = &analysis.evidence;
    let band = match &analysis.band_choice {
        BandChoice::Kurtogram(k) => json!({
            "low_hz": analysis.band_hz.0,
            "high_hz": analysis.band_hz.1,
            "chosen_by": "fast kurtogram (SNR-weighted spectral kurtosis)",
            "kurtogram_level": k.best.level,
            "kurtogram_kurtosis": k.best.kurtosis,
            "kurtogram_weighted_kurtosis": k.best.weighted_kurtosis,
        }),
        BandChoice::Given => json!({
            "low_hz": analysis.band_hz.0,
            "high_hz": analysis.band_hz.1,
            "chosen_by": "--band",
        }),
    };
    let lines: Vec<Value> = analysis
        .lines
        .iter()
        .map(|l| match l.combination {
            Some(c) => json!({
                "frequency_hz": l.peak.frequency_hz,
                "amplitude": l.peak.amplitude,
                "label": c.label(),
                "family": c.family.name(),
                "n": c.n,
                "m": c.m,
                "expected_hz": c.frequency_hz,
            }),
            None => json!({
                "frequency_hz": l.peak.frequency_hz,
                "amplitude": l.peak.amplitude,
                "label": "unexplained",
                "family": Value::Null,
            }),
        })
        .collect();
    json!({
        "signal": signal,
        "defect": analysis.decision.defect.name(),
        "load": analysis.decision.load.map(|l| l.name()),
        "grounds": analysis.decision.grounds.map(|g| g.name()),
        "frequencies": frequencies_json(&analysis.frequencies),
        "analysed": {
            "start_s": analysis.start_time_s,
            "skipped_s": analysis.skipped.seconds,
            "skipped_because": analysis.skipped.describe(),
            "baseline": analysis.baseline.describe(),
            "twin_difference_ratio": analysis.baseline.twin_difference_ratio(),
            "duration_s": analysis.duration_s,
            "sample_rate_hz": analysis.sample_rate_hz,
            "resolution_hz": analysis.spectrum.resolution_hz,
            "label_tolerance_hz": analysis.label_tolerance_hz,
            "prewhitened": analysis.prewhitened,
        },
        "band": band,
        "lines": lines,
        "evidence": {
            "band_kurtosis": evidence.band_kurtosis,
            "band_energy_fraction": evidence.band_energy_fraction,
            "excess_band_energy_db": evidence.excess_band_energy_db,
            "outer": family_json(&evidence.outer, "f_o"),
            "inner": family_json(&evidence.inner, "f_i"),
            "unexplained_total": evidence.unexplained_total,
            "combs": combs_json(&evidence.combs),
            "twin_residual_combs": analysis.residual_combs.as_ref().map(combs_json),
            "thresholds": {
                "min_excess_band_energy_db": MIN_EXCESS_DB,
                "min_band_kurtosis": MIN_BAND_KURTOSIS,
                "min_line_excess_db": MIN_LINE_EXCESS_DB,
                "sideband_ratio": SIDEBAND_THRESHOLD,
            },
        },
    })
}

/// The verdict in words, with the numbers it rests on.
pub fn summary(analysis: &Analysis, signal: &str) -> String {
    let e = &analysis.evidence;
    let f = &analysis.frequencies;
    let mut text = String::new();
    let _ = writeln!(
        text,
        "{signal}: {:.3} s at {:.0} Hz analysed (from t = {:.3} s), resolution {:.3} Hz",
        analysis.duration_s,
        analysis.sample_rate_hz,
        analysis.start_time_s,
        analysis.spectrum.resolution_hz
    );
    let _ = writeln!(text, "dropped from the start: {}", analysis.skipped);
    let _ = writeln!(text, "baseline: {}", analysis.baseline.describe());
    let _ = writeln!(
        text,
        "frequencies: f_s {:.3} Hz, FTF {:.3} Hz, BPFO f_o {:.3} Hz, BPFI f_i {:.3} Hz, BSF {:.3} Hz",
        f.shaft_hz, f.cage_hz, f.outer_race_hz, f.inner_race_hz, f.ball_spin_hz
    );
    let chosen = match &analysis.band_choice {
        BandChoice::Kurtogram(k) => format!(
            "kurtogram level {:.1}, spectral kurtosis {:.1}",
            k.best.level, k.best.kurtosis
        ),
        BandChoice::Given => "given with --band".into(),
    };
    let _ = writeln!(
        text,
        "band: {:.0}-{:.0} Hz ({chosen}); band kurtosis {:.1}; band energy {} the defect-free baseline",
        analysis.band_hz.0,
        analysis.band_hz.1,
        e.band_kurtosis,
        match e.excess_band_energy_db {
            Some(db) => format!("{db:+.1} dB over"),
            None => "not compared with".into(),
        }
    );
    for (name, lines, symbol) in [("outer", &e.outer, "f_o"), ("inner", &e.inner, "f_i")] {
        let _ = writeln!(
            text,
            "{name} family: {symbol} {:.3e}, ({symbol} ± f_s)/{symbol} {:.3}, ({symbol} ± 2f_s)/{symbol} {:.3}, labelled total {:.3e}{}",
            lines.carrier,
            lines.first_sideband_ratio(),
            lines.second_sideband_ratio(),
            lines.labelled_total,
            line_excess_words(lines)
        );
    }
    write_combs(&mut text, &e.combs, "Hz");
    if let Some(residual) = &analysis.residual_combs {
        let _ = writeln!(text, "of the residual from the simulated twin:");
        write_combs(&mut text, residual, "Hz");
    }
    let _ = writeln!(text, "lines (strongest first):");
    write_lines_and_decision(&mut text, &analysis.lines, &analysis.decision, |f| {
        format!("{f:10.3} Hz")
    });
    text
}

/// One line per family: window, observed fundamental, offset and
/// significance (`unit`: Hz or orders).
pub fn write_combs(text: &mut String, combs: &CombEvidence, unit: &str) {
    let _ = writeln!(
        text,
        "combs (false-alarm probability {:.0e} per record, threshold p < {:.1e} per family):",
        combs.false_alarm_probability,
        combs.threshold()
    );
    for m in &combs.matches {
        let _ = writeln!(
            text,
            "  {:5} {} nominal {:.3} {unit}, window {:.3}-{:.3}, observed {:.3} ({:+.2} %), {} members, log10 p {:.1}{}",
            m.family.name(),
            m.family.symbol(),
            m.window.nominal_hz,
            m.window.low_hz,
            m.window.high_hz,
            m.observed_hz,
            m.offset_percent(),
            m.members_used,
            m.log10_p,
            if m.log10_p < combs.log10_threshold() { "  significant" } else { "" }
        );
    }
}

/// ", lines +12.3 dB over the baseline" (nothing without a baseline).
pub fn line_excess_words(lines: &FamilyLines) -> String {
    match lines.line_excess_db() {
        Some(db) => format!(", lines {db:+.1} dB over the baseline"),
        None => String::new(),
    }
}

/// The end of both reports (frequency and order): the 20 strongest lines,
/// each at `position` of its frequency (or order), then the decision.
pub fn write_lines_and_decision(
    text: &mut String,
    lines: &[LabelledLine],
    decision: &Decision,
    position: impl Fn(f64) -> String,
) {
    for l in lines.iter().take(20) {
        let label = l
            .combination
            .map(|c| c.label())
            .unwrap_or_else(|| "unexplained".into());
        let _ = writeln!(
            text,
            "  {}  {:.3e}  {label}",
            position(l.peak.frequency_hz),
            l.peak.amplitude
        );
    }
    let _ = write!(
        text,
        "defect: {}   load: {}",
        decision.defect.name(),
        decision.load.map_or("-", |l| l.name())
    );
    if let Some(grounds) = decision.grounds {
        let _ = write!(text, "   (shown by the {})", grounds.name());
    }
}
