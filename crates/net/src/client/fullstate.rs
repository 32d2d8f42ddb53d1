//! `(fullstate ...)`, v19 (rcss-protocol.md section 6): the exact world a
//! player of a side with `fullstate_l`/`fullstate_r` on gets each cycle,
//! and the [`Frame`] goalmine's team reads from it.

use super::message::{play_mode_of, side_of, MessageError};
use super::sexp::Sexp;
use goalmine_core::{state, BallState, Frame, PlayMode, PlayerId, PlayerState, Side, Vec2};

/// One player in a fullstate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullstatePlayer {
    pub id: PlayerId,
    pub goalie: bool,
    pub player_type: u16,
    pub pos: Vec2,
    pub vel: Vec2,
    /// Global body direction (deg).
    pub body: f64,
    /// Neck relative to the body (deg).
    pub neck: f64,
    /// While pointing: distance and direction (radians, a server quirk).
    pub arm: Option<(f64, f64)>,
    /// `(focus_point DIST DIR)`.
    pub focus: (f64, f64),
    pub stamina: f64,
    pub effort: f64,
    pub recovery: f64,
    pub capacity: f64,
    /// ` t` tackling, ` k` kicked, ` f` fouled (frozen).
    pub action: Option<char>,
    /// ` r` red, ` y` yellow card.
    pub card: Option<char>,
}

/// One fullstate message.
#[derive(Debug, Clone, PartialEq)]
pub struct Fullstate {
    pub time: u32,
    pub play_mode: PlayMode,
    /// `(score OUR THEIR)`: the receiver's goals first.
    pub score_ours_theirs: [u32; 2],
    /// `(count ...)`: the receiver's kick dash turn catch move turn_neck change_view say change_focus.
    pub count: [u32; 9],
    pub ball: BallState,
    pub players: Vec<FullstatePlayer>,
}

fn bad(what: &str) -> MessageError {
    MessageError { offset: 0, expected: format!("{what} in fullstate") }
}

fn nums<const N: usize>(items: &[Sexp<'_>], what: &str) -> Result<[f64; N], MessageError> {
    let mut out = [0.0; N];
    for (i, o) in out.iter_mut().enumerate() {
        *o = items.get(i).and_then(Sexp::num).ok_or_else(|| bad(what))?;
    }
    Ok(out)
}

fn count(v: f64) -> u32 {
    v.clamp(0.0, f64::from(u32::MAX)) as u32
}

impl Fullstate {
    /// From the items of `(fullstate T ...)` (the head included).
    pub fn from_items(items: &[Sexp<'_>]) -> Result<Self, MessageError> {
        let time = items.get(1).and_then(Sexp::num).filter(|t| *t >= 0.0).ok_or_else(|| bad("the cycle"))?;
        let mut fs = Fullstate {
            time: count(time),
            play_mode: PlayMode::Null,
            score_ours_theirs: [0, 0],
            count: [0; 9],
            ball: BallState::default(),
            players: Vec::with_capacity(22),
        };
        let mut seen_mode = false;
        for item in items.iter().skip(2) {
            let list = item.list().ok_or_else(|| bad("a `(...)` item"))?;
            let head = list.first().ok_or_else(|| bad("a non-empty item"))?;
            match head {
                Sexp::Atom("pmode") => {
                    fs.play_mode = list.get(1).and_then(Sexp::atom).and_then(play_mode_of).ok_or_else(|| bad("a play mode name"))?;
                    seen_mode = true;
                }
                Sexp::Atom("score") => {
                    let [a, b] = nums::<2>(&list[1..], "`(score OUR THEIR)`")?;
                    fs.score_ours_theirs = [count(a), count(b)];
                }
                Sexp::Atom("count") => {
                    for (c, v) in fs.count.iter_mut().zip(list[1..].iter()) {
                        *c = count(v.num().ok_or_else(|| bad("counters"))?);
                    }
                }
                Sexp::Atom(_) => {} // vmode, arm: the receiver's view and arm, not needed
                Sexp::List(name) => match name.first().and_then(Sexp::atom) {
                    Some("b") => {
                        let [x, y, vx, vy] = nums::<4>(&list[1..], "`((b) X Y VX VY)`")?;
                        fs.ball = BallState { pos: Vec2::new(x, y), vel: Vec2::new(vx, vy) };
                    }
                    Some("p") => fs.players.push(player(name, &list[1..])?),
                    _ => return Err(bad("`(b)` or `(p SIDE UNUM [g] TYPE)`")),
                },
                Sexp::Quoted(_) => return Err(bad("an item name")),
            }
        }
        if !seen_mode {
            return Err(bad("`(pmode MODE)`"));
        }
        Ok(fs)
    }

    /// Writes the world into `frame` as the engine's own frame would show
    /// it to the team: absolute coordinates, the score as [left, right],
    /// players not listed disconnected. What a fullstate does not carry is
    /// left out: other players' command counters, and the state bits
    /// of the last step beyond what the markers tell (a `k` marker sets
    /// `KICK`, `t` sets `TACKLE`, `f` `FOUL_CHARGED`; ball and player
    /// collisions, catches and failed kicks are not shown).
    pub fn write_frame(&self, receiver: Side, frame: &mut Frame) {
        frame.time = self.time;
        frame.play_mode = self.play_mode;
        let [ours, theirs] = self.score_ours_theirs;
        frame.score = if receiver == Side::Left { [ours, theirs] } else { [theirs, ours] };
        frame.ball = self.ball;
        for (i, p) in frame.players.iter_mut().enumerate() {
            *p = PlayerState::disconnected(PlayerId::from_index(i));
        }
        for fp in &self.players {
            let p = &mut frame.players[fp.id.index()];
            let mut bits = state::STAND;
            if fp.goalie {
                bits |= state::GOALIE;
            }
            bits |= match fp.action {
                Some('t') => state::TACKLE,
                Some('k') => state::KICK,
                Some('f') => state::FOUL_CHARGED,
                _ => 0,
            };
            bits |= match fp.card {
                Some('r') => state::RED_CARD,
                Some('y') => state::YELLOW_CARD,
                _ => 0,
            };
            p.state = bits;
            p.player_type = fp.player_type;
            p.pos = fp.pos;
            p.vel = fp.vel;
            p.body = fp.body;
            p.neck = fp.neck;
            p.focus = Some(fp.focus);
            p.stamina = fp.stamina;
            p.effort = fp.effort;
            p.recovery = fp.recovery;
            p.capacity = Some(fp.capacity);
        }
    }
}

/// `((p SIDE UNUM [g] TYPE) X Y VX VY BODY NECK [AD AR] (focus_point D DIR) (stamina S E R C) [t|k|f] [r|y])`.
fn player(name: &[Sexp<'_>], rest: &[Sexp<'_>]) -> Result<FullstatePlayer, MessageError> {
    let what = "`(p SIDE UNUM [g] TYPE)`";
    let side = name.get(1).and_then(Sexp::atom).and_then(side_of).ok_or_else(|| bad(what))?;
    let unum = name.get(2).and_then(Sexp::num).filter(|u| (1.0..=11.0).contains(u)).ok_or_else(|| bad(what))? as u8;
    let goalie = name.get(3).and_then(Sexp::atom) == Some("g");
    let ty = name.get(if goalie { 4 } else { 3 }).and_then(Sexp::num).filter(|t| (0.0..=f64::from(u16::MAX)).contains(t)).ok_or_else(|| bad(what))?;
    if name.len() != if goalie { 5 } else { 4 } {
        return Err(bad(what));
    }
    let [x, y, vx, vy, body, neck] = nums::<6>(rest, "a player's X Y VX VY BODY NECK")?;
    let mut i = 6;
    let mut arm = None;
    if let (Some(d), Some(a)) = (rest.get(6).and_then(Sexp::num), rest.get(7).and_then(Sexp::num)) {
        arm = Some((d, a));
        i = 8;
    }
    let mut p = FullstatePlayer {
        id: PlayerId::new(side, unum),
        goalie,
        player_type: ty as u16,
        pos: Vec2::new(x, y),
        vel: Vec2::new(vx, vy),
        body,
        neck,
        arm,
        focus: (0.0, 0.0),
        stamina: 0.0,
        effort: 0.0,
        recovery: 0.0,
        capacity: 0.0,
        action: None,
        card: None,
    };
    let mut stamina_seen = false;
    for item in &rest[i.min(rest.len())..] {
        match item {
            Sexp::List(l) if item.head() == Some("focus_point") => {
                let [d, a] = nums::<2>(&l[1..], "`(focus_point D DIR)`")?;
                p.focus = (d, a);
            }
            Sexp::List(l) if item.head() == Some("stamina") => {
                let [s, e, r, c] = nums::<4>(&l[1..], "`(stamina S EFFORT RECOVERY CAPACITY)`")?;
                (p.stamina, p.effort, p.recovery, p.capacity) = (s, e, r, c);
                stamina_seen = true;
            }
            Sexp::Atom(m @ ("t" | "k" | "f")) if p.action.is_none() => p.action = m.chars().next(),
            Sexp::Atom(c @ ("r" | "y")) if p.card.is_none() => p.card = c.chars().next(),
            _ => return Err(bad("`(focus_point ...)`, `(stamina ...)` or a marker t k f r y")),
        }
    }
    if !stamina_seen {
        return Err(bad("`(stamina S EFFORT RECOVERY CAPACITY)`"));
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::super::message::{parse_message, ServerMessage};
    use super::*;

    /// The spec's example as the real server sent it (one line on the wire),
    /// with markers added to the right goalie.
    const EXAMPLE: &str = "(fullstate 2 (pmode kick_off_l) (vmode high normal) (count 0 0 0 0 1 0 0 0 0) (arm (movable 2) (expires 17) (target 5 0) (count 1)) (score 0 1) ((b) 0 0 0 0) ((p l 1 g 0) -50 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)) ((p l 2 1) -0.5 0 0 0 0 0 5 0 (focus_point 0 0) (stamina 8000 0.853022 1 130600)) ((p r 1 0) 9.2665 -1.8533 0.01 -0 12.5 -90 (focus_point 0 0) (stamina 8000 1 1 130600) k y))\0";

    fn example() -> Fullstate {
        match parse_message(EXAMPLE.as_bytes()).unwrap() {
            ServerMessage::Fullstate(f) => *f,
            m => panic!("{m:?}"),
        }
    }

    #[test]
    fn the_example_is_read_exactly() {
        let fs = example();
        assert_eq!((fs.time, fs.play_mode, fs.score_ours_theirs), (2, PlayMode::KickOffL, [0, 1]));
        assert_eq!(fs.count[4], 1);
        assert_eq!(fs.players.len(), 3);
        let g = fs.players[0];
        assert!(g.goalie && g.id == PlayerId::new(Side::Left, 1) && g.pos == Vec2::new(-50.0, 0.0));
        let p2 = fs.players[1];
        assert_eq!((p2.player_type, p2.arm, p2.effort), (1, Some((5.0, 0.0)), 0.853022));
        let r1 = fs.players[2];
        assert_eq!((r1.pos, r1.vel, r1.body, r1.neck), (Vec2::new(9.2665, -1.8533), Vec2::new(0.01, -0.0), 12.5, -90.0));
        assert_eq!((r1.action, r1.card, r1.capacity), (Some('k'), Some('y'), 130600.0));
    }

    #[test]
    fn the_frame_is_absolute_with_the_score_left_first() {
        let fs = example();
        let mut f = Frame::empty();
        fs.write_frame(Side::Right, &mut f);
        assert_eq!(f.score, [1, 0]);
        let r1 = f.player(PlayerId::new(Side::Right, 1));
        assert_eq!(r1.pos, Vec2::new(9.2665, -1.8533));
        assert!(r1.has(state::KICK) && r1.has(state::YELLOW_CARD) && !r1.is_goalie());
        assert!(f.player(PlayerId::new(Side::Left, 1)).is_goalie());
        assert!(!f.player(PlayerId::new(Side::Left, 3)).is_enabled());
    }

    #[test]
    fn a_goalie_holding_the_ball_is_the_engines_free_kick() {
        let msg = EXAMPLE.replace("kick_off_l", "goalie_catch_ball_r");
        match parse_message(msg.as_bytes()).unwrap() {
            ServerMessage::Fullstate(f) => assert_eq!(f.play_mode, PlayMode::FreeKickR),
            m => panic!("{m:?}"),
        }
    }

    #[test]
    fn broken_players_are_errors_not_guesses() {
        for broken in [
            EXAMPLE.replace("(p r 1 0)", "(p x 1 0)"),
            EXAMPLE.replace("(p r 1 0)", "(p r 12 0)"),
            EXAMPLE.replace("(p r 1 0)", "(p r 1)"),
            EXAMPLE.replace("9.2665 -1.8533", "9.2665"),
            EXAMPLE.replace("(stamina 8000 1 1 130600) k y", "k y"),
            EXAMPLE.replace("(pmode kick_off_l) ", ""),
            EXAMPLE.replace(" k y", " z"),
        ] {
            assert!(parse_message(broken.as_bytes()).is_err(), "{broken}");
        }
    }
}

/// The start of a fullstate, `(fullstate T (pmode M) (vmode Q W) (count ...)`:
/// what differs between the fullstates a team's players get in one cycle.
/// A team reads one whole fullstate per cycle and only this of the others.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FullstateHead {
    pub time: u32,
    /// The receiver's kick dash turn catch move turn_neck change_view say change_focus.
    pub count: [u32; 9],
}

impl FullstateHead {
    /// Reads the head of a fullstate datagram without parsing the rest.
    pub fn read(bytes: &[u8]) -> Result<Self, MessageError> {
        // Only the head is looked at (a team reads eleven fullstates a
        // cycle); the text ends at the first NUL, so one inside the head cuts it.
        let rest = bytes.strip_prefix(b"(fullstate ").ok_or_else(|| bad("`(fullstate T`"))?;
        let number = |w: &[u8]| -> Option<u32> {
            if w.is_empty() || w.len() > 9 || !w.iter().all(u8::is_ascii_digit) {
                return None;
            }
            Some(w.iter().fold(0, |v, &c| v * 10 + u32::from(c - b'0')))
        };
        let end = rest.iter().position(|&c| c == b' ' || c == 0).filter(|&e| rest[e] == b' ').ok_or_else(|| bad("the cycle"))?;
        let time = number(&rest[..end]).ok_or_else(|| bad("the cycle"))?;
        let at = rest.windows(7).position(|w| w == b"(count ").ok_or_else(|| bad("`(count ...)`"))?;
        let body = &rest[at + 7..];
        let close = body.iter().position(|&c| c == b')').ok_or_else(|| bad("`)` closing `(count ...)`"))?;
        if rest[..at + 7 + close].contains(&0) {
            return Err(bad("`(count ...)`"));
        }
        let mut count = [0u32; 9];
        let mut n = 0;
        for (c, w) in count.iter_mut().zip(body[..close].split(|b| b.is_ascii_whitespace()).filter(|w| !w.is_empty())) {
            *c = number(w).ok_or_else(|| bad("counters"))?;
            n += 1;
        }
        if n == 0 {
            return Err(bad("counters"));
        }
        Ok(FullstateHead { time, count })
    }
}

#[cfg(test)]
mod head_tests {
    use super::*;

    #[test]
    fn the_head_agrees_with_the_whole_message() {
        let msg = b"(fullstate 2 (pmode kick_off_l) (vmode high normal) (count 3 0 7 0 1 0 0 0 4) (arm (movable 2) (expires 17) (target 5 0) (count 1)) (score 0 0) ((b) 0 0 0 0))\0";
        assert_eq!(FullstateHead::read(msg).unwrap(), FullstateHead { time: 2, count: [3, 0, 7, 0, 1, 0, 0, 0, 4] });
        for broken in [
            &b"(fullstate x (count 1))"[..],
            b"(fullstate 2 (pmode play_on))",
            b"(fullstate 2 (count a b))",
            b"(fullstate 2 (count 1 2",
            b"(see 2)",
            b"(fullstate 2 (pmode play_on)\0 (count 1 2))",
            b"(fullstate 2\0 (count 1 2))",
            b"(fullstate 2 (count 1 -2))",
        ] {
            assert!(FullstateHead::read(broken).is_err(), "{}", String::from_utf8_lossy(broken));
        }
    }
}
