//! Reading the signals to diagnose from result files (the `simulate`
//! command's CSV or Parquet, or fmpy's CSV) as checked records.

use std::path::Path;

use bearing_rotor_diagnosis::order_report::ANGLE_COLUMN;
use bearing_rotor_diagnosis::Record;
use bearing_rotor_scenario::results;

/// Reads `signal` from a result file (CSV or Parquet) as a checked record.
pub fn read_record(path: &Path, signal: &str) -> Result<Record, String> {
    let columns = results::read_file(path, &[signal])?;
    Record::from_time_series(&columns.time, &columns.time_quantum, &columns.columns[0])
        .map_err(|e| format!("{}: column '{signal}': {e}", path.display()))
}

/// Reads `signal` and the shaft angle (the tachometer) from a result file.
pub fn read_with_angle(path: &Path, signal: &str) -> Result<(Record, Vec<f64>), String> {
    let record = read_record(path, signal)?;
    let angle = results::read_file(path, &[ANGLE_COLUMN])
        .map_err(|e| {
            format!(
                "--orders needs the tachometer column '{ANGLE_COLUMN}' in {}: {e}",
                path.display()
            )
        })?
        .columns
        .remove(0);
    if let Some(row) = angle.iter().position(|a| !a.is_finite()) {
        return Err(format!(
            "{}: column '{ANGLE_COLUMN}' is NaN or infinite in data row {row}",
            path.display()
        ));
    }
    Ok((record, angle))
}
