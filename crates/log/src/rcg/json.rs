//! JSON game logs (rcssserver 17 `ULG6`+array, 18 `JSON`, 19 `[`): a bounded
//! scanner cuts the top-level array into elements, each parsed with serde_json.

use super::backend::Ctx;
use super::{Message, Record, TeamRecord};
use crate::error::{LogError, Location};
use crate::input::Source;
use goalmine_core::{Counters, Frame, PlayMode, PlayerId, Side, Vec2, ViewQuality};
use serde_json::{Map, Value};
use std::io::BufRead;

pub(crate) struct JsonBackend {
    offset: u64,
    buf: Vec<u8>,
    opened: bool,
    ended: bool,
}

type Obj = Map<String, Value>;

impl JsonBackend {
    pub fn new(offset: u64) -> Self {
        JsonBackend { offset, buf: Vec::new(), opened: false, ended: false }
    }

    /// Next element's bytes into `self.buf`; Ok(false) at the end.
    fn next_element(&mut self, src: &mut Source, ctx: &mut Ctx<'_>) -> Result<Option<u64>, LogError> {
        self.buf.clear();
        let mut depth = 0u32;
        let mut in_str = false;
        let mut esc = false;
        let mut start = None;
        loop {
            let avail = match src.reader.fill_buf() {
                Ok(a) => a,
                Err(e) if Source::is_truncation(&e) => {
                    ctx.warn(ctx.loc.at_offset(self.offset), "truncated", format!("compressed stream ends early: {e}"));
                    return Ok(None);
                }
                Err(e) => return Err(src.io_error(e, self.offset)),
            };
            if avail.is_empty() {
                if start.is_some() || !self.ended {
                    let at = start.unwrap_or(self.offset);
                    ctx.warn(ctx.loc.at_offset(at), "truncated", format!("JSON ends early at byte {}", self.offset));
                }
                return Ok(None);
            }
            let mut used = 0;
            let mut done = false;
            for &b in avail {
                used += 1;
                self.offset += 1;
                if start.is_none() {
                    match b {
                        b' ' | b'\t' | b'\r' | b'\n' | b',' => continue,
                        b'[' if !self.opened => {
                            self.opened = true;
                            continue;
                        }
                        b']' if self.opened => {
                            self.ended = true;
                            continue;
                        }
                        b'{' if self.opened && !self.ended => {
                            start = Some(self.offset - 1);
                            depth = 1;
                            self.buf.push(b);
                            continue;
                        }
                        0 => {
                            src.reader.consume(used);
                            ctx.warn(
                                ctx.loc.at_offset(self.offset - 1),
                                "truncated",
                                format!("NUL padding at byte {}: the log stops here", self.offset - 1),
                            );
                            return Ok(None);
                        }
                        _ => {
                            let loc = ctx.loc.at_offset(self.offset - 1);
                            src.reader.consume(used);
                            return Err(LogError::syntax(loc, "`{` starting an element of the top-level array", &[b]));
                        }
                    }
                }
                self.buf.push(b);
                if in_str {
                    if esc {
                        esc = false;
                    } else if b == b'\\' {
                        esc = true;
                    } else if b == b'"' {
                        in_str = false;
                    }
                } else {
                    match b {
                        b'"' => in_str = true,
                        b'{' | b'[' => depth += 1,
                        b'}' | b']' => {
                            depth -= 1;
                            if depth == 0 {
                                done = true;
                                break;
                            }
                        }
                        _ => {}
                    }
                }
            }
            src.reader.consume(used);
            if done {
                return Ok(start);
            }
            if self.buf.len() > ctx.opts.max_record {
                return Err(LogError::TooLong { loc: ctx.loc.at_offset(start.unwrap_or(0)), limit: ctx.opts.max_record });
            }
        }
    }

    pub fn next(&mut self, src: &mut Source, ctx: &mut Ctx<'_>) -> Result<Option<Record>, LogError> {
        loop {
            let Some(at) = self.next_element(src, ctx)? else { return Ok(None) };
            let loc = ctx.loc.at_offset(at);
            let res = serde_json::from_slice::<Value>(&self.buf)
                .map_err(|e| LogError::Json { loc: loc.clone(), message: e.to_string() })
                .and_then(|v| element(v, &loc, ctx));
            match res {
                Ok(Some(r)) => return Ok(Some(r)),
                Ok(None) => continue,
                Err(e) if ctx.opts.lenient => ctx.warn(loc, "skipped_record", e.to_string()),
                Err(e) => return Err(e),
            }
        }
    }
}

fn bad(loc: &Location, what: &str) -> LogError {
    LogError::Json { loc: loc.clone(), message: format!("expected {what}") }
}

fn num(o: &Obj, k: &str) -> Option<f64> {
    o.get(k).and_then(Value::as_f64)
}

fn uint(o: &Obj, k: &str) -> Option<u32> {
    o.get(k).and_then(Value::as_u64).and_then(|v| u32::try_from(v).ok())
}

fn value_text(v: &Value) -> String {
    match v {
        Value::String(s) => format!("\"{s}\""),
        Value::Bool(b) => u8::from(*b).to_string(),
        other => other.to_string(),
    }
}

fn element(v: Value, loc: &Location, ctx: &mut Ctx<'_>) -> Result<Option<Record>, LogError> {
    let Value::Object(top) = v else { return Err(bad(loc, "an object")) };
    let Some((key, body)) = top.into_iter().next() else { return Ok(None) };
    let obj = || -> Result<&Obj, LogError> { body.as_object().ok_or_else(|| bad(loc, "an object value")) };
    match key.as_str() {
        "version" => {
            if let Some(v) = body.as_str() {
                ctx.header.server_version = Some(v.to_string());
            }
            Ok(None)
        }
        "timestamp" => Ok(None),
        "server_param" | "player_param" | "player_type" => {
            let o = obj()?;
            let h = &mut *ctx.header;
            let mut t = goalmine_core::PlayerType::default_of(&h.server);
            let mut raw = Vec::new();
            for (k, v) in o {
                let text = value_text(v);
                let r = match key.as_str() {
                    "server_param" => h.server.set_by_name(k, &text),
                    "player_param" => h.player.set_by_name(k, &text),
                    _ => t.set_by_name(k, &text),
                };
                r.map_err(|source| LogError::Param { loc: loc.clone(), source })?;
                raw.push((k.clone(), text));
            }
            Ok(Some(match key.as_str() {
                "server_param" => {
                    h.server_raw = raw;
                    Record::ServerParam(Box::new(h.server.clone()))
                }
                "player_param" => {
                    h.player_raw = raw;
                    Record::PlayerParam(Box::new(h.player.clone()))
                }
                _ => {
                    if h.player_types.len() < 1000 {
                        h.player_types.push(t.clone());
                    }
                    Record::PlayerType(Box::new(t))
                }
            }))
        }
        "playmode" => {
            let o = obj()?;
            let time = uint(o, "time").ok_or_else(|| bad(loc, "playmode.time"))?;
            let mode = o
                .get("mode")
                .and_then(Value::as_str)
                .and_then(PlayMode::from_name)
                .ok_or_else(|| bad(loc, "playmode.mode, a play mode name"))?;
            Ok(Some(Record::PlayMode { time, mode }))
        }
        "team" => Ok(Some(Record::Team(team(obj()?, loc)?))),
        "msg" => {
            let o = obj()?;
            Ok(Some(Record::Msg(Message {
                time: uint(o, "time").ok_or_else(|| bad(loc, "msg.time"))?,
                board: uint(o, "board").unwrap_or(1),
                text: o.get("message").and_then(Value::as_str).unwrap_or("").to_string(),
            })))
        }
        "show" => Ok(Some(Record::Show(Box::new(show(obj()?, loc)?)))),
        other => {
            ctx.warn(loc.clone(), "unknown_record", format!("unknown JSON element `{other}` skipped"));
            Ok(None)
        }
    }
}

fn team(o: &Obj, loc: &Location) -> Result<TeamRecord, LogError> {
    let time = uint(o, "time").ok_or_else(|| bad(loc, "team.time"))?;
    let mut t = TeamRecord { time, ..Default::default() };
    let mut pen = [0u32; 4];
    let mut has_pen = false;
    for (i, k) in ["l", "r"].iter().enumerate() {
        let Some(s) = o.get(*k).and_then(Value::as_object) else { continue };
        t.names[i] = s.get("name").and_then(Value::as_str).filter(|n| !n.is_empty() && *n != "null").map(str::to_string);
        t.score[i] = uint(s, "score").unwrap_or(0);
        if let (Some(ps), Some(pm)) = (uint(s, "pen_score"), uint(s, "pen_miss")) {
            has_pen = true;
            pen[i * 2] = ps;
            pen[i * 2 + 1] = pm;
        }
    }
    t.penalty = has_pen.then_some(pen);
    Ok(t)
}

fn show(o: &Obj, loc: &Location) -> Result<Frame, LogError> {
    let mut f = Frame::empty();
    f.time = uint(o, "time").ok_or_else(|| bad(loc, "show.time"))?;
    f.stoppage = uint(o, "stime").unwrap_or(0);
    let b = o.get("ball").and_then(Value::as_object).ok_or_else(|| bad(loc, "show.ball"))?;
    f.ball.pos = Vec2::new(num(b, "x").unwrap_or(0.0), num(b, "y").unwrap_or(0.0));
    f.ball.vel = Vec2::new(num(b, "vx").unwrap_or(0.0), num(b, "vy").unwrap_or(0.0));
    let players = o.get("players").and_then(Value::as_array).ok_or_else(|| bad(loc, "show.players"))?;
    for p in players {
        let p = p.as_object().ok_or_else(|| bad(loc, "a player object"))?;
        let side = p.get("side").and_then(Value::as_str).and_then(|s| s.chars().next()).and_then(Side::from_letter);
        let unum = uint(p, "unum").filter(|u| (1..=11).contains(u));
        let (Some(side), Some(unum)) = (side, unum) else { return Err(bad(loc, "player side l/r and unum 1..11")) };
        let id = PlayerId { side, unum: unum as u8 };
        let s = &mut f.players[id.index()];
        s.player_type = uint(p, "type").unwrap_or(0).min(u16::MAX as u32) as u16;
        s.state = uint(p, "state").unwrap_or(0);
        s.pos = Vec2::new(num(p, "x").unwrap_or(0.0), num(p, "y").unwrap_or(0.0));
        s.vel = Vec2::new(num(p, "vx").unwrap_or(0.0), num(p, "vy").unwrap_or(0.0));
        s.body = num(p, "body").unwrap_or(0.0);
        s.neck = num(p, "neck").unwrap_or(0.0);
        s.point_to = match (num(p, "px"), num(p, "py")) {
            (Some(x), Some(y)) => Some(Vec2::new(x, y)),
            _ => None,
        };
        s.view_quality = if p.get("vq").and_then(Value::as_str) == Some("l") { ViewQuality::Low } else { ViewQuality::High };
        s.view_width = num(p, "vw").unwrap_or(0.0);
        s.focus = match (num(p, "fdist"), num(p, "fdir")) {
            (Some(d), Some(a)) => Some((d, a)),
            _ => None,
        };
        s.stamina = num(p, "stamina").unwrap_or(0.0);
        s.effort = num(p, "effort").unwrap_or(0.0);
        s.recovery = num(p, "recovery").unwrap_or(0.0);
        s.capacity = num(p, "capacity");
        let fside = p.get("fside").and_then(Value::as_str).and_then(|s| s.chars().next()).and_then(Side::from_letter);
        s.attention = match (fside, uint(p, "fnum").filter(|u| (1..=11).contains(u))) {
            (Some(fs), Some(fu)) => Some(PlayerId { side: fs, unum: fu as u8 }),
            _ => None,
        };
        const C: [&str; 12] = [
            "kick", "dash", "turn", "catch", "move", "turn_neck", "change_view", "say", "tackle", "pointto",
            "attentionto", "change_focus",
        ];
        let mut c = [0u32; 12];
        for (i, k) in C.iter().enumerate() {
            c[i] = uint(p, k).unwrap_or(0);
        }
        s.counters = Counters::from_slice(&c);
    }
    Ok(f)
}
