//! `bearing-rotor diagnose SCENARIO.json RESULT.csv --signal NAME [--json]
//! [--plot FILE.svg|.png] [--band LOW:HIGH] [--baseline BASELINE.csv]
//! [--orders]`.
//!
//! Reads one signal from a result CSV (the `simulate` command's or fmpy's),
//! runs the envelope analysis of [`crate::diagnosis`] with the scenario's
//! fault frequencies, and prints the verdict with its evidence. The
//! defect-free baseline the decision compares against is simulated from the
//! scenario with every defect depth set to 0, at the record's sample rate
//! and length, unless `--baseline` gives it. `--orders` tracks the
//! `shaft.angle` column and reports the envelope order spectrum instead
//! (see [`super::diagnose_orders`]).

use std::path::{Path, PathBuf};

use serde_json::{json, Value};

use super::frequencies::{frequencies_json, scenario_frequencies};
use crate::diagnosis::analysis::LabelledLine;
use crate::diagnosis::decision::{
    Decision, FamilyLines, MIN_BAND_KURTOSIS, MIN_EXCESS_DB, SIDEBAND_THRESHOLD,
};
use crate::diagnosis::{analyse, Analysis, BandChoice, Record, Settings};
use crate::result_csv;
use crate::scenario::Scenario;
use crate::variables::{self, Causality};

const USAGE: &str = "usage: bearing-rotor diagnose SCENARIO.json RESULT.csv --signal NAME \
[--json] [--plot FILE.svg|FILE.png] [--band LOW_HZ:HIGH_HZ] [--baseline BASELINE.csv] [--orders]";

/// The defect depth parameters, set to 0 for the baseline.
const DEFECT_DEPTHS: [&str; 4] = [
    "bearing1.outer.depth",
    "bearing1.inner.depth",
    "bearing2.outer.depth",
    "bearing2.inner.depth",
];

/// `scenario` without defects, recording every 1/`sample_rate_hz` s up to
/// `stop_time_s`.
pub fn defect_free(scenario: &Scenario, sample_rate_hz: f64, stop_time_s: f64) -> Scenario {
    let mut baseline = scenario.clone();
    baseline
        .parameters
        .retain(|(name, _)| !DEFECT_DEPTHS.contains(&name.as_str()));
    for name in DEFECT_DEPTHS {
        baseline.parameters.push((name.to_string(), 0.0));
    }
    baseline.output_interval = 1.0 / sample_rate_hz;
    baseline.stop_time = stop_time_s;
    baseline
}

/// Simulates `scenario` and returns output `signal` as a record.
pub fn simulate_signal(scenario: &Scenario, signal: &str) -> Result<Record, String> {
    check_signal_name(signal)?;
    let mut time = Vec::with_capacity(scenario.sample_count());
    let mut values = Vec::with_capacity(scenario.sample_count());
    scenario
        .run(
            |t, sim| {
                time.push(t);
                values.push(sim.get_by_name(signal).unwrap_or(f64::NAN));
            },
            |_| {},
        )
        .map_err(|e| format!("simulation failed: {e}"))?;
    let exact = vec![0.0; time.len()];
    Record::from_time_series(&time, &exact, &values).map_err(|e| e.to_string())
}

pub(super) fn check_signal_name(signal: &str) -> Result<(), String> {
    match variables::by_name(signal) {
        Some(v) if v.causality == Causality::Output => Ok(()),
        _ => Err(format!(
            "--signal {signal}: not an output of the model; outputs are {}",
            variables::outputs()
                .map(|v| v.name)
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}

/// Diagnoses `record` (output `signal` of `scenario`'s machine) against a
/// simulated defect-free baseline, or against `baseline` when given.
pub fn diagnose_record(
    scenario: &Scenario,
    record: &Record,
    baseline: Option<&Record>,
    settings: &Settings,
    signal: &str,
) -> Result<Analysis, String> {
    let frequencies = scenario_frequencies(scenario)?;
    let simulated;
    let baseline = match baseline {
        Some(b) => b,
        None => {
            simulated = simulate_baseline(scenario, record, signal)?;
            &simulated
        }
    };
    analyse(record, Some(baseline), &frequencies, settings).map_err(|e| e.to_string())
}

/// `signal` of `scenario` without defects, on the grid of `record`.
pub fn simulate_baseline(
    scenario: &Scenario,
    record: &Record,
    signal: &str,
) -> Result<Record, String> {
    let end = record.start_time_s + (record.samples.len() - 1) as f64 / record.sample_rate_hz;
    let reference = defect_free(scenario, record.sample_rate_hz, end);
    simulate_signal(&reference, signal).map_err(|e| format!("defect-free baseline: {e}"))
}

/// Reads `signal` from a result CSV as a checked record.
pub fn read_record(path: &Path, signal: &str) -> Result<Record, String> {
    let columns = result_csv::read_file(path, &[signal])?;
    Record::from_time_series(&columns.time, &columns.time_quantum, &columns.columns[0])
        .map_err(|e| format!("{}: column '{signal}': {e}", path.display()))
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
        "frequencies": frequencies_json(&analysis.frequencies),
        "analysed": {
            "start_s": analysis.start_time_s,
            "duration_s": analysis.duration_s,
            "sample_rate_hz": analysis.sample_rate_hz,
            "resolution_hz": analysis.spectrum.resolution_hz,
            "label_tolerance_hz": analysis.label_tolerance_hz,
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
            "thresholds": {
                "min_excess_band_energy_db": MIN_EXCESS_DB,
                "min_band_kurtosis": MIN_BAND_KURTOSIS,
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
    use std::fmt::Write as _;
    let _ = writeln!(
        text,
        "{signal}: {:.3} s at {:.0} Hz analysed (from t = {:.3} s), resolution {:.3} Hz",
        analysis.duration_s,
        analysis.sample_rate_hz,
        analysis.start_time_s,
        analysis.spectrum.resolution_hz
    );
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
            "{name} family: {symbol} {:.3e}, ({symbol} ± f_s)/{symbol} {:.3}, ({symbol} ± 2f_s)/{symbol} {:.3}, labelled total {:.3e}",
            lines.carrier,
            lines.first_sideband_ratio(),
            lines.second_sideband_ratio(),
            lines.labelled_total
        );
    }
    let _ = writeln!(text, "lines (strongest first):");
    write_lines_and_decision(&mut text, &analysis.lines, &analysis.decision, |f| {
        format!("{f:10.3} Hz")
    });
    text
}

/// The end of both reports (frequency and order): the 20 strongest lines,
/// each at `position` of its frequency (or order), then the decision.
pub(super) fn write_lines_and_decision(
    text: &mut String,
    lines: &[LabelledLine],
    decision: &Decision,
    position: impl Fn(f64) -> String,
) {
    use std::fmt::Write;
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
}

fn parse_band(text: &str) -> Result<(f64, f64), String> {
    let (low, high) = text
        .split_once(':')
        .ok_or_else(|| format!("--band {text}: expected LOW_HZ:HIGH_HZ, e.g. 8000:20000"))?;
    let number = |s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| format!("--band {text}: '{s}' is not a number"))
    };
    Ok((number(low)?, number(high)?))
}

/// Parses the arguments, diagnoses, prints (and plots).
pub fn run(args: &[String]) -> Result<(), String> {
    let mut positional = Vec::new();
    let mut signal = None;
    let mut json_output = false;
    let mut orders = false;
    let mut plot = None;
    let mut baseline_path = None;
    let mut settings = Settings::default();
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--signal" => signal = Some(it.next().ok_or("--signal needs a column name")?.clone()),
            "--json" => json_output = true,
            "--orders" => orders = true,
            "--plot" => plot = Some(PathBuf::from(it.next().ok_or("--plot needs a file name")?)),
            "--band" => {
                settings.band_hz = Some(parse_band(it.next().ok_or("--band needs LOW:HIGH")?)?)
            }
            "--baseline" => {
                baseline_path = Some(PathBuf::from(
                    it.next().ok_or("--baseline needs a CSV file")?,
                ))
            }
            other if other.starts_with('-') => {
                return Err(format!("unknown option '{other}'\n{USAGE}"))
            }
            other => positional.push(PathBuf::from(other)),
        }
    }
    let [scenario_path, result_path] = positional.as_slice() else {
        return Err(USAGE.into());
    };
    let signal =
        signal.ok_or_else(|| format!("missing --signal NAME (e.g. resonator1.ay)\n{USAGE}"))?;
    check_signal_name(&signal)?;
    if let Some(path) = &plot {
        super::plot_file::check_extension(path)?;
    }
    if orders && plot.is_some() {
        return Err("--plot is not available with --orders: use the JSON (--json) for the order spectrum's lines".into());
    }
    let scenario = Scenario::load(scenario_path)?;
    if orders {
        return super::diagnose_orders::run(
            &scenario,
            result_path,
            baseline_path.as_deref(),
            &settings,
            &signal,
            json_output,
        );
    }
    let record = read_record(result_path, &signal)?;
    let baseline = match &baseline_path {
        Some(path) => Some(read_record(path, &signal)?),
        None => None,
    };
    let analysis = diagnose_record(&scenario, &record, baseline.as_ref(), &settings, &signal)?;
    if json_output {
        println!(
            "{}",
            serde_json::to_string_pretty(&diagnosis_json(&analysis, &signal)).unwrap()
        );
    } else {
        println!("{}", summary(&analysis, &signal));
    }
    if let Some(path) = &plot {
        let title = format!("{} — {}", scenario_path.display(), signal);
        super::plot_file::write(path, &analysis, &title)?;
    }
    Ok(())
}
