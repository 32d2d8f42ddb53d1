//! Set pieces: kick-off, kick-in, free kick, corner, goal kick, indirect
//! free kick (drop balls resume play at once). Our kicker walks up, waits for
//! the mates to spread, then passes or kicks long; it never touches the ball
//! again after dashing until someone else has (the free-kick fault). In the
//! opponents' set pieces everyone keeps the distance the referee demands.

use crate::field::PassRules;
use crate::formation;
use crate::situation::SetPiece;
use crate::team::Team;
use goalmine_core::{pitch, BodyCommand, Vec2};
use goalmine_engine::Observation;

impl Team {
    pub(crate) fn kick_off(&mut self, obs: &Observation<'_>, k: usize, ours: bool) -> Option<BodyCommand> {
        // Number 10 kicks off; without it, the field player nearest the ball
        // (a kick-off has no time limit: someone must take it).
        let s = &self.sit;
        let taker = if s.pl[9].enabled {
            Some(9)
        } else {
            (1..11).filter(|&j| s.pl[j].enabled).min_by(|&a, &b| s.pl[a].pos.dist(s.ball).total_cmp(&s.pl[b].pos.dist(s.ball)))
        };
        if ours && taker == Some(k) {
            if self.sit.mate_kickable[k] {
                if self.mode_age() < 3 {
                    return None;
                }
                // The first touch: a short pass back to the central midfielder.
                let target = if self.sit.pl[6].enabled { self.sit.pl[6].pos } else { Vec2::new(-12.0, 0.0) };
                let speed = (1.0 + self.sit.ball.dist(target) * (1.0 - obs.profile.server.ball_decay)).min(2.2);
                let cmd = self.kick_cmd(obs, k, target, speed, true, true).map(|c| c.0);
                self.took_set_piece(k);
                return cmd;
            }
            let power = self.dash_power(obs, k, 60.0, true);
            return self.go_to(obs, k, self.sit.ball, power, 0.6);
        }
        if k == 0 {
            return self.goalie_position(obs, k);
        }
        self.face(k, self.sit.ball, 20.0)
    }

    pub(crate) fn set_piece(&mut self, obs: &Observation<'_>, k: usize, kind: SetPiece, ours: bool) -> Option<BodyCommand> {
        if !ours {
            return self.reposition(obs, k, pitch::CENTER_CIRCLE_R + 1.0);
        }
        if kind == SetPiece::FreeKick && k == 0 && self.holds_ball(obs, k) {
            return self.goalie_distribute(obs, k);
        }
        let kicker = self.set_kicker(kind);
        if kicker == Some(k) {
            return self.take_set_piece(obs, k, kind);
        }
        if kicker == Some(0) {
            if let Some(spot) = formation::build_up(k as u8 + 1) {
                let dist = self.sit.pl[k].pos.dist(spot);
                let power = self.dash_power(obs, k, if dist > 6.0 { 80.0 } else { 40.0 }, false);
                return self.go_to(obs, k, spot, power, 1.0).or_else(|| self.face(k, self.sit.ball, 30.0));
            }
        }
        self.reposition(obs, k, 0.0)
    }

    /// The mate who takes our set piece, chosen once per set piece: the goalie
    /// for goal kicks (and after its catch), else the nearest field player.
    fn set_kicker(&mut self, kind: SetPiece) -> Option<usize> {
        if let Some(k) = self.mem.set_kicker {
            return Some(k);
        }
        let s = &self.sit;
        let goalie_takes = kind == SetPiece::GoalKick || (kind == SetPiece::FreeKick && s.pl[0].pos.dist(s.ball) < 0.6);
        let chosen = if goalie_takes && s.pl[0].enabled {
            Some(0)
        } else {
            (1..11)
                .filter(|&j| s.pl[j].enabled)
                .min_by(|&a, &b| s.pl[a].pos.dist(s.ball).total_cmp(&s.pl[b].pos.dist(s.ball)))
        };
        self.mem.set_kicker = chosen;
        chosen
    }

    fn take_set_piece(&mut self, obs: &Observation<'_>, k: usize, kind: SetPiece) -> Option<BodyCommand> {
        let sp = &obs.profile.server;
        let ball = self.sit.ball;
        if !self.sit.mate_kickable[k] {
            let power = self.dash_power(obs, k, 100.0, true);
            let ka = self.ptype(obs, k).kickable_area(sp);
            return self.go_to(obs, k, ball, power, ka * 0.6).or_else(|| self.face(k, ball, 20.0));
        }
        let wait = match kind {
            SetPiece::GoalKick => 8,
            SetPiece::Corner => 14,
            _ => 10,
        };
        let limit = (sp.drop_ball_time.max(20) as u64).saturating_sub(10);
        if self.mode_age() < wait.min(limit) {
            return self.face(k, Vec2::new(pitch::HALF_LENGTH, 0.0), 30.0);
        }
        let offside = matches!(kind, SetPiece::FreeKick | SetPiece::Indirect);
        let min_x = if kind == SetPiece::GoalKick { -pitch::HALF_LENGTH + pitch::PENALTY_AREA_LENGTH + 2.0 } else { -pitch::HALF_LENGTH };
        let rules = PassRules { margin: self.skill.pass_margin - 0.5, offside, min_x, allow_two: true };
        let cmd = if let Some(p) = self.best_pass(obs, k, rules) {
            self.stats.passes += 1;
            self.kick_cmd(obs, k, p.target, p.speed, true, true).map(|c| c.0)
        } else if kind == SetPiece::Corner {
            let target = Vec2::new(pitch::HALF_LENGTH - 10.0, 0.0);
            let speed = (1.0 + ball.dist(target) * (1.0 - sp.ball_decay)).min(sp.ball_speed_max);
            self.kick_cmd(obs, k, target, speed, true, true).map(|c| c.0)
        } else {
            self.clear(obs, k)
        };
        if cmd.is_some() {
            self.took_set_piece(k);
        }
        cmd
    }

    /// Back to the formation spot for the current ball, at least `keep_away`
    /// from the ball (the opponents' set pieces); the goalie to its own spot.
    pub(crate) fn reposition(&mut self, obs: &Observation<'_>, k: usize, keep_away: f64) -> Option<BodyCommand> {
        if k == 0 {
            return self.goalie_position(obs, k);
        }
        let s = &self.sit;
        let ball = s.ball;
        let mut target = formation::home(k as u8 + 1, ball, s.offside_line.max(ball.x), self.sit.mode_is_our_set_piece());
        if keep_away > 0.0 {
            let d = target - ball;
            if d.norm() < keep_away {
                let dir = if d.norm() > 1e-6 { d / d.norm() } else { Vec2::new(-1.0, 0.0) };
                target = ball + dir * keep_away;
            }
        }
        let dist = s.pl[k].pos.dist(target);
        let power = self.dash_power(obs, k, if dist > 8.0 { 70.0 } else { 40.0 }, false);
        self.go_to(obs, k, target, power, 1.0).or_else(|| self.face(k, ball, 30.0))
    }
}
