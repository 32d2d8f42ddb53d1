//! The kick skill: sends the ball towards a target at a desired speed with
//! the kick power rate model of rcss-physics.md section 6.1, in one kick when
//! the ball's position allows it, otherwise in two ("smart kick"): a first
//! kick puts the ball where the second can reach the speed.
//!
//! Rotation invariant: positions, velocities and the body angle may be in
//! any frame (global, or a team's own), as long as they share it. Kick
//! directions come out relative to the body, as the protocol wants them.

use goalmine_core::{normalize_angle, PlayerType, ServerParams, Vec2};
use std::f64::consts::PI;

/// The kicker and the ball, in one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KickState {
    pub me_pos: Vec2,
    /// The player's velocity as a frame reports it (it moves the player next step).
    pub me_vel: Vec2,
    /// Body direction (rad).
    pub me_body: f64,
    pub ball_pos: Vec2,
    /// The ball's velocity as a frame reports it.
    pub ball_vel: Vec2,
}

/// One kick command and what it should do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KickAction {
    /// Kick power in [0, maxpower].
    pub power: f64,
    /// Kick direction relative to the body (deg).
    pub dir_deg: f64,
    /// The ball velocity expected just after this kick (noise-free).
    pub ball_vel: Vec2,
    /// True if this kick is the one that sends the ball on its way; false for
    /// the first kick of a two-kick plan.
    pub final_kick: bool,
}

/// The effective-power factor of a ball at `ball` for a player at `me`
/// facing `body` (1 straight ahead touching, 0.5 at the edge behind).
pub fn kick_factor(sp: &ServerParams, pt: &PlayerType, me: Vec2, body: f64, ball: Vec2) -> f64 {
    let to = ball - me;
    let dir_diff = normalize_angle(to.angle() - body).abs();
    let gap = (to.norm() - pt.player_size - sp.ball_size).max(0.0);
    (1.0 - 0.25 * dir_diff / PI - 0.25 * gap / pt.kickable_margin).max(0.0)
}

/// Largest acceleration one kick can give a ball at `ball` (m/cycle).
pub fn max_accel(sp: &ServerParams, pt: &PlayerType, me: Vec2, body: f64, ball: Vec2) -> f64 {
    (sp.maxpower * pt.kick_power_rate * kick_factor(sp, pt, me, body, ball)).min(sp.ball_accel_max)
}

/// The largest speed a ball with velocity `w` can get along unit `e` from an
/// acceleration of at most `a`; None if not even the direction is reachable.
fn best_speed_along(w: Vec2, e: Vec2, a: f64) -> Option<f64> {
    let ew = e.dot(w);
    let disc = ew * ew - w.norm_sq() + a * a;
    (disc >= 0.0).then(|| ew + disc.sqrt()).filter(|s| *s > 0.0)
}

/// Least distance (m) from the shooter to the nearest opponent at which a
/// shot may take two kicks (one to place the ball, one to strike it): a
/// nearer opponent could tackle the ball in between, so the shooter strikes
/// with the best single kick. The team's shot and the reach policy's plan
/// both read it, so that the policy weighs the kick the shooter will take.
pub const TWO_KICK_SHOT_ROOM: f64 = 3.0;

/// The fastest one-kick speed towards `dir` (rad) from the current state.
pub fn max_speed_toward(sp: &ServerParams, pt: &PlayerType, s: &KickState, dir: f64) -> f64 {
    let a = max_accel(sp, pt, s.me_pos, s.me_body, s.ball_pos);
    best_speed_along(s.ball_vel, Vec2::polar(1.0, dir), a).unwrap_or(0.0).min(sp.ball_speed_max)
}

/// One kick giving the ball velocity `v` (before the speed cap), if reachable.
fn single(sp: &ServerParams, pt: &PlayerType, s: &KickState, v: Vec2) -> Option<KickAction> {
    let factor = kick_factor(sp, pt, s.me_pos, s.me_body, s.ball_pos);
    let rate = pt.kick_power_rate * factor;
    if rate <= 0.0 {
        return None;
    }
    let a = v - s.ball_vel;
    let need = a.norm();
    if need > sp.ball_accel_max + 1e-9 || need / rate > sp.maxpower + 1e-9 {
        return None;
    }
    Some(KickAction {
        power: (need / rate).min(sp.maxpower),
        dir_deg: normalize_angle(a.angle() - s.me_body).to_degrees(),
        ball_vel: v.clamp_norm(sp.ball_speed_max),
        final_kick: true,
    })
}

/// The kick command that sends the ball towards `target` at `speed` (the
/// ball's speed just after the kick), or the first of two kicks when one
/// cannot reach that speed and two can do better. `allow_two` false (an
/// opponent is close) takes the best single kick. None if the ball is not
/// kickable or no kick moves it towards the target.
pub fn kick_to(
    sp: &ServerParams,
    pt: &PlayerType,
    s: &KickState,
    target: Vec2,
    speed: f64,
    allow_two: bool,
) -> Option<KickAction> {
    if s.me_pos.dist(s.ball_pos) > pt.kickable_area(sp) {
        return None;
    }
    let speed = speed.clamp(0.0, sp.ball_speed_max);
    let dir = (target - s.ball_pos).angle();
    let e = Vec2::polar(1.0, dir);
    if let Some(k) = single(sp, pt, s, e * speed) {
        return Some(k);
    }
    let one = max_speed_toward(sp, pt, s, dir);
    if allow_two && one < speed - 0.05 {
        if let Some((first, two)) = best_preparation(sp, pt, s, target, speed) {
            if two > one + 0.1 {
                return Some(first);
            }
        }
    }
    if one > 0.05 {
        return single(sp, pt, s, e * (one - 1e-9)).or_else(|| single(sp, pt, s, e * (one * 0.98)));
    }
    // Not even the direction is reachable in one kick: stop the ball (or get
    // as close to stopping it as one kick can) and try again next cycle.
    stop_ball(sp, pt, s)
}

/// A kick that cancels as much of the ball's velocity as possible.
pub fn stop_ball(sp: &ServerParams, pt: &PlayerType, s: &KickState) -> Option<KickAction> {
    let factor = kick_factor(sp, pt, s.me_pos, s.me_body, s.ball_pos);
    let rate = pt.kick_power_rate * factor;
    let speed = s.ball_vel.norm();
    if rate <= 0.0 || speed < 1e-6 {
        return None;
    }
    let a = (speed).min(sp.maxpower * rate).min(sp.ball_accel_max);
    let accel = s.ball_vel * (-a / speed);
    Some(KickAction {
        power: a / rate,
        dir_deg: normalize_angle(accel.angle() - s.me_body).to_degrees(),
        ball_vel: s.ball_vel + accel,
        final_kick: false,
    })
}

/// The best first kick of a two-kick plan and the speed the second kick can
/// then reach: the ball is put at one of a few spots around the player's
/// next position, where it stays kickable and the second kick is strong.
fn best_preparation(sp: &ServerParams, pt: &PlayerType, s: &KickState, target: Vec2, speed: f64) -> Option<(KickAction, f64)> {
    let me_next = s.me_pos + s.me_vel;
    let ka = pt.kickable_area(sp);
    let min_r = pt.player_size + sp.ball_size + 0.08;
    let mut best: Option<(KickAction, f64)> = None;
    const ANGLES: [f64; 9] = [0.0, 0.4, -0.4, 0.8, -0.8, 1.3, -1.3, 2.0, -2.0];
    for &r_share in &[0.15, 0.4, 0.65] {
        let r = min_r + (ka - min_r) * r_share;
        for &off in &ANGLES {
            let q = me_next + Vec2::polar(r, s.me_body + off);
            let u = q - s.ball_pos;
            if u.norm() > sp.ball_speed_max {
                continue;
            }
            let Some(first) = single(sp, pt, s, u) else { continue };
            // The second kick, from q, with the player at me_next.
            let w = u * sp.ball_decay;
            let a2 = max_accel(sp, pt, me_next, s.me_body, q);
            let e2 = Vec2::polar(1.0, (target - q).angle());
            let Some(two) = best_speed_along(w, e2, a2) else { continue };
            let two = two.min(sp.ball_speed_max).min(speed);
            if best.as_ref().is_none_or(|b| two > b.1 + 1e-9) {
                best = Some((KickAction { final_kick: false, ..first }, two));
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rest_state(ball: Vec2) -> KickState {
        KickState { me_pos: Vec2::ZERO, me_vel: Vec2::ZERO, me_body: 0.0, ball_pos: ball, ball_vel: Vec2::ZERO }
    }

    #[test]
    fn one_kick_from_a_touching_ball_reaches_2_7() {
        let sp = ServerParams::default();
        let pt = PlayerType::default_of(&sp);
        let s = rest_state(Vec2::new(0.385, 0.0));
        let k = kick_to(&sp, &pt, &s, Vec2::new(20.0, 0.385), 2.7, true).unwrap();
        assert!(k.final_kick);
        assert!((k.power - 100.0).abs() < 1e-6, "{k:?}");
        assert!((k.ball_vel.norm() - 2.7).abs() < 1e-9);
    }

    #[test]
    fn a_ball_at_the_edge_behind_needs_two_kicks_for_full_speed() {
        let sp = ServerParams::default();
        let pt = PlayerType::default_of(&sp);
        // Edge behind: factor 0.5, one kick gives 1.35 at most.
        let s = rest_state(Vec2::new(-1.08, 0.0));
        let one = max_speed_toward(&sp, &pt, &s, 0.0);
        assert!((one - 100.0 * 0.027 * (1.0 - 0.25 - 0.25 * (1.08 - 0.385) / 0.7)).abs() < 1e-9);
        let k = kick_to(&sp, &pt, &s, Vec2::new(30.0, 0.0), 2.7, true).unwrap();
        assert!(!k.final_kick, "first of two kicks: {k:?}");
        let k1 = kick_to(&sp, &pt, &s, Vec2::new(30.0, 0.0), 2.7, false).unwrap();
        assert!(k1.final_kick && (k1.ball_vel.norm() - one).abs() < 1e-6);
    }
}
