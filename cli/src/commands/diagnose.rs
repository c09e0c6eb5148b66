//! `bearing-rotor diagnose SCENARIO.json RESULT.csv --signal NAME [--json]
//! [--plot FILE.svg|.png] [--band LOW:HIGH] [--baseline BASELINE.csv]
//! [--orders]`.
//!
//! Reads one signal from a result CSV (the `simulate` command's or fmpy's),
//! runs the envelope analysis with the scenario's fault frequencies, and
//! prints the verdict with its evidence. The defect-free baseline the
//! decision compares against is simulated from the scenario with every
//! defect depth set to 0, at the record's sample rate and length, unless
//! `--baseline` gives it. `--orders` tracks the `shaft.angle` column and
//! reports the envelope order spectrum instead.

use std::path::PathBuf;

use bearing_rotor_diagnosis::order_report::{orders_json, orders_summary};
use bearing_rotor_diagnosis::report::{diagnosis_json, summary};
use bearing_rotor_diagnosis::simulated::{check_signal_name, diagnose_orders, diagnose_record};
use bearing_rotor_diagnosis::Settings;
use bearing_rotor_scenario::Scenario;

use super::record_files::{read_record, read_with_angle};
use crate::plot;

/// Envelope diagnosis of one signal of a result file: the defect
/// (outer / inner / none) and the load (stationary / rotating).
///
/// The band is chosen by the kurtogram (or --band), band-passed, and the
/// envelope spectrum's lines are labelled with the scenario's fault
/// frequencies; the band energy is compared with a defect-free simulation
/// of the same scenario (or --baseline).
#[derive(clap::Args)]
pub struct Args {
    /// The scenario the record was simulated from (bearing geometry, speed,
    /// and the parameters of the defect-free baseline).
    pub scenario: PathBuf,
    /// The result CSV: `bearing-rotor simulate`'s or fmpy's.
    pub result: PathBuf,
    /// The column to diagnose, an output of the model (e.g. resonator1.ay).
    #[arg(long, value_name = "NAME", value_parser = signal_name)]
    pub signal: String,
    /// Print one JSON object instead of the text report.
    #[arg(long)]
    pub json: bool,
    /// Write the envelope spectrum and band-passed signal as a figure
    /// (.svg or .png).
    #[arg(long, value_name = "FILE", value_parser = plot_file, conflicts_with = "orders")]
    pub plot: Option<PathBuf>,
    /// Analyse this band [Hz] instead of the kurtogram's choice.
    #[arg(long, value_name = "LOW_HZ:HIGH_HZ", value_parser = band)]
    pub band: Option<(f64, f64)>,
    /// A result CSV of the healthy machine to compare the band energy with,
    /// instead of a simulated defect-free baseline.
    #[arg(long, value_name = "BASELINE.csv")]
    pub baseline: Option<PathBuf>,
    /// Order tracking with the record's shaft.angle column (run-ups): the
    /// envelope spectrum over shaft orders instead of frequency.
    #[arg(long)]
    pub orders: bool,
}

fn signal_name(text: &str) -> Result<String, String> {
    check_signal_name(text).map(|()| text.to_string())
}

fn plot_file(text: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(text);
    plot::file::check_extension(&path).map(|()| path)
}

fn band(text: &str) -> Result<(f64, f64), String> {
    let (low, high) = text
        .split_once(':')
        .ok_or_else(|| format!("expected LOW_HZ:HIGH_HZ, e.g. 8000:20000, got {text}"))?;
    let number = |s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| format!("'{s}' is not a number"))
    };
    Ok((number(low)?, number(high)?))
}

/// Diagnoses, prints (and plots).
pub fn run(args: Args) -> Result<(), String> {
    let settings = Settings {
        band_hz: args.band,
        ..Settings::default()
    };
    let scenario = Scenario::load(&args.scenario)?;
    let baseline = match &args.baseline {
        Some(path) => Some(read_record(path, &args.signal)?),
        None => None,
    };
    let signal = args.signal.as_str();
    if args.orders {
        let (record, angle) = read_with_angle(&args.result, signal)?;
        let analysis = diagnose_orders(
            &scenario,
            &record,
            &angle,
            baseline.as_ref(),
            &settings,
            signal,
        )?;
        if args.json {
            print_json(&orders_json(&analysis, signal));
        } else {
            println!("{}", orders_summary(&analysis, signal));
        }
        return Ok(());
    }
    let record = read_record(&args.result, signal)?;
    let analysis = diagnose_record(&scenario, &record, baseline.as_ref(), &settings, signal)?;
    if args.json {
        print_json(&diagnosis_json(&analysis, signal));
    } else {
        println!("{}", summary(&analysis, signal));
    }
    if let Some(path) = &args.plot {
        let title = format!("{} — {}", args.scenario.display(), signal);
        plot::file::write(path, &analysis, &title)?;
    }
    Ok(())
}

fn print_json(value: &serde_json::Value) {
    println!(
        "{}",
        serde_json::to_string_pretty(value).expect("a report is valid JSON")
    );
}
