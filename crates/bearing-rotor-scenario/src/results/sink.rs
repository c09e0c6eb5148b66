//! Where a run's samples go: the writers of [`super::csv_writer`] and
//! [`super::parquet_file`] behind one interface, and [`Pipelined`], which
//! hands the samples in blocks to a thread that formats and writes them,
//! so that on a machine with a second core writing costs the simulation
//! next to nothing.

use std::fmt;
use std::sync::mpsc::{sync_channel, Receiver, SyncSender};
use std::thread::JoinHandle;

/// Why samples could not be written (the I/O error, such as a full disk).
#[derive(Debug, Clone, PartialEq)]
pub struct SinkError(pub String);

impl SinkError {
    pub fn io(e: impl fmt::Display) -> SinkError {
        SinkError(format!("write failed: {e}"))
    }
}

impl fmt::Display for SinkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SinkError {}

impl From<SinkError> for String {
    fn from(e: SinkError) -> String {
        e.0
    }
}

/// A result file being written, one sample (time and signal values, in the
/// order of the names it was created with) at a time.
pub trait ResultSink: Send {
    fn push(&mut self, time: f64, values: &[f64]) -> Result<(), SinkError>;
    /// Writes what is buffered and closes the file.
    fn finish(self: Box<Self>) -> Result<(), SinkError>;
}

/// Samples per block handed to the writer thread.
const BLOCK_ROWS: usize = 4096;
/// Blocks in flight: the simulation runs at most this far ahead of the
/// writer (a few MB), then waits for it.
const BLOCKS_IN_FLIGHT: usize = 4;

/// Samples, row after row.
struct Block {
    time: Vec<f64>,
    values: Vec<f64>,
}

/// A [`ResultSink`] run on a thread of its own: [`ResultSink::push`] only
/// copies the sample into a block; full blocks go to the writer thread.
/// A write error stops the writer and is returned by the next `push` or
/// by `finish`.
pub struct Pipelined {
    columns: usize,
    block: Block,
    to_writer: Option<SyncSender<Block>>,
    recycled: Receiver<Block>,
    writer: Option<JoinHandle<Result<(), SinkError>>>,
}

impl Pipelined {
    /// Starts the writer thread for `sink`, whose samples have `columns`
    /// values.
    pub fn new(sink: Box<dyn ResultSink>, columns: usize) -> Result<Pipelined, SinkError> {
        let (to_writer, from_main) = sync_channel::<Block>(BLOCKS_IN_FLIGHT);
        let (to_main, recycled) = sync_channel::<Block>(BLOCKS_IN_FLIGHT + 2);
        let writer = std::thread::Builder::new()
            .name("result-writer".into())
            .spawn(move || write_blocks(sink, columns, from_main, to_main))
            .map_err(|e| SinkError(format!("cannot start the writer thread: {e}")))?;
        Ok(Pipelined {
            columns,
            block: Block::with_capacity(columns),
            to_writer: Some(to_writer),
            recycled,
            writer: Some(writer),
        })
    }

    /// Hands the current block to the writer; on failure, its error.
    fn send_block(&mut self) -> Result<(), SinkError> {
        let next = self
            .recycled
            .try_recv()
            .unwrap_or_else(|_| Block::with_capacity(self.columns));
        let full = std::mem::replace(&mut self.block, next);
        let sender = self.to_writer.as_ref().expect("sending before finish");
        if sender.send(full).is_err() {
            // The writer stopped: it failed.
            return Err(self.join());
        }
        Ok(())
    }

    /// The writer's result once it has stopped.
    fn join(&mut self) -> SinkError {
        self.to_writer = None;
        match self.writer.take().map(JoinHandle::join) {
            Some(Ok(Err(e))) => e,
            Some(Err(_)) => SinkError("the writer thread panicked".into()),
            _ => SinkError("the writer stopped".into()),
        }
    }
}

impl Block {
    fn with_capacity(columns: usize) -> Block {
        Block {
            time: Vec::with_capacity(BLOCK_ROWS),
            values: Vec::with_capacity(BLOCK_ROWS * columns),
        }
    }
}

fn write_blocks(
    mut sink: Box<dyn ResultSink>,
    columns: usize,
    blocks: Receiver<Block>,
    recycle: SyncSender<Block>,
) -> Result<(), SinkError> {
    for mut block in blocks {
        for (k, &time) in block.time.iter().enumerate() {
            sink.push(time, &block.values[k * columns..(k + 1) * columns])?;
        }
        block.time.clear();
        block.values.clear();
        // The main thread may have enough blocks already.
        let _ = recycle.try_send(block);
    }
    sink.finish()
}

impl ResultSink for Pipelined {
    fn push(&mut self, time: f64, values: &[f64]) -> Result<(), SinkError> {
        self.block.time.push(time);
        self.block.values.extend_from_slice(values);
        if self.block.time.len() == BLOCK_ROWS {
            self.send_block()?;
        }
        Ok(())
    }

    fn finish(mut self: Box<Self>) -> Result<(), SinkError> {
        if !self.block.time.is_empty() {
            self.send_block()?;
        }
        self.to_writer = None;
        match self.writer.take().map(JoinHandle::join) {
            Some(Ok(result)) => result,
            Some(Err(_)) => Err(SinkError("the writer thread panicked".into())),
            None => Ok(()),
        }
    }
}

impl Drop for Pipelined {
    /// An unfinished sink (a failed run) stops its writer before the
    /// caller removes the partial file.
    fn drop(&mut self) {
        self.to_writer = None;
        if let Some(writer) = self.writer.take() {
            let _ = writer.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    /// The samples a recorder was given: (time, values).
    type Rows = Arc<Mutex<Vec<(f64, Vec<f64>)>>>;

    /// Records what it is given; fails at sample `fail_at` if set.
    struct Recorder {
        rows: Rows,
        fail_at: Option<usize>,
    }

    impl ResultSink for Recorder {
        fn push(&mut self, time: f64, values: &[f64]) -> Result<(), SinkError> {
            let mut rows = self.rows.lock().unwrap();
            if Some(rows.len()) == self.fail_at {
                return Err(SinkError("disk full".into()));
            }
            rows.push((time, values.to_vec()));
            Ok(())
        }
        fn finish(self: Box<Self>) -> Result<(), SinkError> {
            Ok(())
        }
    }

    #[test]
    fn every_sample_arrives_in_order() {
        let rows = Arc::new(Mutex::new(Vec::new()));
        let recorder = Recorder {
            rows: rows.clone(),
            fail_at: None,
        };
        let mut sink = Box::new(Pipelined::new(Box::new(recorder), 2).unwrap());
        let n = 3 * BLOCK_ROWS + 17;
        for k in 0..n {
            sink.push(k as f64, &[k as f64, -(k as f64)]).unwrap();
        }
        sink.finish().unwrap();
        let rows = rows.lock().unwrap();
        assert_eq!(rows.len(), n);
        for (k, (t, v)) in rows.iter().enumerate() {
            assert_eq!((*t, v.as_slice()), (k as f64, &[k as f64, -(k as f64)][..]));
        }
    }

    #[test]
    fn a_write_error_reaches_the_caller() {
        let recorder = Recorder {
            rows: Arc::new(Mutex::new(Vec::new())),
            fail_at: Some(5000),
        };
        let mut sink = Box::new(Pipelined::new(Box::new(recorder), 1).unwrap());
        let mut error = None;
        for k in 0..20 * BLOCK_ROWS {
            if let Err(e) = sink.push(k as f64, &[0.0]) {
                error = Some(e);
                break;
            }
        }
        let error = error
            .or_else(|| sink.finish().err())
            .expect("the error is reported");
        assert_eq!(error, SinkError("disk full".into()));
    }
}
