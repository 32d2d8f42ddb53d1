//! Text RCG (ULG4/5/6) line parsers: a hand-rolled byte cursor, no regex and no
//! per-token allocation on the `show` path.
//!
//! One parser per ULG line kind (show, msg, playmode, team, server/player
//! params) share the cursor; with their tests they are a little over 500 lines.

use super::{Header, Message, TeamRecord};
use crate::num::{parse_f64, parse_state, parse_u32};
use goalmine_core::{Frame, PlayMode, PlayerId, Side, ViewQuality};

/// A parse failure inside one line: byte position and what was expected.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PErr {
    pub pos: usize,
    pub expected: &'static str,
    /// A parameter error, when a known parameter had a bad value.
    pub param: Option<goalmine_core::ParamError>,
}

type R<T> = Result<T, PErr>;

/// A cursor over one line.
pub(crate) struct Cur<'a> {
    pub s: &'a [u8],
    pub p: usize,
}

impl<'a> Cur<'a> {
    pub fn new(s: &'a [u8]) -> Self {
        Cur { s, p: 0 }
    }

    #[inline]
    pub fn err<T>(&self, expected: &'static str) -> R<T> {
        Err(PErr { pos: self.p, expected, param: None })
    }

    #[inline]
    pub fn ws(&mut self) {
        while self.p < self.s.len() && (self.s[self.p] == b' ' || self.s[self.p] == b'\t') {
            self.p += 1;
        }
    }

    #[inline]
    pub fn peek(&self) -> Option<u8> {
        self.s.get(self.p).copied()
    }

    #[inline]
    pub fn eat(&mut self, c: u8) -> bool {
        self.ws();
        if self.peek() == Some(c) {
            self.p += 1;
            true
        } else {
            false
        }
    }

    #[inline]
    pub fn expect(&mut self, c: u8, what: &'static str) -> R<()> {
        if self.eat(c) {
            Ok(())
        } else {
            self.err(what)
        }
    }

    /// The next token: bytes up to whitespace or a parenthesis.
    #[inline]
    pub fn token(&mut self) -> &'a [u8] {
        self.ws();
        let start = self.p;
        while self.p < self.s.len() && !matches!(self.s[self.p], b' ' | b'\t' | b'(' | b')') {
            self.p += 1;
        }
        &self.s[start..self.p]
    }

    /// The next token read by `parse`; on failure the error points at the token.
    #[inline]
    fn number<T>(&mut self, what: &'static str, parse: impl Fn(&[u8]) -> Option<T>) -> R<T> {
        let save = self.p;
        let t = self.token();
        match parse(t) {
            Some(v) => Ok(v),
            None => {
                self.p = save;
                self.ws();
                self.err(what)
            }
        }
    }

    #[inline]
    pub fn f64(&mut self, what: &'static str) -> R<f64> {
        self.number(what, parse_f64)
    }

    #[inline]
    pub fn u32(&mut self, what: &'static str) -> R<u32> {
        self.number(what, parse_u32)
    }

    pub fn lit(&mut self, word: &[u8], what: &'static str) -> R<()> {
        self.ws();
        if self.s[self.p..].starts_with(word) {
            self.p += word.len();
            Ok(())
        } else {
            self.err(what)
        }
    }

    pub fn end(&mut self) -> R<()> {
        self.ws();
        if self.p == self.s.len() {
            Ok(())
        } else {
            self.err("end of line")
        }
    }

    fn side(&mut self) -> R<Side> {
        let save = self.p;
        match self.token() {
            b"l" => Ok(Side::Left),
            b"r" => Ok(Side::Right),
            _ => {
                self.p = save;
                self.ws();
                self.err("side `l` or `r`")
            }
        }
    }

    fn unum(&mut self) -> R<u8> {
        let save = self.p;
        let v = self.u32("uniform number 1..11")?;
        if (1..=11).contains(&v) {
            Ok(v as u8)
        } else {
            self.p = save;
            self.ws();
            self.err("uniform number 1..11")
        }
    }
}

/// Parses `(show T ((b) ...) P*22)` into `f` (players not listed stay as
/// they are in `f`; callers pass a fresh [`Frame::empty`]).
pub(crate) fn parse_show(s: &[u8], f: &mut Frame) -> R<()> {
    let mut c = Cur::new(s);
    c.lit(b"(show", "`(show`")?;
    f.time = c.u32("cycle number")?;
    show_inline_items(&mut c, f)?;
    c.expect(b'(', "`((b)`")?;
    c.expect(b'(', "`((b)`")?;
    c.lit(b"b", "`(b)`")?;
    c.expect(b')', "`)` after `(b`")?;
    f.ball.pos.x = c.f64("ball x")?;
    f.ball.pos.y = c.f64("ball y")?;
    f.ball.vel.x = c.f64("ball vx")?;
    f.ball.vel.y = c.f64("ball vy")?;
    c.expect(b')', "`)` closing the ball")?;
    let mut seen = 0u32;
    loop {
        if c.eat(b')') {
            break;
        }
        parse_player(&mut c, f, &mut seen)?;
    }
    c.end()
}

/// The monitor protocol's show (rcssserver's `dispsender`, v5) carries the
/// play mode and the teams inline: `(show T (pm N) (tm L R SL SR [..]) ((b) ...`.
fn show_inline_items(c: &mut Cur<'_>, f: &mut Frame) -> R<()> {
    loop {
        c.ws();
        let rest = &c.s[c.p..];
        if rest.starts_with(b"(pm ") {
            c.p += 4;
            let id = c.u32("play mode id")?;
            f.play_mode = u8::try_from(id).ok().and_then(PlayMode::from_id).map_or_else(|| c.err("a play mode id (0-51)"), Ok)?;
            c.expect(b')', "`)` after the play mode")?;
        } else if rest.starts_with(b"(tm ") {
            c.p += 4;
            c.token();
            c.token();
            f.score[0] = c.u32("left score")?;
            f.score[1] = c.u32("right score")?;
            let mut pens = [0u32; 4];
            let mut n = 0;
            while !c.eat(b')') {
                if n == 4 {
                    return c.err("`)` closing the team item");
                }
                pens[n] = c.u32("penalty counts")?;
                n += 1;
            }
            f.penalty_score = (n == 4).then_some([pens[0], pens[2]]);
        } else {
            return Ok(());
        }
    }
}

fn parse_player(c: &mut Cur<'_>, f: &mut Frame, seen: &mut u32) -> R<()> {
    c.expect(b'(', "`((SIDE UNUM)` or `)` ending the show")?;
    c.expect(b'(', "`((SIDE UNUM)`")?;
    let side = c.side()?;
    let unum = c.unum()?;
    c.expect(b')', "`)` after the uniform number")?;
    let idx = PlayerId { side, unum }.index();
    if *seen & (1 << idx) != 0 {
        return c.err("each player once per show");
    }
    *seen |= 1 << idx;
    let p = &mut f.players[idx];
    p.side = side;
    p.unum = unum;
    let t = c.u32("player type id")?;
    p.player_type = u16::try_from(t).or_else(|_| c.err("player type id"))?;
    let save = c.p;
    let st = c.token();
    p.state = match parse_state(st) {
        Some(v) => v,
        None => {
            c.p = save;
            c.ws();
            return c.err("state `0` or `0x` hex");
        }
    };
    let mut nums = [0.0f64; 8];
    let mut n = 0;
    loop {
        c.ws();
        match c.peek() {
            Some(b'(') | Some(b')') | None => break,
            _ => {}
        }
        if n == 8 {
            return c.err("`(v` after x y vx vy body neck [pointx pointy]");
        }
        nums[n] = c.f64("a number (x y vx vy body neck [pointx pointy])")?;
        n += 1;
    }
    if n != 6 && n != 8 {
        return c.err("x y vx vy body neck [pointx pointy] before `(v`");
    }
    p.pos.x = nums[0];
    p.pos.y = nums[1];
    p.vel.x = nums[2];
    p.vel.y = nums[3];
    p.body = nums[4];
    p.neck = nums[5];
    p.point_to = if n == 8 { Some(goalmine_core::Vec2::new(nums[6], nums[7])) } else { None };
    p.focus = None;
    p.capacity = None;
    p.attention = None;
    loop {
        if c.eat(b')') {
            return Ok(());
        }
        c.expect(b'(', "`(v`, `(fp`, `(s`, `(f`, `(c` or `)`")?;
        let save = c.p;
        let tag = c.token();
        match tag {
            b"v" => {
                let save = c.p;
                p.view_quality = match c.token() {
                    b"h" => ViewQuality::High,
                    b"l" => ViewQuality::Low,
                    _ => {
                        c.p = save;
                        c.ws();
                        return c.err("view quality `h` or `l`");
                    }
                };
                p.view_width = c.f64("view width")?;
            }
            b"fp" => {
                let d = c.f64("focus distance")?;
                let a = c.f64("focus direction")?;
                p.focus = Some((d, a));
            }
            b"s" => {
                p.stamina = c.f64("stamina")?;
                p.effort = c.f64("effort")?;
                p.recovery = c.f64("recovery")?;
                c.ws();
                if c.peek() != Some(b')') {
                    p.capacity = Some(c.f64("capacity or `)`")?);
                }
            }
            b"f" => {
                let s = c.side()?;
                let u = c.unum()?;
                p.attention = Some(PlayerId { side: s, unum: u });
            }
            // librcsc's converters write `(fl 1)` for `(f l 1)`.
            b"fl" | b"fr" => {
                let s = if tag == b"fl" { Side::Left } else { Side::Right };
                let u = c.unum()?;
                p.attention = Some(PlayerId { side: s, unum: u });
            }
            b"c" => {
                let mut v = [0u32; 12];
                let mut k = 0;
                loop {
                    c.ws();
                    if c.peek() == Some(b')') {
                        break;
                    }
                    if k == 12 {
                        return c.err("`)` after at most 12 counters");
                    }
                    v[k] = c.u32("a counter")?;
                    k += 1;
                }
                if k < 11 {
                    return c.err("11 or 12 counters");
                }
                p.counters = goalmine_core::Counters::from_slice(&v[..k]);
            }
            _ => {
                c.p = save;
                c.ws();
                return c.err("`v`, `fp`, `s`, `f` or `c`");
            }
        }
        c.expect(b')', "`)` closing the group")?;
    }
}

/// `(playmode T NAME)`.
pub(crate) fn parse_playmode(s: &[u8]) -> R<(u32, PlayMode)> {
    let mut c = Cur::new(s);
    c.lit(b"(playmode", "`(playmode`")?;
    let t = c.u32("cycle number")?;
    let save = c.p;
    let name = c.token();
    let mode = std::str::from_utf8(name).ok().and_then(PlayMode::from_name).filter(|m| *m != PlayMode::Null);
    let Some(mode) = mode else {
        c.p = save;
        c.ws();
        return c.err("a play mode name");
    };
    c.expect(b')', "`)`")?;
    c.end()?;
    Ok((t, mode))
}

/// `(team T LEFT RIGHT LS RS [LPS LPM RPS RPM])`.
pub(crate) fn parse_team(s: &[u8]) -> R<TeamRecord> {
    let mut c = Cur::new(s);
    c.lit(b"(team", "`(team`")?;
    let time = c.u32("cycle number")?;
    let mut names: [Option<String>; 2] = [None, None];
    for n in names.iter_mut() {
        let save = c.p;
        let t = c.token();
        if t.is_empty() {
            c.p = save;
            c.ws();
            return c.err("a team name");
        }
        *n = if t == b"null" { None } else { Some(String::from_utf8_lossy(t).into_owned()) };
    }
    let score = [c.u32("left score")?, c.u32("right score")?];
    let mut penalty = None;
    c.ws();
    if c.peek() != Some(b')') {
        penalty = Some([
            c.u32("left penalty score")?,
            c.u32("left penalty misses")?,
            c.u32("right penalty score")?,
            c.u32("right penalty misses")?,
        ]);
    }
    c.expect(b')', "`)`")?;
    c.end()?;
    Ok(TeamRecord { time, names, score, penalty })
}

/// `(msg T BOARD "TEXT")`; TEXT runs to the final `")` (inner quotes are not escaped).
pub(crate) fn parse_msg(s: &[u8]) -> R<Message> {
    let mut c = Cur::new(s);
    c.lit(b"(msg", "`(msg`")?;
    let time = c.u32("cycle number")?;
    let board = c.u32("board number")?;
    c.ws();
    if c.peek() != Some(b'"') {
        return c.err("`\"` opening the message");
    }
    let start = c.p + 1;
    let mut end = s.len();
    while end > start && (s[end - 1] == b' ' || s[end - 1] == b'\t') {
        end -= 1;
    }
    if end < start + 2 || s[end - 1] != b')' || s[end - 2] != b'"' {
        c.p = end;
        return c.err("`\")` ending the message");
    }
    let text = String::from_utf8_lossy(&s[start..end - 2]).into_owned();
    Ok(Message { time, board, text })
}

/// `(NAME (k v)(k v)...)` pairs, calling `set(name, value, value_pos)`.
pub(crate) fn parse_pairs(
    s: &[u8],
    head: &'static [u8],
    mut set: impl FnMut(&str, &str) -> Result<bool, goalmine_core::ParamError>,
    raw: &mut Vec<(String, String)>,
) -> R<()> {
    let mut c = Cur::new(s);
    c.lit(head, "a parameter line")?;
    loop {
        if c.eat(b')') {
            return c.end();
        }
        c.expect(b'(', "`(NAME VALUE)` or `)`")?;
        let name = c.token();
        if name.is_empty() {
            return c.err("a parameter name");
        }
        c.ws();
        let vpos = c.p;
        let value: &[u8] = if c.peek() == Some(b'"') {
            let start = c.p;
            match memchr::memchr(b'"', &s[start + 1..]) {
                Some(i) => {
                    c.p = start + 1 + i + 1;
                    &s[start..c.p]
                }
                None => return c.err("closing `\"`"),
            }
        } else {
            let t = c.token();
            if t.is_empty() {
                return c.err("a parameter value");
            }
            t
        };
        c.expect(b')', "`)` closing the parameter")?;
        let (Ok(n), Ok(v)) = (std::str::from_utf8(name), std::str::from_utf8(value)) else {
            return Err(PErr { pos: vpos, expected: "UTF-8 text", param: None });
        };
        if let Err(e) = set(n, v) {
            return Err(PErr { pos: vpos, expected: "a valid parameter value", param: Some(e) });
        }
        if raw.len() < 10_000 {
            raw.push((n.to_string(), v.to_string()));
        }
    }
}

/// Which header line this is, and apply it to `h`.
pub(crate) fn parse_header_line(s: &[u8], h: &mut Header) -> Option<R<HeaderKind>> {
    if s.starts_with(b"(server_param") {
        let mut raw = Vec::new();
        let r = parse_pairs(s, b"(server_param", |n, v| h.server.set_by_name(n, v), &mut raw);
        h.server_raw = raw;
        Some(r.map(|_| HeaderKind::Server))
    } else if s.starts_with(b"(player_param") {
        let mut raw = Vec::new();
        let r = parse_pairs(s, b"(player_param", |n, v| h.player.set_by_name(n, v), &mut raw);
        h.player_raw = raw;
        Some(r.map(|_| HeaderKind::Player))
    } else if s.starts_with(b"(player_type") {
        let mut t = goalmine_core::PlayerType::default_of(&h.server);
        let mut raw = Vec::new();
        let r = parse_pairs(s, b"(player_type", |n, v| t.set_by_name(n, v), &mut raw);
        if r.is_ok() && h.player_types.len() < 1000 {
            h.player_types.push(t);
        }
        Some(r.map(|_| HeaderKind::Type))
    } else {
        None
    }
}

/// Which header record a line was.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum HeaderKind {
    Server,
    Player,
    Type,
}

#[cfg(test)]
mod tests {
    use super::*;

    const SHOW: &str = "(show 461 ((b) 42.6389 -3.1028 2.1375 1.7754) ((l 1) 0 0x9 -50 0 0 0 0 0 (v h 60) (s 7750.22 0.971129 1 117348) (c 3 186 493 0 1 683 25 69 0 10 140)) ((l 10) 7 0x3 39.8893 -5.0781 0.0367 -0.0201 -23.774 58 35.9456 -4.9738 (v h 60) (s 7750.22 0.971129 1 117348) (f l 2) (c 3 186 493 0 1 683 25 69 0 10 140)) ((r 1) 0 0 -30 -37 -0 0 0 0 (v l 90) (fp 0 0) (s 8000 1 1) (c 0 0 0 0 0 0 0 0 0 0 0 7)))";

    #[test]
    fn monitor_show_carries_play_mode_and_teams() {
        let mut f = Frame::empty();
        let line = "(show 12 (pm 3) (tm TeamA null 2 1) ((b) 1 2 0.5 0) ((l 1) 0 0x9 -50 0 0 0 0 0 (v h 120) (fp 0 0) (s 8000 1 1 130600) (c 0 0 0 0 1 0 0 0 0 0 0 0)))";
        parse_show(line.as_bytes(), &mut f).ok().unwrap();
        assert_eq!((f.time, f.play_mode, f.score), (12, PlayMode::PlayOn, [2, 1]));
        assert_eq!(f.ball.pos.x, 1.0);
        assert!(parse_show(b"(show 12 (pm 99) ((b) 0 0 0 0))", &mut f).is_err());
    }

    #[test]
    fn show_with_optional_parts() {
        let mut f = Frame::empty();
        parse_show(SHOW.as_bytes(), &mut f).unwrap();
        assert_eq!(f.time, 461);
        let p = &f.players[9];
        assert_eq!(p.state, 3);
        assert_eq!(p.point_to.unwrap().x, 35.9456);
        assert_eq!(p.attention, Some(PlayerId { side: Side::Left, unum: 2 }));
        assert_eq!(p.capacity, Some(117348.0));
        assert_eq!(p.counters.kick, 3);
        let r = &f.players[11];
        assert_eq!(r.state, 0);
        assert_eq!(r.capacity, None);
        assert_eq!(r.focus, Some((0.0, 0.0)));
        assert_eq!(r.counters.change_focus, 7);
        assert_eq!(r.view_quality, ViewQuality::Low);
        assert!(r.vel.x.is_sign_negative());
    }

    #[test]
    fn show_errors_name_column() {
        let mut f = Frame::empty();
        let bad = SHOW.replace("0x3", "0q3");
        let e = parse_show(bad.as_bytes(), &mut f).unwrap_err();
        assert_eq!(&bad.as_bytes()[e.pos..e.pos + 3], b"0q3");
        assert!(e.expected.contains("state"));
    }

    #[test]
    fn team_msg_playmode() {
        let t = parse_team(b"(team 2949 HELIOS_A null 1 1 1 1 1 0)").unwrap();
        assert_eq!(t.names[1], None);
        assert_eq!(t.penalty, Some([1, 1, 1, 0]));
        let m = parse_msg(b"(msg 0 1 \"(team_graphic_r (23 5 \"8 8 2 1\" \".\tc #FCFEFB\"))\")").unwrap();
        assert!(m.text.starts_with("(team_graphic_r (23 5 \"8 8"));
        assert!(m.text.ends_with("#FCFEFB\"))"));
        assert_eq!(parse_playmode(b"(playmode 296 goal_r)").unwrap(), (296, PlayMode::GoalR));
        assert!(parse_playmode(b"(playmode 296 goal_x)").is_err());
    }
}
