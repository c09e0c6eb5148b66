//! Writing result CSV: a header `time,name,…` and one row per sample, the
//! time as plain decimal and every signal in exponent form, each the
//! shortest text that parses back to the same f64 ([`super::float_text`]).

use std::io::Write;

use super::float_text::{push_exponential, push_plain};
use super::sink::{ResultSink, SinkError};

/// A CSV result file being written to `out` (buffer it: rows are written
/// one `write_all` each).
pub struct CsvWriter<W: Write> {
    out: W,
    line: Vec<u8>,
    numbers: ryu::Buffer,
    columns: usize,
}

impl<W: Write> CsvWriter<W> {
    /// Writes the header: `time` and the `names` of the signals.
    pub fn new(mut out: W, names: &[&str]) -> Result<CsvWriter<W>, SinkError> {
        let mut header = String::from("time");
        for name in names {
            header.push(',');
            header.push_str(name);
        }
        header.push('\n');
        out.write_all(header.as_bytes()).map_err(SinkError::io)?;
        Ok(CsvWriter {
            out,
            line: Vec::with_capacity(32 * (names.len() + 1)),
            numbers: ryu::Buffer::new(),
            columns: names.len(),
        })
    }
}

impl<W: Write + Send> ResultSink for CsvWriter<W> {
    fn push(&mut self, time: f64, values: &[f64]) -> Result<(), SinkError> {
        debug_assert_eq!(values.len(), self.columns);
        self.line.clear();
        push_plain(&mut self.line, time, &mut self.numbers);
        for &value in values {
            self.line.push(b',');
            push_exponential(&mut self.line, value, &mut self.numbers);
        }
        self.line.push(b'\n');
        self.out.write_all(&self.line).map_err(SinkError::io)
    }

    fn finish(mut self: Box<Self>) -> Result<(), SinkError> {
        self.out.flush().map_err(SinkError::io)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_the_header_then_time_and_values() {
        let mut bytes = Vec::new();
        let mut writer = Box::new(CsvWriter::new(&mut bytes, &["a", "b"]).unwrap());
        writer.push(0.0, &[1.0, -1.5e-3]).unwrap();
        writer.push(2e-5, &[0.0, 3e2]).unwrap();
        writer.finish().unwrap();
        assert_eq!(
            String::from_utf8(bytes).unwrap(),
            "time,a,b\n0,1e0,-1.5e-3\n0.00002,0e0,3e2\n"
        );
    }
}
