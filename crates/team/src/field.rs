//! A field player in play: with the ball (shoot, pass, dribble, clear),
//! chasing it (the fastest mate by reach cycles), or positioning (formation,
//! marking, blocking the shot lane).
//!
//! A little over 500 lines: the field player's one decision, in the order it
//! is taken (the kick choices share its scoring of passes and dribbles).

use crate::formation::{self, Role};
use crate::kick;
use crate::reach::{ReachModel, MAX_CYCLES};
use crate::situation::{Pl, Situation, PATH};
use crate::team::{ShotIntent, Team};
use goalmine_core::{pitch, BodyCommand, Vec2};
use goalmine_engine::Observation;

/// A pass: where to, how fast, how good.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Pass {
    pub target: Vec2,
    pub speed: f64,
    pub score: f64,
}

/// A dribble: the direction (rad) and speed of the self-pass, its score, and
/// the clearance (m) from opponents along it.
#[derive(Debug, Clone, Copy)]
struct Dribble {
    dir: f64,
    speed: f64,
    score: f64,
    clearance: f64,
}

/// Where a pass may go.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PassRules {
    /// Minimal safety (cycles the receiver beats every opponent by).
    pub margin: f64,
    /// Offside counts (not from kick-ins, corners, goal kicks).
    pub offside: bool,
    /// Receivers' points must be beyond this x (goal kicks must leave the area).
    pub min_x: f64,
    /// A two-kick pass is allowed (no opponent close).
    pub allow_two: bool,
}

const OWN_GOAL: Vec2 = Vec2::new(-pitch::HALF_LENGTH, 0.0);
const OPP_GOAL: Vec2 = Vec2::new(pitch::HALF_LENGTH, 0.0);

/// Distance to the goal (m) within which a place gains value for being
/// close to the goal, not only for being far upfield.
const SHOOTING_ZONE: f64 = 22.0;

/// |y| (m) beyond which a player is on a wing.
const WING_Y: f64 = 14.0;

/// x (m, own coordinates) from which a wide attack turns in towards the goal
/// (the cut-back zone by the byline).
const BYLINE_ZONE_X: f64 = 42.0;

/// Distance (m) of the nearest opponent within which the carrier gives the
/// ball away with its best safe pass rather than dribble: a tackle reaches
/// 2 m ahead of the tackler (>= 0.8 success within 1.5 m) and a presser
/// closes about 1 m a cycle, so at 3 m the next cycle may be a tackle. Real
/// carriers release it so: in the shared helios-base logs an opponent is
/// within 3 m of the ball in 13 % of the cycles a player has it within
/// 1.1 m (ours 38 % with a 2 m release), and tackles number ~40 a match, ours ~70.
const RELEASE_PRESS: f64 = 3.0;

/// Distance (m) of the nearest opponent within which a carrier hemmed in
/// (no clear dribble) takes a pass at a risk rather than keep the ball.
const RISKY_PRESS: f64 = 3.5;

/// Within this distance of our goal line (m), and wider than
/// [`CONTAIN_Y`], an opponent on the ball is not closed down: the defence
/// lets him run at the byline and guards the area. Real defences do so: in
/// the shared helios-base and Cyrus2D logs a carrier within 16.5 m of the
/// goal line and wider than 18 m has his nearest opponent a median 4.5-8.5 m
/// away (ours 2.3-3.0 m when our quickest man went at him), 4-7 of them in
/// the area; 16.5-22.5 m out, 3.6 m at |y| 18-24 and 6.2 m wider (ours 2.5
/// and 3.1). 59 % of the real carriers who get the ball on a wing 6-22 m
/// from the line take it on to the byline beside the goal (ours 14 %), where
/// 40 % of the real shots come from (`scripts/wing_play.py`, `goalmine
/// compare`'s angle off the goal axis).
const CONTAIN_DEPTH: f64 = 22.0;
/// |y| (m) beyond which a carrier near our goal line is contained: the
/// half-width of the area (20.16 m) less 2 m (nearer the goal, real
/// defenders close down, a median 3 m away).
const CONTAIN_Y: f64 = 18.0;

/// Attackers are marked man to man only this close to our goal (x, own
/// coordinates: the last 22.5 m); farther out the defence holds its zones
/// and presses the ball, as real defences do.
const MARK_ZONE_X: f64 = -30.0;

/// How much a place is worth to the attack (m of progress): how far upfield,
/// plus, near the goal, how close to it. A cross from the wing into the box
/// or a dribble from the byline towards the goal is progress, though it
/// gains no x.
pub(crate) fn attack_value(p: Vec2) -> f64 {
    p.x + 1.5 * (SHOOTING_ZONE - p.dist(OPP_GOAL)).max(0.0)
}

/// Whether the opponents have the ball (at one's feet, or one gets to it
/// first) beside our area, within [`CONTAIN_DEPTH`] of our goal line and
/// wider than [`CONTAIN_Y`]: then our quickest man does not go for it (a
/// tackle in reach is still made, and the lane blocker stands goal-side).
/// The place is the seen ball's, as the chase that it stops uses; who has
/// the ball at his feet is the team's current view (`opp_can_kick`).
pub(crate) fn lets_the_winger_run(s: &Situation) -> bool {
    let ball = s.seen_ball;
    let theirs = s.opp_can_kick || s.opp_t < s.our_t;
    theirs && ball.x < -pitch::HALF_LENGTH + CONTAIN_DEPTH && ball.y.abs() > CONTAIN_Y
}

/// x (m, own coordinates) of the ball from which the attack fills the box:
/// about 30 m from the goal, where a cross or a cut-back can follow within a
/// dribble or two. Real helios-base and Cyrus2D attacks have two attackers
/// in the area while the ball is 12-28 m from the goal (`scripts/attack_shape.py`).
const BOX_RUN_X: f64 = 24.0;

/// Distance to the goal (m) within which a receiver in space can shoot
/// first time: real helios-base shots are 75 % within 15 m.
const FIRST_TIME_DIST: f64 = 16.0;

/// The mates who make the box runs: the three forwards and the central
/// midfielder (a midfielder arriving late at the penalty spot, the cut-back's
/// target, as real attacks have one).
const BOX_RUNNERS: [usize; 4] = [9, 8, 10, 6];

/// Extra cost (m) of the midfielder taking a post: the forwards attack the
/// posts, the midfielder the spot, unless it is much closer.
const MIDFIELD_POST_COST: f64 = 6.0;

/// The runs into the box of an attack near it, by mate index: the near post,
/// the far post (as seen from the ball's side) and the penalty spot, each
/// taken by the runner that gets the three filled with the least running
/// (the carrier, who has the ball or goes for it, runs with the ball). None
/// for everyone when the team does not have the ball or it is far from the
/// box. The spots stay onside; a deep defence pulls them out of the area.
pub(crate) fn box_runs(s: &Situation, carrier: Option<usize>) -> [Option<Vec2>; 11] {
    let mut runs = [None; 11];
    let ours = (0..11).any(|j| s.mate_kickable[j]) || (s.our_t <= s.opp_t && !s.opp_can_kick);
    let ball = s.seen_ball;
    if s.mode != crate::situation::Mode::PlayOn || !ours || ball.x < BOX_RUN_X {
        return runs;
    }
    let side = if ball.y >= 0.0 { 1.0 } else { -1.0 };
    let onside = |p: Vec2| Vec2::new(p.x.min(s.offside_line - 0.8), p.y);
    let spots = [
        onside(Vec2::new(pitch::HALF_LENGTH - 5.0, 3.5 * side)),
        onside(Vec2::new(pitch::HALF_LENGTH - 6.5, -5.0 * side)),
        onside(Vec2::new(pitch::HALF_LENGTH - pitch::PENALTY_SPOT_DIST - 0.5, -side)),
    ];
    let mut runners = [0usize; 4];
    let mut n = 0;
    for j in BOX_RUNNERS.into_iter().filter(|&j| Some(j) != carrier && s.pl[j].enabled) {
        runners[n] = j;
        n += 1;
    }
    let cost = |j: usize, spot: usize| {
        let extra = if spot < 2 && formation::role(j as u8 + 1) != Role::Forward { MIDFIELD_POST_COST } else { 0.0 };
        s.pl[j].pos.dist(spots[spot]) + extra
    };
    // Every way of giving the spots to distinct runners (at most 4 * 3 * 2).
    let mut best: Option<(f64, [usize; 3])> = None;
    for a in 0..n {
        for b in (0..n).filter(|&b| b != a) {
            for c in (0..n).filter(|&c| c != a && c != b) {
                let pick = [runners[a], runners[b], runners[c]];
                let total: f64 = (0..3).map(|i| cost(pick[i], i)).sum();
                if best.is_none_or(|x| total < x.0 - 1e-9) {
                    best = Some((total, pick));
                }
            }
        }
    }
    if let Some((_, pick)) = best {
        for (spot, j) in spots.into_iter().zip(pick) {
            runs[j] = Some(spot);
        }
    }
    runs
}

/// The least roll (m) a set piece's clearance must have room for inside
/// the lines, or it is not a clearance.
const MIN_SET_CLEAR: f64 = 10.0;

/// How far (m) a ball from `from` along unit `e` rolls before it comes
/// within 1.5 m of a touchline or 1 m of a goal line.
fn room_in_play(from: Vec2, e: Vec2) -> f64 {
    let limit = |p: f64, d: f64, edge: f64| {
        if d > 1e-9 {
            (edge - p) / d
        } else if d < -1e-9 {
            (-edge - p) / d
        } else if p.abs() <= edge {
            f64::INFINITY
        } else {
            0.0
        }
    };
    limit(from.x, e.x, pitch::HALF_LENGTH - 1.0).min(limit(from.y, e.y, pitch::HALF_WIDTH - 1.5)).max(0.0)
}

/// A runner more than 2 m from its spot sprints there; closer, it settles.
fn me_far(me: Vec2, spot: Vec2) -> bool {
    me.dist(spot) > 2.0
}

impl Team {
    pub(crate) fn field_play_on(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        if self.sit.mate_kickable[k] && !self.barred(k) {
            return self.with_ball(obs, k);
        }
        if let Some(t) = self.tackle(obs, k) {
            return Some(t);
        }
        let mate_in_control = (1..11).any(|j| j != k && self.sit.mate_kickable[j] && !self.barred(j));
        if !mate_in_control && self.chaser() == Some(k) && !lets_the_winger_run(&self.sit) {
            return self.chase(obs, k);
        }
        self.position_in_play(obs, k, mate_in_control)
    }

    /// The mate who goes for the ball: the fastest field player, unless it
    /// may not touch the ball or the goalie gets there first in its area
    /// and goes (not against an attacker who is there before it).
    pub(crate) fn chaser(&self) -> Option<usize> {
        let s = &self.sit;
        if s.goalie_t < s.our_t && !self.mem.back_pass_risk && !s.goalie_beaten() {
            return None;
        }
        match s.our_fastest {
            Some(f) if self.barred(f) => s.second_fastest,
            other => other,
        }
    }

    /// The mate on the ball, or the one going to get it: the attack's
    /// carrier, whom the box runs leave out.
    fn carrier(&self) -> Option<usize> {
        (1..11).find(|&j| self.sit.mate_kickable[j] && !self.barred(j)).or_else(|| self.chaser())
    }

    fn chase(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let (t, point) = self.sit.reach[k]?;
        let ka = self.model.as_ref()?.motion(self.sit.pl[k].player_type).kickable_area;
        let power = self.dash_power(obs, k, 100.0, true);
        let me = self.sit.pl[k];
        if t > 0 && me.pos.dist(point) < ka * 0.4 {
            // Waiting at the meeting point: face the ball.
            return self.face(k, self.sit.seen_ball, 25.0);
        }
        self.go_to(obs, k, point, power, ka * 0.35).or_else(|| self.face(k, self.sit.seen_ball, 25.0))
    }

    fn position_in_play(&mut self, obs: &Observation<'_>, k: usize, attacking: bool) -> Option<BodyCommand> {
        let unum = k as u8 + 1;
        let s = &self.sit;
        let mut target = formation::home(unum, s.seen_ball, s.offside_line, attacking || s.our_t <= s.opp_t);
        let defending = !attacking && s.opp_t < s.our_t;
        let mut urgent = false;
        if defending {
            if s.blocker == Some(k) {
                let b = s.seen_ball;
                let to_goal = OWN_GOAL - b;
                let d = to_goal.norm();
                target = b + to_goal * (d.min(12.0) * 0.35 / d.max(1e-6));
                urgent = true;
            } else if let Some(o) = s.marks[k] {
                let opp = s.pl[o].pos;
                let to_goal = OWN_GOAL - opp;
                target = opp + to_goal * (1.8 / to_goal.norm().max(1e-6));
                if formation::role(unum) == Role::Defender {
                    // A defender marks a runner in front of the line from the
                    // line, in his lane: stepping out to him would open the area.
                    target.x = target.x.min(formation::back_line(s.seen_ball.dist(OWN_GOAL)));
                }
            }
        }
        if attacking && formation::role(unum) == Role::Forward {
            // Make the run: up to the offside line, into the space off the ball.
            target.x = target.x.max((s.offside_line - 1.0).min(s.seen_ball.x + 18.0));
            urgent = true;
        }
        if let Some(spot) = box_runs(s, self.carrier())[k] {
            urgent = me_far(s.pl[k].pos, spot);
            target = spot;
        }
        let me = s.pl[k];
        let dist = me.pos.dist(target);
        let desired = if urgent || dist > 10.0 {
            90.0
        } else if dist > 4.0 {
            65.0
        } else {
            35.0
        };
        let power = self.dash_power(obs, k, desired, urgent);
        self.go_to(obs, k, target, power, 1.0).or_else(|| self.face(k, self.sit.seen_ball, 30.0))
    }

    /// Who marks whom and who blocks the lane, once per cycle.
    pub(crate) fn plan_defence(&mut self) {
        let s = &mut self.sit;
        s.marks = [None; 11];
        s.blocker = None;
        if s.mode != crate::situation::Mode::PlayOn {
            return;
        }
        let chaser = match s.our_fastest {
            Some(f) if self.mem.set_taker == Some((f, true)) => s.second_fastest,
            other => other,
        };
        let ball = s.seen_ball;
        // The lane blocker: the field player nearest a point between ball and goal.
        if ball.dist(OWN_GOAL) < 38.0 {
            let lane = ball + (OWN_GOAL - ball) * 0.3;
            s.blocker = (1..11)
                .filter(|&j| Some(j) != chaser && s.pl[j].enabled)
                .min_by(|&a, &b| s.pl[a].pos.dist(lane).total_cmp(&s.pl[b].pos.dist(lane)));
        }
        // Greedy marking: defenders, then midfielders, take the nearest free
        // attacker in their zone (the ball carrier is the chaser's).
        let mut taken = [false; 22];
        if let Some(o) = s.opp_fastest {
            taken[o] = true;
        }
        for j in 1..8 {
            if Some(j) == chaser || Some(j) == s.blocker || !s.pl[j].enabled {
                continue;
            }
            let home = formation::home(j as u8 + 1, ball, s.offside_line, false);
            let zone = if formation::role(j as u8 + 1) == Role::Defender { 13.0 } else { 9.0 };
            let mut best: Option<(usize, f64)> = None;
            for (o, opp) in s.pl.iter().enumerate().skip(11) {
                if taken[o] || !opp.enabled || opp.goalie || opp.pos.x > MARK_ZONE_X {
                    continue;
                }
                let d = opp.pos.dist(home);
                if d < zone && best.is_none_or(|b| d < b.1) {
                    best = Some((o, d));
                }
            }
            if let Some((o, _)) = best {
                taken[o] = true;
                s.marks[j] = Some(o);
            }
        }
    }

    /// The ball is ours to play: shoot if the policy says so, else pass,
    /// dribble or clear.
    fn with_ball(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let press = self.sit.nearest_opp_dist(self.sit.pl[k].pos);
        if let Some(plan) = self.policy.decide(obs, obs.me) {
            let target = self.sit.own(plan.target);
            if let Some((cmd, act)) = self.kick_cmd(obs, k, target, plan.speed, press > kick::TWO_KICK_SHOT_ROOM, true) {
                if act.final_kick {
                    self.stats.shots += 1;
                    self.intents.push(ShotIntent {
                        time: obs.frame.time,
                        shooter: obs.me,
                        target: plan.target,
                        speed: act.ball_vel.norm(),
                    });
                }
                return Some(cmd);
            }
        }
        let rules = PassRules { margin: self.skill.pass_margin, offside: true, min_x: -pitch::HALF_LENGTH, allow_two: press > 4.0 };
        let pass = self.best_pass(obs, k, rules);
        let Dribble { dir: dribble_dir, speed: dribble_speed, score: dribble_score, clearance } = self.best_dribble(obs, k);
        let ball = self.sit.ball;
        let danger = ball.x < -30.0 && ball.y.abs() < 25.0;
        if let Some(p) = pass {
            if p.score > dribble_score || press < RELEASE_PRESS || (danger && press < 5.0) {
                self.stats.passes += 1;
                return self.kick_cmd(obs, k, p.target, p.speed, rules.allow_two, true).map(|c| c.0);
            }
        }
        // Clear under pressure at the back; upfield a hoofed ball is a ball
        // given away, so there the carrier passes at a risk or shields it.
        if press < 2.5 && (danger || (clearance < 2.0 && ball.x < 0.0)) {
            return self.clear(obs, k);
        }
        if press < RISKY_PRESS && clearance < 2.0 {
            let risky = PassRules { margin: self.skill.pass_margin - 1.5, ..rules };
            if let Some(p) = self.best_pass(obs, k, risky) {
                self.stats.passes += 1;
                return self.kick_cmd(obs, k, p.target, p.speed, false, true).map(|c| c.0);
            }
        }
        self.dribble(obs, k, dribble_dir, dribble_speed, press)
    }

    /// A self-pass along `dir` at `speed`: turn with the ball first when the
    /// body points elsewhere and nobody presses, then kick the ball ahead.
    fn dribble(&mut self, obs: &Observation<'_>, k: usize, dir: f64, speed: f64, press: f64) -> Option<BodyCommand> {
        let me = self.sit.pl[k];
        let off = goalmine_core::normalize_angle(dir - me.body).abs();
        if off > 0.45 && press > 3.0 && self.sit.ball_vel.norm() < 0.25 {
            let ka = self.model.as_ref()?.motion(me.player_type).kickable_area;
            // Keep the ball kickable while turning: it must not drift out of reach.
            let drift = (self.sit.ball + self.sit.ball_vel) - (me.pos + me.vel);
            if drift.norm() < ka - 0.15 {
                return self.face(k, me.pos + Vec2::polar(5.0, dir), 10.0);
            }
        }
        self.stats.dribbles += 1;
        let target = self.sit.ball + Vec2::polar(10.0, dir);
        self.kick_cmd(obs, k, target, speed, false, true).map(|c| c.0)
    }

    /// The kick speed that puts the ball along `dir` where mate `k` will be
    /// after the kick and `dashes` dashes.
    fn dribble_speed(&self, obs: &Observation<'_>, k: usize, dir: f64, dashes: usize) -> f64 {
        let sp = &obs.profile.server;
        let me = self.sit.pl[k];
        let e = Vec2::polar(1.0, dir);
        let Some(model) = self.model.as_ref() else { return 0.6 };
        let motion = model.motion(me.player_type);
        let scale = (me.effort / motion.effort_max).clamp(0.1, 1.0);
        let carry = me.vel.dot(e).max(0.0) / (1.0 - motion.decay);
        let player_travel = carry + motion.dash_table[dashes] * scale;
        let ahead = (self.sit.ball - me.pos).dot(e);
        let travel = (player_travel + 0.4 - ahead).max(0.3);
        let n = dashes as i32 + 1;
        (travel * (1.0 - sp.ball_decay) / (1.0 - sp.ball_decay.powi(n))).clamp(0.2, 1.4 + 0.1 * dashes as f64)
    }

    /// A hard kick upfield, away from opponents. Under pressure in play it
    /// may go into touch; a set piece's taker, whom nobody presses, keeps
    /// it in play, kicking softer where a full-power ball would roll out
    /// (`clear_plan`).
    pub(crate) fn clear(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        self.stats.clears += 1;
        let sp = &obs.profile.server;
        let full_roll = sp.ball_speed_max / (1.0 - sp.ball_decay);
        let set_piece = self.sit.mode != crate::situation::Mode::PlayOn;
        let (dir, roll) = self.clear_plan(set_piece.then_some(full_roll));
        let speed = roll.map_or(sp.ball_speed_max, |r| (r * (1.0 - sp.ball_decay)).min(sp.ball_speed_max));
        let target = self.sit.ball + Vec2::polar(30.0, dir);
        self.kick_cmd(obs, k, target, speed, false, true).map(|c| c.0)
    }

    /// The direction (rad, own coordinates) of a clearance from the ball:
    /// upfield, where the opponents leave the widest gap. With `full_roll`
    /// (the m a full-power ball rolls if nobody stops it) it is kept in
    /// play where it can be, also the roll (m) to kick for: a set piece
    /// cleared over a line is the ball given away, and a kick-in cleared
    /// along the touchline went straight out again (a third of the
    /// engine's kick-ins in the attacking third followed a kick-in; real
    /// kick-ins follow tackles, 7.9 of 10.1 a match in the shared
    /// helios-base and Cyrus2D logs).
    pub(crate) fn clear_plan(&self, full_roll: Option<f64>) -> (f64, Option<f64>) {
        let s = &self.sit;
        let ball = s.ball;
        let mut best = (f64::MIN, 0.0);
        // The best direction that keeps a set piece in play: (score, dir, roll).
        let mut best_in_play: Option<(f64, f64, f64)> = None;
        for i in -12..=12 {
            let dir = i as f64 * 0.1;
            let e = Vec2::polar(1.0, dir);
            let end = ball + e * 28.0;
            if end.y.abs() > pitch::HALF_WIDTH + 4.0 {
                continue;
            }
            let mut gap = 12.0_f64;
            for o in s.pl[11..].iter().filter(|o| o.enabled) {
                let rel = o.pos - ball;
                let along = rel.dot(e);
                if along > 0.0 && along < 30.0 {
                    gap = gap.min((rel - e * along).norm() / (0.3 + along * 0.1));
                }
            }
            // Prefer the wings and the forward direction a little.
            let score = gap - 0.3 * dir.abs() + 0.02 * end.y.abs();
            if score > best.0 {
                best = (score, dir);
            }
            if let Some(full) = full_roll {
                let room = room_in_play(ball, e);
                if room >= MIN_SET_CLEAR && best_in_play.is_none_or(|b| score > b.0) {
                    best_in_play = Some((score, dir, room.min(full)));
                }
            }
        }
        best_in_play.map_or((best.1, None), |(_, dir, roll)| (dir, Some(roll)))
    }

    /// The best dribble: a self-pass that the carrier reaches before every
    /// opponent (the passes' safety test with the carrier as receiver), by
    /// the place it gets the ball to; a short one (three dashes) or, in open
    /// space, a long one (six), the way a winger runs at the byline.
    fn best_dribble(&self, obs: &Observation<'_>, k: usize) -> Dribble {
        let s = &self.sit;
        let me = s.pl[k].pos;
        let goal_dir = (OPP_GOAL - me).angle();
        let mut best = Dribble { dir: goal_dir, speed: 0.6, score: f64::MIN, clearance: 0.0 };
        let Some(model) = self.model.as_ref() else { return best };
        let mut path = [Vec2::ZERO; PATH];
        // A winger short of the byline also tries straight down the line.
        let line = me.y.abs() > WING_Y && me.x > 0.0 && me.x < BYLINE_ZONE_X;
        let offsets = [0.0, 0.4, -0.4, 0.8, -0.8, 1.2, -1.2, 1.6, -1.6, if line { -goal_dir } else { f64::NAN }];
        for off in offsets.into_iter().filter(|o| !o.is_nan()) {
            let dir = goal_dir + off;
            let e = Vec2::polar(1.0, dir);
            let near = me + e * 2.5;
            let far = me + e * 5.0;
            if far.x.abs() > pitch::HALF_LENGTH - 1.0 || far.y.abs() > pitch::HALF_WIDTH - 1.0 {
                continue;
            }
            let clearance = s.pl[11..]
                .iter()
                .filter(|o| o.enabled)
                .map(|o| o.pos.dist(near).min(o.pos.dist(far)))
                .fold(10.0_f64, f64::min);
            for dashes in [3, 6] {
                let speed = self.dribble_speed(obs, k, dir, dashes);
                let n = model.ball_path(s.ball, e * speed, Vec2::new(pitch::HALF_LENGTH, pitch::HALF_WIDTH), &mut path).min(dashes + 4);
                let Safety { cycles: safety, goalie_first } = dribble_safety(model, s, &path[..n], dashes as u32 + 1);
                // A dribble into the goalie's hands is a ball given away.
                if goalie_first && safety < 1.0 {
                    continue;
                }
                if dashes > 3 && safety < 2.0 {
                    continue;
                }
                let end = path[n - 1];
                if end.x.abs() > pitch::HALF_LENGTH - 0.5 || end.y.abs() > pitch::HALF_WIDTH - 0.5 {
                    continue;
                }
                // On the passes' scale (their 0.1 x of the receiving point), so
                // that a dribble competes with a pass on what the ball reaches.
                let score = 0.6 * (attack_value(end) - attack_value(me)) + 0.3 * clearance.min(6.0) + 0.5 * safety.clamp(-3.0, 4.0)
                    - 0.3 * off.abs()
                    + 0.1 * end.x;
                if score > best.score {
                    best = Dribble { dir, speed, score, clearance };
                }
            }
        }
        best
    }

    /// The best pass for mate `k`, by how safely the ball gets to the
    /// receiver before any opponent and how far forward it goes.
    pub(crate) fn best_pass(&self, obs: &Observation<'_>, k: usize, rules: PassRules) -> Option<Pass> {
        let model = self.model.as_ref()?;
        let sp = &obs.profile.server;
        let s = &self.sit;
        let pt = self.ptype(obs, k);
        let state = self.kick_state(k);
        let ball = s.ball;
        let mut path = [Vec2::ZERO; PATH];
        let mut best: Option<Pass> = None;
        for j in 1..11 {
            let mate = s.pl[j];
            if j == k || !mate.enabled || self.barred(j) {
                continue;
            }
            if rules.offside && mate.pos.x > s.offside_line {
                continue;
            }
            for lead in [0.0, 4.0, 9.0] {
                let role = formation::role(j as u8 + 1);
                if (lead > 0.0 && role == Role::Defender) || (lead > 5.0 && role != Role::Forward) {
                    continue;
                }
                // Ahead of the receiver: upfield, or near the goal, towards it
                // (a through ball into the box, a cross to the far post).
                let ahead = if mate.pos.x > 30.0 { (OPP_GOAL - mate.pos) / OPP_GOAL.dist(mate.pos).max(1.0) } else { Vec2::new(1.0, 0.0) };
                let lead_to = mate.pos + ahead * lead;
                let recv = Vec2::new(
                    lead_to.x.clamp(-pitch::HALF_LENGTH + 2.0, pitch::HALF_LENGTH - 2.0),
                    lead_to.y.clamp(-pitch::HALF_WIDTH + 1.5, pitch::HALF_WIDTH - 1.5),
                );
                if recv.x < rules.min_x {
                    continue;
                }
                let d = ball.dist(recv);
                if !(4.0..=40.0).contains(&d) {
                    continue;
                }
                let e = (recv - ball) / d;
                let one = kick::max_speed_toward(sp, pt, &state, e.angle());
                let wanted = (1.1 + d * (1.0 - sp.ball_decay)).clamp(1.3, sp.ball_speed_max);
                let (speed, delay) = if wanted <= one {
                    (wanted, 0)
                } else if rules.allow_two {
                    (wanted, 1)
                } else {
                    (one, 0)
                };
                if speed / (1.0 - sp.ball_decay) < d * 1.1 {
                    continue;
                }
                let n = model.ball_path(ball, e * speed, Vec2::new(pitch::HALF_LENGTH, pitch::HALF_WIDTH), &mut path);
                let Some(Safety { cycles: safety, goalie_first }) = pass_safety(model, s, &path[..n], j, delay) else { continue };
                // A ball into the shooting zone is worth a risk, unless the
                // risk is the goalie's catch: a goalie coming out with its
                // arms wins a close race, so the receiver must be clearly first.
                let margin = if goalie_first {
                    rules.margin + 1.0
                } else if recv.dist(OPP_GOAL) < SHOOTING_ZONE {
                    rules.margin - 1.0
                } else {
                    rules.margin
                };
                if safety < margin {
                    continue;
                }
                let mut score = 0.8 * (attack_value(recv) - attack_value(ball)) + 0.6 * safety.min(5.0) + 0.1 * recv.x;
                // A ball to a mate who can shoot first time: close to the goal
                // and with nobody on him (the real teams' cross to the far
                // post, the cut-back to the penalty spot).
                if recv.dist(OPP_GOAL) < FIRST_TIME_DIST {
                    score += 0.5 * (s.nearest_opp_dist(recv) - 1.0).clamp(0.0, 4.0);
                }
                if recv.x < -36.0 && recv.y.abs() < 20.0 {
                    score -= 25.0;
                }
                if best.is_none_or(|b| score > b.score) {
                    best = Some(Pass { target: recv, speed, score });
                }
            }
        }
        best
    }
}

/// The safety of a ball on `path`: cycles by which our player gets it
/// before every opponent, and whether the first opponent to get it is their
/// goalie (who catches it, inside its area).
#[derive(Debug, Clone, Copy)]
struct Safety {
    cycles: f64,
    goalie_first: bool,
}

/// The first opponent cycle on `path` within `horizon` (kick delay
/// included), and whether that opponent is the goalie.
pub(crate) fn first_opponent(model: &ReachModel, s: &Situation, path: &[Vec2], horizon: usize, delay: u32) -> Option<(u32, bool)> {
    s.pl[11..]
        .iter()
        .filter(|o| o.enabled)
        .filter_map(|o| opponent_reach(model, o, path, horizon, delay).map(|t| (t, o.goalie)))
        .min_by_key(|&(t, goalie)| (t, !goalie))
}

/// Cycles by which receiver `j` beats every opponent to the ball on `path`
/// (None if the receiver does not get it within the path).
fn pass_safety(model: &ReachModel, s: &Situation, path: &[Vec2], j: usize, delay: u32) -> Option<Safety> {
    let recv = &s.pl[j];
    let ka = model.motion(recv.player_type).kickable_area;
    let (t_r, _) = model.intercept(&recv.mover(), path, ka * 0.9)?;
    let t_r = t_r + delay;
    let horizon = (t_r as usize + 4).min(path.len().saturating_sub(1)).min(MAX_CYCLES);
    Some(match first_opponent(model, s, path, horizon, delay) {
        None => Safety { cycles: 8.0, goalie_first: false },
        Some((t, goalie)) => Safety { cycles: t as f64 - t_r as f64, goalie_first: goalie },
    })
}

/// Cycles by which the carrier's planned meeting with its own dribble (at
/// cycle `meet`, after the kick and its dashes) comes before the first
/// opponent that can reach the ball on `path`. The carrier does not touch
/// the ball on the way (it runs), so an opponent anywhere on the path
/// before `meet` wins it.
fn dribble_safety(model: &ReachModel, s: &Situation, path: &[Vec2], meet: u32) -> Safety {
    let horizon = path.len().saturating_sub(1).min(MAX_CYCLES);
    match first_opponent(model, s, path, horizon, 0) {
        None => Safety { cycles: 8.0, goalie_first: false },
        Some((t, goalie)) => Safety { cycles: t as f64 - meet as f64, goalie_first: goalie },
    }
}

/// First cycle (kick delay included) at which an opponent reaches the ball
/// on `path` within `horizon` steps.
fn opponent_reach(model: &ReachModel, o: &Pl, path: &[Vec2], horizon: usize, delay: u32) -> Option<u32> {
    let m = o.mover();
    let motion = model.motion(o.player_type);
    let radius = if o.goalie && path.get(horizon).is_some_and(|b| pitch::in_penalty_area(*b, 1.0, 0.0)) {
        motion.catch_reach
    } else {
        motion.kickable_area
    };
    let from = model.inertia_point(&m);
    let end = *path.get(horizon)?;
    // Cheap bound: too far from the whole segment to matter.
    let seg = end - path[0];
    let len = seg.norm().max(1e-9);
    let e = seg / len;
    let rel = from - path[0];
    let along = rel.dot(e).clamp(0.0, len);
    if (rel - e * along).norm() - radius > motion.dash_table[(horizon + delay as usize).min(MAX_CYCLES)] {
        return None;
    }
    (1..=horizon).find(|&t| model.can_reach(&m, from, path[t], radius, t + delay as usize)).map(|t| t as u32 + delay)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::situation::Mode;

    /// A scene in play on: our mates and their players where given (the
    /// rest off the pitch, disabled), the ball at `ball`.
    fn scene(mates: &[(usize, Vec2)], opps: &[Vec2], ball: Vec2) -> Situation {
        let mut s = Situation::new();
        s.mode = Mode::PlayOn;
        for &(j, p) in mates {
            s.pl[j] = Pl { pos: p, enabled: true, effort: 1.0, ..Pl::default() };
        }
        for (i, &p) in opps.iter().enumerate() {
            s.pl[11 + i] = Pl { pos: p, enabled: true, effort: 1.0, goalie: i == 0, ..Pl::default() };
        }
        s.ball = ball;
        s.seen_ball = ball;
        let mut xs: Vec<f64> = opps.iter().map(|p| p.x).collect();
        xs.sort_by(|a, b| b.total_cmp(a));
        s.offside_line = xs.get(1).copied().unwrap_or(0.0).max(ball.x).max(0.0);
        s
    }

    /// The right wing at x 38 (own coordinates, ball.y < 0): the carrier is
    /// the right winger (unum 11); the striker, the left winger and the
    /// central midfielder stand outside the area; a back line at x 44.
    fn wing_attack() -> Situation {
        let ball = Vec2::new(38.0, -22.0);
        let mut s = scene(
            &[(10, Vec2::new(37.6, -22.2)), (9, Vec2::new(31.0, -2.0)), (8, Vec2::new(30.0, 14.0)), (6, Vec2::new(22.0, 0.0)), (7, Vec2::new(25.0, -12.0))],
            &[Vec2::new(51.0, -2.0), Vec2::new(44.0, -14.0), Vec2::new(44.0, -5.0), Vec2::new(44.0, 4.0), Vec2::new(42.0, 13.0)],
            ball,
        );
        s.mate_kickable[10] = true;
        s.our_t = 0;
        s.opp_t = 3;
        s
    }

    #[test]
    fn with_the_ball_on_the_wing_three_mates_run_into_the_area() {
        let s = wing_attack();
        let runs = box_runs(&s, Some(10));
        for (j, what) in [(9, "striker"), (8, "far winger"), (6, "central midfielder")] {
            let p = runs[j].unwrap_or_else(|| panic!("the {what} makes no run: {runs:?}"));
            assert!(pitch::in_penalty_area(p, 1.0, 0.0), "the {what}'s spot {p:?} is outside the area");
            assert!(p.x <= s.offside_line - 0.8 + 1e-9, "the {what}'s spot {p:?} is offside of {}", s.offside_line);
        }
        // The far winger attacks the far post (the side away from the ball), the
        // striker the near one, the midfielder the spot (between them, deepest).
        assert!(runs[8].unwrap().y > 2.0 && runs[9].unwrap().y < -2.0, "{runs:?}");
        assert!(runs[6].unwrap().x < runs[8].unwrap().x.min(runs[9].unwrap().x), "{runs:?}");
        // The carrier runs with the ball; the near-side midfielder stays in support.
        assert_eq!(runs[10], None);
        assert_eq!(runs[7], None);
    }

    #[test]
    fn the_runs_hold_while_a_cross_is_in_flight_and_stop_when_the_ball_is_lost() {
        // The cross on its way to a mate: nobody has it, but we get there first.
        let mut s = wing_attack();
        s.mate_kickable[10] = false;
        s.our_t = 4;
        s.opp_t = 7;
        assert!(box_runs(&s, Some(8)).iter().filter(|r| r.is_some()).count() == 3);
        // They win it: the runs stop (the defence's plan takes over).
        s.our_t = 6;
        s.opp_t = 2;
        assert!(box_runs(&s, Some(8)).iter().all(|r| r.is_none()));
        // Far from the box the team keeps its shape.
        let mut far = wing_attack();
        far.seen_ball = Vec2::new(10.0, -22.0);
        assert!(box_runs(&far, Some(10)).iter().all(|r| r.is_none()));
    }

    #[test]
    fn a_set_piece_cleared_from_the_touchline_stays_in_play() {
        // A kick-in on a touchline with nobody to pass to, their players
        // inside the pitch: up the line is the widest gap, but a ball along
        // the line rolls out again. The set piece comes inside and stops
        // inside the lines, short of the far byline in the attacking third
        // too (a softer kick); a clearance in play under pressure may still
        // go out.
        let roll = 3.0 / (1.0 - 0.94);
        for ball_x in [-27.5, 35.0] {
            let mut team = Team::new(goalmine_core::Side::Left, &crate::preset::preset("mid").unwrap(), 1);
            let ball = Vec2::new(ball_x, pitch::HALF_WIDTH);
            team.sit = scene(
                &[(4, ball + Vec2::new(-0.5, -0.3))],
                &[Vec2::new(50.0, 0.0), Vec2::new(ball_x + 7.0, 22.0), Vec2::new(ball_x + 12.0, 10.0), Vec2::new(ball_x - 3.0, 12.0)],
                ball,
            );
            let (dir, kept) = team.clear_plan(Some(roll));
            let kept = kept.expect("a set piece keeps the ball in play");
            let stop = ball + Vec2::polar(kept, dir);
            assert!(stop.y.abs() <= pitch::HALF_WIDTH - 1.5 + 1e-9 && stop.x <= pitch::HALF_LENGTH - 1.0 + 1e-9, "from x {ball_x} it stops at {stop:?}");
            assert!(kept >= MIN_SET_CLEAR && kept <= roll, "{kept}");
            let (free, none) = team.clear_plan(None);
            assert!(none.is_none());
            let out = ball + Vec2::polar(roll, free);
            assert!(out.y.abs() > pitch::HALF_WIDTH - 1.5 || out.x > pitch::HALF_LENGTH, "in play the widest gap wins: {out:?}");
        }
    }

    #[test]
    fn room_in_play_is_the_distance_to_the_nearer_line() {
        let r = room_in_play(Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0));
        assert!((r - (pitch::HALF_LENGTH - 1.0)).abs() < 1e-9);
        let d = Vec2::polar(1.0, std::f64::consts::FRAC_PI_4);
        let r = room_in_play(Vec2::new(0.0, 20.0), d);
        assert!((r - (pitch::HALF_WIDTH - 1.5 - 20.0) * std::f64::consts::SQRT_2).abs() < 1e-9);
        assert_eq!(room_in_play(Vec2::new(0.0, pitch::HALF_WIDTH), Vec2::new(0.0, 1.0)), 0.0);
    }
}
