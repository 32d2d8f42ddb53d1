//! The streaming shot detector: push frames in order (from a log reader or a
//! live match, the same code), take the shots and blocked kicks it found.
//!
//! The rule (the paper's section III.A, made exact with the state flags a
//! log records):
//! * every successful kick (KICK without KICK_FAULT) whose straight path, as
//!   the ball left the foot, crosses the opponents' goal line within the
//!   posts plus `margin` is a candidate; a later kick by the same player
//!   replaces it (a dribble);
//! * it is a **shot** if the next event is a goal for the kicker's side
//!   (label 1), a catch by the opposing goalie, or the ball over the goal
//!   line with a goal kick or a corner following (label 0); the opposing
//!   goalie's collisions and fumbles do not end a shot (a save is a shot);
//! * it is **blocked** if another player touches the ball first (kick,
//!   successful tackle, catch or fumble, a collision flag), **deflected** if
//!   a kick-in follows without a touch seen, **interrupted** if the ball
//!   stops or play stops otherwise;
//! * a kick at the kicker's own goal followed by the other side's goal is an
//!   own goal, a shot flagged `own_goal`; shoot-out kicks and set-play kicks
//!   are flagged.
//!
//! Timing: the KICK flag is in show T+1 for a kick command sent at T; the
//! world at the kick is show T and the ball velocity just after the kick is
//! the ball's displacement from show T to T+1, which is show T+1's velocity
//! divided by `ball_decay` (rcss-physics.md 3).

mod follow;
mod judge;

use crate::context::{ShotContext, SigmaModel};
use crate::features::shot_features;
use crate::record::{Fate, KickFate, Outcome, ShotRecord, Touch, TouchKind};
use goalmine_core::{Frame, PlayMode, PlayerId, PlayerType, Profile, Side, Vec2};
use judge::{
    caught_in_kick_step, collision, goal_line_speed, goal_x, path_crossing, resolve, same_step_outcome, scored_in_kick_step, Direction, Flight, Kicks,
    Resolution,
};

/// The default of [`DetectorOptions::min_goal_line_speed`] (m/cycle).
pub const DEFAULT_MIN_GOAL_LINE_SPEED: f64 = 0.5;

/// The default of [`DetectorOptions::margin`] (m beyond each post).
pub const DEFAULT_MARGIN: f64 = 2.0;

/// Options of the detector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetectorOptions {
    /// A kick is goal-directed when its straight path crosses the goal line
    /// within the posts plus this margin on each side (m). Default 2.
    pub margin: f64,
    /// Kicks slower than this just after the kick are not candidates
    /// (m/cycle). Default 0: the paper's rule has no threshold.
    pub min_kick_speed: f64,
    /// A kick at the opponents' goal (or the shoot-out goal) is a candidate
    /// only if its noise-free ball would still be this fast when its straight
    /// path reaches the goal line: `speed - (1 - ball_decay) * distance`
    /// (m/cycle; after n cycles the ball has covered D = v (1 - decay^n) /
    /// (1 - decay) and moves at v decay^n = v - (1 - decay) D, rcss-physics.md
    /// 3), negative when it stops short. The paper took "kicks towards the
    /// goal"; passes and crosses from 20-48 m that merely head at the goal
    /// and die in the goalie's hands are not. Default 0.5 (measured on engine
    /// matches against the teams' shot intents: BENCHMARKS.md); 0 turns the
    /// test off (the paper's rule as written). Kicks whose velocity the
    /// frames do not show (caught or reset in the kick's own step) pass.
    pub min_goal_line_speed: f64,
    /// A candidate whose ball is slower than this has stopped (m/cycle). Default 0.05.
    pub stop_speed: f64,
    /// A candidate still unresolved after this many shows is dropped as
    /// stopped. Default 150.
    pub max_flight: u32,
    /// The kick-noise model of `p_inside_posts`. Default Kok's.
    pub sigma: SigmaModel,
}

impl Default for DetectorOptions {
    fn default() -> Self {
        DetectorOptions {
            margin: DEFAULT_MARGIN,
            min_kick_speed: 0.0,
            min_goal_line_speed: DEFAULT_MIN_GOAL_LINE_SPEED,
            stop_speed: 0.05,
            max_flight: 150,
            sigma: SigmaModel::KOK,
        }
    }
}

/// What the detector has found so far.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Detections {
    /// Shots by the paper's rule (goal, caught, out, own goal, shoot-out miss).
    pub shots: Vec<ShotRecord>,
    /// Goal-directed kicks that were blocked, deflected or interrupted.
    pub blocked: Vec<ShotRecord>,
    /// The kicks asked for with [`ShotDetector::follow`], in that order.
    pub fates: Vec<KickFate>,
}

/// A candidate in flight: its record and its ball's flight.
#[derive(Debug, Clone)]
struct Pending {
    rec: ShotRecord,
    flight: Flight,
}

/// Blocked kicks wait here until play stops, to learn whether the ball still
/// went in (a deflected goal).
#[derive(Debug, Clone)]
struct Watched {
    rec: ShotRecord,
    age: u32,
}

/// Finds shots in a stream of frames.
#[derive(Debug, Clone)]
pub struct ShotDetector {
    profile: Profile,
    player_types: Vec<PlayerType>,
    opts: DetectorOptions,
    prev: Option<Box<Frame>>,
    pending: Option<Pending>,
    watched: Vec<Watched>,
    /// Followed kicks (indices into `out.fates`) the next frame shows.
    to_follow: Vec<usize>,
    /// Followed kicks in flight.
    following: Vec<(usize, Flight)>,
    out: Detections,
    frames: u64,
}

impl ShotDetector {
    /// A detector for matches played with `profile`, all players of the
    /// default type (see [`ShotDetector::with_player_types`]).
    pub fn new(profile: &Profile, opts: DetectorOptions) -> Self {
        ShotDetector {
            profile: profile.clone(),
            player_types: Vec::new(),
            opts,
            prev: None,
            pending: None,
            watched: Vec::new(),
            to_follow: Vec::new(),
            following: Vec::new(),
            out: Detections::default(),
            frames: 0,
        }
    }

    /// The heterogeneous player types of the match (a log's `player_type`
    /// lines), for the goalie's dash model and the defenders' reach.
    pub fn with_player_types(mut self, types: Vec<PlayerType>) -> Self {
        self.player_types = types;
        self
    }

    pub fn profile(&self) -> &Profile {
        &self.profile
    }

    pub fn options(&self) -> &DetectorOptions {
        &self.opts
    }

    /// Frames pushed so far.
    pub fn frames_seen(&self) -> u64 {
        self.frames
    }

    /// Feeds the next frame (frames must come in stream order).
    pub fn push(&mut self, frame: &Frame) {
        self.frames += 1;
        if let Some(prev) = self.prev.take() {
            self.step(&prev, frame);
            let mut prev = prev;
            (*prev).clone_from(frame);
            self.prev = Some(prev);
        } else {
            self.no_kick_in_first(frame);
            self.prev = Some(Box::new(frame.clone()));
        }
    }

    /// Feeds the next frame by value: no copy (a log reader yields boxed
    /// frames; this is the extraction path).
    pub fn push_owned(&mut self, frame: Box<Frame>) {
        self.frames += 1;
        if let Some(prev) = self.prev.take() {
            self.step(&prev, &frame);
        } else {
            self.no_kick_in_first(&frame);
        }
        self.prev = Some(frame);
    }

    /// Takes the shots found so far (resolved ones only).
    pub fn take_shots(&mut self) -> Vec<ShotRecord> {
        std::mem::take(&mut self.out.shots)
    }

    /// Takes the blocked kicks found so far (resolved ones only).
    pub fn take_blocked(&mut self) -> Vec<ShotRecord> {
        std::mem::take(&mut self.out.blocked)
    }

    /// Takes the shots and blocked kicks resolved so far (the followed
    /// kicks stay, for [`ShotDetector::finish`]).
    pub fn drain(&mut self) -> Detections {
        Detections { shots: self.take_shots(), blocked: self.take_blocked(), fates: Vec::new() }
    }

    /// Ends the stream: a kick still in flight is interrupted (end of stream),
    /// watched blocked kicks are released.
    pub fn finish(mut self) -> Detections {
        let cycle = self.prev.as_ref().map_or(0, |f| f.time);
        if let Some(p) = self.pending.take() {
            if !p.flight.own_goal_direction {
                let mut rec = p.rec;
                rec.outcome = Outcome::Interrupted;
                rec.outcome_cycle = cycle;
                rec.touch = Some(Touch { kind: TouchKind::EndOfStream, by: None, cycle });
                self.out.blocked.push(rec);
            }
        }
        for w in self.watched.drain(..) {
            self.out.blocked.push(w.rec);
        }
        let end = Fate::Ended { outcome: Outcome::Interrupted, touch: Some(Touch { kind: TouchKind::EndOfStream, by: None, cycle }), end_mode: None };
        for (i, _) in std::mem::take(&mut self.following) {
            self.settle(i, end, cycle);
        }
        for i in std::mem::take(&mut self.to_follow) {
            self.settle(i, Fate::NoKick, cycle);
        }
        self.out.blocked.sort_by_key(|r| (r.cycle, r.stoppage));
        self.out
    }

    fn step(&mut self, prev: &Frame, f: &Frame) {
        self.watch(prev, f);
        let kickers = Kicks::of(prev, f);
        if let Some(mut p) = self.pending.take() {
            p.flight.cycles += 1;
            match resolve(&self.opts, &p.flight, prev, f, &kickers) {
                Resolution::Open => self.pending = Some(p),
                Resolution::Superseded => {}
                Resolution::Ends(outcome, touch, end_mode) => self.close(p, outcome, touch, end_mode, f.time),
            }
        }
        // Several kicks in one step add up (rcss-physics.md 6.1): the net
        // ball velocity is what counts, and a kick towards the opponents' goal
        // is preferred over one at the kicker's own goal.
        let mut best: Option<Pending> = None;
        for &k in kickers.ids() {
            let Some(cand) = self.candidate(prev, f, k) else { continue };
            if best.as_ref().is_none_or(|b| b.flight.own_goal_direction && !cand.flight.own_goal_direction) {
                best = Some(cand);
            }
        }
        self.follow_kicks(prev, f, &kickers);
        let Some(cand) = best else { return };
        if let Some(old) = self.pending.take() {
            self.close(old, Outcome::Blocked, Some(Touch { kind: TouchKind::Kick, by: Some(cand.rec.shooter), cycle: f.time }), None, f.time);
        }
        // The kick's own step may already end it: the ball crossed the line
        // in one step (the kick frame shows the goal) or the goalie caught it
        // before it moved.
        if let Some(outcome) = same_step_outcome(&cand.flight, prev, f) {
            return self.close(cand, outcome, None, Some(f.play_mode), f.time);
        }
        // The ball may hit another player in the kick's own step.
        match collision(f, cand.rec.shooter) {
            Some(by) if !cand.flight.own_goal_direction => {
                let touch = Touch { kind: TouchKind::Collision, by: Some(by), cycle: f.time };
                self.close(cand, Outcome::Blocked, Some(touch), None, f.time)
            }
            _ => self.pending = Some(cand),
        }
    }

    /// How the kick by `k` shown in `f` heads: the ball's velocity just
    /// after it (NaN when the frames do not show it), the goal it is nearest
    /// to (the attacked one; in a shoot-out, the one in use), and, if the
    /// kick is goal-directed by the detector's rule, the goal it is judged
    /// against and whether that is the kicker's own.
    fn direction(&self, prev: &Frame, f: &Frame, k: PlayerId) -> Direction {
        let sp = &self.profile.server;
        // The ball's displacement over the kick step is its velocity just
        // after the kick (rcss-physics.md 3: pos += v, then v *= decay), so
        // it equals show T+1's velocity / ball_decay in every format and
        // does not depend on a log's velocity fields.
        let ball_vel = f.ball.pos - prev.ball.pos;
        let reach = sp.goal_half_width() + self.opts.margin;
        let b = prev.ball.pos;
        // Whether the straight path of `v` crosses the goal line at global x = goal_x within reach.
        let crosses = |goal_x: f64, v: Vec2| path_crossing(b, v, goal_x).is_some_and(|y| y.abs() <= reach);
        let penalty = prev.play_mode.is_penalty() || f.play_mode.is_penalty();
        let attacked = k.side.opponent();
        // The goal the ball is nearest to: in a shoot-out, the one in use.
        let nearer_goal = if penalty && (b.x > 0.0) != (attacked == Side::Right) { k.side } else { attacked };
        let unobserved = Vec2::new(f64::NAN, f64::NAN);
        let judged = |ball_vel: Vec2, goal: Option<(Side, bool)>| Direction { ball_vel, nearer_goal, goal };
        if caught_in_kick_step(f, attacked) {
            // The opposing goalie caught the ball in the kick's own step,
            // before it moved: the frame shows the ball placed in the
            // goalie's hands, so the kick's velocity was never observed. The
            // goalie can catch only in his penalty area: a kick at him there
            // is taken as goal-directed, and its velocity (hence every
            // variable of the kick: speed, direction, target...) is NaN.
            return judged(unobserved, Some((nearer_goal, false)));
        }
        if scored_in_kick_step(prev, f, k.side) && !crosses(goal_x(nearer_goal), ball_vel) {
            // A goal in the kick's own step whose frame shows the ball
            // moved elsewhere (a log whose server resets the ball on a
            // goal; the engine freezes it where it is, so the displacement
            // is the kick): the velocity is unobserved, as for a catch.
            return judged(unobserved, Some((nearer_goal, false)));
        }
        let speed = ball_vel.norm();
        if speed <= 0.0 || speed < self.opts.min_kick_speed {
            return judged(ball_vel, None);
        }
        let fast_enough = |goal_x: f64| {
            let min = self.opts.min_goal_line_speed;
            min <= 0.0 || goal_line_speed(b, ball_vel, goal_x, sp.ball_decay) >= min
        };
        let goal = if crosses(goal_x(attacked), ball_vel) {
            fast_enough(goal_x(attacked)).then_some((attacked, false))
        } else if penalty && crosses(goal_x(k.side), ball_vel) {
            // Shoot-outs use one goal for both teams.
            fast_enough(goal_x(k.side)).then_some((k.side, false))
        } else if crosses(goal_x(k.side), ball_vel) {
            // Kicks at one's own goal keep the paper's rule: they count
            // only when they end in it.
            Some((k.side, true))
        } else {
            None
        };
        judged(ball_vel, goal)
    }

    /// A new candidate for a kick by `k` in show `f`, or None if the kick is
    /// not goal-directed.
    fn candidate(&self, prev: &Frame, f: &Frame, k: PlayerId) -> Option<Pending> {
        let Direction { ball_vel, goal: Some((goal_side, own_goal_direction)), .. } = self.direction(prev, f, k) else { return None };
        let penalty = prev.play_mode.is_penalty() || f.play_mode.is_penalty();
        let attacked = k.side.opponent();
        let ctx = ShotContext {
            frame: prev,
            shooter: k,
            goal_side: if own_goal_direction { attacked } else { goal_side },
            ball_pos: prev.ball.pos,
            ball_vel,
            profile: &self.profile,
            player_types: &self.player_types,
            sigma: self.opts.sigma,
        };
        let rec = ShotRecord {
            cycle: prev.time,
            stoppage: prev.stoppage,
            shooter: k,
            features: shot_features(&ctx),
            outcome: Outcome::Interrupted,
            outcome_cycle: f.time,
            set_play: prev.play_mode != PlayMode::PlayOn && !penalty,
            penalty_shootout: penalty,
            touch: None,
            end_mode: None,
            then_goal: false,
        };
        Some(Pending { rec, flight: Flight { shooter: k, goal_side, own_goal_direction, cycles: 0 } })
    }

    fn close(&mut self, p: Pending, outcome: Outcome, touch: Option<Touch>, end_mode: Option<PlayMode>, cycle: u32) {
        if p.flight.own_goal_direction && outcome != Outcome::OwnGoal {
            // Kicks at one's own goal matter only when they end in it.
            return;
        }
        let mut rec = p.rec;
        rec.outcome = outcome;
        rec.outcome_cycle = cycle;
        rec.touch = touch;
        rec.end_mode = end_mode;
        if outcome.is_shot() {
            self.out.shots.push(rec);
        } else if end_mode.is_some() || matches!(touch, Some(Touch { kind: TouchKind::Stopped, .. })) {
            // Play already stopped (or the ball is dead): nothing more to learn.
            self.out.blocked.push(rec);
        } else {
            self.watched.push(Watched { rec, age: 0 });
        }
    }

    /// Releases blocked kicks once play stops, noting a goal for the kicker's side.
    fn watch(&mut self, prev: &Frame, f: &Frame) {
        if self.watched.is_empty() {
            return;
        }
        let changed = f.play_mode != prev.play_mode && !matches!(f.play_mode, PlayMode::PlayOn);
        let max_age = self.opts.max_flight;
        let mut i = 0;
        while i < self.watched.len() {
            let w = &mut self.watched[i];
            w.age += 1;
            if changed || w.age > max_age {
                let mut w = self.watched.swap_remove(i);
                w.rec.then_goal = changed && f.play_mode.is_goal() && f.play_mode.side() == Some(w.rec.shooter.side);
                w.rec.end_mode = changed.then_some(f.play_mode);
                self.out.blocked.push(w.rec);
            } else {
                i += 1;
            }
        }
    }
}

#[cfg(test)]
mod tests;
