//! Reading numeric variables from MATLAB `.mat` files (level 5, the format
//! the public bearing data sets ship in), with the `matfile` crate.
//!
//! A variable is a vector (n × 1 or 1 × n); integer and single-precision
//! arrays are widened to f64; complex arrays are refused.

use std::fs::File;
use std::io::BufReader;
use std::path::Path;

use matfile::{MatFile, NumericData};

/// The `.mat` file at `path`, parsed.
pub fn open(path: &Path) -> Result<MatFile, String> {
    let file = File::open(path).map_err(|e| format!("cannot open {}: {e}", path.display()))?;
    MatFile::parse(BufReader::new(file)).map_err(|e| {
        format!(
            "{}: not a readable MATLAB level-5 .mat file ({e}); files saved with -v7.3 are HDF5: \
             save them with -v7 or export the signal to CSV",
            path.display()
        )
    })
}

/// The names of the variables in `mat`, for messages.
pub fn names(mat: &MatFile) -> String {
    mat.arrays()
        .iter()
        .map(|a| a.name())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The values of vector variable `name` of the file at `path`, as f64.
pub fn vector(mat: &MatFile, path: &Path, name: &str) -> Result<Vec<f64>, String> {
    let array = mat.find_by_name(name).ok_or_else(|| {
        format!(
            "{}: the file has no variable '{name}'; its variables are: {}",
            path.display(),
            names(mat)
        )
    })?;
    let size = array.size();
    let non_singleton = size.iter().filter(|&&n| n > 1).count();
    if non_singleton > 1 {
        return Err(format!(
            "{}: variable '{name}' is a {} array: expected a vector (one signal)",
            path.display(),
            size.iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(" × ")
        ));
    }
    fn widen<T: Copy + Into<f64>>(real: &[T]) -> Vec<f64> {
        real.iter().map(|&x| x.into()).collect()
    }
    let complex = || format!("{}: variable '{name}' is complex", path.display());
    Ok(match array.data() {
        NumericData::Double { real, imag: None } => real.clone(),
        NumericData::Single { real, imag: None } => widen(real),
        NumericData::Int8 { real, imag: None } => widen(real),
        NumericData::UInt8 { real, imag: None } => widen(real),
        NumericData::Int16 { real, imag: None } => widen(real),
        NumericData::UInt16 { real, imag: None } => widen(real),
        NumericData::Int32 { real, imag: None } => widen(real),
        NumericData::UInt32 { real, imag: None } => widen(real),
        NumericData::Int64 { real, imag: None } => real.iter().map(|&x| x as f64).collect(),
        NumericData::UInt64 { real, imag: None } => real.iter().map(|&x| x as f64).collect(),
        _ => return Err(complex()),
    })
}
