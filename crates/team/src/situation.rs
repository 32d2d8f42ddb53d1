//! What a team makes of one observation, once per cycle: the frame in the
//! team's own coordinates (attacking +x), the play mode as seen by the
//! team, the predicted ball path, every player's interception cycle, and
//! the offside lines. Fixed-size arrays only: no allocation per cycle.

use crate::reach::{Mover, ReachModel, MAX_CYCLES};
use goalmine_core::{pitch, state, Frame, PlayMode, Side, Vec2};
use std::f64::consts::PI;

/// Ball-path length kept per cycle.
pub const PATH: usize = MAX_CYCLES;

/// One player in own coordinates.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Pl {
    pub pos: Vec2,
    pub vel: Vec2,
    /// Body direction (rad), own coordinates.
    pub body: f64,
    pub player_type: usize,
    pub effort: f64,
    pub stamina: f64,
    pub recovery: f64,
    pub enabled: bool,
    pub goalie: bool,
    pub state: u32,
}

impl Pl {
    pub fn mover(&self) -> Mover {
        Mover { pos: self.pos, vel: self.vel, body: self.body, player_type: self.player_type, effort: self.effort }
    }
}

/// The play mode from the team's point of view.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    BeforeKickOff,
    PlayOn,
    /// A goal was scored (`ours` = we scored); players may move.
    AfterGoal { ours: bool },
    KickOff { ours: bool },
    /// Kick-in, free kick, corner, goal kick, indirect free kick.
    SetPiece { kind: SetPiece, ours: bool },
    /// Offside, fouls, back pass, faults: the ball is dead for ~30 cycles.
    Stoppage,
    Over,
    Other,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetPiece {
    KickIn,
    FreeKick,
    Corner,
    GoalKick,
    Indirect,
}

impl Mode {
    pub fn of(mode: PlayMode, side: Side) -> Mode {
        use PlayMode::*;
        let ours = mode.side() == Some(side);
        match mode {
            BeforeKickOff => Mode::BeforeKickOff,
            PlayOn | DropBall => Mode::PlayOn,
            GoalL | GoalR => Mode::AfterGoal { ours },
            KickOffL | KickOffR => Mode::KickOff { ours },
            KickInL | KickInR => Mode::SetPiece { kind: SetPiece::KickIn, ours },
            FreeKickL | FreeKickR => Mode::SetPiece { kind: SetPiece::FreeKick, ours },
            CornerKickL | CornerKickR => Mode::SetPiece { kind: SetPiece::Corner, ours },
            GoalKickL | GoalKickR => Mode::SetPiece { kind: SetPiece::GoalKick, ours },
            IndFreeKickL | IndFreeKickR => Mode::SetPiece { kind: SetPiece::Indirect, ours },
            TimeOver => Mode::Over,
            m if m.is_stoppage() => Mode::Stoppage,
            _ => Mode::Other,
        }
    }
}

/// The team's view of one cycle.
#[derive(Debug, Clone)]
pub struct Situation {
    pub sign: f64,
    pub mode: Mode,
    pub play_mode: PlayMode,
    pub time: u32,
    /// Mates 0..11 (unum 1..11), then opponents 11..22.
    pub pl: [Pl; 22],
    pub ball: Vec2,
    pub ball_vel: Vec2,
    /// The ball the team reacts to (lags the real one by the reaction delay).
    pub seen_ball: Vec2,
    pub seen_ball_vel: Vec2,
    pub path: [Vec2; PATH],
    pub path_len: usize,
    /// Interception cycle and point of each player (None: not within the path).
    pub reach: [Option<(u32, Vec2)>; 22],
    /// Our fastest field player (mate index) and its cycles.
    pub our_fastest: Option<usize>,
    pub our_t: u32,
    pub second_fastest: Option<usize>,
    pub opp_fastest: Option<usize>,
    pub opp_t: u32,
    /// Our goalie's interception (inside its area), if any.
    pub goalie_t: u32,
    /// x (own coordinates) our forwards must stay behind: the second-last
    /// opponent, the ball, or the half-way line, whichever is largest.
    pub offside_line: f64,
    /// Who kicks the ball now: a mate index with the ball in its kickable area.
    pub mate_kickable: [bool; 11],
    pub opp_can_kick: bool,
    /// The opponent (index 11..22) each mate marks while defending.
    pub marks: [Option<usize>; 11],
    /// The mate that blocks the shot lane while defending.
    pub blocker: Option<usize>,
}

impl Situation {
    pub fn new() -> Self {
        Situation {
            sign: 1.0,
            mode: Mode::Other,
            play_mode: PlayMode::BeforeKickOff,
            time: 0,
            pl: [Pl::default(); 22],
            ball: Vec2::ZERO,
            ball_vel: Vec2::ZERO,
            seen_ball: Vec2::ZERO,
            seen_ball_vel: Vec2::ZERO,
            path: [Vec2::ZERO; PATH],
            path_len: 0,
            reach: [None; 22],
            our_fastest: None,
            our_t: u32::MAX,
            second_fastest: None,
            opp_fastest: None,
            opp_t: u32::MAX,
            goalie_t: u32::MAX,
            offside_line: 0.0,
            mate_kickable: [false; 11],
            opp_can_kick: false,
            marks: [None; 11],
            blocker: None,
        }
    }

    /// Own coordinates of a global point.
    #[inline]
    pub fn own(&self, v: Vec2) -> Vec2 {
        v * self.sign
    }

    /// Fills the snapshot part from the frame.
    pub fn read_frame(&mut self, frame: &Frame, side: Side, model: &ReachModel) {
        let sign = side.sign();
        self.sign = sign;
        self.play_mode = frame.play_mode;
        self.mode = Mode::of(frame.play_mode, side);
        self.time = frame.time;
        let flip = if sign < 0.0 { PI } else { 0.0 };
        let sp_ka = |t: usize| model.motion(t).kickable_area;
        self.ball = frame.ball.pos * sign;
        self.ball_vel = frame.ball.vel * sign;
        self.opp_can_kick = false;
        for (k, p) in frame.team(side).iter().chain(frame.team(side.opponent()).iter()).enumerate() {
            let enabled = p.is_enabled();
            let q = Pl {
                pos: p.pos * sign,
                vel: p.vel * sign,
                body: goalmine_core::normalize_angle(p.body.to_radians() + flip),
                player_type: p.player_type as usize,
                effort: p.effort,
                stamina: p.stamina,
                recovery: p.recovery,
                enabled,
                goalie: p.has(state::GOALIE),
                state: p.state,
            };
            self.pl[k] = q;
            let kickable = enabled && q.pos.dist(self.ball) <= sp_ka(q.player_type);
            if k < 11 {
                self.mate_kickable[k] = kickable;
            } else if kickable {
                self.opp_can_kick = true;
            }
        }
        // Offside line for our attackers: second-last opponent, ball, half-way line.
        let (mut first, mut second) = (f64::MIN, f64::MIN);
        for p in self.pl[11..].iter().filter(|p| p.enabled) {
            let x = p.pos.x;
            if x > first {
                second = first;
                first = x;
            } else if x > second {
                second = x;
            }
        }
        self.offside_line = second.max(self.ball.x).max(0.0);
    }

    /// The ball path and every player's interception, from the seen ball.
    pub fn analyse(&mut self, model: &ReachModel) {
        let bounds = Vec2::new(pitch::HALF_LENGTH + 2.0, pitch::HALF_WIDTH + 2.0);
        self.path_len = model.ball_path(self.seen_ball, self.seen_ball_vel, bounds, &mut self.path);
        let path = &self.path[..self.path_len];
        self.our_fastest = None;
        self.second_fastest = None;
        self.opp_fastest = None;
        self.our_t = u32::MAX;
        self.opp_t = u32::MAX;
        self.goalie_t = u32::MAX;
        let mut second_t = u32::MAX;
        for k in 0..22 {
            let p = self.pl[k];
            if !p.enabled {
                self.reach[k] = None;
                continue;
            }
            let radius = model.motion(p.player_type).kickable_area * 0.9;
            let r = model.intercept(&p.mover(), path, radius).or_else(|| {
                // Past the path: the ball has stopped (or left); go to its last point.
                let last = *path.last()?;
                let t = model.cycles_to(&p.mover(), last, radius).max(self.path_len as u32);
                Some((t, last))
            });
            self.reach[k] = r;
            let t = r.map_or(u32::MAX, |r| r.0);
            if k < 11 {
                if p.goalie {
                    let in_area = r.is_some_and(|r| pitch::in_penalty_area(r.1, -1.0, -1.0));
                    if in_area {
                        self.goalie_t = t;
                    }
                    continue;
                }
                if t < self.our_t {
                    self.second_fastest = self.our_fastest;
                    second_t = self.our_t;
                    self.our_t = t;
                    self.our_fastest = Some(k);
                } else if t < second_t {
                    second_t = t;
                    self.second_fastest = Some(k);
                }
            } else if t < self.opp_t {
                self.opp_t = t;
                self.opp_fastest = Some(k);
            }
        }
    }

    /// Whether an opponent gets to the ball before our goalie, who then
    /// does not go for it (a dribbler's push, a through ball): it would
    /// arrive beside him as he kicks. Within a cycle it still goes.
    pub fn goalie_beaten(&self) -> bool {
        self.goalie_t > 1 && self.opp_t < self.goalie_t
    }

    /// Distance from `p` to the nearest enabled opponent.
    pub fn nearest_opp_dist(&self, p: Vec2) -> f64 {
        self.pl[11..].iter().filter(|o| o.enabled).map(|o| o.pos.dist(p)).fold(f64::MAX, f64::min)
    }

}

impl Default for Situation {
    fn default() -> Self {
        Situation::new()
    }
}
