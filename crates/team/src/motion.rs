//! Moving and kicking: go to a point with the dash/turn model, face a
//! point, spend stamina by the team's policy, and turn a kick plan into a
//! kick command with the team's decision noise.

use crate::kick::{self, KickAction, KickState};
use crate::team::Team;
use goalmine_core::{math, normalize_angle, BodyCommand, PlayerType, Vec2};
use goalmine_engine::Observation;

impl Team {
    pub(crate) fn ptype<'o>(&self, obs: &Observation<'o>, k: usize) -> &'o PlayerType {
        let t = self.sit.pl[k].player_type;
        u16::try_from(t)
            .ok()
            .and_then(|id| goalmine_core::player_type_of(obs.player_types, id))
            .unwrap_or(&obs.player_types[t.min(obs.player_types.len().saturating_sub(1))])
    }

    /// The dash power the stamina policy allows: below the threshold, only
    /// what recovery sustains, unless the ball is at stake (`urgent`); never
    /// into the last few hundred points of stamina.
    pub(crate) fn dash_power(&self, obs: &Observation<'_>, k: usize, desired: f64, urgent: bool) -> f64 {
        let sp = &obs.profile.server;
        let me = &self.sit.pl[k];
        let pt = self.ptype(obs, k);
        let sustain = pt.stamina_inc_max * me.recovery;
        let low = me.stamina < self.skill.stamina_threshold * sp.stamina_max;
        let empty = me.stamina < 0.08 * sp.stamina_max;
        let power = if (low && !urgent) || empty { desired.min(sustain) } else { desired };
        power.clamp(0.0, sp.max_dash_power)
    }

    /// Turn to face `point` if more than `tolerance_deg` off; None when facing it.
    pub(crate) fn face(&self, k: usize, point: Vec2, tolerance_deg: f64) -> Option<BodyCommand> {
        let me = &self.sit.pl[k];
        let diff = normalize_angle((point - me.pos).angle() - me.body).to_degrees();
        (diff.abs() > tolerance_deg).then_some(BodyCommand::Turn { moment: diff })
    }

    /// One step towards `target`: turn if the body points too far off
    /// (the moment compensates the turn inertia), dash otherwise. None when
    /// within `tolerance`.
    pub(crate) fn go_to(&self, obs: &Observation<'_>, k: usize, target: Vec2, power: f64, tolerance: f64) -> Option<BodyCommand> {
        let me = &self.sit.pl[k];
        let pt = self.ptype(obs, k);
        let next = me.pos + me.vel;
        let to = target - next;
        let dist = to.norm();
        if dist <= tolerance && me.pos.dist(target) <= tolerance * 1.5 {
            return None;
        }
        let diff = normalize_angle(to.angle() - me.body);
        let allowed = if dist < 1e-6 { std::f64::consts::PI } else { math::asin((tolerance / dist).min(1.0)).max(0.14) };
        if diff.abs() > allowed {
            // Far behind and close: a back dash is cheaper than turning round (v13+ only
            // has dash directions; the old server allows negative power).
            let speed = me.vel.norm();
            let moment = (diff.to_degrees() * (1.0 + pt.inertia_moment * speed)).clamp(-180.0, 180.0);
            return Some(BodyCommand::Turn { moment });
        }
        let power = power.max(0.0);
        (power > 0.0).then_some(BodyCommand::Dash { power, dir: 0.0 })
    }

    /// The kick state of mate `k` in own coordinates.
    pub(crate) fn kick_state(&self, k: usize) -> KickState {
        let me = &self.sit.pl[k];
        KickState { me_pos: me.pos, me_vel: me.vel, me_body: me.body, ball_pos: self.sit.ball, ball_vel: self.sit.ball_vel }
    }

    /// A kick towards `target` (own coordinates) at `speed`, with the team's
    /// direction noise when `noisy`.
    pub(crate) fn kick_cmd(
        &mut self,
        obs: &Observation<'_>,
        k: usize,
        target: Vec2,
        speed: f64,
        allow_two: bool,
        noisy: bool,
    ) -> Option<(BodyCommand, KickAction)> {
        let sp = &obs.profile.server;
        let pt = self.ptype(obs, k);
        let state = self.kick_state(k);
        let act = kick::kick_to(sp, pt, &state, target, speed, allow_two)?;
        let noise = if noisy && act.final_kick { self.kick_noise_deg() } else { 0.0 };
        Some((BodyCommand::Kick { power: act.power, dir: normalize_angle((act.dir_deg + noise).to_radians()).to_degrees() }, act))
    }
}
