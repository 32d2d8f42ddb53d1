//! Opening a log: gzip detected by content (magic 1f 8b), never by name;
//! a bounded line reader that tracks line numbers and byte offsets.

use crate::error::{LogError, Location};
use std::fs::File;
use std::io::{self, BufRead, BufReader, Read};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// Longest record (line, JSON element) a reader accepts: 64 MiB. Show lines
/// are ~4 KB and team-graphic messages ~10 KB; this only stops runaway input.
pub const MAX_RECORD: usize = 64 << 20;

/// Counts the bytes read through it (the compressed offset of a gzip stream).
struct Counting<R> {
    inner: R,
    count: Arc<AtomicU64>,
}

impl<R: Read> Read for Counting<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.count.fetch_add(n as u64, Ordering::Relaxed);
        Ok(n)
    }
}

/// A decompressed byte source plus what is needed to report where it failed.
pub struct Source {
    pub(crate) reader: Box<dyn BufRead + Send>,
    /// Compressed bytes consumed so far, when gzipped.
    pub(crate) gz_offset: Option<Arc<AtomicU64>>,
    pub(crate) loc: Location,
}

impl Source {
    /// Opens a file, transparently decompressing gzip (by magic bytes).
    pub fn open(path: &Path) -> Result<Source, LogError> {
        let loc = Location::file(Some(&path.display().to_string()));
        let f = File::open(path).map_err(|source| LogError::Io { loc: loc.clone(), source })?;
        Source::from_reader(Box::new(f), loc)
    }

    /// Wraps any reader (gzip detected by content). `name` is used in messages.
    pub fn from_reader(r: Box<dyn Read + Send>, loc: Location) -> Result<Source, LogError> {
        let mut br = BufReader::with_capacity(1 << 16, r);
        let head = br.fill_buf().map_err(|source| LogError::Io { loc: loc.clone(), source })?;
        if head.len() >= 2 && head[0] == 0x1f && head[1] == 0x8b {
            let count = Arc::new(AtomicU64::new(0));
            let counting = Counting { inner: br, count: count.clone() };
            let dec = flate2::read::MultiGzDecoder::new(BufReader::with_capacity(1 << 16, counting));
            Ok(Source { reader: Box::new(BufReader::with_capacity(1 << 17, dec)), gz_offset: Some(count), loc })
        } else {
            Ok(Source { reader: Box::new(br), gz_offset: None, loc })
        }
    }

    /// Reads from a byte slice (copied), for tests and in-memory data.
    pub fn from_bytes(bytes: &[u8]) -> Result<Source, LogError> {
        Source::from_reader(Box::new(io::Cursor::new(bytes.to_vec())), Location::file(None))
    }

    /// Turns an I/O error of the (possibly decompressing) reader into a LogError.
    pub(crate) fn io_error(&self, e: io::Error, offset: u64) -> LogError {
        match &self.gz_offset {
            Some(c) if e.kind() != io::ErrorKind::NotFound => LogError::Gzip {
                loc: self.loc.at_offset(offset),
                offset: c.load(Ordering::Relaxed),
                message: e.to_string(),
            },
            _ => LogError::Io { loc: self.loc.at_offset(offset), source: e },
        }
    }

    /// Is this error an unexpected end of a gzip stream (a truncated .gz)?
    pub(crate) fn is_truncation(e: &io::Error) -> bool {
        e.kind() == io::ErrorKind::UnexpectedEof
    }
}

/// Reads one line (without the newline or a trailing CR) into `buf`, at most
/// `limit` bytes. Returns Ok(None) at end of input, otherwise
/// Ok(Some((complete, consumed))): `complete` is false for a last line without
/// a newline, `consumed` counts the raw bytes including the newline. A line
/// over `limit` returns `Err(None)` after consuming it.
pub(crate) fn read_line(
    r: &mut dyn BufRead,
    buf: &mut Vec<u8>,
    limit: usize,
) -> Result<Option<(bool, u64)>, Option<io::Error>> {
    buf.clear();
    let mut too_long = false;
    let mut consumed = 0u64;
    loop {
        let avail = match r.fill_buf() {
            Ok(a) => a,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(Some(e)),
        };
        if avail.is_empty() {
            if too_long {
                return Err(None);
            }
            return Ok(if consumed == 0 { None } else { Some((false, consumed)) });
        }
        match memchr::memchr(b'\n', avail) {
            Some(i) => {
                if !too_long && buf.len() + i <= limit {
                    buf.extend_from_slice(&avail[..i]);
                } else {
                    too_long = true;
                }
                r.consume(i + 1);
                consumed += i as u64 + 1;
                if too_long {
                    return Err(None);
                }
                if buf.last() == Some(&b'\r') {
                    buf.pop();
                }
                return Ok(Some((true, consumed)));
            }
            None => {
                let n = avail.len();
                if !too_long && buf.len() + n <= limit {
                    buf.extend_from_slice(avail);
                } else {
                    too_long = true;
                    buf.clear();
                }
                r.consume(n);
                consumed += n as u64;
            }
        }
    }
}
