//! The shoot-out's reactions to touches of the ball: a kick or tackle
//! (PenaltyRef::kickTaken) and a goalie's catch or punch (ballCaught).

use super::{change, foul, freeze_ball, goal_sign, is_ready, is_setup, is_taken, record, taken, taker};
use crate::events::EventSink;
use crate::world::World;
use goalmine_core::pitch;

/// A kick or tackle by player `i` in a shoot-out mode (PenaltyRef::kickTaken).
pub fn on_kick(world: &mut World, i: usize, sink: &mut impl EventSink) {
    let mode = world.play_mode;
    let t = taker(world);
    let kicker = world.players[i].id;
    let allow_mult = world.profile.server.pen_allow_mult_kicks;
    if world.referee.holder.is_some() {
        // Kicked while the goalie holds the ball: nothing.
    } else if is_setup(mode) {
        foul(world, kicker.side, sink);
    } else if !allow_mult && is_taken(mode) && kicker.side == t {
        foul(world, t, sink);
    } else if is_ready(mode) || is_taken(mode) {
        let st = &world.referee.penalty;
        let last = st.last_taker;
        if is_ready(mode) && kicker.side == t && st.taken_by[t.index()].contains(&kicker.unum) {
            foul(world, t, sink); // this player has already taken a kick
        } else if last.is_some_and(|l| world.players[l].id.side == t && l != i) {
            foul(world, t, sink); // a teammate of the taker
        } else if kicker.side != t && !world.players[i].goalie {
            foul(world, t.opponent(), sink); // a field player of the defence
        } else {
            world.referee.penalty.last_taker = Some(i);
        }
    }
    let mode = world.play_mode;
    if is_ready(mode) {
        let set = &mut world.referee.penalty.taken_by[t.index()];
        if !set.contains(&kicker.unum) {
            set.push(kicker.unum);
        }
        if set.len() == 11 {
            set.clear();
        }
        change(world, taken(t), None, sink);
    } else if !is_taken(mode) {
        // The kick was not allowed: the ball does not move.
        freeze_ball(world);
    }
}

/// A catch or punch by goalie `i` in a shoot-out mode (PenaltyRef::ballCaught).
pub fn on_catch(world: &mut World, i: usize, sink: &mut impl EventSink) {
    let mode = world.play_mode;
    let t = taker(world);
    let catcher = world.players[i].id.side;
    if is_taken(mode) {
        let gs = goal_sign(world);
        let in_area = pitch::in_penalty_area(world.ball.pos, gs, world.profile.server.ball_size);
        if catcher == t || !in_area {
            foul(world, t.opponent(), sink);
        } else {
            record(world, t, false, sink); // a legal catch
        }
    } else if is_ready(mode) {
        foul(world, catcher, sink);
    }
    freeze_ball(world);
}
