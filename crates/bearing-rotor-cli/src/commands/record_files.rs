//! Reading the signals to diagnose from result files (the `simulate`
//! command's CSV or Parquet, fmpy's CSV, or any CSV or Parquet file of a
//! measurement with a time column) as checked records.

use std::path::Path;

use bearing_rotor_diagnosis::order_report::ANGLE_COLUMN;
use bearing_rotor_diagnosis::Record;
use bearing_rotor_scenario::results;

/// Reads `signal` (with the time from `time_column`, default `time` or the
/// first column) from a result file as a checked record.
pub fn read_record(path: &Path, time_column: Option<&str>, signal: &str) -> Result<Record, String> {
    let columns = results::read_file_timed(path, time_column, &[signal])?;
    Record::from_time_series(&columns.time, &columns.time_quantum, &columns.columns[0])
        .map_err(|e| format!("{}: column '{signal}': {e}", path.display()))
}

/// Reads the finite values of `column`, sample by sample with the signal.
pub fn read_column(
    path: &Path,
    time_column: Option<&str>,
    column: &str,
) -> Result<Vec<f64>, String> {
    let values = results::read_file_timed(path, time_column, &[column])?
        .columns
        .remove(0);
    if let Some(row) = values.iter().position(|a| !a.is_finite()) {
        return Err(format!(
            "{}: column '{column}' is NaN or infinite in data row {row}",
            path.display()
        ));
    }
    Ok(values)
}

/// Reads `signal` and the shaft angle (the `shaft.angle` tachometer of a
/// simulation) from a result file.
pub fn read_with_angle(path: &Path, signal: &str) -> Result<(Record, Vec<f64>), String> {
    let record = read_record(path, None, signal)?;
    let angle = read_column(path, None, ANGLE_COLUMN).map_err(|e| {
        if e.contains("no column") {
            format!("--orders needs the tachometer column '{ANGLE_COLUMN}': {e}")
        } else {
            e
        }
    })?;
    Ok((record, angle))
}
