//! Result files: the `time` column and one float64 column per signal.
//!
//! * [`csv_writer`] and [`csv_reader`]: CSV, every number in its shortest
//!   round-trip form, so that it parses back to the same f64;
//! * [`parquet_file`]: Apache Parquet (snappy), with the scenario and the
//!   model's GUID in the file's key-value metadata;
//! * [`sink`]: the writers behind one interface ([`ResultSink`]), and
//!   [`sink::Pipelined`], which formats and writes on a thread of its own
//!   while the simulation goes on;
//! * [`float_text`]: the number formatting of the CSV;
//! * [`mat_file`]: MATLAB level-5 `.mat` files (read only);
//! * [`signal_file`]: one signal to diagnose, with its time base, from
//!   any of these;
//! * [`read_error`]: why a file was not read.
//!
//! [`ResultColumns`] is what a reader returns.

pub mod csv_reader;
pub mod csv_writer;
pub mod float_text;
pub mod mat_file;
pub mod parquet_file;
pub mod read_error;
pub mod signal_file;
pub mod sink;

pub use read_error::{Problem, ReadError};
pub use sink::{ResultSink, SinkError};

use std::path::Path;

/// The time column, its per-row rounding quantum, and the requested columns.
#[derive(Debug, Clone, PartialEq)]
pub struct ResultColumns {
    pub time: Vec<f64>,
    /// The resolution of each written time value [s]: one unit in the last
    /// significant digit of the column's precision; 0 for t = 0 and for
    /// exact (binary) files.
    pub time_quantum: Vec<f64>,
    /// The requested columns, in the order asked for.
    pub columns: Vec<Vec<f64>>,
}

/// The format of a result file, by its extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Csv,
    Parquet,
}

impl Format {
    /// `.csv` or `.parquet` (also `.pq`); anything else is refused with the
    /// extensions there are.
    pub fn of(path: &Path) -> Result<Format, ReadError> {
        match path.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("csv") => Ok(Format::Csv),
            Some(e) if e.eq_ignore_ascii_case("parquet") || e.eq_ignore_ascii_case("pq") => {
                Ok(Format::Parquet)
            }
            _ => Err(ReadError::new(
                path,
                Problem::Extension {
                    expected: ".csv or .parquet",
                },
            )),
        }
    }
}

/// Reads the time column and the columns named in `wanted` from a result
/// file, CSV or Parquet by its extension.
pub fn read_file(path: &Path, wanted: &[&str]) -> Result<ResultColumns, ReadError> {
    read_file_timed(path, None, wanted)
}

/// [`read_file`] with the time in the column named `time_column` (when
/// given; otherwise `time`, or the first column).
pub fn read_file_timed(
    path: &Path,
    time_column: Option<&str>,
    wanted: &[&str],
) -> Result<ResultColumns, ReadError> {
    match Format::of(path)? {
        Format::Csv => csv_reader::read_file_timed(path, time_column, wanted),
        Format::Parquet => parquet_file::read_file_timed(path, time_column, wanted),
    }
}

/// The key-value metadata a result file carries: the scenario that made it
/// (JSON) and the model's GUID and version.
pub fn metadata(scenario_json: &str) -> Vec<(String, String)> {
    vec![
        (
            "bearing_rotor.scenario".to_string(),
            scenario_json.to_string(),
        ),
        (
            "bearing_rotor.guid".to_string(),
            bearing_rotor::generated::GUID.to_string(),
        ),
        (
            "bearing_rotor.version".to_string(),
            env!("CARGO_PKG_VERSION").to_string(),
        ),
    ]
}
