//! One signal of a record file, with its time base and the columns sampled
//! with it (a speed or angle column): the one reader behind every
//! diagnosis of a file. CSV and Parquet by column name, MATLAB `.mat` by
//! variable name.
//!
//! The time base is the file's time column, or the sample rate the caller
//! gives for a file that has none (a one-column CSV, a `.mat` file of bare
//! signals). A file read without a time column whose only column is the
//! signal is refused rather than read with the signal as time.

use std::path::Path;

use super::{csv_reader, mat_file, parquet_file, Format, Problem, ReadError};

/// What to read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignalRequest<'a> {
    /// The column (or `.mat` variable) to diagnose.
    pub signal: &'a str,
    /// The time column: `None` for `time`, or else the first column, of a
    /// CSV or Parquet file.
    pub time_column: Option<&'a str>,
    /// The sample rate [Hz] of a file without a time column (no time
    /// column is read then).
    pub sample_rate_hz: Option<f64>,
    /// A column sampled with the signal (a shaft speed or angle).
    pub companion: Option<&'a str>,
    /// Whether a file without the companion is read without it (instead
    /// of being refused).
    pub companion_optional: bool,
}

/// How the samples are placed in time.
#[derive(Debug, Clone, PartialEq)]
pub enum TimeBase {
    /// The file's time column and the precision each value was written
    /// with (see [`super::ResultColumns::time_quantum`]).
    Column { time: Vec<f64>, quantum: Vec<f64> },
    /// The sample rate the caller gave [Hz].
    Rate(f64),
}

/// What [`read_signal`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalColumns {
    pub time_base: TimeBase,
    pub signal: Vec<f64>,
    /// The companion column, when asked for.
    pub companion: Option<Vec<f64>>,
    /// The scenario a Parquet result file carries in its metadata (JSON).
    pub scenario_json: Option<String>,
}

/// Whether `path` is a `.mat` file (by its extension).
pub fn is_mat(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("mat"))
}

/// Reads the signal (and companion) of `request` from a CSV, Parquet or
/// `.mat` file, by its extension.
pub fn read_signal(path: &Path, request: &SignalRequest<'_>) -> Result<SignalColumns, ReadError> {
    if is_mat(path) {
        return read_mat(path, request);
    }
    let format = Format::of(path).map_err(|_| {
        ReadError::new(
            path,
            Problem::Extension {
                expected: ".csv, .parquet or .mat",
            },
        )
    })?;
    let companion = match request.companion {
        Some(name) if request.companion_optional => {
            let names = match format {
                Format::Csv => csv_reader::header(path)?,
                Format::Parquet => parquet_file::column_names(path)?,
            };
            names.iter().any(|n| n == name).then_some(name)
        }
        other => other,
    };
    let mut wanted = vec![request.signal];
    wanted.extend(companion);
    let (time_base, mut columns) = match request.sample_rate_hz {
        Some(rate) => {
            // Without a time column: the first wanted column stands in
            // for time, and is not used as such.
            let read = super::read_file_timed(path, Some(request.signal), &wanted)?;
            (TimeBase::Rate(rate), read.columns)
        }
        None => {
            let read = super::read_file_timed(path, request.time_column, &wanted)?;
            if read.time == read.columns[0] && request.time_column != Some(request.signal) {
                return Err(ReadError::new(
                    path,
                    Problem::SignalAsTime {
                        signal: request.signal.to_string(),
                    },
                ));
            }
            (
                TimeBase::Column {
                    time: read.time,
                    quantum: read.time_quantum,
                },
                read.columns,
            )
        }
    };
    let companion = companion.map(|_| columns.remove(1));
    let signal = columns.remove(0);
    let scenario_json = match format {
        Format::Parquet => parquet_file::read_metadata(path)?
            .into_iter()
            .find(|(key, _)| key == "bearing_rotor.scenario")
            .map(|(_, value)| value),
        Format::Csv => None,
    };
    Ok(SignalColumns {
        time_base,
        signal,
        companion,
        scenario_json,
    })
}

/// A `.mat` file's variables: the signal, the companion, and the time
/// variable when named (else the sample rate must be given).
fn read_mat(path: &Path, request: &SignalRequest<'_>) -> Result<SignalColumns, ReadError> {
    let mat = mat_file::open(path)?;
    let signal = mat_file::vector(&mat, path, request.signal)?;
    let companion = match request.companion {
        Some(name) if request.companion_optional && mat.find_by_name(name).is_none() => None,
        Some(name) => Some(mat_file::vector(&mat, path, name)?),
        None => None,
    };
    let time_base = match (request.sample_rate_hz, request.time_column) {
        (Some(rate), _) => TimeBase::Rate(rate),
        (None, Some(name)) => {
            let time = mat_file::vector(&mat, path, name)?;
            TimeBase::Column {
                quantum: vec![0.0; time.len()],
                time,
            }
        }
        (None, None) => {
            return Err(ReadError::new(
                path,
                Problem::MatWithoutTime {
                    variables: mat_file::names(&mat),
                },
            ))
        }
    };
    Ok(SignalColumns {
        time_base,
        signal,
        companion,
        scenario_json: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request(signal: &str) -> SignalRequest<'_> {
        SignalRequest {
            signal,
            time_column: None,
            sample_rate_hz: None,
            companion: None,
            companion_optional: false,
        }
    }

    #[test]
    fn a_one_column_csv_needs_a_sample_rate() {
        let dir = std::env::temp_dir().join(format!("signal_file_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("one.csv");
        std::fs::write(&path, "acc\n0.5\n-0.25\n0.125\n").unwrap();
        let e = read_signal(&path, &request("acc")).unwrap_err().to_string();
        assert!(
            e.contains("no time column") && e.contains("sample rate"),
            "{e}"
        );
        let read = read_signal(
            &path,
            &SignalRequest {
                sample_rate_hz: Some(1000.0),
                ..request("acc")
            },
        )
        .unwrap();
        assert_eq!(read.time_base, TimeBase::Rate(1000.0));
        assert_eq!(read.signal, vec![0.5, -0.25, 0.125]);
        let e = read_signal(&dir.join("x.txt"), &request("acc"))
            .unwrap_err()
            .to_string();
        assert!(e.contains(".mat"), "{e}");
    }

    #[test]
    fn a_mat_variable_is_read_with_the_given_rate() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/small_v5.mat");
        let e = read_signal(&path, &request("X001_DE_time"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("sample rate") && e.contains("X001_DE_time"),
            "{e}"
        );
        let read = read_signal(
            &path,
            &SignalRequest {
                sample_rate_hz: Some(12_000.0),
                ..request("X001_DE_time")
            },
        )
        .unwrap();
        assert_eq!(read.signal.len(), 12_000);
        assert!(read.signal.iter().all(|x| x.is_finite()));
        let e = read_signal(&path, &request("X001_FE"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("no variable 'X001_FE'") && e.contains("X001RPM"),
            "{e}"
        );
    }
}
