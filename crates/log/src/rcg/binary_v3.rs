//! Binary v3 (`ULG` 0x03): big-endian chunks of `Int16 mode` + payload
//! (log-formats.md 2.6). Every Int32 is value x 65536; angles in radians.
//!
//! Decoded: SHOW (ball, 22 players, time), PM, TEAM, MSG, PT (id and the
//! first 11 type fields, up to effort_min), and the leading fields of PARAM (`server_params_t`)
//! up to `kick_rand` plus the ball block, whose order librcsc and the spec's
//! sources agree on. The rest of PARAM and all of PPARAM are skipped: their
//! layouts are not given by the spec. v3 records no tackle counter, no stamina
//! capacity, no focus point, no attention target and only 16 state bits.

use super::backend::Ctx;
use super::{Message, Record, TeamRecord};
use crate::error::LogError;
use crate::input::Source;
use goalmine_core::{Counters, Frame, PlayMode, PlayerId, ViewQuality};
use std::io::{ErrorKind, Read};

const SHOW_MODE: u16 = 1;
const MSG_MODE: u16 = 2;
const PM_MODE: u16 = 5;
const TEAM_MODE: u16 = 6;
const PT_MODE: u16 = 7;
const PARAM_MODE: u16 = 8;
const PPARAM_MODE: u16 = 9;

const SHOW_SIZE: usize = 1428;
const PARAM_SIZE: usize = 396;
const PPARAM_SIZE: usize = 132;
const PT_SIZE: usize = 88;
const TEAM_SIZE: usize = 36;
const SCALE: f64 = 65536.0;

pub(crate) struct V3Backend {
    offset: u64,
    buf: Vec<u8>,
    /// PM and TEAM chunks carry no time: they wait here for the next show,
    /// whose time they get (the server writes them just before it).
    pending: std::collections::VecDeque<Record>,
    /// A show read while pending records were still to be handed out.
    ready: std::collections::VecDeque<Record>,
    last_time: u32,
}

fn be16(b: &[u8], i: usize) -> u16 {
    u16::from_be_bytes([b[i], b[i + 1]])
}

fn be32(b: &[u8], i: usize) -> i32 {
    i32::from_be_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]])
}

fn fx(b: &[u8], i: usize) -> f64 {
    be32(b, i) as f64 / SCALE
}

fn deg(b: &[u8], i: usize) -> f64 {
    (be32(b, i) as f64 / SCALE).to_degrees()
}

enum Got {
    Full,
    Eof,
    Partial,
}

impl V3Backend {
    pub fn new(offset: u64) -> Self {
        V3Backend { offset, buf: Vec::with_capacity(SHOW_SIZE), pending: Default::default(), ready: Default::default(), last_time: 0 }
    }

    fn fill(&mut self, src: &mut Source, n: usize) -> Result<Got, std::io::Error> {
        self.buf.clear();
        self.buf.resize(n, 0);
        let mut got = 0;
        while got < n {
            match src.reader.read(&mut self.buf[got..]) {
                Ok(0) => break,
                Ok(k) => got += k,
                Err(e) if e.kind() == ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            }
        }
        self.offset += got as u64;
        Ok(if got == n {
            Got::Full
        } else if got == 0 {
            Got::Eof
        } else {
            Got::Partial
        })
    }

    /// Reads `n` bytes; Ok(false) when the data ends first (with a warning
    /// unless it ended exactly at a chunk boundary).
    fn read(&mut self, src: &mut Source, ctx: &mut Ctx<'_>, n: usize, chunk_start: u64, first: bool) -> Result<bool, LogError> {
        match self.fill(src, n) {
            Ok(Got::Full) => Ok(true),
            Ok(Got::Eof) if first => Ok(false),
            Ok(_) => {
                ctx.warn(
                    ctx.loc.at_offset(chunk_start),
                    "truncated",
                    format!("the data ends inside a chunk starting at byte {chunk_start}: the log stops here"),
                );
                Ok(false)
            }
            Err(e) if Source::is_truncation(&e) => {
                ctx.warn(ctx.loc.at_offset(chunk_start), "truncated", format!("compressed stream ends early: {e}"));
                Ok(false)
            }
            Err(e) => Err(src.io_error(e, self.offset)),
        }
    }

    pub fn next(&mut self, src: &mut Source, ctx: &mut Ctx<'_>) -> Result<Option<Record>, LogError> {
        loop {
            if let Some(r) = self.ready.pop_front() {
                return Ok(Some(r));
            }
            match self.chunk(src, ctx)? {
                None => {
                    // The tail (team after the last show) gets the last show's time.
                    let t = self.last_time;
                    return Ok(self.pending.pop_front().map(|r| stamp(r, t)));
                }
                Some(Record::Show(f)) => {
                    let t = f.time;
                    self.last_time = t;
                    while let Some(r) = self.pending.pop_front() {
                        self.ready.push_back(stamp(r, t));
                    }
                    self.ready.push_back(Record::Show(f));
                }
                Some(r @ (Record::PlayMode { .. } | Record::Team(_) | Record::Msg(_))) => {
                    if self.pending.len() < 10_000 {
                        self.pending.push_back(r);
                    }
                }
                Some(r) => return Ok(Some(r)),
            }
        }
    }

    fn chunk(&mut self, src: &mut Source, ctx: &mut Ctx<'_>) -> Result<Option<Record>, LogError> {
        loop {
            let start = self.offset;
            if !self.read(src, ctx, 2, start, true)? {
                return Ok(None);
            }
            let mode = be16(&self.buf, 0);
            let size = match mode {
                SHOW_MODE => SHOW_SIZE,
                PM_MODE => 1,
                TEAM_MODE => TEAM_SIZE,
                PT_MODE => PT_SIZE,
                PARAM_MODE => PARAM_SIZE,
                PPARAM_MODE => PPARAM_SIZE,
                MSG_MODE => 4,
                0 if self.buf == [0, 0] => {
                    ctx.warn(ctx.loc.at_offset(start), "truncated", format!("NUL padding at byte {start}: the log stops here"));
                    return Ok(None);
                }
                _ => {
                    // Chunks carry no length: after an unknown mode there is no way to resynchronise.
                    let loc = ctx.loc.at_offset(start);
                    if ctx.opts.lenient {
                        ctx.warn(loc, "skipped_record", format!("unknown chunk mode {mode}: the rest is skipped"));
                        return Ok(None);
                    }
                    return Err(LogError::Syntax {
                        loc,
                        expected: "chunk mode 1, 2, 5, 6, 7, 8 or 9".into(),
                        found: mode.to_string(),
                    });
                }
            };
            if !self.read(src, ctx, size, start, false)? {
                return Ok(None);
            }
            let b = &self.buf;
            let rec = match mode {
                SHOW_MODE => Some(Record::Show(Box::new(self.show()))),
                PM_MODE => match PlayMode::from_id(b[0]) {
                    Some(m) => Some(Record::PlayMode { time: 0, mode: m }),
                    None => {
                        let loc = ctx.loc.at_offset(start + 2);
                        let e = LogError::Syntax { loc: loc.clone(), expected: "a play mode id 0..51".into(), found: b[0].to_string() };
                        if ctx.opts.lenient {
                            ctx.warn(loc, "skipped_record", e.to_string());
                            None
                        } else {
                            return Err(e);
                        }
                    }
                },
                TEAM_MODE => Some(Record::Team(team(b))),
                PT_MODE => {
                    let t = player_type(b, ctx);
                    if ctx.header.player_types.len() < 1000 {
                        ctx.header.player_types.push(t.clone());
                    }
                    Some(Record::PlayerType(Box::new(t)))
                }
                PARAM_MODE => {
                    server_params(b, &mut ctx.header.server);
                    Some(Record::ServerParam(Box::new(ctx.header.server.clone())))
                }
                PPARAM_MODE => Some(Record::PlayerParam(Box::new(ctx.header.player.clone()))),
                MSG_MODE => {
                    let board = be16(b, 0) as u32;
                    let len = be16(b, 2) as usize;
                    if !self.read(src, ctx, len, start, false)? {
                        return Ok(None);
                    }
                    let raw = &self.buf[..];
                    let end = memchr::memchr(0, raw).unwrap_or(raw.len());
                    Some(Record::Msg(Message { time: 0, board, text: String::from_utf8_lossy(&raw[..end]).into_owned() }))
                }
                _ => None,
            };
            if let Some(r) = rec {
                return Ok(Some(r));
            }
        }
    }

    fn show(&self) -> Frame {
        let b = &self.buf;
        let mut f = Frame::empty();
        f.ball.pos.x = fx(b, 0);
        f.ball.pos.y = fx(b, 4);
        f.ball.vel.x = fx(b, 8);
        f.ball.vel.y = fx(b, 12);
        for i in 0..22 {
            let o = 16 + i * 64;
            let p = &mut f.players[i];
            let id = PlayerId::from_index(i);
            p.side = id.side;
            p.unum = id.unum;
            p.state = be16(b, o) as u32;
            p.player_type = be16(b, o + 2);
            p.pos.x = fx(b, o + 4);
            p.pos.y = fx(b, o + 8);
            p.vel.x = fx(b, o + 12);
            p.vel.y = fx(b, o + 16);
            p.body = deg(b, o + 20);
            p.neck = deg(b, o + 24);
            p.view_width = deg(b, o + 28);
            p.view_quality = if be16(b, o + 32) == 0 { ViewQuality::Low } else { ViewQuality::High };
            p.stamina = fx(b, o + 36);
            p.effort = fx(b, o + 40);
            p.recovery = fx(b, o + 44);
            let c = |k: usize| be16(b, o + 48 + 2 * k) as u32;
            // v3 order: kick, dash, turn, say, turn_neck, catch, move, change_view.
            p.counters = Counters {
                kick: c(0),
                dash: c(1),
                turn: c(2),
                say: c(3),
                turn_neck: c(4),
                catch: c(5),
                moves: c(6),
                change_view: c(7),
                ..Counters::default()
            };
        }
        f.time = be16(b, 1424) as u32;
        f
    }
}

fn team(b: &[u8]) -> TeamRecord {
    let name = |o: usize| {
        let raw = &b[o..o + 16];
        let end = memchr::memchr(0, raw).unwrap_or(16);
        let s = String::from_utf8_lossy(&raw[..end]).trim().to_string();
        (!s.is_empty() && s != "null").then_some(s)
    };
    TeamRecord {
        time: 0,
        names: [name(0), name(18)],
        score: [be16(b, 16) as u32, be16(b, 34) as u32],
        penalty: None,
    }
}

fn player_type(b: &[u8], ctx: &Ctx<'_>) -> goalmine_core::PlayerType {
    let mut t = goalmine_core::PlayerType::default_of(&ctx.header.server);
    t.id = be16(b, 0) as i64;
    let v = |k: usize| fx(b, 4 + 4 * k);
    t.player_speed_max = v(0);
    t.stamina_inc_max = v(1);
    t.player_decay = v(2);
    t.inertia_moment = v(3);
    t.dash_power_rate = v(4);
    t.player_size = v(5);
    t.kickable_margin = v(6);
    t.kick_rand = v(7);
    t.extra_stamina = v(8);
    t.effort_max = v(9);
    t.effort_min = v(10);
    // The fields after effort_min are not at the next offsets in librcsc's
    // files (checked against the text header); they keep the server defaults.
    t
}

fn server_params(b: &[u8], sp: &mut goalmine_core::ServerParams) {
    let v = |k: usize| fx(b, 4 * k);
    sp.goal_width = v(0);
    sp.inertia_moment = v(1);
    sp.player_size = v(2);
    sp.player_decay = v(3);
    sp.player_rand = v(4);
    sp.player_weight = v(5);
    sp.player_speed_max = v(6);
    sp.player_accel_max = v(7);
    sp.stamina_max = v(8);
    sp.stamina_inc_max = v(9);
    sp.recover_init = v(10);
    sp.recover_dec_thr = v(11);
    sp.recover_min = v(12);
    sp.recover_dec = v(13);
    sp.effort_init = v(14);
    sp.effort_dec_thr = v(15);
    sp.effort_min = v(16);
    sp.effort_dec = v(17);
    sp.effort_inc_thr = v(18);
    sp.effort_inc = v(19);
    sp.kick_rand = v(20);
}

fn stamp(mut r: Record, t: u32) -> Record {
    match &mut r {
        Record::PlayMode { time, .. } => *time = t,
        Record::Team(x) => x.time = t,
        Record::Msg(m) => m.time = t,
        _ => {}
    }
    r
}
