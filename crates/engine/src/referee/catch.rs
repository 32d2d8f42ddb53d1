//! Goalie catches: catch fault outside the area, back pass, the held ball.

use super::Call;
use crate::world::World;
use goalmine_core::{pitch, state, PlayMode, Side, Vec2};

/// Moves a point just outside the penalty area of the goal at x = goal_sign * 52.5.
fn out_of_penalty_area(p: Vec2, goal_sign: f64) -> Vec2 {
    let edge = pitch::HALF_LENGTH - pitch::PENALTY_AREA_LENGTH - 0.1;
    if p.x * goal_sign > edge {
        Vec2::new(goal_sign * edge, p.y.clamp(-pitch::HALF_WIDTH, pitch::HALF_WIDTH))
    } else {
        p
    }
}

/// Moves a point out of the goal area of the goal at x = goal_sign * 52.5.
fn out_of_goal_area(p: Vec2, goal_sign: f64) -> Vec2 {
    let x = p.x * goal_sign;
    if x > pitch::HALF_LENGTH - pitch::GOAL_AREA_LENGTH && p.y.abs() <= pitch::GOAL_AREA_WIDTH / 2.0 {
        Vec2::new(goal_sign * (pitch::HALF_LENGTH - pitch::GOAL_AREA_LENGTH), if p.y >= 0.0 { 1.0 } else { -1.0 } * pitch::GOAL_AREA_WIDTH / 2.0)
    } else {
        p
    }
}

fn catch_fault(side: Side, ball: Vec2) -> Call {
    let own = -side.sign();
    let at = out_of_penalty_area(ball, own);
    Call::at(PlayMode::catch_fault(side), ball).then(PlayMode::free_kick(side.opponent()), Some(at))
}

/// After a successful catch by goalie `i`: catch fault outside its penalty
/// area, back pass after a teammate's kick; None for a clean catch.
pub fn judge_catch(world: &mut World, i: usize) -> Option<Call> {
    let side = world.players[i].id.side;
    let own = -side.sign();
    let ball = world.ball.pos;
    if !pitch::in_penalty_area(ball, own, world.profile.server.ball_size) {
        return Some(catch_fault(side, ball));
    }
    let r = &world.referee;
    let back_pass = world.profile.server.back_passes
        && r.last_kicker.is_some_and(|k| k.side == side && k != world.players[i].id)
        && !r.opponent_touched_since_kick
        && r.last_kick_time != world.time;
    if back_pass {
        world.players[i].state |= state::BACK_PASS;
        let at = out_of_goal_area(ball, own);
        return Some(Call::at(PlayMode::back_pass(side), at).then(PlayMode::indirect_free_kick(side.opponent()), Some(at)));
    }
    None
}

/// A goalie who carried the held ball out of the penalty area.
pub fn judge_held_ball(world: &World) -> Option<Call> {
    let h = world.referee.holder?;
    let side = world.players[h].id.side;
    if !pitch::in_penalty_area(world.ball.pos, -side.sign(), world.profile.server.ball_size) {
        return Some(catch_fault(side, world.ball.pos));
    }
    None
}
