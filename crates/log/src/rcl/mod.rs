//! Command logs (.rcl): every line `TIME,STOPPAGE<TAB>TEXT` (or `TIME<TAB>`
//! before rcssserver 13), parsed into player/coach/trainer commands and
//! referee calls (log-formats.md 2.7).

mod parse;
mod write;

pub use parse::{client_commands, parse_sender, ClientCommands, CommandError};
pub use write::RclWriter;

use crate::error::{LogError, Warning};
use crate::input::{read_line, Source, MAX_RECORD};
use crate::rcg::ReadOptions;
use goalmine_core::BodyCommand;
use std::path::Path;

/// Who sent a command line.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Sender {
    /// `Recv TEAM_UNUM:` (the uniform number is after the last underscore).
    Player { team: String, unum: u8 },
    /// `Recv TEAM_Coach:`, the online coach.
    Coach { team: String },
    /// `Recv Coach:`, the trainer (offline coach).
    Trainer,
}

/// One command of a command line.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    /// kick, dash (incl. bipedal), turn, move, catch, tackle.
    Body(BodyCommand),
    /// `(turn_neck ANGLE)`.
    TurnNeck(f64),
    /// `(change_view WIDTH [QUALITY])`.
    ChangeView { width: String, quality: Option<String> },
    /// `(say ...)`: the argument text as written.
    Say(String),
    /// `(pointto DIST DIR)`, `None` for `(pointto off)`.
    PointTo(Option<(f64, f64)>),
    /// `(attentionto our|opp UNUM)`, `None` for `off`.
    AttentionTo(Option<(String, u8)>),
    /// `(change_focus DIST DIR)` (v18+).
    ChangeFocus(f64, f64),
    /// Anything else (init, reconnect, synch_see, ear, clang, bye, done,
    /// coach commands...): name and argument text.
    Other { name: String, args: String },
}

/// What one rcl line says.
#[derive(Debug, Clone, PartialEq)]
pub enum RclEvent {
    /// `Recv SENDER: (cmd ..)(cmd ..)`.
    Commands { sender: Sender, commands: Vec<Command> },
    /// `(referee MESSAGE)`.
    Referee(String),
    /// Any other text.
    Other(String),
}

/// One rcl line.
#[derive(Debug, Clone, PartialEq)]
pub struct RclEntry {
    /// Game time.
    pub time: u32,
    /// Stoppage-step counter (None for servers before 13).
    pub stoppage: Option<u32>,
    /// What the line says.
    pub event: RclEvent,
    /// 1-based line number in the file.
    pub line: u64,
}

impl RclEntry {
    /// The body command of a player line, with the sender.
    pub fn body_command(&self) -> Option<(&str, u8, &BodyCommand)> {
        match &self.event {
            RclEvent::Commands { sender: Sender::Player { team, unum }, commands } => commands.iter().find_map(|c| match c {
                Command::Body(b) => Some((team.as_str(), *unum, b)),
                _ => None,
            }),
            _ => None,
        }
    }
}

/// A whole command log.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Rcl {
    /// Every line, in order.
    pub entries: Vec<RclEntry>,
    /// Skipped lines and truncation notices.
    pub warnings: Vec<Warning>,
}

/// A streaming rcl reader (iterator of `Result<RclEntry, LogError>`).
pub struct RclReader {
    src: Source,
    opts: ReadOptions,
    buf: Vec<u8>,
    line: u64,
    offset: u64,
    done: bool,
    warnings: Vec<Warning>,
}

impl RclReader {
    /// Opens a file (gzip detected by content).
    pub fn open(path: impl AsRef<Path>, opts: ReadOptions) -> Result<Self, LogError> {
        Ok(Self::new(Source::open(path.as_ref())?, opts))
    }

    /// Reads from a source.
    pub fn new(src: Source, opts: ReadOptions) -> Self {
        RclReader { src, opts, buf: Vec::with_capacity(4096), line: 0, offset: 0, done: false, warnings: Vec::new() }
    }

    /// Warnings so far.
    pub fn warnings(&self) -> &[Warning] {
        &self.warnings
    }

    fn warn(&mut self, loc: crate::Location, kind: &'static str, message: String) {
        if self.warnings.len() < 10_000 {
            self.warnings.push(Warning { loc, kind, message });
        }
    }

    fn next_entry(&mut self) -> Result<Option<RclEntry>, LogError> {
        let limit = self.opts.max_record.min(MAX_RECORD);
        loop {
            let start = self.offset;
            let (complete, consumed) = match read_line(&mut *self.src.reader, &mut self.buf, limit) {
                Ok(None) => return Ok(None),
                Ok(Some(x)) => x,
                Err(None) => {
                    self.line += 1;
                    let loc = self.src.loc.at_line(self.line, 1);
                    if self.opts.lenient {
                        self.warn(loc, "skipped_record", "line too long".into());
                        continue;
                    }
                    return Err(LogError::TooLong { loc, limit });
                }
                Err(Some(e)) if Source::is_truncation(&e) => {
                    let loc = self.src.loc.at_offset(start);
                    self.warn(loc, "truncated", format!("compressed stream ends early: {e}"));
                    return Ok(None);
                }
                Err(Some(e)) => return Err(self.src.io_error(e, start)),
            };
            self.line += 1;
            self.offset += consumed;
            if let Some(i) = memchr::memchr(0, &self.buf) {
                let mut loc = self.src.loc.at_line(self.line, i as u64 + 1);
                loc.offset = Some(start + i as u64);
                self.warn(loc, "truncated", format!("NUL padding at byte {}: the log stops here", start + i as u64));
                return Ok(None);
            }
            if self.buf.iter().all(|b| b.is_ascii_whitespace()) {
                continue;
            }
            match parse::parse_line(&self.buf) {
                Ok(mut e) => {
                    e.line = self.line;
                    return Ok(Some(e));
                }
                Err(e) => {
                    let mut loc = self.src.loc.at_line(self.line, e.pos as u64 + 1);
                    if !complete {
                        loc.offset = Some(start);
                        self.warn(loc, "truncated", format!("the last line is incomplete (byte {start}): the log stops here"));
                        return Ok(None);
                    }
                    let err = LogError::syntax(loc, e.expected, self.buf.get(e.pos..).unwrap_or(&[]));
                    if self.opts.lenient {
                        self.warn(err.location().clone(), "skipped_record", err.to_string());
                        continue;
                    }
                    return Err(err);
                }
            }
        }
    }
}

impl Iterator for RclReader {
    type Item = Result<RclEntry, LogError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        let r = self.next_entry().transpose();
        if !matches!(r, Some(Ok(_))) {
            self.done = true;
        }
        r
    }
}

/// Reads a whole command log (strict).
pub fn read_rcl(path: impl AsRef<Path>) -> Result<Rcl, LogError> {
    read_rcl_with(path, ReadOptions::default())
}

/// Reads a whole command log.
pub fn read_rcl_with(path: impl AsRef<Path>, opts: ReadOptions) -> Result<Rcl, LogError> {
    collect(RclReader::open(path, opts)?)
}

impl Rcl {
    /// Reads a command log from bytes (gzip detected by content).
    pub fn from_bytes(bytes: &[u8], opts: ReadOptions) -> Result<Rcl, LogError> {
        collect(RclReader::new(Source::from_bytes(bytes)?, opts))
    }

    /// Referee calls (time, stoppage, message).
    pub fn referee_calls(&self) -> impl Iterator<Item = (u32, Option<u32>, &str)> {
        self.entries.iter().filter_map(|e| match &e.event {
            RclEvent::Referee(m) => Some((e.time, e.stoppage, m.as_str())),
            _ => None,
        })
    }
}

fn collect(mut r: RclReader) -> Result<Rcl, LogError> {
    let mut entries = Vec::new();
    for e in r.by_ref() {
        entries.push(e?);
    }
    Ok(Rcl { entries, warnings: r.warnings })
}
