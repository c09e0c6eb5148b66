//! The order analysis as a report: one JSON object and the same in
//! words. Orders are cycles per shaft revolution; lines are labelled as in
//! the frequency analysis, with f_s = 1 order.

use std::fmt::Write as _;

use serde_json::{json, Value};

use crate::decision::{
    FamilyLines, MIN_BAND_KURTOSIS, MIN_EXCESS_DB, MIN_LINE_EXCESS_DB, SIDEBAND_THRESHOLD,
};
use crate::families::LabelledLine;
use crate::report::{line_excess_words, write_lines_and_decision};
use crate::{BandChoice, OrderAnalysis};

/// The tachometer column order tracking reads from a result file.
pub const ANGLE_COLUMN: &str = bearing_rotor::variables::names::SHAFT_ANGLE;

fn line_json(l: &LabelledLine) -> Value {
    match l.combination {
        Some(c) => json!({
            "order": l.peak.frequency_hz,
            "amplitude": l.peak.amplitude,
            "label": c.label(),
            "family": c.family.name(),
            "n": c.n,
            "m": c.m,
            "expected_order": c.frequency_hz,
        }),
        None => json!({
            "order": l.peak.frequency_hz,
            "amplitude": l.peak.amplitude,
            "label": "unexplained",
            "family": Value::Null,
        }),
    }
}

/// The order diagnosis as one JSON object; orders are cycles per shaft
/// revolution, labels as in the frequency analysis (f_s = 1 order).
pub fn orders_json(a: &OrderAnalysis, signal: &str) -> Value {
    let e = &a.evidence;
    let family = |lines: &FamilyLines| {
        json!({
            "carrier": lines.carrier,
            "sidebands_m2_m1_p1_p2": lines.sidebands,
            "first_sideband_ratio": lines.first_sideband_ratio(),
            "second_sideband_ratio": lines.second_sideband_ratio(),
            "labelled_total": lines.labelled_total,
            "baseline_total": lines.baseline_total,
            "line_excess_db": lines.line_excess_db(),
        })
    };
    json!({
        "signal": signal,
        "mode": "orders",
        "defect": a.decision.defect.name(),
        "load": a.decision.load.map(|l| l.name()),
        "grounds": a.decision.grounds.map(|g| g.name()),
        "orders": {
            "shaft": a.orders.shaft_hz,
            "ftf": a.orders.cage_hz,
            "bpfo": a.orders.outer_race_hz,
            "bpfi": a.orders.inner_race_hz,
            "bsf": a.orders.ball_spin_hz,
        },
        "tracking": {
            "tachometer": ANGLE_COLUMN,
            "start_s": a.start_time_s,
            "skipped_s": a.skipped.seconds,
            "skipped_because": a.skipped.describe(),
            "baseline": a.baseline.describe(),
            "twin_difference_ratio": a.baseline.twin_difference_ratio(),
            "duration_s": a.duration_s,
            "sample_rate_hz": a.sample_rate_hz,
            "shaft_hz_min": a.shaft_hz_range.0,
            "shaft_hz_max": a.shaft_hz_range.1,
            "revolutions": a.revolutions,
            "samples_per_revolution": a.samples_per_revolution,
            "anti_alias_cutoff_hz": a.anti_alias_cutoff_hz,
            "resolution_orders": a.spectrum.resolution_hz,
            "label_tolerance_orders": a.label_tolerance_orders,
        },
        "band": {
            "low_hz": a.band_hz.0,
            "high_hz": a.band_hz.1,
            "chosen_by": match a.band_choice {
                BandChoice::Kurtogram(_) => "fast kurtogram (SNR-weighted spectral kurtosis)",
                BandChoice::Given => "--band",
            },
        },
        "lines": a.lines.iter().map(line_json).collect::<Vec<_>>(),
        "evidence": {
            "band_kurtosis": e.band_kurtosis,
            "excess_band_energy_db": e.excess_band_energy_db,
            "outer": family(&e.outer),
            "inner": family(&e.inner),
            "unexplained_total": e.unexplained_total,
            "thresholds": {
                "min_excess_band_energy_db": MIN_EXCESS_DB,
                "min_band_kurtosis": MIN_BAND_KURTOSIS,
                "min_line_excess_db": MIN_LINE_EXCESS_DB,
                "sideband_ratio": SIDEBAND_THRESHOLD,
            },
        },
    })
}

/// The order diagnosis in words.
pub fn orders_summary(a: &OrderAnalysis, signal: &str) -> String {
    let e = &a.evidence;
    let o = &a.orders;
    let mut text = String::new();
    let _ = writeln!(
        text,
        "{signal}: {:.3} s at {:.0} Hz analysed (from t = {:.3} s), order tracked with {ANGLE_COLUMN}: \
         {:.1} revolutions, f_s {:.3}-{:.3} Hz, {} samples/rev, anti-alias {:.0} Hz, resolution {:.4} orders",
        a.duration_s,
        a.sample_rate_hz,
        a.start_time_s,
        a.revolutions,
        a.shaft_hz_range.0,
        a.shaft_hz_range.1,
        a.samples_per_revolution,
        a.anti_alias_cutoff_hz,
        a.spectrum.resolution_hz
    );
    let _ = writeln!(text, "dropped from the start: {}", a.skipped);
    let _ = writeln!(text, "baseline: {}", a.baseline.describe());
    let _ = writeln!(
        text,
        "orders: BPFO/f_s {:.4}, BPFI/f_s {:.4}, FTF/f_s {:.4}, BSF/f_s {:.4}",
        o.outer_race_hz, o.inner_race_hz, o.cage_hz, o.ball_spin_hz
    );
    let _ = writeln!(
        text,
        "band: {:.0}-{:.0} Hz; band kurtosis {:.1}; band energy {}",
        a.band_hz.0,
        a.band_hz.1,
        e.band_kurtosis,
        match e.excess_band_energy_db {
            Some(db) => format!("{db:+.1} dB over the defect-free baseline"),
            None => "not compared".into(),
        }
    );
    for (name, lines, symbol) in [("outer", &e.outer, "BPFO"), ("inner", &e.inner, "BPFI")] {
        let _ = writeln!(
            text,
            "{name} family: {symbol} line {:.3e}, ({symbol} ± 1 order)/{symbol} {:.3}, \
             ({symbol} ± 2 orders)/{symbol} {:.3}, labelled total {:.3e}{}",
            lines.carrier,
            lines.first_sideband_ratio(),
            lines.second_sideband_ratio(),
            lines.labelled_total,
            line_excess_words(lines)
        );
    }
    let _ = writeln!(text, "lines (strongest first; f_s = 1 order):");
    write_lines_and_decision(&mut text, &a.lines, &a.decision, |order| {
        format!("{order:9.4} orders")
    });
    text
}
