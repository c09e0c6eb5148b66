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
//!   --pitch-diameter M [--contact-angle DEG] (--speed RAD_S | --rpm RPM |
//!   --speed-column NAME | --angle-column NAME)`: a measured record (CSV,
//!   Parquet or MATLAB `.mat`; `--sample-rate` for a file without time).
//!   There is no simulated baseline: the decision rests on the envelope
//!   evidence, or on a measured healthy `--baseline`; nothing is dropped
//!   unless `--skip`.
//!
//! The record is read once, at the start, into the diagnosis's
//! `Measurement` (samples, rate, unit, shaft speed or angle) and handed
//! down. `--orders` tracks the shaft (`shaft.angle` of a simulation, or
//! the measured angle or speed) and reports the envelope order spectrum.

use std::path::{Path, PathBuf};

use bearing_rotor_diagnosis::measured::{diagnose_measured, diagnose_measured_orders};
use bearing_rotor_diagnosis::order_report::{orders_json, orders_summary, ANGLE_COLUMN};
use bearing_rotor_diagnosis::report::{diagnosis_json, summary};
use bearing_rotor_diagnosis::simulated::{
    check_record_matches, check_same_scenario, check_signal_name, diagnose_orders, diagnose_record,
};
use bearing_rotor_diagnosis::{
    Analysis, Field, Geometry, InputError, MeasuredError, Measurement, OrderAnalysis, Problem,
    Settings, Speed, DEFAULT_UNIT,
};
use bearing_rotor_scenario::Scenario;

use super::bearing_options::BearingOptions;
use super::record_files::{
    flag, read_record, RecordFile, RecordFileError, RecordOptions, ShaftColumn,
};
use crate::plot;
use crate::standard_output::print_line;
use crate::Failure;

/// Envelope diagnosis of one signal: the defect (outer / inner / ball / none) and
/// the load (stationary / rotating).
///
/// With a scenario: a simulated record, compared with the same scenario
/// simulated without defects. Without one: a measured record, with the
/// bearing's geometry and the shaft speed given by the options below (a
/// constant speed is refined from the signal's shaft line when one stands
/// out within 2 %).
/// The band is chosen by the kurtogram (or --band), band-passed, and the
/// envelope spectrum's lines are labelled with the fault frequencies.
#[derive(clap::Args)]
pub struct Args {
    /// [SCENARIO.json] RECORD: the scenario the record was simulated from
    /// (omit it for a measured record), then the record (CSV or Parquet
    /// with a time column or --sample-rate; MATLAB level-5 .mat with
    /// --sample-rate).
    #[arg(value_name = "FILES", num_args = 1..=2, required = true)]
    pub files: Vec<PathBuf>,
    /// The column to diagnose (for a simulation, an output of the model,
    /// e.g. resonator1.ay; for a .mat file, the variable, e.g.
    /// X105_DE_time).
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
    /// A record of the healthy machine (same columns and sample rate, at
    /// least as long; a longer one is cut to the record's length) to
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
    /// The sample rate [Hz] of a record without a time column (a
    /// one-column CSV, a .mat file).
    #[arg(
        long,
        value_name = "HZ",
        conflicts_with = "time_column",
        allow_negative_numbers = true
    )]
    pub sample_rate: Option<f64>,
    /// The unit of the signal, for the figure's axes (e.g. g, m/s^2, V).
    #[arg(long, value_name = "UNIT", default_value = DEFAULT_UNIT)]
    pub unit: String,
    /// Measured record: the bearing and, unless a column gives it, a
    /// constant shaft speed.
    #[command(flatten, next_help_heading = "Measured records")]
    pub bearing: BearingOptions,
    /// Measured record: the column with the shaft speed [rad/s].
    #[arg(long, value_name = "NAME", help_heading = "Measured records",
          conflicts_with_all = ["angle_column", "speed", "rpm"])]
    pub speed_column: Option<String>,
    /// Measured record: the column with the shaft angle [rad] (a
    /// tachometer).
    #[arg(long, value_name = "NAME", help_heading = "Measured records",
          conflicts_with_all = ["speed", "rpm"])]
    pub angle_column: Option<String>,
    /// Measured record: the time column [s] (default: `time`, else the
    /// first column; for a .mat file, the time variable).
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
    if let Some(rate) = args.sample_rate {
        if !(rate.is_finite() && rate > 0.0) {
            return Err(Failure::Usage(format!(
                "--sample-rate {rate}: must be a positive number of Hz"
            )));
        }
    }
    let signal = args.signal.as_str();
    let (report, title) = match args.files.as_slice() {
        [scenario_path, result] => {
            refuse_measurement_options(&args)?;
            check_signal_name(signal).map_err(|e| Failure::Usage(format!("--signal: {e}")))?;
            let scenario = Scenario::load(scenario_path).map_err(String::from)?;
            // The shaft angle, when the file has it, for --orders and to
            // check the record's speed against the scenario's.
            let shaft = ShaftColumn::Angle {
                name: ANGLE_COLUMN,
                required: false,
            };
            let file = read(&args, result, Some(shaft), None)?;
            if args.orders && file.measurement.speed.is_none() {
                return Err(Failure::Runtime(format!(
                    "--orders needs the tachometer column '{ANGLE_COLUMN}': {} has no column '{ANGLE_COLUMN}'",
                    result.display()
                )));
            }
            check_simulated(&scenario, &file, result)?;
            let baseline = read_baseline(&args, &file.measurement)?;
            let record = &file.measurement.record;
            let report = match file.measurement.speed.as_ref().filter(|_| args.orders) {
                Some(Speed::Angle(angle)) => Report::Orders(diagnose_orders(
                    &scenario,
                    record,
                    angle,
                    baseline.as_ref(),
                    &settings,
                    signal,
                )?),
                _ => Report::Frequency(diagnose_record(
                    &scenario,
                    record,
                    baseline.as_ref(),
                    &settings,
                    signal,
                )?),
            };
            (report, format!("{} — {signal}", scenario_path.display()))
        }
        [record_path] => {
            let geometry = measurement_geometry(&args)?;
            let shaft = match (&args.speed_column, &args.angle_column) {
                (Some(name), _) => Some(ShaftColumn::Speed(name)),
                (_, Some(name)) => Some(ShaftColumn::Angle {
                    name,
                    required: true,
                }),
                _ => None,
            };
            let constant = args.bearing.speed_rad_s();
            let file = read(&args, record_path, shaft, constant)?;
            let baseline = match &args.baseline {
                Some(path) => Some(read(&args, path, None, None)?.measurement),
                None => None,
            };
            let m = &file.measurement;
            let report = if args.orders {
                diagnose_measured_orders(m, &geometry, baseline.as_ref(), &settings)
                    .map(Report::Orders)
            } else {
                diagnose_measured(m, &geometry, baseline.as_ref(), &settings).map(Report::Frequency)
            }
            .map_err(|e| match e {
                MeasuredError::Input(e) => input_failure(&e, &args),
                other => Failure::Runtime(other.to_string()),
            })?;
            (report, format!("{} — {signal}", record_path.display()))
        }
        _ => unreachable!("clap takes one or two files"),
    };
    print_line(&match &report {
        Report::Frequency(analysis) if args.json => pretty(&diagnosis_json(analysis, signal)),
        Report::Frequency(analysis) => summary(analysis, signal),
        Report::Orders(analysis) if args.json => pretty(&orders_json(analysis, signal)),
        Report::Orders(analysis) => orders_summary(analysis, signal),
    })?;
    if let (Some(path), Report::Frequency(analysis)) = (&args.plot, &report) {
        plot::file::write(path, analysis, &title, &args.unit)?;
    }
    Ok(())
}

/// Reads `path` once with the options of `args`.
fn read(
    args: &Args,
    path: &Path,
    shaft: Option<ShaftColumn<'_>>,
    constant_speed: Option<f64>,
) -> Result<RecordFile, Failure> {
    let options = RecordOptions {
        signal: &args.signal,
        time_column: args.time_column.as_deref(),
        sample_rate_hz: args.sample_rate,
        unit: &args.unit,
        shaft,
        constant_speed,
    };
    read_record(path, &options).map_err(|e| match e {
        RecordFileError::Input(input) => input_failure(&input, args),
        other => Failure::Runtime(other.to_string()),
    })
}

/// The healthy baseline of a simulated record, when given, checked and cut
/// to the record's length.
fn read_baseline(
    args: &Args,
    record: &Measurement,
) -> Result<Option<bearing_rotor_diagnosis::Record>, Failure> {
    let Some(path) = &args.baseline else {
        return Ok(None);
    };
    let baseline = read(args, path, None, None)?.measurement;
    record
        .baseline_for(&baseline)
        .map(Some)
        .map_err(|e| input_failure(&e, args))
}

/// Refuses a simulated record that its scenario cannot have produced, and
/// a Parquet result that carries another scenario.
fn check_simulated(scenario: &Scenario, file: &RecordFile, path: &Path) -> Result<(), Failure> {
    let refuse = |e: &dyn std::fmt::Display| {
        Failure::Runtime(format!(
            "{}: {e}; diagnose a record with the scenario it was simulated from",
            path.display()
        ))
    };
    if let Some(json) = &file.scenario_json {
        if let Ok(recorded) = Scenario::parse(json) {
            check_same_scenario(&recorded, scenario).map_err(|e| refuse(&e))?;
        }
    }
    check_record_matches(scenario, &file.measurement).map_err(|e| refuse(&e))
}

/// An input error as the command line says it: the option, the value as
/// given, what is wrong, and a hint for a speed in the wrong unit.
fn input_message(e: &InputError, args: &Args) -> String {
    let problem = &e.problem;
    let speed_hint = matches!(
        problem,
        Problem::FaultsAboveNyquist { .. } | Problem::FaultsBelowResolution { .. }
    );
    match e.field {
        Field::Speed => match (args.bearing.rpm, args.bearing.speed) {
            (Some(rpm), None) => {
                let hint = if speed_hint {
                    "; is the speed in rpm?"
                } else {
                    ""
                };
                format!("--rpm {rpm} ({:.4} rad/s): {problem}{hint}", e.value)
            }
            _ => {
                let hint = if speed_hint {
                    "; --speed is in rad/s (rpm × 2π/60): for a speed in rpm use --rpm"
                } else {
                    ""
                };
                format!("--speed {}: {problem}{hint}", e.value)
            }
        },
        Field::ContactAngle => format!(
            "--contact-angle {}: {problem}",
            args.bearing.contact_angle.unwrap_or(e.value.to_degrees())
        ),
        Field::SpeedSignal => format!(
            "--speed-column {}: {problem}",
            args.speed_column.as_deref().unwrap_or("")
        ),
        Field::ShaftAngle => match &args.angle_column {
            Some(name) => format!("--angle-column {name}: {problem}"),
            None => format!("the {ANGLE_COLUMN} column: {problem}"),
        },
        Field::Baseline => format!(
            "--baseline {}: {problem}",
            args.baseline.as_deref().unwrap_or(Path::new("")).display()
        ),
        field => format!("{} {}: {problem}", flag(field), e.value),
    }
}

/// An input error as a failure: a usage error for a value given as an
/// option, a runtime failure for a column or file that does not fit.
fn input_failure(e: &InputError, args: &Args) -> Failure {
    let message = input_message(e, args);
    match e.field {
        Field::SpeedSignal | Field::ShaftAngle | Field::Baseline => Failure::Runtime(message),
        _ => Failure::Usage(message),
    }
}

/// With a scenario the geometry and speed are the scenario's.
fn refuse_measurement_options(args: &Args) -> Result<(), Failure> {
    let mut given = args.bearing.given();
    given.extend(
        [
            ("--speed-column", args.speed_column.is_some()),
            ("--angle-column", args.angle_column.is_some()),
            ("--time-column", args.time_column.is_some()),
        ]
        .into_iter()
        .filter_map(|(name, set)| set.then_some(name)),
    );
    if given.is_empty() {
        Ok(())
    } else {
        Err(Failure::Usage(format!(
            "{} describe a measured record: give them without a scenario (the scenario gives the geometry and the speed)",
            given.join(", ")
        )))
    }
}

/// The bearing's geometry from the options, checked; a missing option is
/// named.
fn measurement_geometry(args: &Args) -> Result<Geometry, Failure> {
    let mut missing = args.bearing.missing_geometry();
    if args.bearing.speed_rad_s().is_none()
        && args.speed_column.is_none()
        && args.angle_column.is_none()
    {
        missing.push("one of --speed RAD_S, --rpm RPM, --speed-column NAME, --angle-column NAME");
    }
    if !missing.is_empty() {
        return Err(Failure::Usage(format!(
            "a record without a scenario is a measurement: it needs {}",
            missing.join(", ")
        )));
    }
    args.bearing
        .geometry()
        .checked()
        .map_err(|e| input_failure(&e, args))
}

fn pretty(value: &serde_json::Value) -> String {
    serde_json::to_string_pretty(value).expect("a report is valid JSON")
}
