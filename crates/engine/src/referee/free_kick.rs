//! Free-kick-like restarts: who may take them, when play resumes, the
//! goal-kick area rule, the free-kick fault and the timeout.

use super::placement::{out_of_penalty_area, truncate_to_pitch};
use super::{touch, Call, Touch};
use crate::world::World;
use goalmine_core::{pitch, PlayMode};

/// A touch in a free-kick-like mode, or the kicker's second touch after it.
pub fn judge_touch(world: &mut World, i: usize, touch: Touch) -> Option<Call> {
    let mode = world.play_mode;
    let id = world.players[i].id;
    let is_kick = matches!(touch, Touch::Kick { .. } | Touch::Tackle { .. });
    if mode.is_free_kick_like() {
        let taker_side = mode.side()?;
        if !is_kick {
            return None;
        }
        if id.side == taker_side {
            world.referee.free_kick_taker = Some((i, false));
            if matches!(mode, PlayMode::IndFreeKickL | PlayMode::IndFreeKickR) {
                world.referee.indirect_kicker = Some(i);
            }
            if matches!(mode, PlayMode::GoalKickL | PlayMode::GoalKickR) {
                return None; // play resumes when the ball leaves the penalty area
            }
            return Some(Call::new(PlayMode::PlayOn));
        }
        if matches!(mode, PlayMode::GoalKickL | PlayMode::GoalKickR) {
            // An opponent touched the ball before it left the area: retake.
            let at = world.ball.pos;
            return Some(Call::at(mode, at));
        }
        return None;
    }
    if mode == PlayMode::PlayOn {
        match world.referee.free_kick_taker {
            Some((t, true)) if t == i && is_kick && world.profile.server.free_kick_faults => {
                world.referee.free_kick_taker = None;
                // rcssserver's callFreeKickFault: on the pitch, out of the faulting team's penalty area.
                let at = out_of_penalty_area(truncate_to_pitch(world.ball.pos), Some(-id.side.sign()));
                return Some(
                    Call::at(PlayMode::free_kick_fault(id.side), at).then(PlayMode::free_kick(id.side.opponent()), Some(at)),
                );
            }
            Some((t, _)) if t != i => world.referee.free_kick_taker = None,
            _ => {}
        }
    }
    None
}

/// After the move: the goal kick leaving the area, the free-kick timeout,
/// and whether the free-kick taker dashed.
pub fn judge(world: &mut World) -> Option<Call> {
    let mode = world.play_mode;
    if let Some((t, dashed)) = world.referee.free_kick_taker {
        if !dashed && world.players[t].dashed {
            world.referee.free_kick_taker = Some((t, true));
        }
    }
    if matches!(mode, PlayMode::GoalKickL | PlayMode::GoalKickR) && world.referee.free_kick_taker.is_some() {
        let own = if mode == PlayMode::GoalKickL { -1.0 } else { 1.0 };
        if !pitch::in_penalty_area(world.ball.pos, own, world.profile.server.ball_size) {
            return Some(Call::new(PlayMode::PlayOn));
        }
        return None;
    }
    let timed = mode.is_free_kick_like() && !matches!(mode, PlayMode::KickOffL | PlayMode::KickOffR);
    let sp = &world.profile.server;
    if timed && sp.drop_ball_time > 0 && world.referee.mode_steps + 1 >= sp.drop_ball_time as u32 {
        return Some(touch::drop_ball(world.ball.pos));
    }
    None
}
