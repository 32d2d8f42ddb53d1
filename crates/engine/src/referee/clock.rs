//! Time: kick-offs, stoppage restarts, half time, full time, extra time.

use super::{Call, AFTER_GOAL_WAIT, STOPPAGE_WAIT};
use crate::events::{Event, EventSink, RefereeCall};
use crate::world::World;
use goalmine_core::{PlayMode, Side, Vec2};

/// The game time at which half `half` (1-based) ends; None when timing is off.
pub fn half_end(world: &World, half: u32) -> Option<u32> {
    let sp = &world.profile.server;
    let normal = sp.nr_normal_halfs.max(0) as u32;
    let half_len = sp.half_time_cycles()?;
    let extra_len = if world.profile.rules.extra_half_time_param { sp.extra_half_time_cycles() } else { half_len };
    Some(if half <= normal { half * half_len } else { normal * half_len + (half - normal) * extra_len })
}

/// The side that kicks off half `half`: the left team the odd halves.
pub fn kick_off_side(half: u32) -> Side {
    if half % 2 == 1 {
        Side::Left
    } else {
        Side::Right
    }
}

/// Starts the next half with its kick-off (the trainer's `start`, or
/// auto_mode): restores stamina at normal-half kick-offs, capacity only at
/// extra-time kick-offs.
pub fn start_half(world: &mut World) -> Call {
    world.referee.half += 1;
    let half = world.referee.half;
    let normal = world.profile.server.nr_normal_halfs.max(0) as u32;
    let sp = world.profile.server.clone();
    for p in world.players.iter_mut().filter(|p| p.enabled) {
        if half <= normal {
            p.stamina = sp.stamina_max;
            p.recovery = sp.recover_init;
            p.effort = world.player_types[p.player_type].effort_max;
        }
        p.capacity = sp.stamina_capacity;
    }
    world.referee.before_kick_off_steps = 0;
    let side = world.referee.next_kick_off.take().unwrap_or_else(|| kick_off_side(half));
    Call::at(PlayMode::kick_off(side), Vec2::ZERO)
}

pub fn judge(world: &mut World, sink: &mut impl EventSink) -> Option<Call> {
    let mode = world.play_mode;
    if mode == PlayMode::TimeOver || super::penalty::in_shoot_out(mode) {
        return None;
    }
    if mode == PlayMode::BeforeKickOff {
        world.referee.before_kick_off_steps += 1;
        let sp = &world.profile.server;
        if sp.auto_mode && world.referee.before_kick_off_steps >= sp.kick_off_wait.max(1) as u32 {
            return Some(start_half(world));
        }
        return None;
    }
    if mode.is_stoppage() {
        let wait = if mode.is_goal() { AFTER_GOAL_WAIT } else { STOPPAGE_WAIT };
        if world.stoppage > wait {
            let (next, ball) = world.referee.restart.unwrap_or((PlayMode::PlayOn, None));
            let mut call = Call::new(next);
            call.ball = ball;
            return Some(call);
        }
        return None;
    }
    // Golden goal: the first goal of extra time ends the match.
    let sp = &world.profile.server;
    let normal = sp.nr_normal_halfs.max(0) as u32;
    let half = world.referee.half;
    if sp.golden_goal && half > normal && world.score[0] != world.score[1] {
        sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::TimeUp));
        return Some(Call::new(PlayMode::TimeOver));
    }
    let end = half_end(world, half)?;
    if world.time < end {
        return None;
    }
    let extra = sp.nr_extra_halfs.max(0) as u32;
    // Extra time needs two teams: rcssserver's TimeRef ends a match with a
    // missing team once normal time is over, whatever the score.
    let one_team_missing = [Side::Left, Side::Right].iter().any(|&s| !world.players.iter().any(|p| p.enabled && p.id.side == s));
    if half >= normal && half < normal + extra && one_team_missing {
        sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::TimeUpWithoutATeam));
        return Some(Call::new(PlayMode::TimeOver));
    }
    let level = world.score[0] == world.score[1];
    let last_normal = half == normal;
    let last_extra = half == normal + extra;
    // A half can overrun its end by a cycle (a goal or offside in its last
    // cycles: the restart's tick leaves the stoppage after this judge ran, and
    // the judge skips stoppage modes). rcssserver's callHalfTime then sets the
    // clock back to the half's end, so the next half starts on time; full time
    // keeps the overrun (the log ends at 6001).
    if half < normal || (half > normal && half < normal + extra) {
        sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::HalfTime));
        world.time = end;
        world.referee.next_kick_off = Some(kick_off_side(half + 1));
        return Some(Call::at(PlayMode::BeforeKickOff, Vec2::ZERO));
    }
    if last_normal && level && extra > 0 {
        sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::TimeExtended));
        world.time = end;
        world.referee.next_kick_off = Some(kick_off_side(half + 1));
        return Some(Call::at(PlayMode::BeforeKickOff, Vec2::ZERO));
    }
    debug_assert!(last_normal || last_extra || half > normal + extra);
    // Level after the last half: the penalty shoot-out (PenaltyRef).
    if sp.penalty_shoot_outs && level && !world.referee.penalty.started {
        super::penalty::start(world, sink);
        return None;
    }
    sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::TimeUp));
    Some(Call::new(PlayMode::TimeOver))
}
