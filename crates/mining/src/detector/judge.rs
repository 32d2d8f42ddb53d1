//! How the detector judges a kick in flight, one frame at a time: the
//! touches, goals and play-mode changes that end it, and the kick's own
//! geometry (where its straight path crosses the goal line, how fast the
//! noise-free ball is there). Candidates and followed kicks alike.

use super::DetectorOptions;
use crate::record::{Outcome, Touch, TouchKind};
use goalmine_core::{pitch, state, Frame, PlayMode, PlayerId, PlayerState, Side, Vec2};

/// A kicked ball on its way.
#[derive(Debug, Clone, Copy)]
pub(super) struct Flight {
    pub shooter: PlayerId,
    /// The side whose goal the ball is heading for.
    pub goal_side: Side,
    /// The kick was at the kicker's own goal (an own goal if the other side scores).
    pub own_goal_direction: bool,
    /// Shows since the kick.
    pub cycles: u32,
}

/// How a kick heads (see `ShotDetector::direction`).
#[derive(Debug, Clone, Copy)]
pub(super) struct Direction {
    pub ball_vel: Vec2,
    pub nearer_goal: Side,
    /// The goal a goal-directed kick is judged against, and whether it is the kicker's own.
    pub goal: Option<(Side, bool)>,
}

/// The global x of `side`'s goal line.
pub(super) fn goal_x(side: Side) -> f64 {
    if side == Side::Right {
        pitch::HALF_LENGTH
    } else {
        -pitch::HALF_LENGTH
    }
}

/// Where the straight path from `b` along `v` crosses the line x = `goal_x`
/// (its global y); None when the ball moves away from that line.
pub(super) fn path_crossing(b: Vec2, v: Vec2, goal_x: f64) -> Option<f64> {
    ((goal_x - b.x) * v.x > 0.0).then(|| b.y + (goal_x - b.x) * v.y / v.x)
}

/// The speed the noise-free ball kicked from `b` with velocity `v` still
/// has when its straight path reaches x = `goal_x`: `|v| - (1 - decay) D`
/// for a path of length D (after n cycles the ball has covered D = v (1 -
/// decay^n) / (1 - decay) and moves at v decay^n = v - (1 - decay) D,
/// rcss-physics.md 3); negative when it stops short.
pub(super) fn goal_line_speed(b: Vec2, v: Vec2, goal_x: f64, decay: f64) -> f64 {
    let speed = v.norm();
    speed - (1.0 - decay) * (goal_x - b.x).abs() * speed / v.x.abs()
}

/// What show `f` does to a kick in flight (`prev` the show before it,
/// `kickers` who moved the ball in that step).
pub(super) fn resolve(opts: &DetectorOptions, p: &Flight, prev: &Frame, f: &Frame, kickers: &Kicks) -> Resolution {
    let kicker = p.shooter;
    let defending = kicker.side.opponent();
    if kickers.contains(kicker) {
        return Resolution::Superseded;
    }
    // 1. Touches by other players in this step. The opposing goalie's
    // collisions and fumbles (a failed catch) do not end a shot: the ball
    // is still live and may be caught or go in.
    for q in &f.players {
        let id = q.id();
        if id == kicker || !q.is_enabled() {
            continue;
        }
        let their_goalie = q.is_goalie() && id.side == defending && !p.own_goal_direction;
        let touch = |kind| Resolution::Ends(Outcome::Blocked, Some(Touch { kind, by: Some(id), cycle: f.time }), None);
        if let Some(tackle) = kickers.by(id) {
            return touch(if tackle { TouchKind::Tackle } else { TouchKind::Kick });
        }
        if q.caught() {
            return if their_goalie { Resolution::Ends(Outcome::Caught, None, None) } else { touch(TouchKind::Catch) };
        }
        if their_goalie {
            continue;
        }
        if q.has(state::CATCH) && q.has(state::CATCH_FAULT) && q.pos.dist(prev.ball.pos) < 2.5 {
            return touch(TouchKind::Catch);
        }
        if q.has(COLLISION) {
            return touch(TouchKind::Collision);
        }
    }
    // 2. A goal by the score: also the shoot-out's deciding kick, after
    // which the server goes straight to time_over.
    let side = kicker.side;
    if !p.own_goal_direction && goals(f, side) > goals(prev, side) {
        return Resolution::Ends(Outcome::Goal, None, Some(f.play_mode));
    }
    if p.own_goal_direction && goals(f, defending) > goals(prev, defending) {
        return Resolution::Ends(Outcome::OwnGoal, None, Some(f.play_mode));
    }
    // 3. Play-mode changes.
    if f.play_mode != prev.play_mode {
        if let Some(r) = mode_change(p, prev, f) {
            return r;
        }
    }
    // 4. A dead ball.
    if f.play_mode == PlayMode::PlayOn
        && (f.ball.vel.norm() < opts.stop_speed || p.cycles > opts.max_flight)
    {
        return Resolution::Ends(Outcome::Interrupted, Some(Touch { kind: TouchKind::Stopped, by: None, cycle: f.time }), None);
    }
    Resolution::Open
}

fn mode_change(p: &Flight, prev: &Frame, f: &Frame) -> Option<Resolution> {
    use PlayMode::*;
    let side = p.shooter.side;
    let mode = f.play_mode;
    let ends = |o: Outcome, kind: Option<TouchKind>| {
        Some(Resolution::Ends(o, kind.map(|kind| Touch { kind, by: None, cycle: f.time }), Some(mode)))
    };
    match mode {
        PlayOn | PenaltyTakenL | PenaltyTakenR => None,
        GoalL | GoalR => {
            let scorer = mode.side();
            if scorer == Some(side) && !p.own_goal_direction {
                ends(Outcome::Goal, None)
            } else if scorer == Some(side.opponent()) && p.own_goal_direction {
                ends(Outcome::OwnGoal, None)
            } else {
                ends(Outcome::Interrupted, Some(TouchKind::PlayStopped))
            }
        }
        PenaltyScoreL | PenaltyScoreR if mode.side() == Some(side) => ends(Outcome::Goal, None),
        PenaltyMissL | PenaltyMissR if mode.side() == Some(side) => ends(Outcome::PenaltyMiss, None),
        // Over the goal line: a goal kick, or a corner when the goalie
        // (whose touches do not end a shot) touched the ball last.
        GoalKickL | GoalKickR | CornerKickL | CornerKickR
            if mode.side() == Some(if matches!(mode, CornerKickL | CornerKickR) { side } else { side.opponent() })
                && !p.own_goal_direction =>
        {
            // Where the ball crossed: its last in-play position and velocity.
            let s = if p.goal_side == Side::Right { 1.0 } else { -1.0 };
            let (b, v) = (prev.ball.pos * s, prev.ball.vel * s);
            let y = if v.x.abs() > 1e-9 { b.y + (pitch::HALF_LENGTH - b.x) * v.y / v.x } else { b.y };
            ends(if y < 0.0 { Outcome::OutLeft } else { Outcome::OutRight }, None)
        }
        KickInL | KickInR => ends(Outcome::Deflected, Some(TouchKind::KickIn)),
        FreeKickL | FreeKickR if mode.side() == Some(side.opponent()) && !p.own_goal_direction => {
            // A catch whose flag the log did not keep: the goalie holds the ball.
            let held = f.goalie(side.opponent()).is_some_and(|g| g.pos.dist(f.ball.pos) < 1.5);
            if held {
                ends(Outcome::Caught, None)
            } else {
                ends(Outcome::Interrupted, Some(TouchKind::PlayStopped))
            }
        }
        _ => ends(Outcome::Interrupted, Some(TouchKind::PlayStopped)),
    }
}

pub(super) enum Resolution {
    Open,
    /// The kicker kicked again: a dribble, no record.
    Superseded,
    Ends(Outcome, Option<Touch>, Option<PlayMode>),
}

/// Goals of a side, shoot-out goals included.
pub(super) fn goals(f: &Frame, side: Side) -> u32 {
    f.score[side.index()] + f.penalty_score.map_or(0, |p| p[side.index()])
}

/// `side` scored in the step that produced `f`.
pub(super) fn scored_in_kick_step(prev: &Frame, f: &Frame, side: Side) -> bool {
    goals(f, side) > goals(prev, side)
}

/// The goalie of `side` caught the ball in the step that produced `f`.
pub(super) fn caught_in_kick_step(f: &Frame, side: Side) -> bool {
    f.goalie(side).is_some_and(|g| g.caught())
}

/// The outcome a new candidate already has in its kick frame `f`: a goal
/// (or own goal) scored in the kick's step, or the opposing goalie's catch
/// in it. Later frames cannot show these any more (the score does not rise
/// again, the catch flag is gone), so they are judged here.
pub(super) fn same_step_outcome(p: &Flight, prev: &Frame, f: &Frame) -> Option<Outcome> {
    let side = p.shooter.side;
    if p.own_goal_direction {
        return scored_in_kick_step(prev, f, side.opponent()).then_some(Outcome::OwnGoal);
    }
    if scored_in_kick_step(prev, f, side) {
        Some(Outcome::Goal)
    } else if caught_in_kick_step(f, side.opponent()) {
        Some(Outcome::Caught)
    } else {
        None
    }
}

/// Collision bits: the ball hit a player or a player ran into it.
const COLLISION: u32 = state::BALL_TO_PLAYER | state::PLAYER_TO_BALL | state::BALL_COLLIDE;

/// The players who moved the ball in one step: successful kicks (KICK
/// without KICK_FAULT; when the log keeps the command counters the kick
/// counter must have gone up too, since it counts successful kicks only) and
/// successful tackles (the TACKLE bit's rising edge: the bit is held while the
/// tackler is frozen; HELIOS shoots with tackles too). Fixed size: no allocation.
pub(super) struct Kicks {
    ids: [PlayerId; 22],
    tackle: [bool; 22],
    n: usize,
}

impl Kicks {
    pub(super) fn of(prev: &Frame, f: &Frame) -> Kicks {
        let mut k = Kicks { ids: [PlayerId { side: Side::Left, unum: 1 }; 22], tackle: [false; 22], n: 0 };
        for (p, b) in f.players.iter().zip(prev.players.iter()) {
            if !p.is_enabled() {
                continue;
            }
            let kicked = p.kicked() && (p.counters.kick == 0 || p.counters.kick != b.counters.kick);
            let tackled = tackled(b, p);
            if kicked || tackled {
                k.ids[k.n] = p.id();
                k.tackle[k.n] = !kicked;
                k.n += 1;
            }
        }
        k
    }

    pub(super) fn ids(&self) -> &[PlayerId] {
        &self.ids[..self.n]
    }

    pub(super) fn contains(&self, id: PlayerId) -> bool {
        self.ids().contains(&id)
    }

    /// Some(true) for a tackle, Some(false) for a kick, None if `id` did neither.
    fn by(&self, id: PlayerId) -> Option<bool> {
        self.ids().iter().position(|&x| x == id).map(|i| self.tackle[i])
    }
}

/// A successful tackle started in this step.
fn tackled(before: &PlayerState, now: &PlayerState) -> bool {
    now.has(state::TACKLE) && !now.has(state::TACKLE_FAULT) && !before.has(state::TACKLE)
}

/// A collision flag of a player other than the kicker and the goalies, in
/// the kick's own step.
pub(super) fn collision(f: &Frame, kicker: PlayerId) -> Option<PlayerId> {
    f.players
        .iter()
        .find(|q| q.id() != kicker && q.is_enabled() && !q.is_goalie() && q.has(COLLISION))
        .map(|q| q.id())
}
