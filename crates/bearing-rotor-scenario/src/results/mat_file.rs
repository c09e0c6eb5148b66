//! Reading numeric variables from MATLAB `.mat` files (level 5, the format
//! the public bearing data sets ship in), with the `matfile` crate.
//!
//! A variable is a vector (n × 1 or 1 × n); integer and single-precision
//! arrays are widened to f64; complex arrays are refused.

use std::fs::File;
use std::io::BufReader;
use std::path::Path;

use matfile::{MatFile, NumericData};

use super::{Problem, ReadError};

/// The `.mat` file at `path`, parsed.
pub fn open(path: &Path) -> Result<MatFile, ReadError> {
    let file = File::open(path).map_err(|e| ReadError::new(path, Problem::Open(e)))?;
    MatFile::parse(BufReader::new(file)).map_err(|e| {
        ReadError::new(
            path,
            Problem::NotMat {
                reason: e.to_string(),
            },
        )
    })
}

/// The names of the variables in `mat`, for messages.
pub fn names(mat: &MatFile) -> Vec<String> {
    mat.arrays().iter().map(|a| a.name().to_string()).collect()
}

/// The values of vector variable `name` of the file at `path`, as f64.
pub fn vector(mat: &MatFile, path: &Path, name: &str) -> Result<Vec<f64>, ReadError> {
    let refuse = |problem| ReadError::new(path, problem);
    let array = mat.find_by_name(name).ok_or_else(|| {
        refuse(Problem::NoVariable {
            name: name.to_string(),
            variables: names(mat),
        })
    })?;
    let size = array.size();
    let non_singleton = size.iter().filter(|&&n| n > 1).count();
    if non_singleton > 1 {
        return Err(refuse(Problem::NotAVector {
            name: name.to_string(),
            size: size.to_vec(),
        }));
    }
    fn widen<T: Copy + Into<f64>>(real: &[T]) -> Vec<f64> {
        real.iter().map(|&x| x.into()).collect()
    }
    let complex = || {
        refuse(Problem::Complex {
            name: name.to_string(),
        })
    };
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
