//! One rcl line: `T,S<TAB>TEXT` (or old `T<TAB>TEXT`) into an [`RclEntry`].

use super::{Command, RclEntry, RclEvent, Sender};
use crate::num::parse_f64;
use goalmine_core::BodyCommand;

/// A parse failure: byte position in the line and what was expected.
pub(crate) struct LErr {
    pub pos: usize,
    pub expected: &'static str,
}

type R<T> = Result<T, LErr>;

fn err<T>(pos: usize, expected: &'static str) -> R<T> {
    Err(LErr { pos, expected })
}

pub(crate) fn parse_line(s: &[u8]) -> R<RclEntry> {
    let Some(tab) = memchr::memchr(b'\t', s) else { return err(0, "`TIME,STOPPAGE<TAB>`") };
    let stamp = &s[..tab];
    let (t, st) = match memchr::memchr(b',', stamp) {
        Some(c) => (&stamp[..c], Some(&stamp[c + 1..])),
        None => (stamp, None),
    };
    let time = crate::num::parse_u32(t).map_or_else(|| err(0, "a cycle number"), Ok)?;
    let stoppage = match st {
        Some(x) => Some(crate::num::parse_u32(x).map_or_else(|| err(t.len() + 1, "a stoppage counter"), Ok)?),
        None => None,
    };
    let body = tab + 1;
    let text = &s[body..];
    let event = if let Some(rest) = text.strip_prefix(b"Recv ") {
        let Some(colon) = find(rest, b": ") else { return err(body + 5, "`SENDER: ` after `Recv `") };
        let who = std::str::from_utf8(&rest[..colon]).map_err(|_| LErr { pos: body + 5, expected: "UTF-8 sender" })?;
        let sender = parse_sender(who).ok_or(LErr { pos: body + 5, expected: "TEAM_UNUM, TEAM_Coach or Coach" })?;
        let off = body + 5 + colon + 2;
        let commands = parse_commands(&s[off..], off)?;
        RclEvent::Commands { sender, commands }
    } else if text.starts_with(b"(referee ") && text.ends_with(b")") {
        RclEvent::Referee(String::from_utf8_lossy(&text[9..text.len() - 1]).trim().to_string())
    } else {
        RclEvent::Other(String::from_utf8_lossy(text).into_owned())
    };
    Ok(RclEntry { time, stoppage, event, line: 0 })
}

fn find(h: &[u8], n: &[u8]) -> Option<usize> {
    h.windows(n.len()).position(|w| w == n)
}

/// `TEAM_UNUM` (the number after the last underscore), `TEAM_Coach`, `Coach`.
pub fn parse_sender(who: &str) -> Option<Sender> {
    if who == "Coach" {
        return Some(Sender::Trainer);
    }
    let (team, tail) = who.rsplit_once('_')?;
    if team.is_empty() {
        return None;
    }
    if tail == "Coach" {
        return Some(Sender::Coach { team: team.to_string() });
    }
    let unum: u8 = tail.parse().ok().filter(|u| (1..=11).contains(u))?;
    Some(Sender::Player { team: team.to_string(), unum })
}

/// Splits `(a ..)(b ..)` into top-level groups (quotes and nesting respected).
pub(crate) fn groups(s: &[u8]) -> Result<Vec<(usize, &[u8])>, usize> {
    let mut out = Vec::new();
    let mut i = 0;
    while let Some(g) = next_group(s, &mut i) {
        out.push(g?);
    }
    Ok(out)
}

/// The next top-level `(...)` group at or after `*i` (blanks, tabs, CR, LF
/// and NUL skipped): its start offset and its inside. `Err(offset)` where the
/// text is not a balanced group.
fn next_group<'a>(s: &'a [u8], i: &mut usize) -> Option<Result<(usize, &'a [u8]), usize>> {
    while *i < s.len() && matches!(s[*i], b' ' | b'\t' | b'\r' | b'\n' | 0) {
        *i += 1;
    }
    if *i >= s.len() {
        return None;
    }
    if s[*i] != b'(' {
        let at = *i;
        *i = s.len();
        return Some(Err(at));
    }
    let start = *i;
    let mut depth = 0i32;
    let mut in_q = false;
    while *i < s.len() {
        let c = s[*i];
        if in_q {
            if c == b'"' {
                in_q = false;
            }
        } else if c == b'"' {
            in_q = true;
        } else if c == b'(' {
            depth += 1;
        } else if c == b')' {
            depth -= 1;
            if depth == 0 {
                break;
            }
        }
        *i += 1;
    }
    if *i >= s.len() {
        *i = s.len();
        return Some(Err(start));
    }
    let inside = &s[start + 1..*i];
    *i += 1;
    Some(Ok((start, inside)))
}

/// Why a client's message stopped parsing: the byte offset in the message
/// and what was expected there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CommandError {
    pub offset: usize,
    pub expected: &'static str,
}

/// A client's message (`(turn 30)(turn_neck 20)(say "x")`, as the rcl logs
/// it) read one command at a time, the way rcssserver executes them: the
/// commands before the first error are good, the error ends the iteration.
/// Numbers must be finite (`nan`, `inf` are errors, as in rcssserver's lexer).
/// No allocation except the text of say and of unknown commands.
pub struct ClientCommands<'a> {
    text: &'a [u8],
    pos: usize,
    failed: bool,
}

/// Reads a client's message (see [`ClientCommands`]).
pub fn client_commands(text: &[u8]) -> ClientCommands<'_> {
    ClientCommands { text, pos: 0, failed: false }
}

impl Iterator for ClientCommands<'_> {
    type Item = Result<Command, CommandError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.failed {
            return None;
        }
        let r = match next_group(self.text, &mut self.pos)? {
            Err(at) => Err(CommandError { offset: at, expected: "a balanced `(command ...)`" }),
            Ok((start, g)) if !numbers_well_formed(g) => {
                Err(CommandError { offset: start + 1, expected: "numbers as rcssserver reads them (`1`, `-0.5`, `.5`, `1e3`)" })
            }
            Ok((start, g)) => match command(g) {
                Err(e) => Err(CommandError { offset: start + 1 + e.pos, expected: e.expected }),
                Ok(c) if !is_finite(&c) => Err(CommandError { offset: start + 1, expected: "finite numbers" }),
                Ok(c) => Ok(c),
            },
        };
        self.failed = r.is_err();
        Some(r)
    }
}

/// Every token made only of number characters (`0-9 + - . e E`) outside
/// quotes is a number of rcssserver's lexer: `[+-]?(D+|D*.D+)([eE][+-]?D+)?`
/// (so `1.` and `1e` are not).
fn numbers_well_formed(g: &[u8]) -> bool {
    let mut in_q = false;
    let mut start = None;
    for (k, &c) in g.iter().enumerate().chain(std::iter::once((g.len(), &b' '))) {
        if c == b'"' {
            in_q = !in_q;
        }
        let numeric = !in_q && (c.is_ascii_digit() || matches!(c, b'+' | b'-' | b'.' | b'e' | b'E'));
        match (numeric, start) {
            (true, None) => start = Some(k),
            (false, Some(s0)) => {
                start = None;
                let tok = &g[s0..k];
                let word_char = |b: &u8| b.is_ascii_alphanumeric() || *b == b'_';
                let glued = g.get(k).is_some_and(word_char) || (s0 > 0 && word_char(&g[s0 - 1]));
                if !glued && tok.iter().any(u8::is_ascii_digit) && !is_protocol_number(tok) {
                    return false;
                }
            }
            _ => {}
        }
    }
    true
}

fn is_protocol_number(t: &[u8]) -> bool {
    let t = t.strip_prefix(b"+").or_else(|| t.strip_prefix(b"-")).unwrap_or(t);
    let (mant, exp) = match t.iter().position(|c| matches!(c, b'e' | b'E')) {
        Some(p) => (&t[..p], Some(&t[p + 1..])),
        None => (t, None),
    };
    let digits = |s: &[u8]| !s.is_empty() && s.iter().all(u8::is_ascii_digit);
    let mant_ok = match mant.iter().position(|&c| c == b'.') {
        Some(p) => digits(&mant[p + 1..]) && (p == 0 || digits(&mant[..p])),
        None => digits(mant),
    };
    let exp_ok = exp.is_none_or(|e| digits(e.strip_prefix(b"+").or_else(|| e.strip_prefix(b"-")).unwrap_or(e)));
    mant_ok && exp_ok
}

fn is_finite(c: &Command) -> bool {
    match c {
        Command::Body(b) => b.is_finite(),
        Command::TurnNeck(a) => a.is_finite(),
        Command::PointTo(Some((d, h))) => d.is_finite() && h.is_finite(),
        Command::ChangeFocus(d, h) => d.is_finite() && h.is_finite(),
        _ => true,
    }
}

fn parse_commands(s: &[u8], base: usize) -> R<Vec<Command>> {
    let gs = groups(s).map_err(|p| LErr { pos: base + p, expected: "balanced `(command ...)` groups" })?;
    let mut out = Vec::with_capacity(gs.len());
    for (p, g) in gs {
        out.push(command(g).map_err(|e| LErr { pos: base + p + 1 + e.pos, expected: e.expected })?);
    }
    Ok(out)
}

fn toks(g: &[u8]) -> impl Iterator<Item = &[u8]> {
    g.split(|c| *c == b' ' || *c == b'\t').filter(|t| !t.is_empty())
}

fn nums<const N: usize>(args: &[u8], min: usize) -> Option<([f64; N], usize)> {
    let mut v = [0.0; N];
    let mut n = 0;
    for t in toks(args) {
        if n == N {
            return None;
        }
        v[n] = parse_f64(t)?;
        n += 1;
    }
    (n >= min).then_some((v, n))
}

fn command(g: &[u8]) -> R<Command> {
    let name_end = g.iter().position(|c| matches!(c, b' ' | b'(' | b'\t')).unwrap_or(g.len());
    let name = &g[..name_end];
    let args = &g[name_end..];
    let bad = |what| LErr { pos: name_end, expected: what };
    let text = || String::from_utf8_lossy(args).trim().to_string();
    Ok(match name {
        b"kick" => {
            let (v, _) = nums::<2>(args, 2).ok_or(bad("`(kick POWER DIR)`"))?;
            Command::Body(BodyCommand::Kick { power: v[0], dir: v[1] })
        }
        b"dash" => {
            if args.contains(&b'(') {
                let gs = groups(args).map_err(|_| bad("`(dash (l P D) (r P D))`"))?;
                let mut lr = [(0.0, 0.0); 2];
                let mut seen = [false; 2];
                for (_, x) in gs {
                    let mut it = toks(x);
                    let k = match it.next() {
                        Some(b"l") => 0,
                        Some(b"r") => 1,
                        _ => return Err(bad("`(l P D)` or `(r P D)`")),
                    };
                    let p = it.next().and_then(parse_f64).ok_or(bad("leg power"))?;
                    let d = it.next().and_then(parse_f64).unwrap_or(0.0);
                    lr[k] = (p, d);
                    seen[k] = true;
                }
                if !(seen[0] && seen[1]) {
                    return Err(bad("`(dash (l P D) (r P D))`"));
                }
                Command::Body(BodyCommand::DashBipedal { left: lr[0], right: lr[1] })
            } else {
                let (v, n) = nums::<2>(args, 1).ok_or(bad("`(dash POWER [DIR])`"))?;
                Command::Body(BodyCommand::Dash { power: v[0], dir: if n > 1 { v[1] } else { 0.0 } })
            }
        }
        b"turn" => Command::Body(BodyCommand::Turn { moment: nums::<1>(args, 1).ok_or(bad("`(turn MOMENT)`"))?.0[0] }),
        b"catch" => Command::Body(BodyCommand::Catch { dir: nums::<1>(args, 1).ok_or(bad("`(catch DIR)`"))?.0[0] }),
        b"move" => {
            let (v, _) = nums::<2>(args, 2).ok_or(bad("`(move X Y)`"))?;
            Command::Body(BodyCommand::Move { x: v[0], y: v[1] })
        }
        b"tackle" => {
            let mut it = toks(args);
            let p = it.next().and_then(parse_f64).ok_or(bad("`(tackle POWER [on|off])`"))?;
            let foul = match it.next() {
                None | Some(b"off") | Some(b"false") => false,
                Some(b"on") | Some(b"true") => true,
                _ => return Err(bad("`on` or `off`")),
            };
            Command::Body(BodyCommand::Tackle { power_or_dir: p, foul })
        }
        b"turn_neck" => Command::TurnNeck(nums::<1>(args, 1).ok_or(bad("`(turn_neck ANGLE)`"))?.0[0]),
        b"change_view" => {
            let mut it = toks(args).map(|t| String::from_utf8_lossy(t).into_owned());
            let width = it.next().ok_or(bad("`(change_view WIDTH [QUALITY])`"))?;
            Command::ChangeView { width, quality: it.next() }
        }
        b"say" => Command::Say(text()),
        b"pointto" => {
            let a = text();
            if a == "off" {
                Command::PointTo(None)
            } else {
                let (v, _) = nums::<2>(args, 2).ok_or(bad("`(pointto DIST DIR)` or `(pointto off)`"))?;
                Command::PointTo(Some((v[0], v[1])))
            }
        }
        b"attentionto" => {
            let a = text();
            if a == "off" {
                Command::AttentionTo(None)
            } else {
                let mut it = toks(args);
                let team = it.next().map(|t| String::from_utf8_lossy(t).into_owned()).ok_or(bad("`our|opp UNUM`"))?;
                let unum = it.next().and_then(crate::num::parse_u32).filter(|u| *u <= 255).ok_or(bad("a uniform number"))?;
                Command::AttentionTo(Some((team, unum as u8)))
            }
        }
        b"change_focus" => {
            let (v, n) = nums::<2>(args, 1).ok_or(bad("`(change_focus DIST DIR)`"))?;
            Command::ChangeFocus(v[0], if n > 1 { v[1] } else { 0.0 })
        }
        _ => {
            if name.is_empty() || !name.iter().all(|c| c.is_ascii_alphanumeric() || *c == b'_' || *c == b'-') {
                return Err(LErr { pos: 0, expected: "a command name" });
            }
            Command::Other { name: String::from_utf8_lossy(name).into_owned(), args: text() }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use goalmine_core::BodyCommand as B;

    #[test]
    fn lines() {
        let e = parse_line(b"3,0\tRecv MT2018_11: (kick 100 36.2268)(turn_neck -134)(change_view narrow)(attentionto our 4)").ok().unwrap();
        assert_eq!((e.time, e.stoppage), (3, Some(0)));
        let RclEvent::Commands { sender, commands } = e.event else { panic!() };
        assert_eq!(sender, Sender::Player { team: "MT2018".into(), unum: 11 });
        assert_eq!(commands[0], Command::Body(B::Kick { power: 100.0, dir: 36.2268 }));
        assert_eq!(commands[3], Command::AttentionTo(Some(("our".into(), 4))));
        let e = parse_line(b"92,0\tRecv HELIOS_A_7: (tackle -9 on)(dash (l 100 0) (r 80 10))").ok().unwrap();
        let RclEvent::Commands { sender, commands } = e.event else { panic!() };
        assert_eq!(sender, Sender::Player { team: "HELIOS_A".into(), unum: 7 });
        assert_eq!(commands[0], Command::Body(B::Tackle { power_or_dir: -9.0, foul: true }));
        assert_eq!(commands[1], Command::Body(B::DashBipedal { left: (100.0, 0.0), right: (80.0, 10.0) }));
        let e = parse_line(b"0,124\tRecv MT2018_Coach: (change_player_type 1 0)").ok().unwrap();
        assert!(matches!(e.event, RclEvent::Commands { sender: Sender::Coach { .. }, .. }));
        let e = parse_line(b"10\tRecv Coach: (change_mode play_on)").ok().unwrap();
        assert_eq!(e.stoppage, None);
        assert!(matches!(e.event, RclEvent::Commands { sender: Sender::Trainer, .. }));
        let e = parse_line(b"455,51\t(referee kick_off_r)").ok().unwrap();
        assert_eq!(e.event, RclEvent::Referee("kick_off_r".into()));
        let e = parse_line(b"0,60\tRecv A_1: (init A (version 14) (goalie))(say \"a)(b\")").ok().unwrap();
        let RclEvent::Commands { commands, .. } = e.event else { panic!() };
        assert_eq!(commands[0], Command::Other { name: "init".into(), args: "A (version 14) (goalie)".into() });
        assert_eq!(commands[1], Command::Say("\"a)(b\"".into()));
        assert!(parse_line(b"181,0\tRecv finalmen").is_err());
        assert!(parse_line(b"1,0\tRecv A_1: (kick 1)").is_err());
        assert!(parse_line(b"x,0\tRecv A_1: (kick 1 2)").is_err());
    }

    #[test]
    fn client_messages_stop_at_the_first_error() {
        // An unknown name is a command of its own: the caller decides (players get an error).
        let got: Vec<_> = client_commands(b"(turn 30)(turn_neck 20)(bar)(dash 10)\0").collect();
        assert_eq!(got.len(), 4);
        assert_eq!(got[0], Ok(Command::Body(B::Turn { moment: 30.0 })));
        assert_eq!(got[1], Ok(Command::TurnNeck(20.0)));
        assert_eq!(got[2], Ok(Command::Other { name: "bar".into(), args: String::new() }));
        let got: Vec<_> = client_commands(b"(turn 30)(kick 1)(dash 10)").collect();
        assert_eq!(got.len(), 2);
        assert_eq!(got[1].as_ref().unwrap_err().offset, 14);
        let got: Vec<_> = client_commands(b"(dash nan)").collect();
        assert!(got[0].is_err());
        let got: Vec<_> = client_commands(b"(dash 10) x").collect();
        assert_eq!(got[1], Err(CommandError { offset: 10, expected: "a balanced `(command ...)`" }));
        assert!(client_commands(b"(dash 10").next().unwrap().is_err());
        for bad in [&b"(dash 1.)"[..], b"(dash 1e)", b"(turn --3)", b"(kick 1.2.3 0)"] {
            assert!(client_commands(bad).next().unwrap().is_err(), "{}", String::from_utf8_lossy(bad));
        }
        for good in [&b"(dash .5)"[..], b"(dash -.5 1e1)", b"(turn +2.5E-3)", b"(say \"1.\")", b"(attentionto our 4)", b"(ear (on r2d2 p))"] {
            assert!(client_commands(good).next().unwrap().is_ok(), "{}", String::from_utf8_lossy(good));
        }
        assert_eq!(client_commands(b" \0").count(), 0);
    }
}
