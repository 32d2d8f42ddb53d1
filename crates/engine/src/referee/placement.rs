//! Where the referee puts players: kick-off halves, free-kick distance,
//! drop-ball clearing, stoppage clearing, the players' area.

use crate::world::World;
use goalmine_core::{pitch, PlayMode, Side, Vec2};

/// rcssserver's `EPS` (utility.h): how far outside an area the referee puts the ball.
const EPS: f64 = 1.0e-10;

/// rcssserver's `Referee::truncateToPitch`: the point clamped onto the pitch.
pub fn truncate_to_pitch(p: Vec2) -> Vec2 {
    Vec2::new(p.x.clamp(-pitch::HALF_LENGTH, pitch::HALF_LENGTH), p.y.clamp(-pitch::HALF_WIDTH, pitch::HALF_WIDTH))
}

/// The goals a placement rule looks at: the one at x = `goal_sign` * 52.5, or
/// both (rcssserver's NEUTRAL side).
fn goals(goal_sign: Option<f64>) -> impl Iterator<Item = f64> {
    [-1.0, 1.0].into_iter().filter(move |g| goal_sign.is_none_or(|s| s == *g))
}

/// rcssserver's `Referee::moveOutOfPenalty`: a point inside a penalty area goes
/// to the area's front corner on its side of the goal axis (y = 0 counts as the
/// -y side), just outside: x and y both move.
pub fn out_of_penalty_area(mut p: Vec2, goal_sign: Option<f64>) -> Vec2 {
    let front = pitch::HALF_LENGTH - pitch::PENALTY_AREA_LENGTH;
    for g in goals(goal_sign) {
        if p.x * g >= front && p.y.abs() <= pitch::PENALTY_AREA_WIDTH / 2.0 {
            p.x = g * (front - EPS);
            p.y = if p.y > 0.0 { 1.0 } else { -1.0 } * (pitch::PENALTY_AREA_WIDTH / 2.0 + EPS);
        }
    }
    p
}

/// rcssserver's `Referee::moveOutOfGoalArea`: a point inside a goal area moves
/// along x to just in front of it; y stays.
pub fn out_of_goal_area(mut p: Vec2, goal_sign: Option<f64>) -> Vec2 {
    let front = pitch::HALF_LENGTH - pitch::GOAL_AREA_LENGTH;
    for g in goals(goal_sign) {
        if p.x * g >= front && p.y.abs() <= pitch::GOAL_AREA_WIDTH / 2.0 {
            p.x = g * (front - EPS);
        }
    }
    p
}

/// Pushes players of `side` (None = everyone) out of the circle of radius `r`
/// around `centre`.
pub fn clear_circle(world: &mut World, side: Option<Side>, centre: Vec2, r: f64) {
    for p in world.players.iter_mut().filter(|p| p.enabled && side.is_none_or(|s| p.id.side == s)) {
        let d = p.pos - centre;
        let dist = d.norm();
        if dist < r {
            let dir = if dist > 1e-9 { d / dist } else { Vec2::new(-p.id.side.sign(), 0.0) };
            p.pos = centre + dir * r;
            p.vel = Vec2::ZERO;
        }
    }
}

/// Kick-off: everyone in its own half (x = -+player_size for those found
/// beyond), the defending side out of the centre circle.
fn kick_off_positions(world: &mut World, kicker: Side) {
    let forbid = world.profile.server.forbid_kick_off_offside;
    let size = world.profile.server.player_size;
    for p in world.players.iter_mut().filter(|p| p.enabled) {
        let own = -p.id.side.sign();
        if forbid && p.pos.x * own < 0.0 {
            p.pos.x = own * size;
        }
    }
    clear_circle(world, Some(kicker.opponent()), Vec2::ZERO, pitch::CENTER_CIRCLE_R + size);
}

/// The clearing radius of a free-kick-like restart.
fn free_kick_radius(world: &World, mode: PlayMode) -> f64 {
    let indirect_in_area = matches!(mode, PlayMode::IndFreeKickL | PlayMode::IndFreeKickR)
        && (pitch::in_penalty_area(world.ball.pos, 1.0, 0.0) || pitch::in_penalty_area(world.ball.pos, -1.0, 0.0));
    if indirect_in_area {
        pitch::GOAL_AREA_LENGTH
    } else {
        pitch::CENTER_CIRCLE_R
    }
}

/// At a play mode change.
pub fn on_mode_change(world: &mut World, mode: PlayMode) {
    let size = world.profile.server.player_size;
    match mode {
        PlayMode::KickOffL | PlayMode::KickOffR => kick_off_positions(world, mode.side().unwrap()),
        PlayMode::DropBall => {
            let at = world.ball.pos;
            clear_circle(world, None, at, pitch::CENTER_CIRCLE_R + size);
        }
        m if m.is_free_kick_like() => {
            let r = free_kick_radius(world, m) + size;
            let at = world.ball.pos;
            clear_circle(world, m.side().map(Side::opponent), at, r);
        }
        _ => {}
    }
}

/// Every step: free-kick distance, kick-off halves, stoppage clearing, the
/// players' area.
pub fn enforce(world: &mut World) {
    let mode = world.play_mode;
    let size = world.profile.server.player_size;
    match mode {
        PlayMode::KickOffL | PlayMode::KickOffR => kick_off_positions(world, mode.side().unwrap()),
        m if m.is_free_kick_like() => {
            let r = free_kick_radius(world, m) + size;
            let at = world.ball.pos;
            clear_circle(world, m.side().map(Side::opponent), at, r);
        }
        m if m.is_stoppage() && !m.is_goal() => {
            // Offenders are cleared in the last 5 of the 30 steps (v15+), every step before.
            let late = world.profile.rules.late_stoppage_clearing;
            if !late || world.stoppage + 5 >= super::STOPPAGE_WAIT {
                let at = world.ball.pos;
                clear_circle(world, m.side(), at, world.profile.server.offside_kick_margin + size);
            }
        }
        _ => {}
    }
}

/// Players are confined to the pitch plus its margin.
pub fn confine(world: &mut World) {
    let (hx, hy) = (pitch::HALF_LENGTH + pitch::MARGIN, pitch::HALF_WIDTH + pitch::MARGIN);
    for p in world.players.iter_mut().filter(|p| p.enabled) {
        p.pos.x = p.pos.x.clamp(-hx, hx);
        p.pos.y = p.pos.y.clamp(-hy, hy);
    }
}

/// before_kick_off with forbid_kick_off_offside: a player found in the
/// opponent half goes to a random spot of its own half.
pub fn before_kick_off(world: &mut World) {
    if !world.profile.server.forbid_kick_off_offside {
        return;
    }
    for i in 0..world.players.len() {
        let p = &world.players[i];
        if !p.enabled {
            continue;
        }
        let own = -p.id.side.sign();
        if p.pos.x * own < 0.0 {
            let x = own * world.rng.uniform(1.0, pitch::HALF_LENGTH - 1.0);
            let y = world.rng.uniform(-pitch::HALF_WIDTH + 1.0, pitch::HALF_WIDTH - 1.0);
            world.players[i].pos = Vec2::new(x, y);
        }
    }
}
