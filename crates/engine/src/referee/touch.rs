//! Goals, the ball out of play, and the ball stuck.

use super::Call;
use crate::events::{Event, EventSink};
use crate::world::World;
use goalmine_core::{pitch, PlayMode, Side, Vec2};

/// The side that scored, if the ball crossed a goal line between the posts
/// in this step (rcss-physics.md 9, "Goal").
pub fn judge_goal(world: &World) -> Option<Side> {
    if world.referee.indirect_kicker.is_some() {
        return None;
    }
    let line = world.profile.server.goal_line_x();
    let mouth = world.profile.server.goal_half_width() + pitch::POST_RADIUS;
    let (p0, p1) = (world.referee.prev_ball, world.ball.pos);
    // A goalie carrying a held ball over its own line concedes.
    if let Some(h) = world.referee.holder {
        let g = &world.players[h];
        let own_x = -g.id.side.sign();
        if p1.x * own_x > line && p1.y.abs() <= mouth {
            return Some(g.id.side.opponent());
        }
        return None;
    }
    for goal_sign in [1.0, -1.0] {
        let (x0, x1) = (p0.x * goal_sign, p1.x * goal_sign);
        if x0 <= line && x1 > line {
            let t = (line - x0) / (x1 - x0);
            let y = p0.y + (p1.y - p0.y) * t;
            if y.abs() <= mouth {
                // The right goal (x > 0) is the left team's target.
                return Some(if goal_sign > 0.0 { Side::Left } else { Side::Right });
            }
        }
    }
    None
}

/// Scores a goal: goal_[side], the ball frozen where it is; after the wait,
/// kick_off for the side that conceded.
pub fn award_goal(world: &mut World, side: Side, sink: &mut impl EventSink) {
    world.score[side.index()] += 1;
    sink.event(world.time, world.stoppage, &Event::Goal { side });
    let pos = world.ball.pos;
    let call = Call::at(PlayMode::goal(side), pos).then(PlayMode::kick_off(side.opponent()), Some(Vec2::ZERO));
    super::apply_call(world, call, sink);
}

/// Corner kick, goal kick or kick-in when the ball left the pitch.
pub fn judge_out_of_play(world: &World) -> Option<Call> {
    if world.referee.holder.is_some() {
        return None;
    }
    let sp = &world.profile.server;
    let b = world.ball.pos;
    let last = world.referee.last_touch;
    if b.x.abs() > sp.goal_line_x() {
        let goal_sign = b.x.signum();
        // The right team defends x > 0.
        let defender = if goal_sign > 0.0 { Side::Right } else { Side::Left };
        let y_sign = if b.y >= 0.0 { 1.0 } else { -1.0 };
        return Some(if last.is_some_and(|p| p.side == defender) {
            let at = Vec2::new(goal_sign * (pitch::HALF_LENGTH - sp.ckick_margin), y_sign * (pitch::HALF_WIDTH - sp.ckick_margin));
            Call::at(PlayMode::corner_kick(defender.opponent()), at)
        } else {
            let at = Vec2::new(
                goal_sign * (pitch::HALF_LENGTH - pitch::GOAL_AREA_LENGTH),
                y_sign * pitch::GOAL_AREA_WIDTH / 2.0,
            );
            Call::at(PlayMode::goal_kick(defender), at)
        });
    }
    if b.y.abs() > pitch::HALF_WIDTH + sp.ball_size {
        let at = Vec2::new(b.x.clamp(-pitch::HALF_LENGTH, pitch::HALF_LENGTH), b.y.clamp(-pitch::HALF_WIDTH, pitch::HALF_WIDTH));
        return Some(match last {
            Some(p) => Call::at(PlayMode::kick_in(p.side.opponent()), at),
            None => drop_ball(at),
        });
    }
    None
}

/// A drop ball at `at`: clamped to the pitch; out of a penalty area to its outer corner.
pub fn drop_ball(at: Vec2) -> Call {
    let mut p = Vec2::new(at.x.clamp(-pitch::HALF_LENGTH, pitch::HALF_LENGTH), at.y.clamp(-pitch::HALF_WIDTH, pitch::HALF_WIDTH));
    for goal_sign in [1.0, -1.0] {
        if pitch::in_penalty_area(p, goal_sign, 0.0) {
            p = Vec2::new(
                goal_sign * (pitch::HALF_LENGTH - pitch::PENALTY_AREA_LENGTH),
                if p.y >= 0.0 { 1.0 } else { -1.0 } * pitch::PENALTY_AREA_WIDTH / 2.0,
            );
        }
    }
    Call::at(PlayMode::DropBall, p)
}

/// Drop ball when, in play_on, the ball stays within ball_stuck_area of one
/// point for drop_ball_time steps.
pub fn judge_stuck(world: &mut World) -> Option<Call> {
    if world.play_mode != PlayMode::PlayOn || world.referee.holder.is_some() {
        world.referee.stuck_steps = 0;
        world.referee.stuck_anchor = world.ball.pos;
        return None;
    }
    let sp = &world.profile.server;
    if world.ball.pos.dist(world.referee.stuck_anchor) > sp.ball_stuck_area {
        world.referee.stuck_anchor = world.ball.pos;
        world.referee.stuck_steps = 0;
        return None;
    }
    world.referee.stuck_steps += 1;
    if sp.drop_ball_time > 0 && world.referee.stuck_steps >= sp.drop_ball_time as u32 {
        world.referee.stuck_steps = 0;
        return Some(drop_ball(world.ball.pos));
    }
    None
}
