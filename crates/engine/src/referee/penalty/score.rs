//! The shoot-out's score: a kick recorded as scored or missed, fouls, and
//! when one side can no longer catch up (PenaltyRef::penalty_check_score).

use super::{change, miss_mode, score_mode, taker, PenaltyEnd};
use crate::events::{Event, EventSink, RefereeCall};
use crate::world::World;
use goalmine_core::{PlayMode, Side};

pub(super) fn record(world: &mut World, side: Side, scored: bool, sink: &mut impl EventSink) {
    let mode = if scored { score_mode(side) } else { miss_mode(side) };
    change(world, mode, None, sink);
    world.referee.penalty.kicks += 1;
    let s = world.penalty_score.get_or_insert([0, 0]);
    if scored {
        s[side.index()] += 1;
    } else {
        world.referee.penalty.misses[side.index()] += 1;
    }
    check_score(world, sink);
}

/// penalty_foul: a foul of the kicking side is a miss, of the other a goal.
pub(super) fn foul(world: &mut World, side: Side, sink: &mut impl EventSink) {
    world.referee.penalty.fouls[side.index()] += 1;
    let t = taker(world);
    if side == t {
        record(world, t, false, sink);
    } else {
        record(world, t, true, sink);
    }
}

/// Records the result and announces it (`penalty_winner_x` / `penalty_draw`).
fn decide(world: &mut World, end: PenaltyEnd, sink: &mut impl EventSink) {
    world.referee.penalty.end = Some(end);
    let call = match end {
        PenaltyEnd::Winner(s) => RefereeCall::PenaltyWinner(s),
        PenaltyEnd::Draw => RefereeCall::PenaltyDraw,
    };
    sink.event(world.time, world.stoppage, &Event::Referee(call));
}

/// penalty_check_score: is the shoot-out decided?
fn check_score(world: &mut World, sink: &mut impl EventSink) {
    let sp = &world.profile.server;
    let nr = sp.pen_nr_kicks.max(0) as u32;
    let extra = sp.pen_max_extra_kicks.max(0) as u32;
    let st = &world.referee.penalty;
    let n = st.kicks;
    let [l, r] = world.penalty_score.unwrap_or([0, 0]);
    if n > 2 * (nr + extra) {
        // Our guard: rcssserver 19 tests this after `n > 2 * nr`, so it is
        // never reached there and a level sudden death goes on for ever.
        if l == r {
            decide(world, PenaltyEnd::Draw, sink);
            world.referee.penalty.time_over = true;
            return;
        }
    }
    if n > 2 * nr {
        // Sudden death: decided after each pair of kicks.
        if n.is_multiple_of(2) && l != r {
            let w = if l > r { Side::Left } else { Side::Right };
            decide(world, PenaltyEnd::Winner(w), sink);
            world.referee.penalty.time_over = true;
        }
        return;
    }
    // Regular kicks: can one side no longer catch up?
    let left_kicks = nr as i64 - (n / 2) as i64;
    let mut max_l = l as i64 + left_kicks;
    let mut max_r = r as i64 + left_kicks;
    if n % 2 == 1 {
        match st.taker {
            Some(Side::Left) => max_l -= 1,
            Some(Side::Right) => max_r -= 1,
            None => {}
        }
    }
    if max_l < r as i64 {
        // rcssserver ends at once for the right team, a cycle later for the left.
        decide(world, PenaltyEnd::Winner(Side::Right), sink);
        change(world, PlayMode::TimeOver, None, sink);
    } else if max_r < l as i64 {
        decide(world, PenaltyEnd::Winner(Side::Left), sink);
        world.referee.penalty.time_over = true;
    }
}
