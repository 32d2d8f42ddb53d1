//! The world state: plain data, serde-able, holding the seeded generator.
//! The stepper (`step.rs`) owns no state of its own.

use crate::referee::RefereeState;
use goalmine_core::{
    state, BallState, Counters, Frame, PlayMode, PlayerId, PlayerState, PlayerType, Profile, Rng, Side, Vec2,
    ViewQuality,
};
use serde::{Deserialize, Serialize};

/// The ball.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Ball {
    pub pos: Vec2,
    pub vel: Vec2,
    /// Acceleration accumulated this cycle (kicks add up); cleared by the move.
    pub accel: Vec2,
}

/// A pending dash, turned into an acceleration at the start of the step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct LegCommand {
    pub accel: Vec2,
}

/// One player as the server keeps it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Player {
    pub id: PlayerId,
    pub enabled: bool,
    pub goalie: bool,
    /// Index into `World::player_types`.
    pub player_type: usize,
    pub pos: Vec2,
    pub vel: Vec2,
    pub accel: Vec2,
    /// Global body direction (rad).
    pub body: f64,
    /// Neck relative to the body (rad).
    pub neck: f64,
    pub stamina: f64,
    pub effort: f64,
    pub recovery: f64,
    /// Stamina still recoverable this half; negative = unlimited.
    pub capacity: f64,
    /// State bits of the step being recorded ([`goalmine_core::state`]).
    pub state: u32,
    pub counters: Counters,
    /// Cycles the player stays frozen after a tackle.
    pub tackle_cycles: u32,
    /// Cycles the player lies down after being fouled.
    pub foul_cycles: u32,
    /// Cycles before the goalie may catch again.
    pub catch_ban: u32,
    pub yellow_card: bool,
    pub red_card: bool,
    /// The player dashed in the current cycle (fouls, free-kick faults).
    pub dashed: bool,
    /// ... and in the cycle before. rcssserver's `dashed()` is
    /// `M_dash_cycles >= 0`: a dash counts for the charge rule in its own
    /// cycle and in the next one, so a ball carrier who kicks in the cycle
    /// of the tackle after dashing the cycle before was dashing.
    #[serde(default)]
    pub dashed_before: bool,
    /// Full view width (deg) and quality, reported in frames.
    pub view_width: f64,
    pub view_quality: ViewQuality,
    pub(crate) leg: Option<LegCommand>,
}

impl Player {
    pub fn new(id: PlayerId) -> Self {
        let side = id.side;
        Player {
            id,
            enabled: false,
            goalie: false,
            player_type: 0,
            pos: Vec2::new(-side.sign() * (3.0 * id.unum as f64), -37.0),
            vel: Vec2::ZERO,
            accel: Vec2::ZERO,
            body: if side == Side::Left { 0.0 } else { std::f64::consts::PI },
            neck: 0.0,
            stamina: 0.0,
            effort: 0.0,
            recovery: 0.0,
            capacity: 0.0,
            state: 0,
            counters: Counters::default(),
            tackle_cycles: 0,
            foul_cycles: 0,
            catch_ban: 0,
            yellow_card: false,
            red_card: false,
            dashed: false,
            dashed_before: false,
            view_width: 120.0,
            view_quality: ViewQuality::High,
            leg: None,
        }
    }

    /// Frozen by a tackle or a foul: body commands are ignored.
    pub fn is_frozen(&self) -> bool {
        self.tackle_cycles > 0 || self.foul_cycles > 0
    }

}

/// Counts of what the engine rejected, for diagnostics.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct EngineStats {
    /// Commands with NaN or infinite arguments, ignored as rcssserver ignores
    /// a command it cannot parse.
    pub malformed_commands: u64,
    /// Commands from disabled or frozen players, or `move`s out of turn.
    pub ignored_commands: u64,
    pub steps: u64,
}

/// Everything that changes during a match.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct World {
    pub profile: Profile,
    /// Player types 0..n (0 = default), drawn from the seed.
    pub player_types: Vec<PlayerType>,
    /// Game time (the show cycle).
    pub time: u32,
    /// Steps since the game time last advanced.
    pub stoppage: u32,
    pub play_mode: PlayMode,
    pub score: [u32; 2],
    pub penalty_score: Option<[u32; 2]>,
    pub ball: Ball,
    /// l1..l11 then r1..r11.
    pub players: Vec<Player>,
    pub referee: RefereeState,
    pub rng: Rng,
    pub stats: EngineStats,
    pub team_names: [String; 2],
}

impl World {
    /// A world before kick-off with every player disconnected. Player types
    /// are drawn from `seed` with their own stream (rcss-physics.md 5.5).
    pub fn new(profile: Profile, seed: u64) -> Result<Self, goalmine_core::ParamError> {
        profile.validate()?;
        let mut rng = Rng::new(seed);
        let mut type_rng = rng.fork(0x7479_7065);
        let player_types = crate::player_types::draw_player_types(&profile, &mut type_rng);
        Ok(World {
            profile,
            player_types,
            time: 0,
            stoppage: 0,
            play_mode: PlayMode::BeforeKickOff,
            score: [0, 0],
            penalty_score: None,
            ball: Ball::default(),
            players: (0..22).map(|i| Player::new(PlayerId::from_index(i))).collect(),
            referee: RefereeState::default(),
            rng,
            stats: EngineStats::default(),
            team_names: [String::new(), String::new()],
        })
    }

    /// Connects a player (as an `init`): placed outside the pitch, stamina full.
    pub fn connect(&mut self, id: PlayerId, goalie: bool) {
        let sp = &self.profile.server;
        let p = &mut self.players[id.index()];
        p.enabled = true;
        p.goalie = goalie;
        p.state = state::STAND | if goalie { state::GOALIE } else { 0 };
        p.stamina = sp.stamina_max;
        p.effort = self.player_types[p.player_type].effort_max;
        p.recovery = sp.recover_init;
        p.capacity = sp.stamina_capacity;
    }

    /// Connects 11 players on each side, number 1 the goalie.
    pub fn connect_all(&mut self) {
        for i in 0..22 {
            let id = PlayerId::from_index(i);
            self.connect(id, id.unum == 1);
        }
    }

    /// Sets a player's heterogeneous type (the online coach's
    /// `change_player_type`), before kick-off.
    pub fn set_player_type(&mut self, id: PlayerId, type_id: usize) -> Result<(), crate::EngineError> {
        if type_id >= self.player_types.len() {
            return Err(crate::EngineError::NoSuchPlayerType { type_id, available: self.player_types.len() });
        }
        let pt_max = self.profile.player.pt_max.max(0) as usize;
        if type_id != 0 || !self.profile.player.allow_mult_default_type {
            let same = self.players[id.side.index() * 11..id.side.index() * 11 + 11]
                .iter()
                .filter(|p| p.id != id && p.player_type == type_id)
                .count();
            if type_id != 0 && same >= pt_max {
                return Err(crate::EngineError::PlayerTypeTaken { type_id, pt_max });
            }
        }
        let effort_max = self.player_types[type_id].effort_max;
        let p = &mut self.players[id.index()];
        p.player_type = type_id;
        p.effort = effort_max;
        Ok(())
    }

    pub fn player(&self, id: PlayerId) -> &Player {
        &self.players[id.index()]
    }

    pub fn player_mut(&mut self, id: PlayerId) -> &mut Player {
        &mut self.players[id.index()]
    }

    /// The frame a game log would record for the current state.
    pub fn to_frame(&self) -> Frame {
        let mut f = Frame::empty();
        self.write_frame(&mut f);
        f
    }

    /// Fills `f` in place (no allocation) with the current state.
    pub fn write_frame(&self, f: &mut Frame) {
        f.time = self.time;
        f.stoppage = self.stoppage;
        f.play_mode = self.play_mode;
        f.score = self.score;
        f.penalty_score = self.penalty_score;
        f.ball = BallState { pos: self.ball.pos, vel: self.ball.vel };
        for (out, p) in f.players.iter_mut().zip(&self.players) {
            *out = PlayerState {
                side: p.id.side,
                unum: p.id.unum,
                player_type: p.player_type as u16,
                state: if p.enabled || p.red_card { p.state } else { 0 },
                pos: p.pos,
                vel: p.vel,
                body: p.body.to_degrees(),
                neck: p.neck.to_degrees(),
                point_to: None,
                view_quality: p.view_quality,
                view_width: p.view_width,
                focus: None,
                stamina: p.stamina,
                effort: p.effort,
                recovery: p.recovery,
                capacity: Some(p.capacity),
                attention: None,
                counters: p.counters,
            };
        }
    }
}
