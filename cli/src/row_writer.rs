//! The rows of `rotorlab simulate`, made, formatted and written on a thread of their own, so
//! that a run's output overlaps the simulation instead of adding to it. The simulation hands
//! over records (its time and state) in chunks; on the writer thread a [`RowSource`] turns each
//! record into a row (the channels, evaluated there), which is formatted (shortest round-trip
//! decimals for CSV, raw float64 bytes for NPY) and written while the next chunk fills. A source
//! that refuses a record (a run that has left its meaning) ends the output before that row; a
//! failed write (a closed pipe, a full disk) stops the writer. Either way the next
//! [`RowWriter::push`] says so, and [`RowWriter::finish`] says why.

use std::io::Write;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

/// The most records per chunk handed to the writer thread (about 200 KiB at 50 values each).
const CHUNK_ROWS: usize = 512;

/// Chunks in flight: a bound on the memory held when the writer falls behind (a slow disk), and
/// enough for the two sides to overlap.
const CHUNKS_IN_FLIGHT: usize = 4;

/// How the rows are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RowFormat {
    /// Comma-separated shortest round-trip decimals, one line per row.
    Csv,
    /// Each row's values as little-endian float64 bytes (after an NPY header).
    Npy,
}

/// Makes the row of each record, on the writer thread.
pub trait RowSource: Send + 'static {
    /// Values per record.
    fn record_len(&self) -> usize;
    /// Values per row.
    fn row_len(&self) -> usize;
    /// The row of `record` into `row` (whole and finite); an error ends the output before it.
    fn row(&mut self, record: &[f64], row: &mut [f64]) -> Result<(), String>;
}

/// How the writer thread ended (its sink flushed and closed).
pub struct Finished<S> {
    /// The source, with whatever it gathered.
    pub source: S,
    /// Rows written.
    pub rows: u64,
    /// The source's error at the first row it refused (the output holds the rows before it).
    pub refused: Option<String>,
}

/// The writer thread has stopped (a refused record or a write error): [`RowWriter::finish`]
/// says why.
#[derive(Debug)]
pub struct Stopped;

/// A writer thread fed with records of a [`RowSource`].
pub struct RowWriter<S> {
    record_len: usize,
    /// Records per chunk.
    per_chunk: usize,
    chunk: Vec<f64>,
    to_writer: Option<SyncSender<Vec<f64>>>,
    spare: Receiver<Vec<f64>>,
    thread: Option<JoinHandle<Result<Finished<S>, String>>>,
    /// Set by the writer thread when it ends, so that the run stops at its next record rather
    /// than at the next full chunk.
    ended: Arc<AtomicBool>,
}

impl<S: RowSource> RowWriter<S> {
    /// Starts the writer thread on `sink` with `source` making the rows, handed over
    /// `per_chunk` records at a time (1..=512; fewer when the records are far apart, so that the
    /// writer meets a refused one soon after the run made it). `io_error` turns a write error
    /// into the command's message (a closed pipe into the quiet one).
    pub fn start(
        sink: Box<dyn Write + Send>,
        source: S,
        format: RowFormat,
        io_error: fn(std::io::Error) -> String,
        per_chunk: usize,
    ) -> Self {
        let record_len = source.record_len();
        let per_chunk = per_chunk.clamp(1, CHUNK_ROWS);
        let (to_writer, from_main) = sync_channel::<Vec<f64>>(CHUNKS_IN_FLIGHT);
        let (give_back, spare) = sync_channel::<Vec<f64>>(CHUNKS_IN_FLIGHT + 1);
        let ended = Arc::new(AtomicBool::new(false));
        let ends = Arc::clone(&ended);
        let thread = std::thread::spawn(move || {
            let result = write_rows(sink, source, from_main, give_back, format, io_error);
            ends.store(true, Ordering::Release);
            result
        });
        Self {
            record_len,
            per_chunk,
            chunk: Vec::with_capacity(per_chunk * record_len),
            to_writer: Some(to_writer),
            spare,
            thread: Some(thread),
            ended,
        }
    }

    /// Queues one record (`record_len` values). Errors: the writer thread has stopped.
    pub fn push(&mut self, record: &[f64]) -> Result<(), Stopped> {
        debug_assert_eq!(record.len(), self.record_len);
        if self.ended.load(Ordering::Acquire) {
            return Err(Stopped);
        }
        self.chunk.extend_from_slice(record);
        if self.chunk.len() >= self.per_chunk * self.record_len.max(1) {
            self.send()?;
        }
        Ok(())
    }

    /// Hands the filled chunk to the writer and takes a spare (or a new) one.
    fn send(&mut self) -> Result<(), Stopped> {
        let next = match self.spare.try_recv() {
            Ok(mut v) => {
                v.clear();
                v
            }
            Err(_) => Vec::with_capacity(self.per_chunk * self.record_len),
        };
        let full = std::mem::replace(&mut self.chunk, next);
        match self.to_writer.as_ref().map(|tx| tx.send(full)) {
            Some(Ok(())) => Ok(()),
            // The writer hung up: it stopped, and finish() says why.
            _ => Err(Stopped),
        }
    }

    /// Makes and writes every queued record's row (up to a refused one), flushes, and returns
    /// how the writer ended; Err: a write error's message.
    pub fn finish(mut self) -> Result<Finished<S>, String> {
        if !self.chunk.is_empty() {
            // A writer that has stopped reports why below.
            let _ = self.send();
        }
        self.to_writer = None;
        match self.thread.take().map(JoinHandle::join) {
            Some(Ok(result)) => result,
            _ => Err("the output writer failed".to_owned()),
        }
    }
}

/// The writer thread: the row of each record, formatted and written, up to a refused record or
/// a write error.
fn write_rows<S: RowSource>(
    mut sink: Box<dyn Write + Send>,
    mut source: S,
    from_main: Receiver<Vec<f64>>,
    give_back: SyncSender<Vec<f64>>,
    format: RowFormat,
    io_error: fn(std::io::Error) -> String,
) -> Result<Finished<S>, String> {
    let record_len = source.record_len();
    let width = source.row_len();
    let mut row = vec![0.0; width];
    let mut line: Vec<u8> = Vec::with_capacity(24 * width.max(1));
    let mut float = zmij::Buffer::new();
    let mut rows = 0;
    let mut refused = None;
    'chunks: for chunk in from_main {
        for record in chunk.chunks_exact(record_len.max(1)) {
            if let Err(e) = source.row(record, &mut row) {
                refused = Some(e);
                break 'chunks;
            }
            line.clear();
            match format {
                RowFormat::Npy => crate::npy::row(&row, &mut line),
                RowFormat::Csv => {
                    for (i, v) in row.iter().enumerate() {
                        if i > 0 {
                            line.push(b',');
                        }
                        line.extend_from_slice(float.format_finite(*v).as_bytes());
                    }
                    line.push(b'\n');
                }
            }
            sink.write_all(&line).map_err(io_error)?;
            rows += 1;
        }
        // The main side may have stopped taking spares; that is fine.
        let _ = give_back.try_send(chunk);
    }
    sink.flush().map_err(io_error)?;
    drop(sink);
    Ok(Finished {
        source,
        rows,
        refused,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    /// A sink that keeps what it is given, shared with the test.
    #[derive(Clone, Default)]
    struct Shared(Arc<Mutex<Vec<u8>>>);

    impl Write for Shared {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    /// A sink that fails after a number of bytes, as a full disk or a closed pipe does.
    struct FailsAfter(usize);

    impl Write for FailsAfter {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            if buf.len() > self.0 {
                return Err(std::io::Error::new(std::io::ErrorKind::BrokenPipe, "gone"));
            }
            self.0 -= buf.len();
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    fn words(e: std::io::Error) -> String {
        format!("io: {e}")
    }

    /// Rows that are the records, refused from a negative first value on.
    struct Same(usize);

    impl RowSource for Same {
        fn record_len(&self) -> usize {
            self.0
        }
        fn row_len(&self) -> usize {
            self.0
        }
        fn row(&mut self, record: &[f64], row: &mut [f64]) -> Result<(), String> {
            if record[0] < 0.0 {
                return Err(format!("refused {}", record[0]));
            }
            row.copy_from_slice(record);
            Ok(())
        }
    }

    /// Every row arrives in order, each value in its shortest round-trip form, across chunk
    /// boundaries and with a partial last chunk.
    #[test]
    fn writes_every_row_in_order() {
        let sink = Shared::default();
        let mut w = RowWriter::start(
            Box::new(sink.clone()),
            Same(3),
            RowFormat::Csv,
            words,
            CHUNK_ROWS,
        );
        let rows = 3 * CHUNK_ROWS + 7;
        for k in 0..rows {
            let k = k as f64;
            w.push(&[k, 0.1 * k, -1.0 / (k + 3.0)]).unwrap();
        }
        let done = w.finish().unwrap();
        assert_eq!((done.rows, done.refused), (rows as u64, None));
        let text = String::from_utf8(sink.0.lock().unwrap().clone()).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), rows);
        for (k, line) in lines.iter().enumerate() {
            let k = k as f64;
            let values: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
            assert_eq!(values, vec![k, 0.1 * k, -1.0 / (k + 3.0)], "row {k}");
        }
    }

    /// NPY rows are the values' little-endian bytes.
    #[test]
    fn npy_rows_are_the_values_bytes() {
        let sink = Shared::default();
        let mut w = RowWriter::start(
            Box::new(sink.clone()),
            Same(2),
            RowFormat::Npy,
            words,
            CHUNK_ROWS,
        );
        w.push(&[1.5, -2.25]).unwrap();
        w.finish().unwrap();
        let bytes = sink.0.lock().unwrap().clone();
        let want: Vec<u8> = [1.5f64, -2.25]
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        assert_eq!(bytes, want);
    }

    /// A write error stops the writer, and the command hears of it as its message.
    #[test]
    fn a_write_error_comes_back() {
        let mut w = RowWriter::start(
            Box::new(FailsAfter(100)),
            Same(4),
            RowFormat::Csv,
            words,
            CHUNK_ROWS,
        );
        for k in 0..100 * CHUNK_ROWS {
            if w.push(&[k as f64; 4]).is_err() {
                break;
            }
        }
        let error = w.finish().err().expect("the sink fails");
        assert!(error.starts_with("io: gone"), "{error}");
    }

    /// A refused record ends the output before its row, with the source's reason; the rows
    /// before it are all written, and the main side hears that the writer stopped.
    #[test]
    fn a_refused_record_ends_the_output_before_it() {
        let sink = Shared::default();
        let mut w = RowWriter::start(
            Box::new(sink.clone()),
            Same(2),
            RowFormat::Csv,
            words,
            CHUNK_ROWS,
        );
        let refused_at = CHUNK_ROWS + 5;
        let mut stopped = false;
        for k in 0..100 * CHUNK_ROWS {
            let first = if k == refused_at { -1.0 } else { k as f64 };
            if w.push(&[first, 0.5]).is_err() {
                stopped = true;
                break;
            }
        }
        assert!(stopped, "the writer stops taking records");
        let done = w.finish().unwrap();
        assert_eq!(done.rows, refused_at as u64);
        assert_eq!(done.refused.as_deref(), Some("refused -1"));
        let text = String::from_utf8(sink.0.lock().unwrap().clone()).unwrap();
        assert_eq!(text.lines().count(), refused_at);
        let last: Vec<f64> = text
            .lines()
            .last()
            .unwrap()
            .split(',')
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(last, [(refused_at - 1) as f64, 0.5]);
    }

    /// Records handed over one at a time stop the run within a few records of a refused one
    /// (the chunks in flight), not a chunk of 512 later.
    #[test]
    fn single_records_stop_the_run_soon_after_a_refusal() {
        let sink = Shared::default();
        let mut w = RowWriter::start(Box::new(sink.clone()), Same(1), RowFormat::Csv, words, 1);
        let mut accepted_after = 0;
        for k in 0..10 * CHUNK_ROWS {
            let value = if k == 10 { -1.0 } else { k as f64 };
            if w.push(&[value]).is_err() {
                break;
            }
            if k > 10 {
                accepted_after += 1;
            }
        }
        assert!(
            accepted_after <= CHUNKS_IN_FLIGHT + 2,
            "{accepted_after} records after"
        );
        let done = w.finish().unwrap();
        assert_eq!(done.rows, 10);
    }
}
