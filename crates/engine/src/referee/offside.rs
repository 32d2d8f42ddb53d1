//! Offside (rcss-physics.md 9): marks set at every touch, called by the v15
//! rule (a candidate plays or tries to play the ball) or the v11 rule (a
//! candidate comes within offside_active_area_size of the ball).

use super::Call;
use crate::world::World;
use goalmine_core::{pitch, OffsideRule, PlayMode, Vec2};

/// Recomputes the marks after player `i` touched the ball: the offside line
/// for `i`'s team is the farthest of the second-last opponent, the ball and
/// the half-way line; teammates beyond it become candidates.
pub fn set_marks(world: &mut World, i: usize, none_from_this_restart: bool) {
    let n = world.players.len();
    if world.referee.offside_marks.len() != n {
        world.referee.offside_marks = vec![None; n];
    }
    world.referee.offside_marks.iter_mut().for_each(|m| *m = None);
    if !world.profile.server.use_offside || none_from_this_restart {
        return;
    }
    let side = world.players[i].id.side;
    let s = side.sign();
    // Opponents' x in the attacking direction, deepest first.
    let mut opp: Vec<f64> = world
        .players
        .iter()
        .filter(|p| p.enabled && p.id.side != side)
        .map(|p| p.pos.x * s)
        .collect();
    opp.sort_by(|a, b| b.total_cmp(a));
    let second_last = opp.get(1).copied().unwrap_or(0.0);
    let line = second_last.max(world.ball.pos.x * s).max(0.0);
    for (j, p) in world.players.iter().enumerate() {
        if j != i && p.enabled && p.id.side == side && p.pos.x * s > line {
            world.referee.offside_marks[j] = Some(Vec2::new(line * s, p.pos.y));
        }
    }
}

fn offside_call(world: &World, i: usize, mark: Vec2) -> Call {
    let side = world.players[i].id.side;
    let attack = side.sign();
    let mut at = mark;
    // Out of the defenders' goal area, and into a pitch shrunk by 1 m.
    let gx = attack * pitch::HALF_LENGTH;
    if (at.x - gx).abs() < pitch::GOAL_AREA_LENGTH && at.y.abs() < pitch::GOAL_AREA_WIDTH / 2.0 {
        at = Vec2::new(attack * (pitch::HALF_LENGTH - pitch::GOAL_AREA_LENGTH), at.y.signum() * pitch::GOAL_AREA_WIDTH / 2.0);
    }
    at.x = at.x.clamp(-pitch::HALF_LENGTH + 1.0, pitch::HALF_LENGTH - 1.0);
    at.y = at.y.clamp(-pitch::HALF_WIDTH + 1.0, pitch::HALF_WIDTH - 1.0);
    Call::at(PlayMode::offside(side), at).then(PlayMode::free_kick(side.opponent()), Some(at))
}

/// v15+: a candidate kicks, tackles or touches the ball.
pub fn judge_touch(world: &World, i: usize) -> Option<Call> {
    if !world.profile.server.use_offside || world.play_mode != PlayMode::PlayOn {
        return None;
    }
    let mark = world.referee.is_candidate(i)?;
    Some(offside_call(world, i, mark))
}

/// v15+: a candidate tries to kick or tackle within the active area.
pub fn judge_attempt(world: &World, i: usize) -> Option<Call> {
    if world.profile.rules.offside_rule != OffsideRule::PlaysBall || world.play_mode != PlayMode::PlayOn {
        return None;
    }
    let mark = world.referee.is_candidate(i)?;
    let near = world.players[i].pos.dist(world.ball.pos) <= world.profile.server.offside_active_area_size;
    near.then(|| offside_call(world, i, mark))
}

/// v11: a candidate comes within the active area of the ball.
pub fn judge_proximity(world: &World) -> Option<Call> {
    if world.profile.rules.offside_rule != OffsideRule::ComesNear
        || !world.profile.server.use_offside
        || world.play_mode != PlayMode::PlayOn
    {
        return None;
    }
    let r = world.profile.server.offside_active_area_size;
    world.referee.offside_marks.iter().enumerate().find_map(|(j, m)| {
        let mark = (*m)?;
        (world.players[j].pos.dist(world.ball.pos) <= r).then(|| offside_call(world, j, mark))
    })
}
