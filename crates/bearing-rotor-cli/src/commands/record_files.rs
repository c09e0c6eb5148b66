//! Reading the record to diagnose, once, into the diagnosis's one record
//! type ([`Measurement`]): from a result file (the `simulate` command's
//! CSV or Parquet, fmpy's CSV), a measurement's CSV or Parquet with or
//! without a time column, or a MATLAB `.mat` file.

use std::path::{Path, PathBuf};

use bearing_rotor_diagnosis::{Field, InputError, Measurement, Record, RecordError, Speed};
use bearing_rotor_scenario::results::signal_file::{read_signal, SignalRequest, TimeBase};
use bearing_rotor_scenario::results::ReadError;

/// A column read with the signal, and what it holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShaftColumn<'a> {
    /// The shaft speed [rad/s] at every sample.
    Speed(&'a str),
    /// The shaft angle [rad] at every sample; `required: false` reads a
    /// file without it as a record without a shaft angle.
    Angle { name: &'a str, required: bool },
}

/// How to read a record file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordOptions<'a> {
    pub signal: &'a str,
    pub time_column: Option<&'a str>,
    pub sample_rate_hz: Option<f64>,
    pub unit: &'a str,
    pub shaft: Option<ShaftColumn<'a>>,
    /// A constant shaft speed [rad/s] given with the record.
    pub constant_speed: Option<f64>,
}

/// A record as read: the measurement and, for a Parquet result, the
/// scenario the file carries (JSON).
pub struct RecordFile {
    pub measurement: Measurement,
    pub scenario_json: Option<String>,
}

/// Why a record file was not read.
#[derive(Debug, thiserror::Error)]
pub enum RecordFileError {
    /// The file, or the columns asked for.
    #[error(transparent)]
    Read(#[from] ReadError),
    /// The samples of the signal column cannot be analysed.
    #[error("{}: column '{column}': {error}", path.display())]
    Samples {
        path: PathBuf,
        column: String,
        error: RecordError,
    },
    /// A speed or angle column that does not fit the record, refused by
    /// [`Measurement::new`]: the caller names the option it came from.
    #[error(transparent)]
    Input(InputError),
}

/// Reads the signal (and the shaft column) of `path` once, checked.
pub fn read_record(
    path: &Path,
    options: &RecordOptions<'_>,
) -> Result<RecordFile, RecordFileError> {
    let (companion, optional) = match options.shaft {
        Some(ShaftColumn::Speed(name)) => (Some(name), false),
        Some(ShaftColumn::Angle { name, required }) => (Some(name), !required),
        None => (None, false),
    };
    let read = read_signal(
        path,
        &SignalRequest {
            signal: options.signal,
            time_column: options.time_column,
            sample_rate_hz: options.sample_rate_hz,
            companion,
            companion_optional: optional,
        },
    )?;
    let in_file = |error: RecordError| RecordFileError::Samples {
        path: path.to_path_buf(),
        column: options.signal.to_string(),
        error,
    };
    let record = match &read.time_base {
        TimeBase::Column { time, quantum } => {
            Record::from_time_series(time, quantum, &read.signal).map_err(in_file)?
        }
        TimeBase::Rate(rate) => Record::from_samples(read.signal, *rate, 0.0).map_err(in_file)?,
    };
    let speed = match (options.shaft, read.companion, options.constant_speed) {
        (Some(ShaftColumn::Speed(_)), Some(values), _) => Some(Speed::Signal(values)),
        (Some(ShaftColumn::Angle { .. }), Some(values), _) => Some(Speed::Angle(values)),
        (_, _, Some(w)) => Some(Speed::Constant(w)),
        _ => None,
    };
    let measurement =
        Measurement::new(record, options.unit, speed).map_err(RecordFileError::Input)?;
    Ok(RecordFile {
        measurement,
        scenario_json: read.scenario_json,
    })
}

/// The option a field of the diagnosis is given with on the command line.
pub fn flag(field: Field) -> &'static str {
    match field {
        Field::Balls => "--balls",
        Field::BallDiameter => "--ball-diameter",
        Field::PitchDiameter => "--pitch-diameter",
        Field::ContactAngle => "--contact-angle",
        Field::Speed => "--speed",
        Field::SpeedSignal => "--speed-column",
        Field::ShaftAngle => "--angle-column",
        Field::Baseline => "--baseline",
    }
}
