//! What every rcg backend (text, binary v3, JSON) is given besides its byte
//! source: the read's options and a [`Ctx`] to fill the header and note
//! warnings in. The reader owns these and drives the backends; the backends
//! do not know the reader.

use super::Header;
use crate::error::{Location, Warning};
use crate::input::MAX_RECORD;

/// How tolerant a read is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReadOptions {
    /// Skip malformed records with a warning instead of failing.
    pub lenient: bool,
    /// Longest record accepted (bytes).
    pub max_record: usize,
}

impl Default for ReadOptions {
    fn default() -> Self {
        ReadOptions { lenient: false, max_record: MAX_RECORD }
    }
}

impl ReadOptions {
    /// Lenient reading: malformed records become warnings.
    pub fn lenient() -> Self {
        ReadOptions { lenient: true, ..Default::default() }
    }
}

/// What a backend needs besides the byte source.
pub(crate) struct Ctx<'a> {
    pub header: &'a mut Header,
    pub warnings: &'a mut Vec<Warning>,
    pub opts: ReadOptions,
    pub loc: &'a Location,
}

impl Ctx<'_> {
    pub fn warn(&mut self, loc: Location, kind: &'static str, message: impl Into<String>) {
        if self.warnings.len() < 10_000 {
            self.warnings.push(Warning { loc, kind, message: message.into() });
        }
    }
}
