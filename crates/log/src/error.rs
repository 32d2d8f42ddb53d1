//! `LogError` (what stopped a read) and `Warning` (what a read skipped or
//! noticed), both carrying a [`Location`].

use goalmine_core::ParamError;
use std::fmt;

/// Where in a log something happened: file, and line/column for text or a
/// byte offset for binary data and gzip streams. Lines and columns are 1-based;
/// offsets are 0-based bytes of the (decompressed) content unless the error
/// says otherwise.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Location {
    /// The file, if reading from one.
    pub path: Option<String>,
    /// 1-based line number (text formats).
    pub line: Option<u64>,
    /// 1-based byte column within the line.
    pub column: Option<u64>,
    /// 0-based byte offset (binary formats, truncation points).
    pub offset: Option<u64>,
}

impl Location {
    /// A location in a file with no position yet.
    pub fn file(path: Option<&str>) -> Self {
        Location { path: path.map(str::to_string), ..Default::default() }
    }

    /// This location at a given line and column.
    pub fn at_line(&self, line: u64, column: u64) -> Self {
        Location { path: self.path.clone(), line: Some(line), column: Some(column), offset: None }
    }

    /// This location at a byte offset.
    pub fn at_offset(&self, offset: u64) -> Self {
        Location { path: self.path.clone(), line: None, column: None, offset: Some(offset) }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.path.as_deref().unwrap_or("<input>"))?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
            if let Some(c) = self.column {
                write!(f, ":{c}")?;
            }
        }
        if let Some(o) = self.offset {
            write!(f, " (byte {o})")?;
        }
        Ok(())
    }
}

/// Everything that can make a log read fail.
#[derive(Debug, thiserror::Error)]
pub enum LogError {
    /// The operating system refused to open or read the file.
    #[error("{loc}: I/O error: {source}")]
    Io {
        loc: Location,
        #[source]
        source: std::io::Error,
    },
    /// The gzip stream is corrupt; `offset` is in the compressed file.
    #[error("{loc}: corrupt gzip stream near compressed byte {offset}: {message}")]
    Gzip { loc: Location, offset: u64, message: String },
    /// The first bytes name no format we know.
    #[error("{loc}: unknown log format: expected ULG4/5/6, ULG\\x03, JSON or '[', found {found:?}")]
    UnknownFormat { loc: Location, found: String },
    /// A known but unsupported version (v1, v2).
    #[error("{loc}: unsupported log version {version}: goalmine reads v3 binary, v4-v6 text and JSON")]
    Unsupported { loc: Location, version: String },
    /// A record does not have the expected syntax.
    #[error("{loc}: expected {expected}, found {found:?}")]
    Syntax { loc: Location, expected: String, found: String },
    /// A known parameter has a value that does not parse.
    #[error("{loc}: {source}")]
    Param {
        loc: Location,
        #[source]
        source: ParamError,
    },
    /// One record is longer than the reader accepts.
    #[error("{loc}: record longer than {limit} bytes")]
    TooLong { loc: Location, limit: usize },
    /// A JSON element is malformed.
    #[error("{loc}: bad JSON: {message}")]
    Json { loc: Location, message: String },
}

impl LogError {
    /// A stable slug naming the kind of problem.
    pub fn kind(&self) -> &'static str {
        match self {
            LogError::Io { .. } => "io",
            LogError::Gzip { .. } => "gzip_corrupt",
            LogError::UnknownFormat { .. } => "unknown_format",
            LogError::Unsupported { .. } => "unsupported_version",
            LogError::Syntax { .. } => "syntax",
            LogError::Param { .. } => "param_bad_value",
            LogError::TooLong { .. } => "record_too_long",
            LogError::Json { .. } => "json",
        }
    }

    /// Where the problem is.
    pub fn location(&self) -> &Location {
        match self {
            LogError::Io { loc, .. }
            | LogError::Gzip { loc, .. }
            | LogError::UnknownFormat { loc, .. }
            | LogError::Unsupported { loc, .. }
            | LogError::Syntax { loc, .. }
            | LogError::Param { loc, .. }
            | LogError::TooLong { loc, .. }
            | LogError::Json { loc, .. } => loc,
        }
    }

    pub(crate) fn syntax(loc: Location, expected: impl Into<String>, found: &[u8]) -> Self {
        LogError::Syntax { loc, expected: expected.into(), found: excerpt(found) }
    }
}

/// Something a read skipped or noticed without failing.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Warning {
    /// Where.
    pub loc: Location,
    /// A stable slug: `skipped_record` (lenient mode), `truncated` (the data
    /// ends mid-record or in NUL padding), `unknown_record`.
    pub kind: &'static str,
    /// Human-readable detail.
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {} ({})", self.loc, self.message, self.kind)
    }
}

/// At most 40 bytes of input, lossily decoded, for messages.
pub(crate) fn excerpt(b: &[u8]) -> String {
    let cut = &b[..b.len().min(40)];
    let mut s = String::from_utf8_lossy(cut).into_owned();
    if b.len() > 40 {
        s.push('…');
    }
    s
}
