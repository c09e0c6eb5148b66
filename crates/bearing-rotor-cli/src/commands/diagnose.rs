//! `bearing-rotor diagnose`: envelope diagnosis of one signal.
//!
//! Two ways in:
//! * `diagnose SCENARIO.json RESULT --signal NAME`: a record simulated
//!   from the scenario (the `simulate` command's CSV or Parquet, or
//!   fmpy's CSV). The scenario gives the geometry and the speed, and the
//!   same scenario simulated without defects is the baseline the band
//!   energy is compared with (unless `--baseline` gives one); the model's
//!   start-up transient is dropped.
//! * `diagnose RECORD --signal NAME --balls N --ball-diameter M
//!   --pitch-diameter M (--speed RAD_S | --speed-column NAME |
//!   --angle-column NAME)`: a measured record. There is no simulated
//!   baseline: the decision rests on the envelope evidence, or on a
//!   measured healthy `--baseline`; nothing is dropped unless `--skip`.
//!
//! `--orders` tracks the shaft (`shaft.angle` of a simulation, or the
//! measured angle or speed) and reports the envelope order spectrum.

use std::path::{Path, PathBuf};

use bearing_rotor_diagnosis::measured::{
    diagnose_measured, diagnose_measured_orders, Geometry, Speed,
};
use bearing_rotor_diagnosis::order_report::{orders_json, orders_summary};
use bearing_rotor_diagnosis::report::{diagnosis_json, summary};
use bearing_rotor_diagnosis::simulated::{check_signal_name, diagnose_orders, diagnose_record};
use bearing_rotor_diagnosis::{Analysis, OrderAnalysis, Record, Settings};
use bearing_rotor_scenario::Scenario;

use super::record_files::{read_column, read_record, read_with_angle};
use crate::plot;
use crate::Failure;

/// Envelope diagnosis of one signal: the defect (outer / inner / none) and
/// the load (stationary / rotating).
///
/// With a scenario: a simulated record, compared with the same scenario
/// simulated without defects. Without one: a measured record, with the
/// bearing's geometry and the shaft speed given by the options below.
/// The band is chosen by the kurtogram (or --band), band-passed, and the
/// envelope spectrum's lines are labelled with the fault frequencies.
#[derive(clap::Args)]
pub struct Args {
    /// [SCENARIO.json] RECORD: the scenario the record was simulated from
    /// (omit it for a measured record), then the record (CSV or Parquet
    /// with a time column).
    #[arg(value_name = "FILES", num_args = 1..=2, required = true)]
    pub files: Vec<PathBuf>,
    /// The column to diagnose (for a simulation, an output of the model,
    /// e.g. resonator1.ay).
    #[arg(long, value_name = "NAME")]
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
    /// A record of the healthy machine (same columns and sample rate) to
    /// compare the band energy with, instead of the simulated defect-free
    /// baseline; for a measured record the only baseline there is.
    #[arg(long, value_name = "HEALTHY")]
    pub baseline: Option<PathBuf>,
    /// Order tracking (run-ups): the envelope spectrum over shaft orders
    /// instead of frequency, with the shaft angle of the record.
    #[arg(long)]
    pub orders: bool,
    /// Seconds to drop from the record's start [s] (default: the model's
    /// start-up transient for a simulation, nothing for a measurement).
    #[arg(long, value_name = "SECONDS", value_parser = seconds)]
    pub skip: Option<f64>,
    /// Measured record: the number of balls.
    #[arg(long, value_name = "N", help_heading = "Measured records")]
    pub balls: Option<usize>,
    /// Measured record: the ball diameter [m].
    #[arg(long, value_name = "M", help_heading = "Measured records")]
    pub ball_diameter: Option<f64>,
    /// Measured record: the pitch diameter [m].
    #[arg(long, value_name = "M", help_heading = "Measured records")]
    pub pitch_diameter: Option<f64>,
    /// Measured record: a constant shaft speed [rad/s].
    #[arg(long, value_name = "RAD_S", help_heading = "Measured records",
          conflicts_with_all = ["speed_column", "angle_column"])]
    pub speed: Option<f64>,
    /// Measured record: the column with the shaft speed [rad/s].
    #[arg(
        long,
        value_name = "NAME",
        help_heading = "Measured records",
        conflicts_with = "angle_column"
    )]
    pub speed_column: Option<String>,
    /// Measured record: the column with the shaft angle [rad] (a
    /// tachometer).
    #[arg(long, value_name = "NAME", help_heading = "Measured records")]
    pub angle_column: Option<String>,
    /// Measured record: the time column [s] (default: `time`, else the
    /// first column).
    #[arg(long, value_name = "NAME", help_heading = "Measured records")]
    pub time_column: Option<String>,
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

fn seconds(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(s) if s.is_finite() && s >= 0.0 => Ok(s),
        _ => Err(format!("'{text}' is not a number of seconds, 0 or more")),
    }
}

/// The two kinds of report.
enum Report {
    Frequency(Analysis),
    Orders(OrderAnalysis),
}

/// Diagnoses, prints (and plots).
pub fn run(args: Args) -> Result<(), Failure> {
    let settings = Settings {
        band_hz: args.band,
        skip_s: args.skip,
        ..Settings::default()
    };
    let signal = args.signal.as_str();
    let (report, title) = match args.files.as_slice() {
        [scenario_path, result] => {
            refuse_measurement_options(&args)?;
            check_signal_name(signal).map_err(|e| Failure::Usage(format!("--signal: {e}")))?;
            let scenario = Scenario::load(scenario_path).map_err(String::from)?;
            let baseline = match &args.baseline {
                Some(path) => Some(read_record(path, None, signal)?),
                None => None,
            };
            let report = if args.orders {
                let (record, angle) = read_with_angle(result, signal)?;
                Report::Orders(diagnose_orders(
                    &scenario,
                    &record,
                    &angle,
                    baseline.as_ref(),
                    &settings,
                    signal,
                )?)
            } else {
                let record = read_record(result, None, signal)?;
                Report::Frequency(diagnose_record(
                    &scenario,
                    &record,
                    baseline.as_ref(),
                    &settings,
                    signal,
                )?)
            };
            (report, format!("{} — {signal}", scenario_path.display()))
        }
        [record_path] => {
            let (record, speed, geometry) = read_measurement(&args, record_path)?;
            let time = args.time_column.as_deref();
            let baseline = match &args.baseline {
                Some(path) => Some(read_record(path, time, signal)?),
                None => None,
            };
            let report = if args.orders {
                Report::Orders(diagnose_measured_orders(
                    &record,
                    &speed,
                    &geometry,
                    baseline.as_ref(),
                    &settings,
                )?)
            } else {
                Report::Frequency(diagnose_measured(
                    &record,
                    &speed,
                    &geometry,
                    baseline.as_ref(),
                    &settings,
                )?)
            };
            (report, format!("{} — {signal}", record_path.display()))
        }
        _ => unreachable!("clap takes one or two files"),
    };
    match &report {
        Report::Frequency(analysis) if args.json => print_json(&diagnosis_json(analysis, signal)),
        Report::Frequency(analysis) => println!("{}", summary(analysis, signal)),
        Report::Orders(analysis) if args.json => print_json(&orders_json(analysis, signal)),
        Report::Orders(analysis) => println!("{}", orders_summary(analysis, signal)),
    }
    if let (Some(path), Report::Frequency(analysis)) = (&args.plot, &report) {
        plot::file::write(path, analysis, &title)?;
    }
    Ok(())
}

/// With a scenario the geometry and speed are the scenario's.
fn refuse_measurement_options(args: &Args) -> Result<(), Failure> {
    let given: Vec<&str> = [
        ("--balls", args.balls.is_some()),
        ("--ball-diameter", args.ball_diameter.is_some()),
        ("--pitch-diameter", args.pitch_diameter.is_some()),
        ("--speed", args.speed.is_some()),
        ("--speed-column", args.speed_column.is_some()),
        ("--angle-column", args.angle_column.is_some()),
        ("--time-column", args.time_column.is_some()),
    ]
    .into_iter()
    .filter_map(|(name, set)| set.then_some(name))
    .collect();
    if given.is_empty() {
        Ok(())
    } else {
        Err(Failure::Usage(format!(
            "{} describe a measured record: give them without a scenario (the scenario gives the geometry and the speed)",
            given.join(", ")
        )))
    }
}

/// The measured record, its speed and the bearing's geometry, from the
/// options; a missing option is named.
fn read_measurement(args: &Args, path: &Path) -> Result<(Record, Speed, Geometry), Failure> {
    let missing: Vec<&str> = [
        ("--balls N", args.balls.is_none()),
        ("--ball-diameter M", args.ball_diameter.is_none()),
        ("--pitch-diameter M", args.pitch_diameter.is_none()),
        (
            "one of --speed RAD_S, --speed-column NAME, --angle-column NAME",
            args.speed.is_none() && args.speed_column.is_none() && args.angle_column.is_none(),
        ),
    ]
    .into_iter()
    .filter_map(|(name, absent)| absent.then_some(name))
    .collect();
    if !missing.is_empty() {
        return Err(Failure::Usage(format!(
            "a record without a scenario is a measurement: it needs {}",
            missing.join(", ")
        )));
    }
    let geometry = Geometry {
        balls: args.balls.unwrap_or_default(),
        ball_diameter_m: args.ball_diameter.unwrap_or_default(),
        pitch_diameter_m: args.pitch_diameter.unwrap_or_default(),
    }
    .checked()
    .map_err(Failure::Usage)?;
    let time = args.time_column.as_deref();
    let record = read_record(path, time, &args.signal)?;
    let speed = match (&args.speed, &args.speed_column, &args.angle_column) {
        (Some(w), _, _) => Speed::Constant(*w),
        (_, Some(column), _) => Speed::Signal(read_column(path, time, column)?),
        (_, _, Some(column)) => Speed::Angle(read_column(path, time, column)?),
        _ => unreachable!("checked above"),
    };
    Ok((record, speed, geometry))
}

fn print_json(value: &serde_json::Value) {
    println!(
        "{}",
        serde_json::to_string_pretty(value).expect("a report is valid JSON")
    );
}
