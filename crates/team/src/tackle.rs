//! Tackling: winning the ball off an opponent who controls it, or, near our
//! goal, one an opponent gets to first, by the server's tackle rule
//! (rcss-physics.md 6.2).
//!
//! A tackle reaches farther than a kick (`tackle_dist` ahead of the body,
//! `tackle_width` to the side) but may fail, and it freezes the tackler for
//! `tackle_cycles` whatever happens. A defender therefore tackles only when
//! the ball is not kickable for it, an opponent is about to play it (controls
//! it, or, near our goal, gets to it first), and the chance of success is high.
//!
//! Like helios-base's basic tackle, a defender without a card fouls on purpose
//! (`(tackle DIR on)`) outside its own penalty area, here only where a fair
//! tackle is unlikely to win the ball: a foul succeeds more often (`foul_exponent` 10 against
//! `tackle_exponent` 6) and freezes the fouled player, at the price of a free
//! kick (or a card, when it charges) if the referee sees it
//! (`foul_detect_probability`). HELIOS tackles so in 32 of the 42 tackles of
//! the first shared rcssserver-19 log, and 13 of them were called.
//!
//! The tackle's direction (v19 tackles by direction) is where the ball is
//! safest: a mate first by a margin, else, in our defensive third, out of
//! the pitch before any opponent gets it, else as late as possible for the
//! opponents, and never towards our own goal. In the nine shared real logs
//! 27 of the 28 corners follow a defender's tackle that wins the ball near
//! its goal line and sends it out (`scripts/corner_origins.py`, BENCHMARKS.md
//! "Corners"); the old choice (upfield, never out) left the engine 0.3.

use crate::field::first_opponent;
use crate::reach::{ReachModel, MAX_CYCLES};
use crate::situation::{Situation, PATH};
use crate::team::Team;
use goalmine_core::{math, normalize_angle, pitch, state, BodyCommand, PlayerId, ServerParams, Vec2};
use goalmine_engine::Observation;
use std::f64::consts::PI;

/// How far (m) around our penalty area a defender tackles a ball the
/// opponents are about to get, before any of them controls it, as
/// helios-base's defenders do in their danger area: a cross or a loose ball
/// an attacker is running onto is put out of play or to a mate rather than
/// left to him. Real defenders make 9.8 tackles a match within 16.5 m of
/// their goal line (of controlled and loose balls), 2.7 of them sending the
/// ball over it for a corner (16 of the 28 real corners are tackled
/// crosses); the engine's, tackling only a controlled ball, made 4.1 and
/// 0.55, now 8.8 and 1.7 (strong against elite, `scripts/corner_origins.py`).
const DANGER_AREA_MARGIN: f64 = 2.0;

/// Least success probability at which a defender tackles (an opponent who
/// controls the ball, or a loose ball one gets to first near our goal).
const MIN_SUCCESS: f64 = 0.8;

/// Least success probability when the ball is in shooting range of our
/// goal: a failed tackle costs less than the shot, or the cross met, that
/// it may prevent.
const MIN_SUCCESS_NEAR_GOAL: f64 = 0.5;

/// The server's chance that a tackle succeeds, with the ball at `rel` in the
/// tackler's body frame (x ahead, y to the left): 1 - ((|x|/D)^e + (|y|/W)^e),
/// where D is `tackle_dist` ahead and `tackle_back_dist` behind. A plain
/// tackle uses e = `tackle_exponent`, an intentional foul on a player who
/// controls the ball `foul_exponent`.
pub(crate) fn success_probability(sp: &ServerParams, rel: Vec2, foul: bool) -> f64 {
    let reach = if rel.x > 0.0 { sp.tackle_dist } else { sp.tackle_back_dist };
    if reach <= 0.0 || sp.tackle_width <= 0.0 {
        return 0.0;
    }
    let e = if foul { sp.foul_exponent } else { sp.tackle_exponent };
    let fail = math::powf(rel.x.abs() / reach, e) + math::powf(rel.y.abs() / sp.tackle_width, e);
    (1.0 - fail).max(0.0)
}

/// Effective tackle power (share of `max_tackle_power`) for a tackle
/// `dir` (rad, relative to the body) when the argument is a direction.
fn direction_power(sp: &ServerParams, dir: f64) -> f64 {
    let max = sp.max_tackle_power.max(1e-9);
    (sp.max_back_tackle_power + (sp.max_tackle_power - sp.max_back_tackle_power) * (1.0 - dir.abs() / PI)) / max
}

impl Team {
    /// A tackle for mate `k`, if an opponent is about to play the ball, we
    /// cannot kick it, and the tackle is likely to win it.
    pub(crate) fn tackle(&mut self, obs: &Observation<'_>, k: usize) -> Option<BodyCommand> {
        let s = &self.sit;
        if s.mate_kickable[k] || s.mate_kickable.iter().enumerate().any(|(j, &b)| b && j != k && !self.barred(j)) {
            return None;
        }
        // An opponent controls the ball, or, in and around our area, gets to
        // it no later than any of our field players and before our goalie
        // (the reach cycles of the team's view, as the chase uses).
        let danger = pitch::in_penalty_area(s.ball, -1.0, DANGER_AREA_MARGIN) && s.opp_t <= s.our_t && s.opp_t < s.goalie_t;
        let contested = s.opp_can_kick || danger;
        if !contested {
            return None;
        }
        let sp = &obs.profile.server;
        let me = s.pl[k];
        // The ball where the tackle meets it: commands act before the ball moves.
        let rel = (s.ball - me.pos).rotate(-me.body);
        let plain = success_probability(sp, rel, false);
        // A foul only where a free kick costs little, and not by a player the
        // referee has booked already (a second yellow is a red).
        let booked = obs.frame.player(PlayerId::new(obs.me.side, k as u8 + 1)).has(state::YELLOW_CARD);
        let may_foul = obs.profile.rules.fouls && s.opp_can_kick && !booked && !pitch::in_penalty_area(s.ball, -1.0, 0.5);
        let by_foul = if may_foul { success_probability(sp, rel, true) } else { 0.0 };
        let near_goal = s.ball.dist(Vec2::new(-pitch::HALF_LENGTH, 0.0)) < 25.0;
        let least = if near_goal { MIN_SUCCESS_NEAR_GOAL } else { MIN_SUCCESS };
        // The foul only where a fair tackle would not do.
        let foul = plain < least && by_foul >= least;
        if plain < least && !foul {
            return None;
        }
        let arg = if obs.profile.rules.tackle_by_direction {
            self.tackle_direction(sp, k).to_degrees()
        } else {
            // v11: a power along the body; backwards if the body faces our goal.
            if math::cos(me.body) >= -0.2 {
                sp.max_tackle_power
            } else {
                -sp.max_tackle_power
            }
        };
        Some(BodyCommand::Tackle { power_or_dir: arg, foul })
    }
}

/// The width (rad, a Gaussian's sigma) of the cone around the line to our
/// goal that a tackled ball should stay out of: a ball played towards our
/// own goal from a tackle is a ball given to the attackers at its mouth.
const GOAL_ANGLE_SIGMA: f64 = 40.0 * PI / 180.0;

/// The share of a safe ball's value kept by a ball that goes out of play
/// before any opponent reaches it, in our defensive third: a corner or a
/// throw-in concedes a set piece, but not the ball at our goal. Below a
/// ball a mate collects (1), above a ball an opponent collects late.
const OUT_VALUE_DEFENDING: f64 = 0.75;

/// The same farther upfield, where a ball out of play is only the ball
/// given away: no better than one an opponent reaches in about 7 cycles.
const OUT_VALUE_UPFIELD: f64 = 0.35;

/// Cycles by which a mate must beat every opponent to the tackled ball for
/// it to count as ours (the passes' margin: a model of the opponents'
/// running is not their running).
const MATE_MARGIN: u32 = 2;

/// x (m, own coordinates) behind which a tackle is in our defensive third.
const DEFENSIVE_THIRD_X: f64 = -pitch::HALF_LENGTH / 3.0;

/// Cycles (sigma) over which a ball an opponent collects grows safer: one
/// he reaches at once is the ball given back under our goal, one he
/// reaches in 10 cycles or more lets the defence re-form.
const OPP_REACH_SIGMA: f64 = 6.0;

/// What a tackle that sends the ball on `path` is worth, in [0, 1]: the
/// first to reach it (a mate, nobody before it leaves the pitch, an
/// opponent and how late), times how far its course is from the line to
/// our goal. None for a ball into our goal or past a post within 3 m.
fn tackle_value(sp: &ServerParams, model: &ReachModel, s: &Situation, path: &[Vec2], me: usize) -> Option<f64> {
    let end = *path.last()?;
    let start = path[0];
    let line = -pitch::HALF_LENGTH;
    if end.x < line {
        let y = start.y + (end.y - start.y) * (line - start.x) / (end.x - start.x).min(-1e-9);
        if y.abs() < sp.goal_half_width() + 3.0 {
            return None;
        }
    }
    let out = end.x.abs() > pitch::HALF_LENGTH || end.y.abs() > pitch::HALF_WIDTH;
    let horizon = path.len().saturating_sub(1).min(MAX_CYCLES);
    let opp = first_opponent(model, s, path, horizon, 0).map(|(t, _)| t);
    let mate = (0..11)
        .filter(|&j| j != me && s.pl[j].enabled)
        .filter_map(|j| {
            let m = s.pl[j].mover();
            let from = model.inertia_point(&m);
            let radius = model.motion(s.pl[j].player_type).kickable_area;
            (1..=horizon).find(|&t| model.can_reach(&m, from, path[t], radius, t)).map(|t| t as u32)
        })
        .min();
    let first = match (mate, opp) {
        (Some(m), Some(o)) if m + MATE_MARGIN <= o => 1.0,
        // A mate only just first: a race at our goal, worth a ball out.
        (Some(m), Some(o)) if m < o => OUT_VALUE_DEFENDING.min(0.5),
        (Some(_), None) => 1.0,
        (_, Some(o)) => 0.7 * (1.0 - math::exp(-(o as f64) * (o as f64) / (2.0 * OPP_REACH_SIGMA * OPP_REACH_SIGMA))),
        (None, None) if out && start.x < DEFENSIVE_THIRD_X => OUT_VALUE_DEFENDING,
        (None, None) if out => OUT_VALUE_UPFIELD,
        // The ball stops on the pitch out of everyone's reach in the
        // horizon: a race to come.
        (None, None) => 0.5,
    };
    let to_goal = (Vec2::new(line, 0.0) - start).angle();
    let moving = (end - start).angle();
    let off = normalize_angle(moving - to_goal).abs();
    let away = 1.0 - math::exp(-off * off / (2.0 * GOAL_ANGLE_SIGMA * GOAL_ANGLE_SIGMA));
    Some(first * away)
}

impl Team {
    /// The tackle direction (rad, relative to the body) for mate `k` (v19's
    /// tackle by direction): where the ball is safest from the opponents.
    /// Like helios-base's tackle, a ball that leaves the pitch before any
    /// opponent gets it is a safe ball (the tackles that win the ball near
    /// our goal line are where real corners come from: 27 of the 28 in the
    /// shared logs), a ball towards our own goal is not, and a ball a mate
    /// collects first is best.
    fn tackle_direction(&self, sp: &ServerParams, k: usize) -> f64 {
        let s = &self.sit;
        let me = s.pl[k];
        let Some(model) = self.model.as_ref() else { return 0.0 };
        // The server's tackle: the power falls from ahead to behind, and with
        // the ball's angle off the body.
        let ball_off = normalize_angle((s.ball - me.pos).angle() - me.body).abs();
        let mut path = [Vec2::ZERO; PATH];
        let mut best = (f64::MIN, 0.0);
        for i in -12..=12 {
            let dir = i as f64 * PI / 16.0;
            let accel = direction_power(sp, dir) * sp.max_tackle_power * sp.tackle_power_rate * (1.0 - 0.5 * ball_off / PI);
            let vel = (s.ball_vel + Vec2::polar(accel.min(sp.ball_accel_max), me.body + dir)).clamp_norm(sp.ball_speed_max);
            let n = model.ball_path(s.ball, vel, Vec2::new(pitch::HALF_LENGTH, pitch::HALF_WIDTH), &mut path);
            let Some(value) = tackle_value(sp, model, s, &path[..n], k) else { continue };
            // Ties (e.g. every direction safe) go to the stronger, straighter tackle.
            let score = value + 0.01 * direction_power(sp, dir);
            if score > best.0 {
                best = (score, dir);
            }
        }
        best.1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use goalmine_core::Profile;

    #[test]
    fn success_follows_the_server_rule() {
        let sp = Profile::v19().server;
        // Right in front at half the tackle distance: 1 - 0.5^6.
        assert!((success_probability(&sp, Vec2::new(1.0, 0.0), false) - (1.0 - 0.015625)).abs() < 1e-12);
        // At the edge of the tackle distance or the width: no chance.
        assert_eq!(success_probability(&sp, Vec2::new(2.0, 0.0), false), 0.0);
        assert_eq!(success_probability(&sp, Vec2::new(0.5, 1.25), false), 0.0);
        // Behind the body with tackle_back_dist 0 (v19): always fails.
        assert_eq!(success_probability(&sp, Vec2::new(-0.1, 0.0), false), 0.0);
        // v11 reaches 0.5 m behind: (0.25/0.5)^6 + (0.5/1.0)^6 = 2/64.
        // An intentional foul: the same place with foul_exponent 10, 1 - 0.5^10.
        assert!((success_probability(&sp, Vec2::new(1.0, 0.0), true) - (1.0 - 0.5f64.powi(10))).abs() < 1e-12);
        let v11 = Profile::v11().server;
        assert!((success_probability(&v11, Vec2::new(-0.25, 0.5), false) - (1.0 - 2.0 / 64.0)).abs() < 1e-12);
    }

    #[test]
    fn direction_power_is_full_ahead_and_back_power_behind() {
        let sp = Profile::v19().server;
        assert!((direction_power(&sp, 0.0) - 1.0).abs() < 1e-12);
        assert!((direction_power(&sp, PI / 2.0) - 0.5).abs() < 1e-12);
        assert!(direction_power(&sp, PI).abs() < 1e-12);
    }
}
