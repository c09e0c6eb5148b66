//! Result files in Apache Parquet: a `time` column and one float64 column
//! per signal (required, plain encoding, snappy pages), written one row
//! group at a time so that memory stays bounded however long the run, with
//! key-value metadata (the scenario, the model's GUID). pandas, polars,
//! pyarrow and DuckDB read them as they are.

use std::fs::File;
use std::io::Write;
use std::path::Path;
use std::sync::Arc;

use parquet::basic::{Compression, Repetition, Type as PhysicalType};
use parquet::column::reader::ColumnReader;
use parquet::data_type::DoubleType;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::{WriterProperties, WriterVersion};
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;

use super::sink::{ResultSink, SinkError};
use super::{Problem, ReadError, ResultColumns};

/// Rows per row group: 2^17 samples, about 1 MB per column.
const ROW_GROUP_ROWS: usize = 1 << 17;

/// A Parquet result file being written.
pub struct ParquetWriter<W: Write + Send> {
    writer: SerializedFileWriter<W>,
    /// `time`, then the signals: the current row group's values.
    columns: Vec<Vec<f64>>,
}

fn parquet_error(e: parquet::errors::ParquetError) -> SinkError {
    SinkError(format!("write failed: {e}"))
}

impl<W: Write + Send> ParquetWriter<W> {
    /// A file with the columns `time` and `names`, and `metadata` as its
    /// key-value metadata.
    pub fn new(
        out: W,
        names: &[&str],
        metadata: &[(String, String)],
    ) -> Result<ParquetWriter<W>, SinkError> {
        let fields = std::iter::once("time")
            .chain(names.iter().copied())
            .map(|name| {
                Type::primitive_type_builder(name, PhysicalType::DOUBLE)
                    .with_repetition(Repetition::REQUIRED)
                    .build()
                    .map(Arc::new)
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(parquet_error)?;
        let schema = Type::group_type_builder("result")
            .with_fields(fields)
            .build()
            .map_err(parquet_error)?;
        let key_values = metadata
            .iter()
            .map(|(k, v)| KeyValue::new(k.clone(), v.clone()))
            .collect();
        let properties = WriterProperties::builder()
            .set_writer_version(WriterVersion::PARQUET_1_0)
            .set_compression(Compression::SNAPPY)
            .set_dictionary_enabled(false)
            .set_created_by(format!("bearing-rotor {}", env!("CARGO_PKG_VERSION")))
            .set_key_value_metadata(Some(key_values))
            .build();
        let writer = SerializedFileWriter::new(out, Arc::new(schema), Arc::new(properties))
            .map_err(parquet_error)?;
        Ok(ParquetWriter {
            writer,
            columns: vec![Vec::with_capacity(ROW_GROUP_ROWS); names.len() + 1],
        })
    }

    fn write_row_group(&mut self) -> Result<(), SinkError> {
        if self.columns[0].is_empty() {
            return Ok(());
        }
        let mut group = self.writer.next_row_group().map_err(parquet_error)?;
        for values in &mut self.columns {
            let mut column = group
                .next_column()
                .map_err(parquet_error)?
                .expect("one column writer per schema column");
            column
                .typed::<DoubleType>()
                .write_batch(values, None, None)
                .map_err(parquet_error)?;
            column.close().map_err(parquet_error)?;
            values.clear();
        }
        group.close().map_err(parquet_error)?;
        Ok(())
    }
}

impl<W: Write + Send> ResultSink for ParquetWriter<W> {
    fn push(&mut self, time: f64, values: &[f64]) -> Result<(), SinkError> {
        debug_assert_eq!(values.len() + 1, self.columns.len());
        self.columns[0].push(time);
        for (column, &value) in self.columns[1..].iter_mut().zip(values) {
            column.push(value);
        }
        if self.columns[0].len() == ROW_GROUP_ROWS {
            self.write_row_group()?;
        }
        Ok(())
    }

    fn finish(mut self: Box<Self>) -> Result<(), SinkError> {
        self.write_row_group()?;
        self.writer.close().map_err(parquet_error)?;
        Ok(())
    }
}

/// Writes whole columns at once: `time` and `columns` (named `names`).
pub fn write_columns(
    path: &Path,
    names: &[&str],
    time: &[f64],
    columns: &[&[f64]],
    metadata: &[(String, String)],
) -> Result<(), SinkError> {
    let file = File::create(path)
        .map_err(|e| SinkError(format!("cannot create {}: {e}", path.display())))?;
    let mut writer = Box::new(ParquetWriter::new(
        std::io::BufWriter::new(file),
        names,
        metadata,
    )?);
    let mut row = vec![0.0; columns.len()];
    for (k, &t) in time.iter().enumerate() {
        for (slot, column) in row.iter_mut().zip(columns) {
            *slot = column[k];
        }
        writer.push(t, &row)?;
    }
    writer.finish()
}

/// Reads the time column (`time_column`, or `time`; a file without it is
/// refused naming its columns) and the columns named in `wanted` from a
/// Parquet result file (any file whose columns are float64). The values
/// are exact, so the time quantum is 0.
pub fn read_file_timed(
    path: &Path,
    time_column: Option<&str>,
    wanted: &[&str],
) -> Result<ResultColumns, ReadError> {
    let refuse = |problem| ReadError::new(path, problem);
    let in_file = |e| refuse(Problem::Parquet(e));
    let file = File::open(path).map_err(|e| refuse(Problem::Open(e)))?;
    let reader = SerializedFileReader::new(file).map_err(in_file)?;
    let schema = reader.metadata().file_metadata().schema_descr_ptr();
    let names: Vec<String> = schema
        .columns()
        .iter()
        .map(|c| c.name().to_string())
        .collect();
    let index_of = |name: &str| {
        names.iter().position(|n| n == name).ok_or_else(|| {
            refuse(Problem::NoColumn {
                name: name.to_string(),
                columns: names.clone(),
            })
        })
    };
    let time_index = match time_column {
        Some(name) => index_of(name)?,
        None => index_of("time").or_else(|e| if names.is_empty() { Err(e) } else { Ok(0) })?,
    };
    let indices = wanted
        .iter()
        .map(|name| index_of(name))
        .collect::<Result<Vec<_>, _>>()?;
    let rows = reader.metadata().file_metadata().num_rows() as usize;
    let mut read_column = |index: usize| -> Result<Vec<f64>, ReadError> {
        let mut values = Vec::with_capacity(rows);
        for g in 0..reader.num_row_groups() {
            let group = reader.get_row_group(g).map_err(in_file)?;
            let ColumnReader::DoubleColumnReader(mut column) =
                group.get_column_reader(index).map_err(in_file)?
            else {
                return Err(refuse(Problem::NotFloat64 {
                    column: names[index].clone(),
                }));
            };
            let group_rows = group.metadata().num_rows() as usize;
            let mut buffer = Vec::with_capacity(group_rows);
            while buffer.len() < group_rows {
                let (records, _, _) = column
                    .read_records(group_rows - buffer.len(), None, None, &mut buffer)
                    .map_err(in_file)?;
                if records == 0 {
                    break;
                }
            }
            values.extend_from_slice(&buffer);
        }
        Ok(values)
    };
    let time = read_column(time_index)?;
    let columns = indices
        .into_iter()
        .map(&mut read_column)
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ResultColumns {
        time_quantum: vec![0.0; time.len()],
        time,
        columns,
    })
}

/// The Parquet file at `path`, opened for reading.
fn open(path: &Path) -> Result<SerializedFileReader<File>, ReadError> {
    let file = File::open(path).map_err(|e| ReadError::new(path, Problem::Open(e)))?;
    SerializedFileReader::new(file).map_err(|e| ReadError::new(path, Problem::Parquet(e)))
}

/// The column names of a Parquet file.
pub fn column_names(path: &Path) -> Result<Vec<String>, ReadError> {
    let reader = open(path)?;
    let schema = reader.metadata().file_metadata().schema_descr_ptr();
    Ok(schema
        .columns()
        .iter()
        .map(|c| c.name().to_string())
        .collect())
}

/// The key-value metadata of a Parquet file.
pub fn read_metadata(path: &Path) -> Result<Vec<(String, String)>, ReadError> {
    let reader = open(path)?;
    Ok(reader
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .map(|kv| {
            kv.iter()
                .map(|e| (e.key.clone(), e.value.clone().unwrap_or_default()))
                .collect()
        })
        .unwrap_or_default())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_and_metadata_come_back_exactly() {
        let dir =
            std::env::temp_dir().join(format!("bearing-rotor-parquet-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("result.parquet");
        let n = ROW_GROUP_ROWS + 1234;
        let time: Vec<f64> = (0..n).map(|k| k as f64 / 50_000.0).collect();
        let a: Vec<f64> = (0..n).map(|k| (k as f64 * 0.37).sin() * 1e-3).collect();
        let b: Vec<f64> = (0..n)
            .map(|k| f64::from_bits(0x3FF0_0000_0000_0000 + k as u64))
            .collect();
        let metadata = vec![("bearing_rotor.guid".to_string(), "{abc}".to_string())];
        write_columns(&path, &["a", "b"], &time, &[&a, &b], &metadata).unwrap();
        let back = read_file_timed(&path, None, &["b", "a"]).unwrap();
        assert_eq!(back.time, time);
        assert_eq!(back.columns, vec![b, a]);
        assert!(back.time_quantum.iter().all(|&q| q == 0.0));
        assert_eq!(read_metadata(&path).unwrap(), metadata);
        let e = read_file_timed(&path, None, &["c"])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("no column 'c'") && e.contains("time, a, b"),
            "{e}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
