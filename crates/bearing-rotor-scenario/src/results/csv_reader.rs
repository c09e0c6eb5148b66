//! Reading simulation results from CSV: the `simulate` command's files
//! (header `time,name,…`, values in Rust's shortest round-trip form) and
//! fmpy's `write_csv` files (every name in double quotes, values printed
//! with `%g`, i.e. six significant digits).
//!
//! Only the requested columns are kept. The precision the time column was
//! written with is returned too, so that the caller can tell rounding from
//! non-uniform sampling (the diagnosis's `Record::from_time_series`).

use std::io::BufRead;

use super::{Problem, ReadError, ResultColumns};

/// Splits a CSV line into fields, removing surrounding double quotes
/// (and un-doubling `""` inside them) and surrounding spaces.
fn fields(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(std::mem::take(&mut field).trim().to_string()),
            _ => field.push(c),
        }
    }
    out.push(field.trim().to_string());
    out
}

/// Significant digits of a number as written ("1.23450e-3" has 6).
fn significant_digits(text: &str) -> usize {
    let mantissa = text
        .trim_start_matches(['+', '-'])
        .split(['e', 'E'])
        .next()
        .unwrap_or("");
    mantissa
        .chars()
        .filter(|c| c.is_ascii_digit())
        .skip_while(|&c| c == '0')
        .count()
}

/// Reads the time column and the columns named in `wanted` from CSV text.
/// The time column is the one named `time`, or else the first column.
///
/// Errors say what to fix: a missing column lists the columns the file has.
pub fn read_columns(reader: impl BufRead, wanted: &[&str]) -> Result<ResultColumns, Problem> {
    read_columns_timed(reader, None, wanted)
}

/// [`read_columns`] with the time in the column named `time_column` (when
/// given; a file without it is refused naming the columns it has).
pub fn read_columns_timed(
    reader: impl BufRead,
    time_column: Option<&str>,
    wanted: &[&str],
) -> Result<ResultColumns, Problem> {
    let mut lines = reader.lines().enumerate();
    let header = loop {
        match lines.next() {
            None => return Err(Problem::Empty),
            Some((_, line)) => {
                let line = line.map_err(Problem::Io)?;
                if !line.trim().is_empty() {
                    break fields(&line);
                }
            }
        }
    };
    let time_index = match time_column {
        None => header.iter().position(|h| h == "time").unwrap_or(0),
        Some(name) => {
            header
                .iter()
                .position(|h| h == name)
                .ok_or_else(|| Problem::NoTimeColumn {
                    name: name.to_string(),
                    columns: header.clone(),
                })?
        }
    };
    let mut indices = Vec::new();
    for name in wanted {
        let index = header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| Problem::NoColumn {
                name: name.to_string(),
                columns: header.clone(),
            })?;
        indices.push(index);
    }
    let mut time = Vec::new();
    let mut time_digits = 0;
    let mut columns = vec![Vec::new(); wanted.len()];
    for (number, line) in lines {
        let line = line.map_err(Problem::Io)?;
        if line.trim().is_empty() {
            continue;
        }
        let row = fields(&line);
        if row.len() != header.len() {
            return Err(Problem::FieldCount {
                line: number + 1,
                found: row.len(),
                expected: header.len(),
            });
        }
        let parse = |index: usize| -> Result<f64, Problem> {
            row[index].parse::<f64>().map_err(|_| Problem::NotANumber {
                line: number + 1,
                column: header[index].clone(),
                text: row[index].clone(),
            })
        };
        time.push(parse(time_index)?);
        time_digits = time_digits.max(significant_digits(&row[time_index]));
        for (column, &index) in columns.iter_mut().zip(&indices) {
            column.push(parse(index)?);
        }
    }
    let time_quantum = time
        .iter()
        .map(|&t| {
            if t == 0.0 || !t.is_finite() {
                0.0
            } else {
                10f64.powi(t.abs().log10().floor() as i32 + 1 - time_digits.max(1) as i32)
            }
        })
        .collect();
    Ok(ResultColumns {
        time,
        time_quantum,
        columns,
    })
}

/// The column names of a CSV file's header.
pub fn header(path: &std::path::Path) -> Result<Vec<String>, ReadError> {
    let file = std::fs::File::open(path).map_err(|e| ReadError::new(path, Problem::Open(e)))?;
    for line in std::io::BufReader::new(file).lines() {
        let line = line.map_err(|e| ReadError::new(path, Problem::Io(e)))?;
        if !line.trim().is_empty() {
            return Ok(fields(&line));
        }
    }
    Ok(Vec::new())
}

/// Reads columns from a CSV file with the time in `time_column` (see
/// [`read_columns_timed`]).
pub fn read_file_timed(
    path: &std::path::Path,
    time_column: Option<&str>,
    wanted: &[&str],
) -> Result<ResultColumns, ReadError> {
    let file = std::fs::File::open(path).map_err(|e| ReadError::new(path, Problem::Open(e)))?;
    read_columns_timed(std::io::BufReader::new(file), time_column, wanted)
        .map_err(|problem| ReadError::new(path, problem))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_cli_format() {
        let text = "time,a,resonator1.ay\n0,1e0,0e0\n0.00002,2e0,-1.5e-3\n";
        let r = read_columns(text.as_bytes(), &["resonator1.ay"]).unwrap();
        assert_eq!(r.time, vec![0.0, 2e-5]);
        assert_eq!(r.columns, vec![vec![0.0, -1.5e-3]]);
        assert_eq!(r.time_quantum[0], 0.0);
        assert!((r.time_quantum[1] - 1e-5).abs() < 1e-20);
    }

    #[test]
    fn reads_fmpys_quoted_header_and_g_format() {
        let text = "\"time\",\"resonator1.ay\",\"rotor.x\"\n10,0.5,1\n10.0001,-0.25,2\n";
        let r = read_columns(text.as_bytes(), &["rotor.x", "resonator1.ay"]).unwrap();
        assert_eq!(r.columns, vec![vec![1.0, 2.0], vec![0.5, -0.25]]);
        // Six significant digits: 10.0001 is known to 1e-4 s.
        assert!((r.time_quantum[1] - 1e-4).abs() < 1e-18);
    }

    #[test]
    fn a_missing_column_names_the_columns_there_are() {
        let e = read_columns("time,x\n0,1\n".as_bytes(), &["resonator2.ay"])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("no column 'resonator2.ay'") && e.contains("time, x"),
            "{e}"
        );
        let e = read_columns("time,x\n0,abc\n".as_bytes(), &["x"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2") && e.contains("abc"), "{e}");
    }
}
