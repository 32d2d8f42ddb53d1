//! What the server says to a player, read from one datagram (rcss-protocol.md
//! sections 2-8, as rcssserver 19 sends it to a v19 player).

use super::fullstate::Fullstate;
use super::sexp::{self, Sexp, SexpError};
use goalmine_core::{PlayMode, Side};

/// One server message. Parameter lines are kept as text: they go to
/// `goalmine_log::read_param_line`, the one reader of those lines.
#[derive(Debug, Clone, PartialEq)]
pub enum ServerMessage {
    /// `(init SIDE UNUM PLAYMODE)`.
    Init { side: Side, unum: u8, play_mode: PlayMode },
    /// `(reconnect SIDE PLAYMODE)`.
    Reconnect { side: Side, play_mode: PlayMode },
    /// `(server_param ...)`, `(player_param ...)`, `(player_type ...)`.
    ParamLine(String),
    /// `(sense_body T ...)`: the clock, and the counters a fullstate leaves out.
    SenseBody(SenseBody),
    Fullstate(Box<Fullstate>),
    /// `(hear T referee MSG)`.
    Referee { time: u32, call: RefereeCall },
    /// Any other `hear` (players, coaches, self).
    Hear { time: u32 },
    /// `(see T ...)`: goalmine's players play from fullstate and leave it.
    See { time: u32 },
    /// `(think)`, synch mode: answer with the cycle's commands, then `(done)`.
    Think,
    /// `(ok ...)`, e.g. `(ok synch_see)`.
    Ok(String),
    /// `(error ...)`.
    Error(String),
    /// `(warning ...)`.
    Warning(String),
    /// `(change_player_type ...)`, `(score ...)`, ... : nothing a fullstate player needs.
    Other(String),
}

/// A referee announcement (section 3.4).
#[derive(Debug, Clone, PartialEq)]
pub enum RefereeCall {
    /// A play mode by its name.
    Mode(PlayMode),
    /// `goal_l_N` / `goal_r_N`: the side that scored and its new score.
    Goal { side: Side, score: u32 },
    /// Any other call (`half_time`, `foul_l`, `yellow_card_l_5`, ...).
    Other(String),
}

/// The parts of `sense_body` a fullstate does not carry.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SenseBody {
    pub time: u32,
    /// `(tackle (expires E) (count N))`.
    pub tackle_count: u32,
    pub tackle_expires: u32,
}

/// Why a datagram is not a server message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MessageError {
    pub offset: usize,
    pub expected: String,
}

impl std::fmt::Display for MessageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "at byte {}: expected {}", self.offset, self.expected)
    }
}

impl From<SexpError> for MessageError {
    fn from(e: SexpError) -> Self {
        MessageError { offset: e.offset, expected: e.expected.to_string() }
    }
}

fn bad(what: &str) -> MessageError {
    MessageError { offset: 0, expected: what.to_string() }
}

/// The side letter of `init`, `fullstate` and the play-mode names.
pub(crate) fn side_of(s: &str) -> Option<Side> {
    match s {
        "l" => Some(Side::Left),
        "r" => Some(Side::Right),
        _ => None,
    }
}

/// A play mode as the server names it in `init`, `hear` and `pmode`;
/// `goalie_catch_ball_l/r` (fullstate's name for a goalie's free kick) is
/// the free kick the engine records.
pub fn play_mode_of(name: &str) -> Option<PlayMode> {
    match name {
        "goalie_catch_ball_l" => Some(PlayMode::FreeKickL),
        "goalie_catch_ball_r" => Some(PlayMode::FreeKickR),
        "" => None,
        n => PlayMode::from_name(n),
    }
}

fn time_of(items: &[Sexp<'_>], what: &str) -> Result<u32, MessageError> {
    items.get(1).and_then(Sexp::num).filter(|t| *t >= 0.0 && *t <= f64::from(u32::MAX)).map(|t| t as u32).ok_or_else(|| bad(what))
}

/// Reads one datagram the server sent to a player.
pub fn parse_message(bytes: &[u8]) -> Result<ServerMessage, MessageError> {
    let text = sexp::datagram_text(bytes);
    // Parameter lines are long and read by the log crate's parser.
    for head in [&b"(server_param"[..], b"(player_param", b"(player_type"] {
        if text.starts_with(head) {
            return match std::str::from_utf8(text) {
                Ok(s) => Ok(ServerMessage::ParamLine(s.to_string())),
                Err(e) => Err(MessageError { offset: e.valid_up_to(), expected: "ASCII text".into() }),
            };
        }
    }
    // The messages of every cycle, read without building a tree: a team's
    // eleven players get some 25 of them a cycle.
    if let Some(rest) = text.strip_prefix(b"(see ") {
        if let Some((time, _)) = leading_u32(rest) {
            return Ok(ServerMessage::See { time });
        }
    }
    if text == b"(think)" {
        return Ok(ServerMessage::Think);
    }
    if let Some(sb) = text.strip_prefix(b"(sense_body ").and_then(sense_body_fast) {
        return Ok(ServerMessage::SenseBody(sb));
    }
    let tree = sexp::parse(text)?;
    let items = tree.list().unwrap_or(&[]);
    let head = tree.head().ok_or_else(|| bad("a message name after `(`"))?;
    let rest_text = || {
        let s = String::from_utf8_lossy(text);
        let inner = s.strip_prefix('(').and_then(|s| s.strip_suffix(')')).unwrap_or(&s);
        inner.split_once(' ').map(|(_, r)| r.to_string()).unwrap_or_default()
    };
    Ok(match head {
        "init" => {
            let side = items.get(1).and_then(Sexp::atom).and_then(side_of).ok_or_else(|| bad("`(init l|r UNUM PLAYMODE)`"))?;
            let unum = items.get(2).and_then(Sexp::num).filter(|u| (1.0..=11.0).contains(u)).ok_or_else(|| bad("a uniform number 1-11"))?;
            let play_mode = items.get(3).and_then(Sexp::atom).and_then(play_mode_of).ok_or_else(|| bad("a play mode name"))?;
            ServerMessage::Init { side, unum: unum as u8, play_mode }
        }
        "reconnect" => {
            let side = items.get(1).and_then(Sexp::atom).and_then(side_of).ok_or_else(|| bad("`(reconnect l|r PLAYMODE)`"))?;
            let play_mode = items.get(2).and_then(Sexp::atom).and_then(play_mode_of).ok_or_else(|| bad("a play mode name"))?;
            ServerMessage::Reconnect { side, play_mode }
        }
        "sense_body" => ServerMessage::SenseBody(sense_body(items)?),
        "fullstate" => ServerMessage::Fullstate(Box::new(Fullstate::from_items(items)?)),
        "hear" => {
            let time = time_of(items, "`(hear T ...)`")?;
            match (items.get(2).and_then(Sexp::atom), items.get(3).and_then(Sexp::atom)) {
                (Some("referee"), Some(call)) => ServerMessage::Referee { time, call: referee_call(call) },
                _ => ServerMessage::Hear { time },
            }
        }
        "see" => ServerMessage::See { time: time_of(items, "`(see T ...)`")? },
        "think" => ServerMessage::Think,
        "ok" => ServerMessage::Ok(rest_text()),
        "error" => ServerMessage::Error(rest_text()),
        "warning" => ServerMessage::Warning(rest_text()),
        _ => ServerMessage::Other(String::from_utf8_lossy(text).into_owned()),
    })
}

fn referee_call(call: &str) -> RefereeCall {
    for (prefix, side) in [("goal_l_", Side::Left), ("goal_r_", Side::Right)] {
        if let Some(n) = call.strip_prefix(prefix).and_then(|n| n.parse().ok()) {
            return RefereeCall::Goal { side, score: n };
        }
    }
    match play_mode_of(call) {
        Some(m) => RefereeCall::Mode(m),
        None => RefereeCall::Other(call.to_string()),
    }
}

/// The unsigned integer that starts `text` and the rest after it, if a
/// space or `)` ends it.
fn leading_u32(text: &[u8]) -> Option<(u32, &[u8])> {
    let digits = text.iter().take_while(|c| c.is_ascii_digit()).count();
    if digits == 0 || digits > 9 || !matches!(text.get(digits), Some(b' ' | b')')) {
        return None;
    }
    let v = text[..digits].iter().fold(0u32, |v, &c| v * 10 + u32::from(c - b'0'));
    Some((v, &text[digits..]))
}

/// `(sense_body T ... (tackle (expires E) (count N)) ...)` as rcssserver
/// prints it (v12+), after the head; None for anything else, which the
/// general reader then takes (and judges).
fn sense_body_fast(rest: &[u8]) -> Option<SenseBody> {
    let (time, rest) = leading_u32(rest)?;
    if !rest.ends_with(b")") || rest.iter().filter(|&&c| c == b'(').count() != rest.iter().filter(|&&c| c == b')').count() - 1 {
        return None;
    }
    const TACKLE: &[u8] = b" (tackle (expires ";
    let at = rest.windows(TACKLE.len()).position(|w| w == TACKLE)?;
    let (tackle_expires, rest) = leading_u32(&rest[at + TACKLE.len()..])?;
    let rest = rest.strip_prefix(b") (count ")?;
    let (tackle_count, rest) = leading_u32(rest)?;
    rest.starts_with(b"))").then_some(SenseBody { time, tackle_count, tackle_expires })
}

fn sense_body(items: &[Sexp<'_>]) -> Result<SenseBody, MessageError> {
    let mut sb = SenseBody { time: time_of(items, "`(sense_body T ...)`")?, ..Default::default() };
    for item in items.iter().skip(2) {
        if item.head() != Some("tackle") {
            continue;
        }
        for field in item.list().unwrap_or(&[]).iter().skip(1) {
            let v = field.list().and_then(|l| l.get(1)).and_then(Sexp::num).unwrap_or(0.0).max(0.0) as u32;
            match field.head() {
                Some("expires") => sb.tackle_expires = v,
                Some("count") => sb.tackle_count = v,
                _ => {}
            }
        }
    }
    Ok(sb)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn handshake_and_cycle_messages_as_the_server_sends_them() {
        assert_eq!(
            parse_message(b"(init l 1 before_kick_off)\0").unwrap(),
            ServerMessage::Init { side: Side::Left, unum: 1, play_mode: PlayMode::BeforeKickOff }
        );
        assert_eq!(parse_message(b"(init r 11 goal_l)\0").unwrap(), ServerMessage::Init { side: Side::Right, unum: 11, play_mode: PlayMode::GoalL });
        assert_eq!(parse_message(b"(error no_more_team)\0").unwrap(), ServerMessage::Error("no_more_team".into()));
        assert_eq!(parse_message(b"(ok synch_see)\0").unwrap(), ServerMessage::Ok("synch_see".into()));
        assert_eq!(parse_message(b"(think)\0").unwrap(), ServerMessage::Think);
        assert!(matches!(parse_message(b"(server_param (audio_cut_dist 50))\0").unwrap(), ServerMessage::ParamLine(_)));
        let sb = b"(sense_body 95 (view_mode high normal) (stamina 7943.3 0.853022 130557) (speed 0.27 3) (head_angle 0) (kick 1) (dash 1) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 1) (change_view 0) (change_focus 0) (arm (movable 0) (expires 15) (target 4.4 0) (count 1)) (focus (target none) (count 0)) (tackle (expires 3) (count 2)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))\0";
        assert_eq!(parse_message(sb).unwrap(), ServerMessage::SenseBody(SenseBody { time: 95, tackle_count: 2, tackle_expires: 3 }));
        // The general reader agrees with the quick one, and takes what it leaves.
        let tree = sexp::parse(sb).unwrap();
        assert_eq!(sense_body(tree.list().unwrap()).unwrap(), SenseBody { time: 95, tackle_count: 2, tackle_expires: 3 });
        assert_eq!(parse_message(b"(sense_body 7 (tackle (expires 1) (count 4)))").unwrap(), ServerMessage::SenseBody(SenseBody { time: 7, tackle_count: 4, tackle_expires: 1 }));
        assert_eq!(parse_message(b"(sense_body 7 (tackle (count 4) (expires 1)))").unwrap(), ServerMessage::SenseBody(SenseBody { time: 7, tackle_count: 4, tackle_expires: 1 }));
        assert_eq!(parse_message(b"(sense_body 7 (kick 1))").unwrap(), ServerMessage::SenseBody(SenseBody { time: 7, ..Default::default() }));
        assert!(parse_message(b"(sense_body 7 (tackle (expires 1) (count 4))").is_err());
        assert_eq!(parse_message(b"(see 12 ((b) 10 0) ((f c) 3 4))").unwrap(), ServerMessage::See { time: 12 });
        assert!(parse_message(b"(see x)").is_err());
    }

    #[test]
    fn referee_calls() {
        let call = |s: &str| match parse_message(s.as_bytes()).unwrap() {
            ServerMessage::Referee { call, .. } => call,
            m => panic!("{m:?}"),
        };
        assert_eq!(call("(hear 0 referee kick_off_l)"), RefereeCall::Mode(PlayMode::KickOffL));
        assert_eq!(call("(hear 3000 referee goal_r_2)"), RefereeCall::Goal { side: Side::Right, score: 2 });
        assert_eq!(call("(hear 6000 referee time_over)"), RefereeCall::Mode(PlayMode::TimeOver));
        assert_eq!(call("(hear 12 referee yellow_card_l_5)"), RefereeCall::Other("yellow_card_l_5".into()));
        assert_eq!(parse_message(b"(hear 12 -30 our 4 \"x\")").unwrap(), ServerMessage::Hear { time: 12 });
    }

    #[test]
    fn malformed_messages_say_what_was_expected() {
        assert_eq!(parse_message(b"(init x 1 play_on)").unwrap_err().expected, "`(init l|r UNUM PLAYMODE)`");
        assert_eq!(parse_message(b"(init l 12 play_on)").unwrap_err().expected, "a uniform number 1-11");
        assert_eq!(parse_message(b"(sense_body)").unwrap_err().expected, "`(sense_body T ...)`");
        assert_eq!(parse_message(b"(hear -1 referee play_on)").unwrap_err().expected, "`(hear T ...)`");
        assert!(parse_message(b"(server_param \xff)").is_err());
    }
}
