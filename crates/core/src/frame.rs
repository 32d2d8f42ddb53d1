//! `Frame`: exactly what one game-log `show` record holds, plus the play mode,
//! the score and the clock. The engine emits one per step and every log reader
//! yields the same type.

use crate::{PlayMode, PlayerId, Side, Vec2};
use serde::{Deserialize, Serialize};

/// Player state bits of a show record (log-formats.md section 2.3).
pub mod state {
    pub const DISABLE: u32 = 0x0;
    pub const STAND: u32 = 0x1;
    pub const KICK: u32 = 0x2;
    pub const KICK_FAULT: u32 = 0x4;
    pub const GOALIE: u32 = 0x8;
    pub const CATCH: u32 = 0x10;
    pub const CATCH_FAULT: u32 = 0x20;
    pub const BALL_TO_PLAYER: u32 = 0x40;
    pub const PLAYER_TO_BALL: u32 = 0x80;
    pub const DISCARD: u32 = 0x100;
    pub const LOST: u32 = 0x200;
    pub const BALL_COLLIDE: u32 = 0x400;
    pub const PLAYER_COLLIDE: u32 = 0x800;
    pub const TACKLE: u32 = 0x1000;
    pub const TACKLE_FAULT: u32 = 0x2000;
    pub const BACK_PASS: u32 = 0x4000;
    pub const FREE_KICK_FAULT: u32 = 0x8000;
    pub const POST_COLLIDE: u32 = 0x10000;
    pub const FOUL_CHARGED: u32 = 0x20000;
    pub const YELLOW_CARD: u32 = 0x40000;
    pub const RED_CARD: u32 = 0x80000;
    pub const ILLEGAL_DEFENSE: u32 = 0x100000;

    /// Bits that persist from one recorded step to the next.
    pub const PERSISTENT: u32 = STAND | GOALIE | DISCARD | YELLOW_CARD | RED_CARD;
}

/// How many decimals rcssserver prints in a show record (and goalmine's rcg
/// writer with it): positions and velocities to 1e-4 m, angles to 1e-3 deg;
/// stamina, effort, recovery and capacity with 6 significant digits
/// ([`crate::params::format_float`]).
pub mod show_precision {
    pub const POS_DECIMALS: usize = 4;
    pub const VEL_DECIMALS: usize = 4;
    pub const ANGLE_DECIMALS: usize = 3;
    pub const STAMINA_SIGNIFICANT: i32 = 6;

    /// One unit of the last printed place of `decimals` decimals.
    pub fn unit(decimals: usize) -> f64 {
        10f64.powi(-(decimals as i32))
    }

    /// One unit of the last printed digit of `v` with [`STAMINA_SIGNIFICANT`] digits.
    pub fn significant_unit(v: f64) -> f64 {
        if v == 0.0 || !v.is_finite() {
            return 0.0;
        }
        10f64.powi(crate::math::log10(v.abs()).floor() as i32 - (STAMINA_SIGNIFICANT - 1))
    }
}

/// The cumulative command counters of a show record, in log order.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counters {
    pub kick: u32,
    pub dash: u32,
    pub turn: u32,
    pub catch: u32,
    pub moves: u32,
    pub turn_neck: u32,
    pub change_view: u32,
    pub say: u32,
    pub tackle: u32,
    pub pointto: u32,
    pub attentionto: u32,
    /// v6 only.
    pub change_focus: u32,
}

impl Counters {
    /// The counters in log order (kick, dash, turn, catch, move, turn_neck,
    /// change_view, say, tackle, pointto, attentionto, change_focus).
    pub fn to_array(&self) -> [u32; 12] {
        [
            self.kick, self.dash, self.turn, self.catch, self.moves, self.turn_neck, self.change_view, self.say,
            self.tackle, self.pointto, self.attentionto, self.change_focus,
        ]
    }

    pub fn from_slice(v: &[u32]) -> Self {
        let g = |i: usize| v.get(i).copied().unwrap_or(0);
        Counters {
            kick: g(0),
            dash: g(1),
            turn: g(2),
            catch: g(3),
            moves: g(4),
            turn_neck: g(5),
            change_view: g(6),
            say: g(7),
            tackle: g(8),
            pointto: g(9),
            attentionto: g(10),
            change_focus: g(11),
        }
    }
}

/// View quality of a player.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ViewQuality {
    #[default]
    High,
    Low,
}

/// The ball in a show record.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct BallState {
    pub pos: Vec2,
    /// After the step's decay (m/cycle).
    pub vel: Vec2,
}

/// One player in a show record.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlayerState {
    pub side: Side,
    pub unum: u8,
    /// Heterogeneous player type id.
    pub player_type: u16,
    /// State bits ([`state`]); 0 = not connected.
    pub state: u32,
    pub pos: Vec2,
    /// After the step's decay (m/cycle).
    pub vel: Vec2,
    /// Global body direction (deg).
    pub body: f64,
    /// Neck angle relative to the body (deg), in [-90, 90].
    pub neck: f64,
    /// Global point the arm points at, while pointing.
    pub point_to: Option<Vec2>,
    pub view_quality: ViewQuality,
    /// Full view-cone width (deg).
    pub view_width: f64,
    /// Focus point (distance, direction relative to the neck), v6 only.
    pub focus: Option<(f64, f64)>,
    pub stamina: f64,
    pub effort: f64,
    pub recovery: f64,
    /// Stamina still recoverable this half (v5+).
    pub capacity: Option<f64>,
    /// The attentionto target.
    pub attention: Option<PlayerId>,
    pub counters: Counters,
}

impl PlayerState {
    /// A disconnected player of the given id.
    pub fn disconnected(id: PlayerId) -> Self {
        PlayerState {
            side: id.side,
            unum: id.unum,
            player_type: 0,
            state: 0,
            pos: Vec2::ZERO,
            vel: Vec2::ZERO,
            body: 0.0,
            neck: 0.0,
            point_to: None,
            view_quality: ViewQuality::High,
            view_width: 90.0,
            focus: None,
            stamina: 0.0,
            effort: 0.0,
            recovery: 0.0,
            capacity: None,
            attention: None,
            counters: Counters::default(),
        }
    }

    pub fn id(&self) -> PlayerId {
        PlayerId { side: self.side, unum: self.unum }
    }

    #[inline]
    pub fn has(&self, bit: u32) -> bool {
        self.state & bit != 0
    }

    pub fn is_enabled(&self) -> bool {
        self.state != 0 && !self.has(state::DISCARD)
    }

    pub fn is_goalie(&self) -> bool {
        self.has(state::GOALIE)
    }

    /// A kick was executed in the step that produced this frame and succeeded.
    pub fn kicked(&self) -> bool {
        self.has(state::KICK) && !self.has(state::KICK_FAULT)
    }

    /// A catch was executed and succeeded.
    pub fn caught(&self) -> bool {
        self.has(state::CATCH) && !self.has(state::CATCH_FAULT)
    }

    /// The direction the player faces: body + neck (deg).
    pub fn face(&self) -> f64 {
        crate::geom::normalize_deg(self.body + self.neck)
    }
}

/// One simulation step as a game log records it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// Game time (the show's cycle number).
    pub time: u32,
    /// Stoppage steps within the same game time (0 in text logs, which do not record it).
    pub stoppage: u32,
    pub play_mode: PlayMode,
    /// Goals [left, right].
    pub score: [u32; 2],
    /// Penalty shoot-out goals [left, right], once a shoot-out has started.
    pub penalty_score: Option<[u32; 2]>,
    pub ball: BallState,
    /// l1..l11 then r1..r11 (see [`PlayerId::index`]).
    pub players: [PlayerState; 22],
}

impl Frame {
    /// An empty frame: time 0, before kick-off, every player disconnected.
    pub fn empty() -> Self {
        Frame {
            time: 0,
            stoppage: 0,
            play_mode: PlayMode::BeforeKickOff,
            score: [0, 0],
            penalty_score: None,
            ball: BallState::default(),
            players: std::array::from_fn(|i| PlayerState::disconnected(PlayerId::from_index(i))),
        }
    }

    pub fn player(&self, id: PlayerId) -> &PlayerState {
        &self.players[id.index()]
    }

    pub fn team(&self, side: Side) -> &[PlayerState] {
        &self.players[side.index() * 11..side.index() * 11 + 11]
    }

    /// The goalie of a side, if one is connected.
    pub fn goalie(&self, side: Side) -> Option<&PlayerState> {
        self.team(side).iter().find(|p| p.is_goalie() && p.is_enabled())
    }
}

impl Default for Frame {
    fn default() -> Self {
        Frame::empty()
    }
}
