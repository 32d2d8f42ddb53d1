//! The streaming game-log reader: picks a backend from the first bytes and
//! fills each show's play mode, score and stoppage counter from the records
//! before it.

use super::backend::{Ctx, ReadOptions};
use super::binary_v3::V3Backend;
use super::json::JsonBackend;
use super::text::{self, HeaderKind, PErr};
use super::{detect_format, Format, Header, Rcg, Record};
use crate::error::{excerpt, LogError, Location, Warning};
use crate::input::{read_line, Source};
use goalmine_core::{Frame, PlayMode};
use std::io::BufRead;
use std::path::Path;

enum Backend {
    Text(TextBackend),
    V3(V3Backend),
    Json(JsonBackend),
}

/// A streaming reader over the records of one game log. Iterate it for
/// `Result<Record, LogError>`; after an error it yields nothing more.
/// [`RcgReader::header`] and [`RcgReader::warnings`] grow as records are read.
pub struct RcgReader {
    src: Source,
    format: Format,
    backend: Backend,
    header: Header,
    warnings: Vec<Warning>,
    opts: ReadOptions,
    done: bool,
    mode: PlayMode,
    score: [u32; 2],
    penalty: Option<[u32; 2]>,
    last_time: Option<u32>,
    stoppage: u32,
}

impl RcgReader {
    /// Opens a file (gzip detected by content).
    pub fn open(path: impl AsRef<Path>, opts: ReadOptions) -> Result<Self, LogError> {
        Self::new(Source::open(path.as_ref())?, opts)
    }

    /// Reads from an already opened source.
    pub fn new(mut src: Source, opts: ReadOptions) -> Result<Self, LogError> {
        let head = match src.reader.fill_buf() {
            Ok(h) => h[..h.len().min(64)].to_vec(),
            Err(e) => return Err(src.io_error(e, 0)),
        };
        let (format, skip) = detect_format(&head)
            .ok_or_else(|| LogError::UnknownFormat { loc: src.loc.at_offset(0), found: excerpt(&head) })?;
        let backend = match format {
            Format::V1 | Format::V2 => {
                return Err(LogError::Unsupported { loc: src.loc.at_offset(0), version: format!("{format:?}") })
            }
            Format::V3 => {
                src.reader.consume(skip);
                Backend::V3(V3Backend::new(skip as u64))
            }
            Format::Json => {
                src.reader.consume(skip);
                Backend::Json(JsonBackend::new(skip as u64))
            }
            _ => Backend::Text(TextBackend { buf: Vec::with_capacity(8192), line: 0, offset: 0 }),
        };
        Ok(RcgReader {
            src,
            format,
            backend,
            header: Header::default(),
            warnings: Vec::new(),
            opts,
            done: false,
            mode: PlayMode::BeforeKickOff,
            score: [0, 0],
            penalty: None,
            last_time: None,
            stoppage: 0,
        })
    }

    /// The detected format.
    pub fn format(&self) -> Format {
        self.format
    }

    /// The header records read so far.
    pub fn header(&self) -> &Header {
        &self.header
    }

    /// Warnings so far.
    pub fn warnings(&self) -> &[Warning] {
        &self.warnings
    }

    /// Takes the header and warnings out of a finished reader.
    pub fn into_parts(self) -> (Header, Vec<Warning>) {
        (self.header, self.warnings)
    }

    fn next_record(&mut self) -> Result<Option<Record>, LogError> {
        let loc = self.src.loc.clone();
        let mut ctx = Ctx { header: &mut self.header, warnings: &mut self.warnings, opts: self.opts, loc: &loc };
        let (rec, knows_stoppage) = match &mut self.backend {
            Backend::Text(b) => (b.next(&mut self.src, &mut ctx)?, false),
            Backend::V3(b) => (b.next(&mut self.src, &mut ctx)?, false),
            Backend::Json(b) => (b.next(&mut self.src, &mut ctx)?, true),
        };
        let Some(mut rec) = rec else { return Ok(None) };
        match &mut rec {
            Record::PlayMode { mode, .. } => self.mode = *mode,
            Record::Team(t) => {
                self.score = t.score;
                self.penalty = t.penalty.map(|p| [p[0], p[2]]);
            }
            Record::Show(f) => {
                f.play_mode = self.mode;
                f.score = self.score;
                f.penalty_score = self.penalty;
                if !knows_stoppage {
                    self.stoppage = if self.last_time == Some(f.time) { self.stoppage + 1 } else { 0 };
                    f.stoppage = self.stoppage;
                }
                self.last_time = Some(f.time);
            }
            _ => {}
        }
        Ok(Some(rec))
    }
}

impl Iterator for RcgReader {
    type Item = Result<Record, LogError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        match self.next_record() {
            Ok(Some(r)) => Some(Ok(r)),
            Ok(None) => {
                self.done = true;
                None
            }
            Err(e) => {
                self.done = true;
                Some(Err(e))
            }
        }
    }
}

/// Reads a whole game log into memory with default (strict) options.
pub fn read_rcg(path: impl AsRef<Path>) -> Result<Rcg, LogError> {
    read_rcg_with(path, ReadOptions::default())
}

/// Reads a whole game log into memory.
pub fn read_rcg_with(path: impl AsRef<Path>, opts: ReadOptions) -> Result<Rcg, LogError> {
    collect(RcgReader::open(path, opts)?)
}

impl Rcg {
    /// Reads a whole game log from bytes (gzip detected by content).
    pub fn from_bytes(bytes: &[u8], opts: ReadOptions) -> Result<Rcg, LogError> {
        collect(RcgReader::new(Source::from_bytes(bytes)?, opts)?)
    }
}

fn collect(mut r: RcgReader) -> Result<Rcg, LogError> {
    let mut rcg = Rcg {
        format: r.format,
        header: Header::default(),
        teams: [None, None],
        frames: Vec::new(),
        playmodes: Vec::new(),
        team_changes: Vec::new(),
        messages: Vec::new(),
        warnings: Vec::new(),
    };
    for rec in r.by_ref() {
        match rec? {
            Record::Show(f) => rcg.frames.push(*f),
            Record::PlayMode { time, mode } => rcg.playmodes.push((time, mode)),
            Record::Team(t) => {
                rcg.teams = t.names.clone();
                rcg.team_changes.push(t);
            }
            Record::Msg(m) => rcg.messages.push(m),
            _ => {}
        }
    }
    let (h, w) = r.into_parts();
    rcg.header = h;
    rcg.warnings = w;
    Ok(rcg)
}

/// Text v4/v5/v6: one record per line.
struct TextBackend {
    buf: Vec<u8>,
    line: u64,
    offset: u64,
}

impl TextBackend {
    fn next(&mut self, src: &mut Source, ctx: &mut Ctx<'_>) -> Result<Option<Record>, LogError> {
        loop {
            let start = self.offset;
            let (complete, consumed) = match read_line(&mut *src.reader, &mut self.buf, ctx.opts.max_record) {
                Ok(None) => return Ok(None),
                Ok(Some(x)) => x,
                Err(None) => {
                    self.line += 1;
                    let loc = ctx.loc.at_line(self.line, 1);
                    if ctx.opts.lenient {
                        ctx.warn(loc, "skipped_record", "record too long");
                        continue;
                    }
                    return Err(LogError::TooLong { loc, limit: ctx.opts.max_record });
                }
                Err(Some(e)) => {
                    if Source::is_truncation(&e) {
                        let mut loc = ctx.loc.at_line(self.line + 1, 1);
                        loc.offset = Some(start);
                        ctx.warn(loc, "truncated", format!("compressed stream ends early: {e}"));
                        return Ok(None);
                    }
                    return Err(src.io_error(e, start));
                }
            };
            self.line += 1;
            self.offset += consumed;
            let s = &self.buf[..];
            if let Some(i) = memchr::memchr(0, s) {
                let mut loc = ctx.loc.at_line(self.line, i as u64 + 1);
                loc.offset = Some(start + i as u64);
                ctx.warn(loc, "truncated", format!("NUL padding at byte {}: the log stops here", start + i as u64));
                return Ok(None);
            }
            if s.iter().all(|b| b.is_ascii_whitespace()) {
                continue;
            }
            if self.line == 1 && s.starts_with(b"ULG") {
                continue;
            }
            let res = parse_line(s, ctx.header);
            match res {
                Ok(Some(r)) => return Ok(Some(r)),
                Ok(None) => continue,
                Err(e) => {
                    let mut loc = ctx.loc.at_line(self.line, e.pos as u64 + 1);
                    if !complete {
                        loc.offset = Some(start);
                        ctx.warn(loc, "truncated", format!("the last line is incomplete (byte {start}): the log stops here"));
                        return Ok(None);
                    }
                    let err = perr_to_error(e, loc, s);
                    if ctx.opts.lenient {
                        ctx.warn(err.location().clone(), "skipped_record", err.to_string());
                        continue;
                    }
                    return Err(err);
                }
            }
        }
    }
}

pub(crate) fn perr_to_error(e: PErr, loc: Location, s: &[u8]) -> LogError {
    match e.param {
        Some(p) => LogError::Param { loc, source: p },
        None => LogError::syntax(loc, e.expected, s.get(e.pos..).unwrap_or(&[])),
    }
}

/// Applies one parameter line, `(server_param ...)`, `(player_param ...)` or
/// `(player_type ...)`, as a text log holds it and as rcssserver sends it to
/// a client at connection, to `header` (a `player_type` line starts from the
/// default type of `header.server` and is appended to `header.player_types`).
/// Unknown parameter names are ignored, as when reading a log. The error
/// gives the column (line 1) and what was expected.
pub fn read_param_line(line: &str, header: &mut Header) -> Result<(), LogError> {
    let s = line.trim_end().as_bytes();
    let loc = Location::file(None);
    match text::parse_header_line(s, header) {
        Some(Ok(_)) => Ok(()),
        Some(Err(e)) => {
            let at = loc.at_line(1, e.pos as u64 + 1);
            Err(perr_to_error(e, at, s))
        }
        None => Err(LogError::syntax(loc.at_line(1, 1), "a parameter line: (server_param, (player_param or (player_type", s)),
    }
}

/// One text line to a record; Ok(None) for header lines handled in place.
fn parse_line(s: &[u8], header: &mut Header) -> Result<Option<Record>, PErr> {
    if s.starts_with(b"(show ") {
        let mut f = Box::new(Frame::empty());
        text::parse_show(s, &mut f)?;
        return Ok(Some(Record::Show(f)));
    }
    if s.starts_with(b"(playmode ") {
        let (time, mode) = text::parse_playmode(s)?;
        return Ok(Some(Record::PlayMode { time, mode }));
    }
    if s.starts_with(b"(team ") {
        return Ok(Some(Record::Team(text::parse_team(s)?)));
    }
    if s.starts_with(b"(msg ") {
        return Ok(Some(Record::Msg(text::parse_msg(s)?)));
    }
    match text::parse_header_line(s, header) {
        Some(Ok(HeaderKind::Server)) => Ok(Some(Record::ServerParam(Box::new(header.server.clone())))),
        Some(Ok(HeaderKind::Player)) => Ok(Some(Record::PlayerParam(Box::new(header.player.clone())))),
        Some(Ok(HeaderKind::Type)) => match header.player_types.last() {
            Some(t) => Ok(Some(Record::PlayerType(Box::new(t.clone())))),
            None => Ok(None),
        },
        Some(Err(e)) => Err(e),
        None => Err(PErr { pos: 0, expected: "a record: (show, (playmode, (team, (msg, (server_param, (player_param or (player_type", param: None }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parameter_line_sets_what_it_names_and_errors_say_where() {
        let mut h = Header::default();
        read_param_line("(server_param (ball_decay 0.9)(goal_width 14.5)(clang_win_size 300))\n", &mut h).unwrap();
        assert_eq!(h.server.ball_decay, 0.9);
        assert_eq!(h.server.goal_width, 14.5);
        read_param_line("(player_type (id 3)(player_decay 0.45))", &mut h).unwrap();
        assert_eq!(h.player_types.len(), 1);
        assert_eq!((h.player_types[0].id, h.player_types[0].player_decay), (3, 0.45));
        let e = read_param_line("(server_param (ball_decay abc))", &mut h).unwrap_err();
        assert!(e.to_string().contains("ball_decay") && e.to_string().contains(":1:"), "{e}");
        let e = read_param_line("(show 1 ((b) 0 0 0 0))", &mut h).unwrap_err();
        assert!(e.to_string().contains("server_param"), "{e}");
        let e = read_param_line("(server_param (ball_decay 0.9)", &mut h).unwrap_err();
        assert!(e.to_string().contains("1:"), "{e}");
    }
}
