//! A player slot as the server keeps it between cycles: its connection,
//! protocol version and see mode, the commands it sent this cycle, and the
//! state the engine does not model (arm, attention, focus, ear); and the
//! execution of one datagram of player commands (rcss-protocol.md 8).

use super::socket::ClientSocket;
use super::ProtocolParams;
use goalmine_core::{normalize_deg, BodyCommand, ClientCommand, PlayMode, PlayerId, Side, Vec2, ViewQuality};
use goalmine_engine::World;
use goalmine_log::rcl::Command;
use std::io::Write;

/// The view width a player chose.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ViewWidth {
    Narrow,
    Normal,
    Wide,
}

impl ViewWidth {
    pub fn name(self) -> &'static str {
        match self {
            ViewWidth::Narrow => "narrow",
            ViewWidth::Normal => "normal",
            ViewWidth::Wide => "wide",
        }
    }

    fn from_name(s: &str) -> Option<Self> {
        match s {
            "narrow" => Some(ViewWidth::Narrow),
            "normal" => Some(ViewWidth::Normal),
            "wide" => Some(ViewWidth::Wide),
            _ => None,
        }
    }

    /// The full cone (deg): synchronous see 2/3, 4/3, 2 x visible_angle,
    /// asynchronous 1/2, 1, 2 x.
    pub fn cone(self, visible_angle: f64, synch_see: bool) -> f64 {
        let f = match (self, synch_see) {
            (ViewWidth::Narrow, true) => 2.0 / 3.0,
            (ViewWidth::Normal, true) => 4.0 / 3.0,
            (ViewWidth::Narrow, false) => 0.5,
            (ViewWidth::Normal, false) => 1.0,
            (ViewWidth::Wide, _) => 2.0,
        };
        visible_angle * f
    }

    /// Synchronous see: one see every 1, 2 or 3 cycles.
    pub fn synch_interval(self) -> u32 {
        match self {
            ViewWidth::Narrow => 1,
            ViewWidth::Normal => 2,
            ViewWidth::Wide => 3,
        }
    }
}

/// The arm (`pointto`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Arm {
    /// The global point pointed at, while pointing.
    pub target: Option<Vec2>,
    /// Cycles until the point expires.
    pub expires: u32,
    /// Cycles until a new pointto is accepted.
    pub movable: u32,
}

/// Which messages a player hears: `[our, opp]` x `[partial, complete]`.
pub type Ear = [[bool; 2]; 2];

/// One of the 22 player slots.
#[derive(Debug)]
pub struct Slot {
    pub id: PlayerId,
    /// The client's own socket while connected.
    pub socket: Option<ClientSocket>,
    /// An init ever succeeded for this number (init does not reuse it).
    pub used: bool,
    /// Protocol version (integer part); 3 for a slot never initialised.
    pub version: u32,
    pub synch_see: bool,
    pub gaussian_see: bool,
    pub view: ViewWidth,
    /// Visual calls since the last see (see rcss-protocol.md 3.2).
    pub see_counter: u32,
    /// This cycle's main command and turn_neck (the first of each wins).
    pub pending: ClientCommand,
    /// Synch mode: `(done)` received since the last step.
    pub done: bool,
    /// A kick command this cycle; `kick_marker` is the last step's (the `k` of see/fullstate).
    pub kicked: bool,
    pub kick_marker: bool,
    pub arm: Arm,
    pub attention: Option<PlayerId>,
    /// change_focus state: distance (m) and direction relative to the head (deg).
    pub focus: (f64, f64),
    pub ear: Ear,
    pub clang: Option<(i64, i64)>,
    /// This cycle's accepted say (heard next cycle).
    pub said: Option<String>,
    /// Hearing capacity left this cycle: [teammates, opponents].
    pub hear_capacity: [i64; 2],
}

impl Slot {
    pub fn new(id: PlayerId) -> Self {
        Slot {
            id,
            socket: None,
            used: false,
            version: 3,
            synch_see: false,
            gaussian_see: false,
            view: ViewWidth::Normal,
            see_counter: 0,
            pending: ClientCommand::NONE,
            done: false,
            kicked: false,
            kick_marker: false,
            arm: Arm::default(),
            attention: None,
            focus: (0.0, 0.0),
            ear: [[false, true], [false, true]],
            clang: None,
            said: None,
            hear_capacity: [0, 0],
        }
    }

    /// The view cone this player has now (deg).
    pub fn cone(&self, visible_angle: f64) -> f64 {
        self.view.cone(visible_angle, self.synch_see)
    }

    /// After a step: the kick marker moves on, the arm counts down.
    pub fn after_step(&mut self) {
        self.kick_marker = self.kicked;
        self.kicked = false;
        self.pending = ClientCommand::NONE;
        self.done = false;
        self.arm.movable = self.arm.movable.saturating_sub(1);
        self.arm.expires = self.arm.expires.saturating_sub(1);
        if self.arm.expires == 0 {
            self.arm.target = None;
        }
    }
}

/// What a datagram of commands asks of the server beyond the world and the slot.
#[derive(Debug, Default, PartialEq)]
pub struct Requests {
    /// `(bye)`: drop the connection.
    pub bye: bool,
    /// `(sense_body)`: one immediately.
    pub sense_body: bool,
}

/// Replies to send back, in order (each one datagram).
pub type Replies = Vec<&'static str>;

/// Everything [`execute`] needs besides the slot.
pub struct Context<'a> {
    pub world: &'a mut World,
    pub proto: &'a ProtocolParams,
    /// Per-command text replies that carry numbers (`score`, `ok clang`) go here, one per line.
    pub text_replies: &'a mut Vec<Vec<u8>>,
}

/// Executes one datagram of player commands as rcssserver does: command by
/// command until the first one it cannot parse or does not know, which gets
/// one `(error illegal_command_form)`.
pub fn execute(slot: &mut Slot, text: &[u8], ctx: &mut Context<'_>, replies: &mut Replies) -> Requests {
    let mut req = Requests::default();
    for parsed in goalmine_log::rcl::client_commands(text) {
        let Ok(cmd) = parsed else {
            replies.push("(error illegal_command_form)");
            break;
        };
        match one(slot, cmd, ctx, replies, &mut req) {
            Ok(()) => {}
            Err(()) => {
                replies.push("(error illegal_command_form)");
                break;
            }
        }
        if req.bye {
            break;
        }
    }
    req
}

fn one(slot: &mut Slot, cmd: Command, ctx: &mut Context<'_>, replies: &mut Replies, req: &mut Requests) -> Result<(), ()> {
    let i = slot.id.index();
    match cmd {
        Command::Body(b) => {
            if let BodyCommand::Kick { .. } = b {
                slot.kicked = true;
            }
            if let BodyCommand::Move { x, .. } = b {
                if ctx.world.play_mode == PlayMode::BeforeKickOff && x >= -0.3 && slot.pending.body.is_none() {
                    replies.push("(warning moving_to_opponent_field)");
                }
            }
            if slot.pending.body.is_none() {
                slot.pending.body = Some(b);
            }
        }
        Command::TurnNeck(a) => {
            if slot.pending.turn_neck.is_none() {
                slot.pending.turn_neck = Some(a);
            }
        }
        Command::ChangeView { width, quality } => {
            let width = ViewWidth::from_name(&width).ok_or(())?;
            let quality = match quality.as_deref() {
                None | Some("high") => ViewQuality::High,
                Some("low") => ViewQuality::Low,
                Some(_) => return Err(()),
            };
            // Synchronous see has no low quality: the command is ignored.
            if !(slot.synch_see && quality == ViewQuality::Low) {
                slot.view = width;
                let cone = slot.cone(ctx.world.profile.server.visible_angle);
                let p = &mut ctx.world.players[i];
                p.view_width = cone;
                p.view_quality = quality;
                p.counters.change_view += 1;
                slot.focus.1 = slot.focus.1.clamp(-cone / 2.0, cone / 2.0);
            }
        }
        Command::Say(text) => {
            let msg = text.strip_prefix('"').and_then(|t| t.strip_suffix('"')).unwrap_or(&text);
            if msg.len() as i64 <= ctx.proto.say_msg_size && !msg.is_empty() {
                ctx.world.players[i].counters.say += 1;
                slot.said = Some(msg.to_string());
            }
        }
        Command::PointTo(target) => {
            if slot.arm.movable == 0 {
                let p = &mut ctx.world.players[i];
                match target {
                    Some((dist, dir)) => {
                        let head = p.body + p.neck + dir.to_radians();
                        slot.arm.target = Some(p.pos + Vec2::polar(dist, head));
                        slot.arm.expires = ctx.proto.point_to_duration.max(0) as u32;
                        slot.arm.movable = ctx.proto.point_to_ban.max(0) as u32;
                    }
                    None => {
                        slot.arm.target = None;
                        slot.arm.expires = 0;
                    }
                }
                p.counters.pointto += 1;
            }
        }
        Command::AttentionTo(target) => {
            match target {
                None => slot.attention = None,
                Some((team, unum)) => {
                    if let Some(side) = side_named(&team, slot.id.side, &ctx.world.team_names) {
                        let target = PlayerId::new(side, unum);
                        let ok = (1..=11).contains(&unum) && target != slot.id && ctx.world.player(target).enabled;
                        if !ok {
                            return Ok(());
                        }
                        slot.attention = Some(target);
                    } else {
                        return Ok(());
                    }
                }
            }
            ctx.world.players[i].counters.attentionto += 1;
        }
        Command::ChangeFocus(dd, dh) => {
            let half = slot.cone(ctx.world.profile.server.visible_angle) / 2.0;
            slot.focus.0 = (slot.focus.0 + dd).clamp(0.0, 40.0);
            slot.focus.1 = normalize_deg(slot.focus.1 + dh).clamp(-half, half);
            ctx.world.players[i].counters.change_focus += 1;
        }
        Command::Other { name, args } => other(slot, &name, args.trim(), ctx, replies, req)?,
    }
    Ok(())
}

/// `our`/`opp`/`l`/`r`/`left`/`right` or a team name, seen from `me`.
fn side_named(word: &str, me: Side, names: &[String; 2]) -> Option<Side> {
    match word {
        "our" => Some(me),
        "opp" => Some(me.opponent()),
        "l" | "left" => Some(Side::Left),
        "r" | "right" => Some(Side::Right),
        name => [Side::Left, Side::Right].into_iter().find(|s| !names[s.index()].is_empty() && names[s.index()] == name),
    }
}

fn other(slot: &mut Slot, name: &str, args: &str, ctx: &mut Context<'_>, replies: &mut Replies, req: &mut Requests) -> Result<(), ()> {
    let bare = matches!(name, "done" | "bye" | "sense_body" | "synch_see" | "gaussian_see" | "score");
    if bare && !args.is_empty() {
        return Err(());
    }
    match name {
        "done" => slot.done = true,
        "bye" => req.bye = true,
        "sense_body" => req.sense_body = true,
        "synch_see" => {
            if !slot.synch_see {
                slot.synch_see = true;
                let cone = slot.cone(ctx.world.profile.server.visible_angle);
                let p = &mut ctx.world.players[slot.id.index()];
                p.view_width = cone;
                p.view_quality = ViewQuality::High;
            }
            replies.push("(ok synch_see)");
        }
        "gaussian_see" => {
            slot.gaussian_see = true;
            replies.push("(ok gaussian_see)");
        }
        "score" => {
            let (us, them) = (slot.id.side.index(), slot.id.side.opponent().index());
            let mut m = Vec::with_capacity(32);
            let _ = write!(m, "(score {} {} {})", ctx.world.time, ctx.world.score[us], ctx.world.score[them]);
            ctx.text_replies.push(m);
        }
        "compression" => replies.push("(warning compression_unsupported)"),
        "long_kick" => {}
        "clang" => {
            let inner = args.strip_prefix("(ver").and_then(|r| r.strip_suffix(')')).ok_or(())?;
            let mut it = inner.split_whitespace().map(|t| t.parse::<i64>());
            let (Some(Ok(lo)), Some(Ok(hi)), None) = (it.next(), it.next(), it.next()) else { return Err(()) };
            slot.clang = Some((lo, hi));
            let mut m = Vec::with_capacity(32);
            let _ = write!(m, "(ok clang (ver {lo} {hi}))");
            ctx.text_replies.push(m);
        }
        "ear" => match ear(slot, args, ctx) {
            Ok(()) => {}
            Err(EarError::NoTeam(name)) => ctx.text_replies.push(format!("(error no team with name {name})").into_bytes()),
            Err(EarError::Form) => return Err(()),
        },
        _ => return Err(()),
    }
    Ok(())
}

enum EarError {
    Form,
    NoTeam(String),
}

/// `(ear (on|off [our|opp|l|r|left|right|TEAM] [partial|complete|p|c]))`.
fn ear(slot: &mut Slot, args: &str, ctx: &mut Context<'_>) -> Result<(), EarError> {
    let inner = args.strip_prefix('(').and_then(|r| r.strip_suffix(')')).ok_or(EarError::Form)?;
    let mut words = inner.split_whitespace();
    let on = match words.next() {
        Some("on") => true,
        Some("off") => false,
        _ => return Err(EarError::Form),
    };
    let mut sides = [true, true];
    let mut modes = [true, true];
    for w in words {
        match w {
            "partial" | "p" => modes = [true, false],
            "complete" | "c" => modes = [false, true],
            team => {
                let side = side_named(team, slot.id.side, &ctx.world.team_names).ok_or_else(|| EarError::NoTeam(team.to_string()))?;
                let ours = side == slot.id.side;
                sides = [ours, !ours];
            }
        }
    }
    for (s, &pick) in sides.iter().enumerate() {
        for (m, &pick_mode) in modes.iter().enumerate() {
            if pick && pick_mode {
                slot.ear[s][m] = on;
            }
        }
    }
    Ok(())
}
