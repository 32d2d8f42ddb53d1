//! The goalie: stands where a full-power shot from the ball leaves the
//! least of the goal uncovered (both posts reachable in time, by the
//! dash/turn reach model), meets a shot at the point of its path it can have
//! deepest inside its catch area in time (the save bound's own plan, so the
//! ball's and its own movement noise least undo the catch), catches aimed at
//! the ball up to its goal line, comes out
//! for a loose ball it reaches before any attacker, sets (brakes to rest,
//! facing the ball) rather than charge an attacker who has the ball in
//! shooting range, never catches a back pass, clears or passes when it may
//! not catch, and distributes after a catch with its moves. `goalie_skill` degrades this best: a lower skill
//! catches only nearer the body, dashes less hard and stands less well.
//!
//! About 500 lines of behaviour and 100 of tests: one role's whole decision,
//! in the order it is taken.

use crate::field::PassRules;
use crate::reach::{Mover, ReachModel, MAX_CYCLES};
use crate::team::Team;
use goalmine_core::{math, normalize_angle, pitch, BodyCommand, ServerParams, Vec2};
use goalmine_engine::Observation;

const OWN_GOAL: Vec2 = Vec2::new(-pitch::HALF_LENGTH, 0.0);
/// Depths (m off the goal line) the goalie weighs for its guard point.
const GUARD_DEPTHS: [f64; 6] = [0.8, 1.3, 1.8, 2.4, 3.0, 4.0];
/// Points this far (m) behind the goal centre whose line to the ball sets
/// the guard point's lateral place (0: the goal centre; far: the ball's y).
const GUARD_BACKS: [f64; 6] = [0.0, 2.0, 4.0, 7.0, 12.0, 30.0];
/// Where the goalie stands when every place covers the whole goal: near
/// its line on the line to a point 7 m behind the goal (the real goalies'
/// habit: ~1.5 m deep, guarding the near post).
const PREFERRED_DEPTH: f64 = 1.5;
const PREFERRED_BACK: f64 = 7.0;
/// Slack (cycles) beyond which a covered target counts no more.
const GUARD_SLACK_CAP: i32 = 2;
/// From this `goalie_skill` on the goalie reacts to a kick at once.
const ALERT_SKILL: f64 = 0.6;
/// Beyond this distance of the ball to the goal (m) no shot is weighed.
const GUARD_RANGE: f64 = 40.0;
/// An attacker on the ball within this distance of the goal (m) may shoot:
/// the goalie sets (71 of the 73 shots of the real logs came from within 25 m).
const SET_RANGE: f64 = 25.0;
/// Within this distance (m) of its guard point the goalie brakes to set.
const SET_NEAR: f64 = 2.0;
/// A drift that ends this near (m) the guard point needs no brake.
const SET_SETTLE: f64 = 0.5;
/// Slower than this (m/cycle) the goalie counts as set.
const SET_SPEED: f64 = 0.1;
/// How far behind the line (m) a point of the seen path may be to be met.
const LINE_SLACK: f64 = 0.5;
/// How far outside its reach (m) a shot the goalie cannot reach in time may
/// pass for it still to go for the nearest point.
const PASS_BY: f64 = 1.5;

/// Where and when the goalie meets the ball: path point `point`, `cycles`
/// from now, to be at least `inset` m inside the catch region (negative:
/// the nearest it can pass).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Meeting {
    point: Vec2,
    cycles: usize,
    inset: f64,
}

/// A guard point and the body direction (rad) to wait in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Guard {
    pub ball: Vec2,
    pub point: Vec2,
    pub body: f64,
    pub slack: i32,
}

impl Team {
    pub(crate) fn goalie_play_on(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let lagging = self.sit.seen_ball != self.sit.ball || self.sit.seen_ball_vel != self.sit.ball_vel;
        if lagging && self.goalie_alert() {
            // An alert goalie watches the ball: it reacts in the cycle it sees
            // a kick, whatever the team's reaction delay.
            let team_view = self.sit.clone();
            self.sit.seen_ball = self.sit.ball;
            self.sit.seen_ball_vel = self.sit.ball_vel;
            let model = self.model.take()?;
            self.sit.analyse(&model);
            self.model = Some(model);
            let cmd = self.goalie_decide(obs, k);
            self.sit = team_view;
            return cmd;
        }
        self.goalie_decide(obs, k)
    }

    /// Whether the goalie is alert: it reacts to a kick in the cycle it sees it.
    pub(crate) fn goalie_alert(&self) -> bool {
        self.skill.goalie_skill >= ALERT_SKILL
    }

    fn goalie_decide(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let sp = &obs.profile.server;
        let motion = self.model.as_ref()?.motion(self.sit.pl[k].player_type);
        let (ka, reach) = (motion.kickable_area, motion.catch_reach);
        let me = self.sit.pl[k];
        let ball = self.sit.ball;
        let skill = self.skill.goalie_skill.clamp(0.0, 1.0);
        // Inside the area with a margin for the ball's noise on its field
        // sides; up to the goal line itself (a ball behind it is a goal or
        // out before any catch, and a shot is often caught on the line).
        let in_area = pitch::in_penalty_area(Vec2::new(ball.x.max(-pitch::HALF_LENGTH + 0.3), ball.y), -1.0, -0.3);
        let ban = sp.catch_ban_cycle.max(0) as u64;
        let ban_ok = self.mem.catch_attempt.is_none_or(|c| self.mem.cycle > c + ban);
        let may_catch = in_area && !self.mem.back_pass_risk;
        let shot = self.shot_on_goal(obs);
        if may_catch && ban_ok {
            // A shot is caught with any fair chance; a loose ball only surely.
            let min_chance = if shot { 0.75 - 0.45 * skill } else { 0.95 };
            let stretch = motion.catch_max_length / sp.catchable_area_l;
            if let Some((dir, chance)) = best_catch(sp, stretch, me.pos, me.body, ball) {
                let passing = ball.dist(me.pos + me.vel * motion.decay) > reach && shot;
                if chance >= min_chance || (passing && chance > 0.0) {
                    self.mem.catch_attempt = Some(self.mem.cycle);
                    self.stats.catch_attempts += 1;
                    return Some(BodyCommand::Catch { dir });
                }
            }
        }
        if self.sit.mate_kickable[k] && !self.barred(k) {
            if shot || self.sit.nearest_opp_dist(me.pos) < 2.5 {
                return self.punch_wide(obs, k);
            }
            return self.goalie_kick(obs, k);
        }
        let loose = !self.sit.opp_can_kick && self.sit.goalie_t < self.sit.opp_t;
        // An attacker with the ball at his feet within shooting range, which
        // the goalie cannot take next cycle: it does not run at him (helios-
        // base's goalie chases no ball an opponent has two cycles sooner) but
        // sets, at rest and facing the ball, as real goalies are at the kick
        // (the real logs: 88 % of the goalies slower than 0.2 m/cycle at a
        // shot): a goalie on the run turns slowly and drifts past a shot.
        let set = self.sit.opp_can_kick && self.sit.goalie_t > 1 && self.sit.seen_ball.dist(OWN_GOAL) < SET_RANGE;
        // Nor does it run for a ball an attacker gets to first, even by one
        // cycle (a dribbler's push ahead, a through ball; `goalie_beaten`):
        // it would arrive beside him as he shoots, the ball passing it out
        // of its catch angles. It takes its guard point for where he will
        // have the ball, and comes out when he is no sooner than it. On the
        // 160 strong/elite matches of `goalmine compare` (seeds 101-404) the
        // goalie that still ran for those stood within 3 m of the ball at 73
        // of the 279 shots it could reach 1-3 cycles early, and 69 of them
        // scored (the real logs have no such shot). With our quickest field
        // player going for the ball it leaves (`chaser`), the same matches
        // have fewer goals (7.54 against 7.81 a match) and those shots score
        // 0.49 against 0.56 (real 0.34); yielding only to an attacker two
        // cycles sooner, or braking where it stood (session 10), left the
        // reach-margin bins further from the real ones.
        if shot || (!set && !self.sit.goalie_beaten() && self.sit.goalie_t <= self.sit.our_t) || loose {
            // A shot is met inside the area (the meeting point is), wherever the ball is now.
            let radius = if may_catch || (shot && !self.mem.back_pass_risk) { reach * (0.75 + 0.25 * skill) } else { ka * 0.9 };
            if let Some(meet) = self.goalie_meeting_point(k, radius, shot) {
                let power = self.dash_power(obs, k, 100.0 * (0.6 + 0.4 * skill), true);
                return self.goalie_run(obs, k, meet, power, radius).or_else(|| self.face(k, self.sit.seen_ball, 20.0));
            }
        }
        if set {
            if let Some(brake) = self.goalie_set(obs, k) {
                return Some(brake);
            }
        }
        self.goalie_position(obs, k)
    }

    /// Near its guard point and still moving: the dash that stops it (the
    /// push that cancels its velocity, at the effectiveness of the dash's
    /// angle, as far as the power allows). None at rest, far from the guard
    /// point (it must get there first), or when its drift takes it nearer.
    fn goalie_set(&self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let me = self.sit.pl[k];
        let speed = me.vel.norm();
        let guard = self.mem.guard?;
        let model = self.model.as_ref()?;
        let here = guard.point.dist(me.pos);
        // Its drift takes it nearer the guard point (or ends by it): the guard
        // step brings it to rest there. Braked is only a goalie drifting away
        // (the guard point moved across with the attacker) or past.
        let settles = model.inertia_point(&me.mover()).dist(guard.point) < here.max(SET_SETTLE);
        if speed < SET_SPEED || here > SET_NEAR || settles {
            return None;
        }
        let motion = model.motion(me.player_type);
        let pt = self.ptype(obs, k);
        let sp = &obs.profile.server;
        let back = normalize_angle((-me.vel).angle() - me.body);
        if !obs.profile.rules.dash_with_direction && back.abs() > 0.3 {
            // Without angled dashes only a forward dash against the motion brakes.
            return None;
        }
        let step = sp.dash_angle_step.max(1e-3);
        let dir = if obs.profile.rules.dash_with_direction { (back.to_degrees() / step).round() * step } else { 0.0 };
        let per_power = motion.dash_rate(dir.to_radians()).max(1e-3) * pt.dash_power_rate * me.effort;
        let power = (speed / per_power.max(1e-9)).min(sp.max_dash_power);
        Some(BodyCommand::Dash { power, dir })
    }

    /// Where and when to meet the seen ball, and the radius to run with:
    /// the shot's point of the path inside the penalty area and in front of
    /// the line that the goalie can have deepest inside its catch region in
    /// time, by the plan the save bound counts ([`ReachModel::catch_depth`]:
    /// turns, angled dashes and the catch directions), the earliest of the
    /// best (to 1 cm): the deeper the ball, the more of the movement noise
    /// the goalie cannot see coming it survives (a full shot from 15 m
    /// strays ~0.3 m off its seen path in 4 cycles, the goalie's own dashes
    /// and turns 10 %). Nowhere in time, the point it passes nearest (the
    /// noise may still bring the ball in).
    /// Against a loose ball, the first point it reaches.
    fn goalie_meeting_point(&self, k: usize, radius: f64, shot: bool) -> Option<Meeting> {
        let model = self.model.as_ref()?;
        let m = self.sit.pl[k].mover();
        let path = &self.sit.path[..self.sit.path_len];
        if !shot {
            let found = path.iter().enumerate().skip(1).take(MAX_CYCLES).find(|&(t, &b)| pitch::in_penalty_area(b, -1.0, -0.5) && model.catch_plan_at(&m, b, t, radius, 0.0).is_some());
            return found.map(|(t, &b)| Meeting { point: b, cycles: t, inset: 0.0 });
        }
        // Margin of a point: its depth in the region, and its distance in front
        // of the line (a ball caught there must not cross first).
        let mut best: Option<(f64, Vec2, usize)> = None;
        for (t, &b) in path.iter().enumerate().skip(1).take(MAX_CYCLES) {
            // A point just behind the line counts, its gap negative: the
            // ball's noise may yet keep it in front there.
            let gap = b.x + pitch::HALF_LENGTH;
            if gap < -LINE_SLACK {
                break;
            }
            if !pitch::in_penalty_area(Vec2::new(b.x.max(-pitch::HALF_LENGTH), b.y), -1.0, 0.0) {
                continue;
            }
            let Some((depth, _)) = model.catch_depth(&m, b, t, radius, PASS_BY) else { continue };
            let margin = depth.min(gap);
            if best.is_none_or(|(top, _, _)| margin > top + 0.01) {
                best = Some((margin, b, t));
            }
        }
        let (margin, b, t) = best?;
        // Run to have the ball as deep as it can.
        Some(Meeting { point: b, cycles: t, inset: margin })
    }

    /// One step of the run that has `point` within `radius` of the goalie
    /// (inside its catch region) in `cycles` cycles, as the reach model's
    /// fastest plan runs it: a dash at the plan's end point (v19's angled
    /// dash, the body kept where it is) when no turn pays, else a turn to
    /// the plan's body direction; the push cut to land on the end point (the
    /// radius already keeps the ball as deep inside as there is time for).
    /// None when the ball will be inside the region already.
    fn goalie_run(&self, obs: &Observation<'_>, k: usize, meet: Meeting, power: f64, radius: f64) -> Option<BodyCommand> {
        let Meeting { point, cycles, inset } = meet;
        let me = self.sit.pl[k];
        let model = self.model.as_ref()?;
        let m = me.mover();
        let plan = model.catch_plan_at(&m, point, cycles, radius, inset).or_else(|| model.plan_catch(&m, model.drift_point(&m, cycles), point, radius))?;
        if plan.cycles == 0 {
            return None;
        }
        let pt = self.ptype(obs, k);
        if plan.turns > 0 {
            let diff = normalize_angle(plan.body - me.body);
            let moment = (diff.to_degrees() * (1.0 + pt.inertia_moment * me.vel.norm())).clamp(-180.0, 180.0);
            return Some(BodyCommand::Turn { moment });
        }
        let to = plan.end - (me.pos + me.vel);
        if to.norm() < 0.05 {
            return None;
        }
        let dir = if obs.profile.rules.dash_with_direction { normalize_angle(to.angle() - me.body) } else { 0.0 };
        let sp = &obs.profile.server;
        let rate = model.motion(me.player_type).dash_rate(dir).max(1e-3);
        let per_power = rate * pt.dash_power_rate * me.effort;
        let power = power.min(to.norm() / per_power.max(1e-9)).max(1.0);
        let step = sp.dash_angle_step.max(1e-3);
        Some(BodyCommand::Dash { power, dir: (dir.to_degrees() / step).round() * step })
    }

    /// Whether the seen ball is on its way into our goal.
    pub(crate) fn shot_on_goal(&self, obs: &Observation<'_>) -> bool {
        let hw = obs.profile.server.goal_half_width();
        let path = &self.sit.path[..self.sit.path_len];
        if self.sit.seen_ball_vel.x > -0.3 {
            return false;
        }
        for w in path.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b.x < -pitch::HALF_LENGTH && a.x >= -pitch::HALF_LENGTH {
                let s = (a.x + pitch::HALF_LENGTH) / (a.x - b.x).max(1e-9);
                let y = a.y + (b.y - a.y) * s;
                return y.abs() < hw + 1.5;
            }
        }
        false
    }

    /// To the guard point for the ball (where the ball will be when someone
    /// reaches it, if nobody has it), then wait there facing the ball,
    /// ready to dash at an angle to either post.
    pub(crate) fn goalie_position(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let me = self.sit.pl[k];
        let path = &self.sit.path[..self.sit.path_len];
        let controlled = self.sit.opp_can_kick || self.sit.mate_kickable.iter().any(|&b| b);
        let ahead = if controlled { 0 } else { self.sit.our_t.min(self.sit.opp_t) as usize };
        let base = path.get(ahead.min(path.len().saturating_sub(1))).copied().unwrap_or(self.sit.seen_ball);
        let guard = match self.mem.guard {
            // Worked out again once the ball moved by a few per cent of its distance.
            Some(g) if g.ball.dist(base) < (0.04 * base.dist(OWN_GOAL)).clamp(0.3, 1.2) => g,
            _ => {
                let model = self.model.as_ref()?;
                let g = guard_point(model, &obs.profile.server, &me.mover(), base, self.skill.goalie_skill);
                self.mem.guard = Some(g);
                g
            }
        };
        let target = guard.point;
        let far = me.pos.dist(target);
        let tolerance = (0.1 * base.dist(me.pos)).clamp(0.4, 1.0);
        let urgent = far > 3.0 || base.dist(OWN_GOAL) < 25.0;
        let power = self.dash_power(obs, k, if far > 2.0 { 100.0 } else { 60.0 }, urgent);
        if far > tolerance {
            return self.guard_step(obs, k, target, power, tolerance);
        }
        let diff = normalize_angle(guard.body - me.body).to_degrees();
        (diff.abs() > 10.0).then_some(BodyCommand::Turn { moment: diff })
    }

    /// One step to the guard point: a short way with an angled dash, the
    /// body kept as it is (the next shot then needs no turn) and the push
    /// cut so as to come to rest there; far, or facing away from the ball,
    /// turn and run.
    fn guard_step(&self, obs: &Observation<'_>, k: usize, target: Vec2, power: f64, tolerance: f64) -> Option<BodyCommand> {
        let me = self.sit.pl[k];
        let to = target - (me.pos + me.vel);
        let facing = normalize_angle((self.sit.seen_ball - me.pos).angle() - me.body).abs() < 0.6;
        if !obs.profile.rules.dash_with_direction || to.norm() > 5.0 || !facing {
            return self.go_to(obs, k, target, power, tolerance);
        }
        let motion = self.model.as_ref()?.motion(me.player_type);
        // Far from it, the push that lands there next cycle (the quickest);
        // on the last half metre the push whose drift ends there.
        let push = if to.norm() > 0.5 { to } else { (target - me.pos) * (1.0 - motion.decay) - me.vel };
        let dir = normalize_angle(push.angle() - me.body);
        let pt = self.ptype(obs, k);
        let sp = &obs.profile.server;
        let per_power = motion.dash_rate(dir).max(1e-3) * pt.dash_power_rate * me.effort;
        let power = power.min(push.norm() / per_power.max(1e-9));
        let step = sp.dash_angle_step.max(1e-3);
        (power > 1.0).then_some(BodyCommand::Dash { power, dir: (dir.to_degrees() / step).round() * step })
    }

    /// A shot it may not catch, or an attacker on top of it: away from the
    /// goal towards the nearer touch line, as hard as possible.
    fn punch_wide(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        self.stats.clears += 1;
        let ball = self.sit.ball;
        let side = if ball.y >= 0.0 { 1.0 } else { -1.0 };
        let target = Vec2::new(ball.x + 12.0, side * (pitch::HALF_WIDTH + 3.0));
        let speed = obs.profile.server.ball_speed_max;
        self.kick_cmd(obs, k, target, speed, false, true).map(|c| c.0)
    }

    /// The goalie has the ball at its feet in play: a safe pass out, or clear.
    fn goalie_kick(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let press = self.sit.nearest_opp_dist(self.sit.pl[k].pos);
        let rules = PassRules { margin: self.skill.pass_margin + 1.0, offside: true, min_x: -34.0, allow_two: press > 4.0 };
        if press > 3.0 {
            if let Some(p) = self.best_pass(obs, k, rules) {
                self.stats.passes += 1;
                return self.kick_cmd(obs, k, p.target, p.speed, rules.allow_two, true).map(|c| c.0);
            }
        }
        self.clear(obs, k)
    }

    /// Whether mate `k` is the goalie holding the ball (our free kick after a catch).
    pub(crate) fn holds_ball(&self, obs: &Observation<'_>, k: usize) -> bool {
        let me = self.sit.pl[k];
        let pt = self.ptype(obs, k);
        me.goalie
            && me.pos.dist(self.sit.ball) < pt.player_size + obs.profile.server.ball_size + 0.05
            && pitch::in_penalty_area(self.sit.ball, -1.0, 0.0)
    }

    /// After a catch: one move to the emptier side of the area, face the
    /// field, let the mates spread, then pass or kick long.
    pub(crate) fn goalie_distribute(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let sp = &obs.profile.server;
        let age = self.mode_age();
        let me = self.sit.pl[k];
        if age >= 1 && self.mem.goalie_moves == 0 && sp.goalie_max_moves > 0 {
            let (mut neg, mut pos) = (0, 0);
            for o in self.sit.pl[11..].iter().filter(|o| o.enabled && o.pos.x < 0.0) {
                if o.pos.y < 0.0 {
                    neg += 1;
                } else {
                    pos += 1;
                }
            }
            let y = if neg < pos { -9.0 } else { 9.0 };
            self.mem.goalie_moves += 1;
            return Some(BodyCommand::Move { x: -43.0, y });
        }
        if let Some(turn) = self.face(k, me.pos + Vec2::new(10.0, 0.0), 15.0) {
            return Some(turn);
        }
        if age < 14 {
            return None;
        }
        // The margin of every other set piece: the mates have come to the
        // build-up spots and the opponents keep the free kick's distance, so
        // a pass to a free mate is as safe as any restart's.
        let rules = PassRules { margin: self.skill.pass_margin - 0.5, offside: true, min_x: -34.0, allow_two: true };
        let cmd = match self.best_pass(obs, k, rules) {
            Some(p) => {
                self.stats.passes += 1;
                self.kick_cmd(obs, k, p.target, p.speed, true, true).map(|c| c.0)
            }
            None => self.clear(obs, k),
        };
        if cmd.is_some() {
            self.took_set_piece(k);
        }
        cmd
    }
}

/// A catch direction (deg, relative to the body) and its chance of success
/// (rcss-physics 7: sure within the short length, falling linearly to 0 at
/// the stretched length). The direction is the ball's, turned just enough
/// to bring the ball within the short length (the rectangle's far corner
/// reaches sqrt(L^2 + W^2/4)) or within the catch angles (a ball up to W/2
/// behind the body's centre is caught with the rectangle turned to the
/// side), keeping the ball `EDGE` m off the rectangle's edges. None when no
/// catch direction covers the ball.
fn best_catch(sp: &ServerParams, stretch: f64, me: Vec2, body: f64, ball: Vec2) -> Option<(f64, f64)> {
    const EDGE: f64 = 1e-4;
    let to = ball - me;
    let r = to.norm();
    let l_max = sp.catchable_area_l * stretch;
    let l_min = (sp.catchable_area_l * (2.0 - stretch)).min(l_max);
    let half_w = sp.catchable_area_w / 2.0 - EDGE;
    if r < EDGE {
        return Some((0.0, sp.catch_probability));
    }
    let theta = normalize_angle(to.angle() - body).to_degrees();
    // The turn of the rectangle off the ball: at most what keeps it within
    // the width, at least what the catch angles demand.
    let most = if r <= half_w { math::acos(EDGE / r.max(EDGE)).to_degrees() } else { math::asin(half_w / r).to_degrees() };
    let (lo, hi) = (sp.min_catch_angle, sp.max_catch_angle);
    let least = if theta > hi { theta - hi } else if theta < lo { lo - theta } else { 0.0 };
    let want = if r > l_min - EDGE { math::acos(((l_min - EDGE).max(0.0) / r).min(1.0)).to_degrees() } else { 0.0 };
    let off = want.clamp(least, most.max(least));
    if off > most + 1e-9 {
        return None;
    }
    // Turned towards the body axis (a turn away could leave the catch angles).
    let dir = if theta >= 0.0 { theta - off } else { theta + off };
    if dir < lo - 1e-9 || dir > hi + 1e-9 {
        return None;
    }
    let x = r * math::cos(off.to_radians());
    if x > l_max {
        return None;
    }
    let chance = if x <= l_min || l_max <= l_min { sp.catch_probability } else { sp.catch_probability * (l_max - x) / (l_max - l_min) };
    Some((dir.clamp(lo, hi), chance))
}

/// How far (m) one step's movement noise may shift a full shot against a
/// goalie at full speed (rcss-physics 3: up to `rand * |v|` each, for the
/// ball and for the player): what a plan made a cycle ahead cannot see.
fn noise_inset(sp: &ServerParams) -> f64 {
    sp.ball_rand * sp.ball_speed_max + sp.player_rand * sp.player_speed_max
}

/// Slack (cycles) of a goalie moving as `m` against the ball path `path`
/// (`path[t]` after `t` steps from the kick): the most cycles it has to
/// spare at any point of the path in front of the line, less the cycle
/// the kick itself takes to be seen. Negative: it is late by that much.
/// A run with a turn counts the turn's noise (`turn_noise`).
fn cover_slack(model: &ReachModel, m: &Mover, path: &[Vec2], reach: f64, inset: f64, turn_noise: f64) -> i32 {
    let mut best = -(MAX_CYCLES as i32);
    for (t, &b) in path.iter().enumerate().skip(1) {
        if b.x <= -pitch::HALF_LENGTH {
            break;
        }
        let c = model.cycles_to_catch(m, b, reach, inset, turn_noise) as i32;
        best = best.max(t as i32 - 1 - c);
        if best >= GUARD_SLACK_CAP {
            break;
        }
    }
    best
}

/// The place, for the ball at `ball`, that leaves the least of the goal
/// uncovered against a full-power shot: over depths and lateral places,
/// the one whose worst target (the posts, the centre, between) has the
/// most slack, capped, then nearest the preferred place. The goalie waits
/// facing the ball (angled dashes to either post, no turn).
fn guard_point(model: &ReachModel, sp: &ServerParams, me: &Mover, ball: Vec2, skill: f64) -> Guard {
    let hw = sp.goal_half_width();
    let reach = model.motion(me.player_type).catch_reach * (0.75 + 0.25 * skill.clamp(0.0, 1.0));
    let at = |depth: f64, back: f64| -> Option<Vec2> {
        let x = -pitch::HALF_LENGTH + depth;
        let base = Vec2::new(-pitch::HALF_LENGTH - back, 0.0);
        if ball.x <= x + 0.5 {
            return None;
        }
        let y = base.y + (ball.y - base.y) * (x - base.x) / (ball.x - base.x);
        Some(Vec2::new(x, y.clamp(-hw + 0.3, hw - 0.3)))
    };
    // Facing the ball: a shot to either side then needs no turn (v19 dashes
    // sideways and backwards), and the catch angles cover the ball.
    let waiting_body = |p: Vec2| -> f64 { (ball - p).angle() };
    if ball.dist(OWN_GOAL) > GUARD_RANGE || ball.x <= -pitch::HALF_LENGTH + 1.3 {
        let point = at(2.0, PREFERRED_BACK).unwrap_or(Vec2::new(-pitch::HALF_LENGTH + 0.8, ball.y.clamp(-hw + 0.5, hw - 0.5)));
        return Guard { ball, point, body: waiting_body(point), slack: GUARD_SLACK_CAP };
    }
    let speed = sp.ball_speed_max;
    let targets = [-(hw - 0.3), -hw / 2.0, 0.0, hw / 2.0, hw - 0.3];
    let mut paths = [[Vec2::ZERO; MAX_CYCLES]; 5];
    let mut lens = [0usize; 5];
    let bounds = Vec2::new(pitch::HALF_LENGTH + 1.0, pitch::HALF_WIDTH + 1.0);
    for (i, &y) in targets.iter().enumerate() {
        let to = Vec2::new(-pitch::HALF_LENGTH, y) - ball;
        let v = to / to.norm().max(1e-9) * speed;
        lens[i] = model.ball_path(ball, v, bounds, &mut paths[i]);
    }
    // Covered means with the ball a step's noise inside the catch region,
    // and with a turn (a side-on goalie to its back post, one facing the
    // ball to either) as far off as the server's noise may leave it: up to
    // `player_rand` of the moment, 18 deg of a half turn, which costs every
    // dash after it 12 % of its push (a run that needs no turn does not
    // pay it). Counted at its worst, as the ball's step: the goalie's trace
    // showed the runs after a turn losing 2-3 times as many saveable 15 m
    // shots as those without, at the same planned depth.
    let inset = noise_inset(sp);
    let turn_noise = sp.player_rand;
    let slacks = |m: &Mover| -> [i32; 5] { std::array::from_fn(|i| cover_slack(model, m, &paths[i][..lens[i]], reach, inset, turn_noise)) };
    let mover = |p: Vec2, body: f64| Mover { pos: p, vel: Vec2::ZERO, body, player_type: me.player_type, effort: me.effort };
    // The worst target first, then the average, each capped: a covered
    // target earns nothing more.
    let value = |s: &[i32; 5]| -> f64 {
        let capped = s.map(|x| x.clamp(-4, GUARD_SLACK_CAP) as f64);
        capped.iter().copied().fold(f64::MAX, f64::min) + 0.25 * capped.iter().sum::<f64>() / 5.0
    };
    let consider = |depth: f64, back: f64, best: &mut Option<(f64, Guard)>| {
        if let Some(p) = at(depth, back) {
            let body = waiting_body(p);
            let s = slacks(&mover(p, body));
            let score = value(&s) - 0.1 * (depth - PREFERRED_DEPTH).abs() - 0.01 * (back - PREFERRED_BACK).abs();
            if best.as_ref().is_none_or(|(b, _)| score > *b) {
                *best = Some((score, Guard { ball, point: p, body, slack: s.iter().copied().min().unwrap_or(0) }));
            }
        }
    };
    let mut best: Option<(f64, Guard)> = None;
    let depth_of = |best: &Option<(f64, Guard)>| best.map_or(PREFERRED_DEPTH, |(_, g)| g.point.x + pitch::HALF_LENGTH);
    for depth in GUARD_DEPTHS {
        consider(depth, PREFERRED_BACK, &mut best);
    }
    let depth = depth_of(&best);
    let mut best_back = PREFERRED_BACK;
    let mut best_score = best.map_or(f64::MIN, |(s, _)| s);
    for back in GUARD_BACKS {
        consider(depth, back, &mut best);
        if best.is_some_and(|(s, _)| s > best_score) {
            best_score = best.map_or(f64::MIN, |(s, _)| s);
            best_back = back;
        }
    }
    for depth in GUARD_DEPTHS {
        consider(depth, best_back, &mut best);
    }
    // The waiting body: facing the ball, or side-on along the mouth
    // either way (then a forward and a back dash cover the posts); the
    // ball-facing stance on a tie.
    if let Some((_, g)) = best.as_mut() {
        let d = (ball - g.point).angle();
        let half = std::f64::consts::FRAC_PI_2;
        let mut top = f64::MIN;
        for b in [d, normalize_angle(d - half), normalize_angle(d + half), normalize_angle(d - half / 2.0), normalize_angle(d + half / 2.0)] {
            let v = value(&slacks(&mover(g.point, b)));
            if v > top + 1e-9 {
                top = v;
                g.body = b;
            }
        }
    }
    best.map_or_else(
        || {
            let point = Vec2::new(-pitch::HALF_LENGTH + 0.8, ball.y.clamp(-hw + 0.5, hw - 0.5));
            Guard { ball, point, body: waiting_body(point), slack: 0 }
        },
        |(_, g)| g,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use goalmine_core::Profile;

    fn setup() -> (Profile, ReachModel, Mover) {
        let profile = Profile::v19();
        let model = ReachModel::new(&profile, &[]);
        let me = Mover { pos: Vec2::new(-51.0, 0.0), vel: Vec2::ZERO, body: 0.0, player_type: 0, effort: 1.0 };
        (profile, model, me)
    }

    #[test]
    fn the_guard_point_stays_near_the_line_and_inside_the_posts() {
        let (profile, model, me) = setup();
        let hw = profile.server.goal_half_width();
        for d in [10.0, 15.0, 20.0, 25.0, 30.0, 45.0] {
            for a in [-50.0_f64, -25.0, 0.0, 25.0, 50.0] {
                let ball = OWN_GOAL + Vec2::polar(d, a.to_radians());
                let g = guard_point(&model, &profile.server, &me, ball, 0.95);
                let depth = g.point.x + pitch::HALF_LENGTH;
                assert!((0.5..=4.0).contains(&depth), "ball {ball:?}: depth {depth}");
                assert!(g.point.y.abs() < hw, "ball {ball:?}: {g:?}");
                // On the ball's side of the goal, never beyond it.
                assert!(g.point.y * ball.y >= -1e-9 && g.point.y.abs() <= ball.y.abs() + 1e-9, "ball {ball:?}: {g:?}");
            }
        }
    }

    #[test]
    fn from_25_m_the_guard_point_covers_every_target() {
        let (profile, model, me) = setup();
        for a in [-30.0_f64, 0.0, 30.0] {
            let ball = OWN_GOAL + Vec2::polar(25.0, a.to_radians());
            let g = guard_point(&model, &profile.server, &me, ball, 1.0);
            assert!(g.slack >= 0, "ball {ball:?}: {g:?}");
        }
    }

    #[test]
    fn the_catch_aims_at_the_ball_within_the_catch_area_and_angles() {
        let sp = Profile::v19().server;
        let me = Vec2::new(-50.0, 0.0);
        let ball = me + Vec2::polar(1.1, 0.5);
        let (dir, chance) = best_catch(&sp, 1.0, me, 0.0, ball).expect("catchable");
        assert!((dir - 0.5_f64.to_degrees()).abs() < 1e-9, "dir {dir}");
        assert_eq!(chance, sp.catch_probability);
        // Beyond the catch length straight ahead, the rectangle turned so its
        // far corner holds the ball: sure up to sqrt(1.2^2 + 0.5^2) = 1.30 m.
        assert_eq!(best_catch(&sp, 1.0, me, 0.0, me + Vec2::new(1.29, 0.0)).map(|c| c.1), Some(sp.catch_probability));
        assert_eq!(best_catch(&sp, 1.0, me, 0.0, me + Vec2::new(1.31, 0.0)), None);
        // Stretched (1.3): sure to 1.2 * 0.7 = 0.84 m, falling to 0 at 1.56 m
        // along the rectangle; at 1.2 m the turned rectangle holds the ball at
        // x = sqrt(1.2^2 - 0.5^2) = 1.091 m.
        let (_, part) = best_catch(&sp, 1.3, me, 0.0, me + Vec2::new(1.2, 0.0)).expect("catchable");
        let x = (1.44_f64 - 0.25).sqrt();
        assert!((part - sp.catch_probability * (1.56 - x) / (1.56 - 0.84)).abs() < 1e-3, "{part}");
        // Behind the shoulders: only within W/2 = 0.5 m of the body's centre line.
        assert!(best_catch(&sp, 1.0, me, 0.0, me + Vec2::new(-0.45, 1.0)).is_some());
        assert_eq!(best_catch(&sp, 1.0, me, 0.0, me + Vec2::new(-0.55, 1.0)), None);
        assert_eq!(best_catch(&sp, 1.0, me, 0.0, me - Vec2::new(1.0, 0.0)), None);
    }

    /// The server's test (rcss-physics 7): the catch direction clipped to the
    /// catch angles, the ball inside the L x W rectangle turned to it.
    /// `inset`: the ball at least that far inside the rectangle.
    fn server_catches(sp: &ServerParams, me: Vec2, body: f64, ball: Vec2, dir_deg: f64, inset: f64) -> bool {
        let dir = dir_deg.clamp(sp.min_catch_angle, sp.max_catch_angle).to_radians();
        let rel = (ball - me).rotate(-(body + dir));
        rel.x >= inset && rel.x <= sp.catchable_area_l - inset && rel.y.abs() <= sp.catchable_area_w / 2.0 - inset
    }

    #[test]
    fn every_ball_some_catch_direction_covers_is_caught_and_no_other() {
        let sp = Profile::v19().server;
        let me = Vec2::new(-50.0, 3.0);
        let mut caught = 0;
        for body_deg in [0.0_f64, 37.0, -120.0, 180.0] {
            let body = body_deg.to_radians();
            for i in -16..=16 {
                for j in -16..=16 {
                    let ball = me + Vec2::new(i as f64 * 0.0875, j as f64 * 0.0875);
                    // Some direction covers it 1 mm inside, by a scan of the catch angles (0.05 deg steps).
                    let coverable = (0..=3600).any(|s| server_catches(&sp, me, body, ball, -90.0 + s as f64 * 0.05, 1e-3));
                    match best_catch(&sp, 1.0, me, body, ball) {
                        Some((dir, _)) => {
                            assert!(server_catches(&sp, me, body, ball, dir, 0.0), "body {body_deg} ball {ball:?}: dir {dir} misses");
                            caught += 1;
                        }
                        None => assert!(!coverable, "body {body_deg} ball {ball:?}: a direction covers it"),
                    }
                }
            }
        }
        assert!(caught > 1000, "{caught}");
    }
}
