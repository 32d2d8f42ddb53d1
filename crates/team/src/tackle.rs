//! Tackling: winning the ball off an opponent who controls it, by the
//! server's tackle rule (rcss-physics.md 6.2).
//!
//! A tackle reaches farther than a kick (`tackle_dist` ahead of the body,
//! `tackle_width` to the side) but may fail, and it freezes the tackler for
//! `tackle_cycles` whatever happens. A defender therefore tackles only when
//! the ball is not kickable for it, an opponent is about to play it, and the
//! chance of success is high.
//!
//! Like helios-base's basic tackle, a defender without a card fouls on purpose
//! (`(tackle DIR on)`) outside its own penalty area, here only where a fair
//! tackle is unlikely to win the ball: a foul succeeds more often (`foul_exponent` 10 against
//! `tackle_exponent` 6) and freezes the fouled player, at the price of a free
//! kick (or a card, when it charges) if the referee sees it
//! (`foul_detect_probability`). HELIOS tackles so in 32 of the 42 tackles of
//! the first shared rcssserver-19 log, and 13 of them were called.

use crate::team::Team;
use goalmine_core::{math, normalize_angle, pitch, state, BodyCommand, PlayerId, ServerParams, Vec2};
use goalmine_engine::Observation;
use std::f64::consts::PI;

/// Least success probability at which a defender tackles an opponent who
/// controls the ball.
const MIN_SUCCESS: f64 = 0.8;

/// Least success probability when the opponent is in a shooting position:
/// a failed tackle costs less than a shot.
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
        // An opponent controls the ball, or gets to it before any of us.
        let contested = s.opp_can_kick;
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
        let aim = self.clear_direction();
        let arg = if obs.profile.rules.tackle_by_direction {
            // Prefer the clearing direction, but not at the price of most of
            // the power, and keep the ball on the field.
            let mut best = (f64::MIN, 0.0);
            for i in -8..=8 {
                let dir = i as f64 * PI / 16.0;
                let abs = me.body + dir;
                let power = direction_power(sp, dir);
                let forward = math::cos(normalize_angle(abs - aim));
                let travel = power * sp.max_tackle_power * sp.tackle_power_rate / (1.0 - sp.ball_decay);
                let end = s.ball + Vec2::polar(travel, abs);
                let out = end.y.abs() > pitch::HALF_WIDTH || end.x.abs() > pitch::HALF_LENGTH;
                let score = power * (0.4 + 0.6 * forward) - if out { 0.5 } else { 0.0 };
                if score > best.0 {
                    best = (score, dir);
                }
            }
            best.1.to_degrees()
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
