//! Goalie catches: catch fault outside the area, back pass, the held ball.

use super::placement::{out_of_goal_area, out_of_penalty_area, truncate_to_pitch};
use super::Call;
use crate::world::World;
use goalmine_core::{pitch, state, PlayMode, Side, Vec2};

/// rcssserver's `CatchRef::callCatchFault`: the ball goes on the pitch and out
/// of the goalie's penalty area at once, and the free kick is taken there.
fn catch_fault(side: Side, ball: Vec2) -> Call {
    let at = out_of_penalty_area(truncate_to_pitch(ball), Some(-side.sign()));
    Call::at(PlayMode::catch_fault(side), at).then(PlayMode::free_kick(side.opponent()), Some(at))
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
        // rcssserver's callBackPass: on the pitch, out of the goalie's goal area along x.
        let at = out_of_goal_area(truncate_to_pitch(ball), Some(own));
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
