//! A team: eleven players of one side, each a client of the engine.
//!
//! The players share what a team of clients would share by reasoning alike:
//! every player reads the same fullstate frame, so the team works out the
//! situation once per cycle (own coordinates, interception cycles, who
//! chases, who marks whom) and each player then picks its own command.
//! Nothing here touches the world: the only output is a [`ClientCommand`].

use crate::formation;
use crate::policy::ShootPolicy;
use crate::preset::{Preset, Skill};
use crate::reach::ReachModel;
use crate::situation::{Mode, Situation};
use goalmine_core::{math, pitch, state, BodyCommand, ClientCommand, Frame, PlayMode, PlayerId, Rng, Side, Vec2};
use goalmine_engine::Observation;

/// A kick made to shoot: the ground truth of intent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShotIntent {
    /// The cycle whose command was the kick (the log shows it at `time + 1`).
    pub time: u32,
    pub shooter: PlayerId,
    pub target: Vec2,
    pub speed: f64,
}

/// What a team did, counted by its own decisions (kicks it sent with an aim).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct TeamStats {
    /// Kicks whose aim was a shot (one per [`ShotIntent`]).
    pub shots: u32,
    /// Kicks aimed at a teammate (set pieces included).
    pub passes: u32,
    pub dribbles: u32,
    /// Long kicks away from pressure.
    pub clears: u32,
    /// Catch commands sent by the goalie.
    pub catch_attempts: u32,
    /// Cycles of play in which one of our players had the ball within kicking reach.
    pub possession_cycles: u32,
}

/// Team memory of the rules-relevant past, rebuilt from the frames seen.
#[derive(Debug, Clone, Default)]
pub(crate) struct Memory {
    /// Team-local cycle counter (one per observed step).
    pub cycle: u64,
    /// The last kick was ours and no opponent has touched the ball since
    /// (a catch now would be a back pass).
    pub back_pass_risk: bool,
    /// The mate (index) that took the last set piece, and whether it dashed since.
    pub set_taker: Option<(usize, bool)>,
    /// This cycle's changes to `set_taker` (a set-piece kick, the taker's
    /// dash), applied when the next cycle starts so that every player of a
    /// cycle decides on the same memory, whatever order they are asked in.
    pub pending_taker: Option<usize>,
    pub pending_dash: bool,
    /// The mate chosen to take the current set piece.
    pub set_kicker: Option<usize>,
    pub mode: Option<PlayMode>,
    /// Team cycle at which the current play mode started.
    pub mode_since: u64,
    /// Team cycle of the goalie's last catch attempt.
    pub catch_attempt: Option<u64>,
    /// Moves the goalie has made while holding the ball.
    pub goalie_moves: u32,
    /// Ball prediction for the reaction delay: where the team believed the
    /// ball would be this cycle, and since when the real one differs.
    pub believed: Option<(Vec2, Vec2)>,
    pub changed_at: u64,
    /// Tackle counters seen last cycle (a rise with the tackle bit = a tackle).
    pub tackles: [u32; 22],
    /// The goalie's last guard point and the ball it was worked out for.
    pub guard: Option<crate::goalie::Guard>,
}

/// One side's players.
pub struct Team {
    pub(crate) side: Side,
    pub(crate) skill: Skill,
    pub(crate) policy: Box<dyn ShootPolicy>,
    pub(crate) intents: Vec<ShotIntent>,
    pub(crate) rng: Rng,
    pub(crate) model: Option<ReachModel>,
    pub(crate) sit: Situation,
    pub(crate) mem: Memory,
    pub(crate) stats: TeamStats,
    last_fp: u64,
    last_key: (u32, u32, PlayMode),
    seed: u64,
}

impl Team {
    /// A team playing `preset`; `seed` drives its own decision noise only.
    pub fn new(side: Side, preset: &Preset, seed: u64) -> Self {
        Team::with_policy(side, preset.skill.clone(), preset.shoot.build(), seed)
    }

    /// The same team with another shoot policy (the paper's experiment).
    pub fn with_policy(side: Side, skill: Skill, policy: Box<dyn ShootPolicy>, seed: u64) -> Self {
        Team {
            side,
            skill,
            policy,
            intents: Vec::with_capacity(64),
            rng: Rng::new(seed ^ 0x7465_616d_u64.wrapping_mul(side.index() as u64 + 1)),
            model: None,
            sit: Situation::new(),
            mem: Memory::default(),
            stats: TeamStats::default(),
            last_fp: 0,
            last_key: (u32::MAX, u32::MAX, PlayMode::Null),
            seed,
        }
    }

    pub fn side(&self) -> Side {
        self.side
    }

    pub fn seed(&self) -> u64 {
        self.seed
    }

    pub fn skill(&self) -> &Skill {
        &self.skill
    }

    pub fn policy_name(&self) -> &str {
        self.policy.name()
    }

    /// Unum 1 is the goalie (connect it with `goalie = true`).
    pub fn is_goalie(unum: u8) -> bool {
        unum == 1
    }

    /// What the team did so far.
    pub fn stats(&self) -> TeamStats {
        self.stats
    }

    /// The shots noted since the last call.
    pub fn take_intents(&mut self) -> Vec<ShotIntent> {
        std::mem::take(&mut self.intents)
    }

    /// The command of player `obs.me` for this cycle.
    pub fn act(&mut self, obs: &Observation<'_>) -> ClientCommand {
        if obs.me.side != self.side || !(1..=11).contains(&obs.me.unum) {
            return ClientCommand::NONE;
        }
        self.begin_cycle(obs);
        let k = obs.me.unum as usize - 1;
        if !self.sit.pl[k].enabled {
            return ClientCommand::NONE;
        }
        // Each player's noise comes from its own stream per cycle, so the
        // order in which a runner asks the players does not matter.
        self.rng = Rng::new(
            self.seed
                ^ self.mem.cycle.wrapping_mul(0x9E37_79B9_7F4A_7C15)
                ^ ((k as u64 + 1) << 56)
                ^ (self.side.index() as u64) << 62,
        );
        let body = self.decide(obs, k);
        if let Some(BodyCommand::Dash { .. }) = body {
            let taker = self.mem.pending_taker.or(self.mem.set_taker.map(|t| t.0));
            if taker == Some(k) {
                self.mem.pending_dash = true;
            }
        }
        match body {
            Some(b) => ClientCommand::body(b),
            None => ClientCommand::NONE,
        }
    }

    fn decide(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let unum = k as u8 + 1;
        match self.sit.mode {
            Mode::BeforeKickOff | Mode::AfterGoal { .. } => self.line_up(obs, k),
            Mode::Over | Mode::Other => None,
            Mode::PlayOn => {
                let goalie = Team::is_goalie(unum) && self.sit.pl[k].goalie;
                // An alert goalie does not hesitate against a shot.
                let saving = goalie && self.goalie_alert() && self.sit.ball_vel.x < -0.3;
                if self.skill.hesitation > 0.0 && self.rng.unit() < self.skill.hesitation && !self.sit.mate_kickable[k] && !saving {
                    return None;
                }
                if goalie {
                    self.goalie_play_on(obs, k)
                } else {
                    self.field_play_on(obs, k)
                }
            }
            Mode::KickOff { ours } => self.kick_off(obs, k, ours),
            Mode::SetPiece { kind, ours } => self.set_piece(obs, k, kind, ours),
            Mode::Stoppage => self.reposition(obs, k, pitch::CENTER_CIRCLE_R + 0.5),
        }
    }

    /// Moves to the kick-off line-up (allowed before kick-off and after a goal).
    fn line_up(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let unum = k as u8 + 1;
        let ours_next = match self.sit.mode {
            Mode::AfterGoal { ours } => !ours,
            _ => {
                let half = obs.profile.server.half_time_cycles().unwrap_or(u32::MAX).max(1);
                let second_half = obs.frame.time >= half && half > 0;
                (self.side == Side::Left) != second_half
            }
        };
        let target = formation::kick_off(unum, ours_next);
        let me = self.sit.pl[k];
        if me.pos.dist(target) > 0.5 {
            return Some(BodyCommand::Move { x: target.x, y: target.y });
        }
        self.face(k, self.sit.ball, 20.0)
    }

    /// Starts a new team cycle when the observation is of a new step: the
    /// situation, the reaction-delayed ball, and the rule memory.
    fn begin_cycle(&mut self, obs: &Observation<'_>) {
        let f = obs.frame;
        // A new step shows a new clock, or (before kick-off, where the clock
        // stands) moved objects or new command counters. Players may be asked
        // in any order.
        let key = (f.time, f.stoppage, f.play_mode);
        let fp = frame_fingerprint(f);
        if key == self.last_key && fp == self.last_fp {
            return;
        }
        self.last_key = key;
        self.last_fp = fp;
        self.mem.cycle += 1;
        if !self.model.as_ref().is_some_and(|m| m.fits(obs.profile, obs.player_types)) {
            self.model = Some(ReachModel::new(obs.profile, obs.player_types));
        }
        let model = self.model.take().expect("built above");
        self.sit.read_frame(f, self.side, &model);
        if let Some(t) = self.mem.pending_taker.take() {
            self.mem.set_taker = Some((t, false));
        }
        if std::mem::take(&mut self.mem.pending_dash) {
            if let Some((t, _)) = self.mem.set_taker {
                self.mem.set_taker = Some((t, true));
            }
        }
        self.update_memory(f);
        self.perceive_ball(&model);
        self.sit.analyse(&model);
        self.model = Some(model);
        self.plan_defence();
        if self.sit.mode == Mode::PlayOn && self.sit.mate_kickable.iter().any(|&b| b) {
            self.stats.possession_cycles += 1;
        }
    }

    /// The ball the team reacts to: after a change of trajectory the players
    /// keep believing the old one for `reaction_cycles`.
    fn perceive_ball(&mut self, model: &ReachModel) {
        let (pos, vel) = (self.sit.ball, self.sit.ball_vel);
        let (mut seen_pos, mut seen_vel) = (pos, vel);
        if self.sit.mode == Mode::PlayOn && self.skill.reaction_cycles > 0 {
            if let Some((bp, bv)) = self.mem.believed {
                let surprised = bp.dist(pos) > 0.4 || bv.dist(vel) > 0.2;
                if surprised && self.mem.cycle > self.mem.changed_at + u64::from(self.skill.reaction_cycles) + 1 {
                    self.mem.changed_at = self.mem.cycle;
                }
                if self.mem.cycle < self.mem.changed_at + u64::from(self.skill.reaction_cycles) {
                    seen_pos = bp;
                    seen_vel = bv;
                }
            }
        }
        self.sit.seen_ball = seen_pos;
        self.sit.seen_ball_vel = seen_vel;
        self.mem.believed = Some((seen_pos + seen_vel, seen_vel * model.ball_decay));
    }

    /// Back-pass risk, set-piece taker, and play-mode age, from the frame's
    /// state bits (what a monitor shows of the last step).
    fn update_memory(&mut self, f: &Frame) {
        let own = self.side.index();
        let mut our_touch = false;
        let mut their_touch = false;
        let mut other_touch_than_taker = false;
        for (i, p) in f.players.iter().enumerate() {
            let ours = i / 11 == own;
            let tackled = p.counters.tackle > self.mem.tackles[i] && p.has(state::TACKLE);
            self.mem.tackles[i] = p.counters.tackle;
            let kicked = p.kicked() || tackled;
            let touched = kicked || p.has(state::BALL_COLLIDE) || p.caught();
            if kicked && ours {
                our_touch = true;
            }
            if touched && !ours {
                their_touch = true;
            }
            if p.caught() {
                self.mem.back_pass_risk = false;
            }
            let mate = if ours { Some(p.unum as usize - 1) } else { None };
            if touched && self.mem.set_taker.is_some_and(|(t, _)| mate != Some(t)) {
                other_touch_than_taker = true;
            }
        }
        if our_touch {
            self.mem.back_pass_risk = true;
        } else if their_touch {
            self.mem.back_pass_risk = false;
        }
        if other_touch_than_taker {
            self.mem.set_taker = None;
        }
        if self.mem.mode != Some(f.play_mode) {
            self.mem.mode = Some(f.play_mode);
            self.mem.mode_since = self.mem.cycle;
            self.mem.set_kicker = None;
            if f.play_mode != PlayMode::PlayOn && !self.sit.mode_is_our_set_piece() {
                self.mem.set_taker = None;
            }
            if !matches!(self.sit.mode, Mode::SetPiece { .. }) {
                self.mem.goalie_moves = 0;
            }
        }
    }

    /// Cycles since the current play mode started.
    pub(crate) fn mode_age(&self) -> u64 {
        self.mem.cycle - self.mem.mode_since
    }

    /// Notes that mate `k` kicked in a set piece (the engine now watches its
    /// second touch).
    pub(crate) fn took_set_piece(&mut self, k: usize) {
        self.mem.pending_taker = Some(k);
    }

    /// Whether mate `k` may not kick now (it took a set piece, then dashed,
    /// and nobody else has touched the ball: a second kick is a free-kick fault).
    pub(crate) fn barred(&self, k: usize) -> bool {
        self.mem.set_taker == Some((k, true))
    }

    /// Gaussian noise (deg) for a chosen kick direction.
    pub(crate) fn kick_noise_deg(&mut self) -> f64 {
        let s = self.skill.decision_noise_deg;
        if s <= 0.0 {
            return 0.0;
        }
        let u1 = self.rng.unit().max(1e-12);
        let u2 = self.rng.unit();
        s * (-2.0 * math::ln(u1)).sqrt() * math::cos(std::f64::consts::TAU * u2)
    }
}

/// What changes from one step to the next even when the clock stands still.
fn frame_fingerprint(f: &Frame) -> u64 {
    let mut h = f.ball.pos.x.to_bits() ^ f.ball.pos.y.to_bits().rotate_left(21);
    for p in &f.players {
        let c = &p.counters;
        h = h.rotate_left(5) ^ u64::from(c.kick + c.dash + c.turn + c.catch + c.moves + c.tackle + c.turn_neck) ^ p.pos.x.to_bits();
    }
    h
}

impl Situation {
    pub(crate) fn mode_is_our_set_piece(&self) -> bool {
        matches!(self.mode, Mode::SetPiece { ours: true, .. } | Mode::KickOff { ours: true })
    }
}
