//! Why a result or record file was not read: the file, and what in it
//! (the column, the variable, the line) was wrong. Each front end phrases
//! its message from these; `Display` gives the command line's.

use std::path::{Path, PathBuf};

/// A file that could not be read, and why.
#[derive(Debug, thiserror::Error)]
#[error("{}: {problem}", path.display())]
pub struct ReadError {
    pub path: PathBuf,
    pub problem: Problem,
}

impl ReadError {
    pub fn new(path: &Path, problem: Problem) -> ReadError {
        ReadError {
            path: path.to_path_buf(),
            problem,
        }
    }
}

/// What was wrong with the file.
#[derive(Debug, thiserror::Error)]
pub enum Problem {
    /// The extension names no format this reader knows.
    #[error("the file name must end in {expected}")]
    Extension { expected: &'static str },
    #[error("cannot open the file: {0}")]
    Open(#[source] std::io::Error),
    #[error("cannot read the file: {0}")]
    Io(#[source] std::io::Error),
    /// A CSV file without a header line.
    #[error("the file is empty: expected a header line `time,…`")]
    Empty,
    #[error("the file has no time column '{name}'; its columns are: {}", .columns.join(", "))]
    NoTimeColumn { name: String, columns: Vec<String> },
    #[error("the file has no column '{name}'; its columns are: {}", .columns.join(", "))]
    NoColumn { name: String, columns: Vec<String> },
    /// A CSV row with another number of fields than the header.
    #[error("line {line}: {found} fields where the header has {expected}")]
    FieldCount {
        line: usize,
        found: usize,
        expected: usize,
    },
    #[error("line {line}: '{text}' in column '{column}' is not a number")]
    NotANumber {
        line: usize,
        column: String,
        text: String,
    },
    /// A Parquet column of another physical type.
    #[error("column '{column}' is not float64")]
    NotFloat64 { column: String },
    #[error("not a readable Parquet file: {0}")]
    Parquet(#[source] parquet::errors::ParquetError),
    /// What the `matfile` crate said about a file it could not parse.
    #[error(
        "not a readable MATLAB level-5 .mat file ({reason}); files saved with -v7.3 are HDF5: \
         save them with -v7 or export the signal to CSV"
    )]
    NotMat { reason: String },
    #[error("the file has no variable '{name}'; its variables are: {}", .variables.join(", "))]
    NoVariable {
        name: String,
        variables: Vec<String>,
    },
    #[error("variable '{name}' is a {} array: expected a vector (one signal)", shape(.size))]
    NotAVector { name: String, size: Vec<usize> },
    #[error("variable '{name}' is complex")]
    Complex { name: String },
    /// A file read for its time column whose first column is the signal.
    #[error(
        "the file has no time column (its first column is the signal '{signal}'): \
         give the sample rate"
    )]
    SignalAsTime { signal: String },
    #[error(
        "a .mat file has no time column by default: give the sample rate \
         (or name the time variable); its variables are: {}",
        .variables.join(", ")
    )]
    MatWithoutTime { variables: Vec<String> },
}

/// `4 × 2` for an array's size.
fn shape(size: &[usize]) -> String {
    size.iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(" × ")
}
