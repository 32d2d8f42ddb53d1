//! Text RCG writer (v4, v5 default, v6), in rcssserver's order: for each
//! step a `playmode` line if the mode changed, a `team` line if names or
//! score changed, then the `show`; at the end the `(result ...)` message and
//! the tail `team` line (rcssserver 19 writes the message first, then the team).

use super::{Header, TeamRecord};
use crate::num::push_fixed;
use goalmine_core::params::format_float;
use goalmine_core::{Frame, PlayMode, PlayerState, ViewQuality};
use goalmine_core::frame::show_precision::{ANGLE_DECIMALS, POS_DECIMALS, VEL_DECIMALS};
use std::io::{self, Write};
use std::path::Path;

/// Which text format to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WriteVersion {
    /// `ULG4`: 3 stamina numbers, 11 counters.
    V4,
    /// `ULG5`: adds stamina capacity (rcssserver 13-17 default).
    #[default]
    V5,
    /// `ULG6`: adds `(fp ..)` and the change_focus counter (rcssserver 18+).
    V6,
}

/// Writes a text game log to any `Write`.
pub struct RcgWriter<W: Write> {
    out: W,
    version: WriteVersion,
    buf: Vec<u8>,
    mode: Option<PlayMode>,
    team: TeamRecord,
    team_written: bool,
    last_time: u32,
}

impl RcgWriter<Box<dyn Write>> {
    /// Creates a file; with `gzip` the content is gzip-compressed.
    pub fn create(path: impl AsRef<Path>, version: WriteVersion, gzip: bool) -> io::Result<Self> {
        let f = io::BufWriter::with_capacity(1 << 16, std::fs::File::create(path)?);
        let out: Box<dyn Write> = if gzip {
            Box::new(flate2::write::GzEncoder::new(f, flate2::Compression::default()))
        } else {
            Box::new(f)
        };
        Ok(RcgWriter::new(out, version))
    }
}

impl<W: Write> RcgWriter<W> {
    /// A writer; nothing is written until [`RcgWriter::write_header`].
    pub fn new(out: W, version: WriteVersion) -> Self {
        RcgWriter {
            out,
            version,
            buf: Vec::with_capacity(8192),
            mode: None,
            team: TeamRecord::default(),
            team_written: false,
            last_time: 0,
        }
    }

    /// Sets the team names used by the automatic team lines.
    pub fn set_team_names(&mut self, names: [Option<String>; 2]) {
        if self.team.names != names {
            self.team.names = names;
            self.team_written = false;
        }
    }

    /// `ULGn`, `server_param`, `player_param` and the `player_type` lines.
    /// Parameters come from the raw pairs when the header has them (every
    /// parameter as the server wrote it), otherwise from the typed structs.
    pub fn write_header(&mut self, h: &Header) -> io::Result<()> {
        let v = match self.version {
            WriteVersion::V4 => 4,
            WriteVersion::V5 => 5,
            WriteVersion::V6 => 6,
        };
        writeln!(self.out, "ULG{v}")?;
        let server: Vec<(String, String)> = if h.server_raw.is_empty() {
            let mut e: Vec<_> = h.server.entries().into_iter().map(|(n, v)| (n.to_string(), v.to_string())).collect();
            e.sort();
            e
        } else {
            h.server_raw.clone()
        };
        write_pairs(&mut self.out, "server_param", &server)?;
        let player: Vec<(String, String)> = if h.player_raw.is_empty() {
            let mut e: Vec<_> = h.player.entries().into_iter().map(|(n, v)| (n.to_string(), v.to_string())).collect();
            e.sort();
            e
        } else {
            h.player_raw.clone()
        };
        write_pairs(&mut self.out, "player_param", &player)?;
        for t in &h.player_types {
            let e: Vec<_> = t.entries().into_iter().map(|(n, v)| (n.to_string(), v.to_string())).collect();
            write_pairs(&mut self.out, "player_type", &e)?;
        }
        Ok(())
    }

    /// A `(playmode T NAME)` line (also remembered, so `write_frame` does not repeat it).
    pub fn write_playmode(&mut self, time: u32, mode: PlayMode) -> io::Result<()> {
        self.mode = Some(mode);
        writeln!(self.out, "(playmode {time} {})", mode.name())
    }

    /// A `team` line as given (penalty misses are only known from here).
    pub fn write_team(&mut self, t: &TeamRecord) -> io::Result<()> {
        self.team = t.clone();
        self.team_written = true;
        let name = |n: &Option<String>| n.clone().unwrap_or_else(|| "null".into());
        write!(self.out, "(team {} {} {} {} {}", t.time, name(&t.names[0]), name(&t.names[1]), t.score[0], t.score[1])?;
        if let Some(p) = t.penalty {
            write!(self.out, " {} {} {} {}", p[0], p[1], p[2], p[3])?;
        }
        writeln!(self.out, ")")
    }

    /// A `(msg T BOARD "TEXT")` line.
    pub fn write_msg(&mut self, time: u32, board: u32, text: &str) -> io::Result<()> {
        writeln!(self.out, "(msg {time} {board} \"{text}\")")
    }

    /// One step: a playmode line if the frame's mode changed, a team line if
    /// its score or penalty score changed (or names were set), then the show.
    pub fn write_frame(&mut self, f: &Frame) -> io::Result<()> {
        if self.mode != Some(f.play_mode) {
            self.write_playmode(f.time, f.play_mode)?;
        }
        let pen = self.team.penalty.map(|p| [p[0], p[2]]);
        if !self.team_written || self.team.score != f.score || pen != f.penalty_score {
            let mut t = self.team.clone();
            t.time = f.time;
            t.score = f.score;
            t.penalty = f.penalty_score.map(|p| {
                let old = self.team.penalty.unwrap_or([0; 4]);
                [p[0], old[1], p[1], old[3]]
            });
            self.write_team(&t)?;
        }
        self.last_time = f.time;
        self.buf.clear();
        show_line(&mut self.buf, f, self.version);
        self.out.write_all(&self.buf)
    }

    /// The tail: `(msg T 1 "(result STAMP LEFT_s-vs-RIGHT_s)")` when `stamp`
    /// (`YYYYMMDDhhmm`) is given, then the final team line; returns the output.
    pub fn finish(mut self, stamp: Option<&str>) -> io::Result<W> {
        let t = self.last_time;
        if let Some(s) = stamp {
            let name = crate::name::score_part(&self.team);
            self.write_msg(t, 1, &format!("(result {s} {name})"))?;
        }
        let mut team = self.team.clone();
        team.time = t;
        self.write_team(&team)?;
        self.out.flush()?;
        Ok(self.out)
    }

    /// Flushes and returns the output without a tail.
    pub fn into_inner(mut self) -> io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}

fn write_pairs(out: &mut impl Write, head: &str, pairs: &[(String, String)]) -> io::Result<()> {
    write!(out, "({head} ")?;
    for (n, v) in pairs {
        write!(out, "({n} {v})")?;
    }
    writeln!(out, ")")
}

/// Appends one `show` line (with newline) for `f` in the given version.
pub fn show_line(out: &mut Vec<u8>, f: &Frame, v: WriteVersion) {
    let _ = write!(out, "(show {} ((b) ", f.time);
    push_fixed(out, f.ball.pos.x, POS_DECIMALS);
    out.push(b' ');
    push_fixed(out, f.ball.pos.y, POS_DECIMALS);
    out.push(b' ');
    push_fixed(out, f.ball.vel.x, VEL_DECIMALS);
    out.push(b' ');
    push_fixed(out, f.ball.vel.y, VEL_DECIMALS);
    out.push(b')');
    for p in &f.players {
        out.push(b' ');
        player(out, p, v);
    }
    out.extend_from_slice(b")\n");
}

fn player(out: &mut Vec<u8>, p: &PlayerState, v: WriteVersion) {
    let _ = write!(out, "(({} {}) {} ", p.side.letter(), p.unum, p.player_type);
    if p.state == 0 {
        out.push(b'0');
    } else {
        let _ = write!(out, "0x{:x}", p.state);
    }
    for (x, d) in [
        (p.pos.x, POS_DECIMALS),
        (p.pos.y, POS_DECIMALS),
        (p.vel.x, VEL_DECIMALS),
        (p.vel.y, VEL_DECIMALS),
        (p.body, ANGLE_DECIMALS),
        (p.neck, ANGLE_DECIMALS),
    ] {
        out.push(b' ');
        push_fixed(out, x, d);
    }
    if let Some(pt) = p.point_to {
        out.push(b' ');
        push_fixed(out, pt.x, 4);
        out.push(b' ');
        push_fixed(out, pt.y, 4);
    }
    let q = if p.view_quality == ViewQuality::High { 'h' } else { 'l' };
    let _ = write!(out, " (v {q} {})", format_float(p.view_width));
    if v == WriteVersion::V6 {
        let (d, a) = p.focus.unwrap_or((0.0, 0.0));
        let _ = write!(out, " (fp {} {})", format_float(d), format_float(a));
    }
    let _ = write!(out, " (s {} {} {}", format_float(p.stamina), format_float(p.effort), format_float(p.recovery));
    if v != WriteVersion::V4 {
        let _ = write!(out, " {}", format_float(p.capacity.unwrap_or(0.0)));
    }
    out.push(b')');
    if let Some(a) = p.attention {
        let _ = write!(out, " (f {} {})", a.side.letter(), a.unum);
    }
    out.extend_from_slice(b" (c");
    let c = p.counters.to_array();
    let n = if v == WriteVersion::V6 { 12 } else { 11 };
    for x in &c[..n] {
        let _ = write!(out, " {x}");
    }
    out.extend_from_slice(b"))");
}
