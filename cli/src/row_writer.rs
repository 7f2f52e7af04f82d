//! The rows of `rotorlab simulate`, formatted and written on a thread of their own, so that a
//! run's output (shortest round-trip decimals for CSV, raw float64 bytes for NPY) overlaps the
//! simulation instead of adding to it. The simulation hands over whole, finite rows in chunks;
//! the writer thread formats a chunk while the next one fills. A failed write (a closed pipe,
//! a full disk) stops the writer, and the next [`RowWriter::push`] returns the error.

use std::io::Write;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

/// Rows per chunk handed to the writer thread (about 200 KiB of values at 50 channels).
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

/// A writer thread fed with rows of `width` values.
pub struct RowWriter {
    width: usize,
    chunk: Vec<f64>,
    to_writer: Option<SyncSender<Vec<f64>>>,
    spare: Receiver<Vec<f64>>,
    thread: Option<JoinHandle<Result<Box<dyn Write + Send>, String>>>,
    rows: u64,
}

impl RowWriter {
    /// Starts the writer thread on `sink` for rows of `width` values. `io_error` turns a write
    /// error into the command's message (a closed pipe into the quiet one).
    pub fn start(
        sink: Box<dyn Write + Send>,
        width: usize,
        format: RowFormat,
        io_error: fn(std::io::Error) -> String,
    ) -> Self {
        let (to_writer, from_main) = sync_channel::<Vec<f64>>(CHUNKS_IN_FLIGHT);
        let (give_back, spare) = sync_channel::<Vec<f64>>(CHUNKS_IN_FLIGHT + 1);
        let thread = std::thread::spawn(move || {
            let mut sink = sink;
            let mut line: Vec<u8> = Vec::with_capacity(24 * width.max(1));
            let mut float = zmij::Buffer::new();
            for chunk in from_main {
                for row in chunk.chunks_exact(width.max(1)) {
                    line.clear();
                    match format {
                        RowFormat::Npy => crate::npy::row(row, &mut line),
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
                }
                // The main side may have stopped taking spares; that is fine.
                let _ = give_back.try_send(chunk);
            }
            sink.flush().map_err(io_error)?;
            Ok(sink)
        });
        Self {
            width,
            chunk: Vec::with_capacity(CHUNK_ROWS * width),
            to_writer: Some(to_writer),
            spare,
            thread: Some(thread),
            rows: 0,
        }
    }

    /// Queues one row (`width` finite values). Errors: the writer thread has stopped on a write
    /// error (its message).
    pub fn push(&mut self, row: &[f64]) -> Result<(), String> {
        debug_assert_eq!(row.len(), self.width);
        self.chunk.extend_from_slice(row);
        self.rows += 1;
        if self.chunk.len() >= CHUNK_ROWS * self.width.max(1) {
            self.send()?;
        }
        Ok(())
    }

    /// Rows queued so far (all of them are written once [`finish`](Self::finish) succeeds).
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// Hands the filled chunk to the writer and takes a spare (or a new) one.
    fn send(&mut self) -> Result<(), String> {
        let next = match self.spare.try_recv() {
            Ok(mut v) => {
                v.clear();
                v
            }
            Err(_) => Vec::with_capacity(CHUNK_ROWS * self.width),
        };
        let full = std::mem::replace(&mut self.chunk, next);
        let sent = self.to_writer.as_ref().map(|tx| tx.send(full));
        match sent {
            Some(Ok(())) => Ok(()),
            // The writer hung up: it stopped on an error, which finish() returns.
            _ => Err(self.stop()),
        }
    }

    /// Tells the writer that no more rows come, waits for it, and returns its sink or its error.
    fn join(&mut self) -> Result<Box<dyn Write + Send>, String> {
        self.to_writer = None;
        match self.thread.take().map(JoinHandle::join) {
            Some(Ok(result)) => result,
            Some(Err(_)) => Err("the output writer failed".to_owned()),
            None => Err("the output writer has already stopped".to_owned()),
        }
    }

    /// Ends the writer after its error and returns that error.
    fn stop(&mut self) -> String {
        match self.join() {
            Err(e) => e,
            Ok(_) => "the output writer stopped early".to_owned(),
        }
    }

    /// Writes every queued row, flushes and returns the sink.
    pub fn finish(mut self) -> Result<Box<dyn Write + Send>, String> {
        if !self.chunk.is_empty() {
            self.send()?;
        }
        self.join()
    }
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

    /// Every row arrives in order, each value in its shortest round-trip form, across chunk
    /// boundaries and with a partial last chunk.
    #[test]
    fn writes_every_row_in_order() {
        let sink = Shared::default();
        let mut w = RowWriter::start(Box::new(sink.clone()), 3, RowFormat::Csv, words);
        let rows = 3 * CHUNK_ROWS + 7;
        for k in 0..rows {
            let k = k as f64;
            w.push(&[k, 0.1 * k, -1.0 / (k + 3.0)]).unwrap();
        }
        assert_eq!(w.rows(), rows as u64);
        w.finish().unwrap();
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
        let mut w = RowWriter::start(Box::new(sink.clone()), 2, RowFormat::Npy, words);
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
        let mut w = RowWriter::start(Box::new(FailsAfter(100)), 4, RowFormat::Csv, words);
        let mut error = None;
        for k in 0..100 * CHUNK_ROWS {
            if let Err(e) = w.push(&[k as f64; 4]) {
                error = Some(e);
                break;
            }
        }
        let error = match error {
            Some(e) => e,
            None => w.finish().err().expect("the sink fails"),
        };
        assert!(error.starts_with("io: gone"), "{error}");
    }
}
