//! The penalty shoot-out (rcssserver's PenaltyRef, `penalty_shoot_outs`).
//!
//! What a real rcssserver 19 log shows (20261213193329-HELIOS_A_1_2-vs-
//! HELIOS_B_1_4, half_time 30 so the shoot-out starts at 2 * 300 + 2 * 1000
//! = 2600 with the scores level):
//!
//! * at 2600 the referee says `penalty_onfield_r` (the goal used, drawn at
//!   random) and the mode becomes `penalty_setup_l` (the first kicker, drawn
//!   at random); the ball is put at (+10, 0) = 42.5 m (`pen_dist_x`) in front
//!   of that goal, and the goalie of the team that does not defend that goal
//!   (l1) is moved to (42.5, 10), near it;
//! * kickers alternate: setup_l, setup_r, setup_l, ...;
//! * setup -> ready after 70 cycles the first time (the timer is counted down
//!   once in the cycle the shoot-out starts), 71 afterwards: `pen_setup_wait`
//!   plus one, as the timer is set when the mode changes and reaches zero
//!   one cycle later;
//! * ready -> miss after 11 cycles (`pen_ready_wait` + 1) when nobody kicks;
//!   a kick in ready -> taken at once; taken -> miss after `pen_taken_wait`
//!   plus one cycles at the latest;
//! * score/miss -> the next setup after 11 cycles (`pen_before_setup_wait` + 1);
//! * the shoot-out ends as soon as one side cannot catch up (2-4 after four
//!   kicks each): `penalty_score_r`, `penalty_winner_r` and `time_over` in the
//!   same cycle (3591).
//!
//! The rules follow PenaltyRef: a goal is the ball crossing the goal line
//! between the posts in a taken mode; a miss is the ball leaving the pitch, a
//! legal catch by the defending goalie, the timer running out, or a foul of
//! the kicking side (a kick in setup, a second kick when `pen_allow_mult_kicks`
//! is false, a kick by a teammate of the taker, a kicker who already took a
//! kick); a foul of the defending side counts as a goal. With
//! `pen_coach_moves_players` the referee puts misplaced players back (kicker
//! next to the ball, its goalie beside the goal, the others in the centre
//! circle, the defending goalie no further out than `pen_max_goalie_dist_x`).
//!
//! The judges: this module runs the shoot-out's state machine (modes and
//! timers, [`judge`]); `score` keeps the score and decides the winner;
//! `placement` checks and (with `pen_coach_moves_players`) corrects where the
//! players stand; `touch` reacts to kicks and catches.
//!
//! Known difference: foul calls are kept in
//! [`PenaltyState`] (there is no `RefereeCall` for them); and the shoot-out
//! ends level after `pen_nr_kicks + pen_max_extra_kicks` kicks each (in
//! rcssserver 19 that branch is unreachable and sudden death never ends).

mod placement;
mod score;
mod touch;

pub use touch::{on_catch, on_kick};

use super::{apply_call, Call};
use crate::events::{Event, EventSink, RefereeCall};
use crate::world::World;
use goalmine_core::{pitch, PlayMode, Side, Vec2};
use placement::{check_players, put_back};
use score::{foul, record};
use serde::{Deserialize, Serialize};

/// Why a penalty ended, as PenaltyRef's calls name it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PenaltyEnd {
    Winner(Side),
    Draw,
}

/// What PenaltyRef remembers.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PenaltyState {
    /// The shoot-out has started (rcssserver's `first_time` latch).
    pub started: bool,
    /// The goal used: the goal of this side (`penalty_onfield_x`).
    pub goal: Option<Side>,
    /// The side taking the current kick.
    pub taker: Option<Side>,
    /// Cycles left in the current penalty mode.
    pub timer: i64,
    /// Kicks taken, both sides together.
    pub kicks: u32,
    /// Missed kicks, [left, right] (the scores are in `World::penalty_score`).
    pub misses: [u32; 2],
    /// The player who kicked the current penalty (index into `World::players`).
    pub last_taker: Option<usize>,
    /// Unums who already took a kick, per side (cleared when all 11 have).
    pub taken_by: [Vec<u8>; 2],
    /// TimeOver is due at the next judge.
    pub time_over: bool,
    /// The result, once decided.
    pub end: Option<PenaltyEnd>,
    /// Fouls called (`penalty_foul_x`), per side.
    pub fouls: [u32; 2],
}

fn setup(s: Side) -> PlayMode {
    PlayMode::sided(s, PlayMode::PenaltySetupL, PlayMode::PenaltySetupR)
}

fn ready(s: Side) -> PlayMode {
    PlayMode::sided(s, PlayMode::PenaltyReadyL, PlayMode::PenaltyReadyR)
}

fn taken(s: Side) -> PlayMode {
    PlayMode::sided(s, PlayMode::PenaltyTakenL, PlayMode::PenaltyTakenR)
}

fn miss_mode(s: Side) -> PlayMode {
    PlayMode::sided(s, PlayMode::PenaltyMissL, PlayMode::PenaltyMissR)
}

fn score_mode(s: Side) -> PlayMode {
    PlayMode::sided(s, PlayMode::PenaltyScoreL, PlayMode::PenaltyScoreR)
}

fn is_setup(m: PlayMode) -> bool {
    matches!(m, PlayMode::PenaltySetupL | PlayMode::PenaltySetupR)
}

fn is_ready(m: PlayMode) -> bool {
    matches!(m, PlayMode::PenaltyReadyL | PlayMode::PenaltyReadyR)
}

fn is_taken(m: PlayMode) -> bool {
    matches!(m, PlayMode::PenaltyTakenL | PlayMode::PenaltyTakenR)
}

fn is_over(m: PlayMode) -> bool {
    matches!(m, PlayMode::PenaltyMissL | PlayMode::PenaltyMissR | PlayMode::PenaltyScoreL | PlayMode::PenaltyScoreR)
}

/// The five shoot-out modes (penalty_kick_x are not part of it).
pub fn in_shoot_out(m: PlayMode) -> bool {
    (40..=49).contains(&m.id())
}

/// The x sign of the goal used.
fn goal_sign(world: &World) -> f64 {
    // The goal of the left team is at x = -pitch::HALF_LENGTH.
    -world.referee.penalty.goal.unwrap_or(Side::Right).sign()
}

fn taker(world: &World) -> Side {
    world.referee.penalty.taker.unwrap_or(Side::Left)
}

/// Changes the mode and sets the timer (PenaltyRef::playModeChange).
fn change(world: &mut World, mode: PlayMode, ball: Option<Vec2>, sink: &mut impl EventSink) {
    apply_call(world, Call { mode, ball, then: None }, sink);
    let sp = &world.profile.server;
    let st = &mut world.referee.penalty;
    if is_setup(mode) {
        st.last_taker = None;
        st.timer = sp.pen_setup_wait;
    } else if is_ready(mode) {
        st.last_taker = None;
        st.timer = sp.pen_ready_wait;
    } else if is_taken(mode) {
        st.timer = sp.pen_taken_wait;
    } else if is_over(mode) {
        st.last_taker = None;
        st.timer = sp.pen_before_setup_wait;
    }
}

/// Stops the ball where it is (Stadium::placeBall with the current position).
fn freeze_ball(world: &mut World) {
    world.ball.vel = Vec2::ZERO;
    world.ball.accel = Vec2::ZERO;
}

/// Starts the shoot-out (PenaltyRef::startPenaltyShootout); called by the
/// clock at the end of the last half with the scores level.
pub fn start(world: &mut World, sink: &mut impl EventSink) {
    if world.referee.penalty.started {
        return;
    }
    let goal = if world.rng.unit() < 0.5 { Side::Left } else { Side::Right };
    let first_flip = if world.rng.unit() < 0.5 { Side::Left } else { Side::Right };
    world.referee.holder = None;
    world.referee.penalty = PenaltyState { started: true, goal: Some(goal), taker: Some(first_flip), ..Default::default() };
    world.penalty_score = Some([0, 0]);
    sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::PenaltyOnField(goal)));
    // The goalie of the team that does not defend that goal comes close to it.
    let gs = goal_sign(world);
    let other = goal.opponent();
    for p in world.players.iter_mut().filter(|p| p.enabled && p.goalie && p.id.side == other) {
        p.pos = Vec2::new(gs * (pitch::HALF_LENGTH - 10.0), 10.0);
        p.vel = Vec2::ZERO;
        p.accel = Vec2::ZERO;
    }
    init_kick(world, sink);
}

/// The next kick: the other side sets up, the ball on the spot (penalty_init).
fn init_kick(world: &mut World, sink: &mut impl EventSink) {
    let next = taker(world).opponent();
    world.referee.penalty.taker = Some(next);
    let spot = Vec2::new(goal_sign(world) * (pitch::HALF_LENGTH - world.profile.server.pen_dist_x), 0.0);
    change(world, setup(next), Some(spot), sink);
}

/// The judge after the move in shoot-out modes (PenaltyRef::analyseImpl).
pub fn judge(world: &mut World, sink: &mut impl EventSink) {
    let mode = world.play_mode;
    if !in_shoot_out(mode) {
        return;
    }
    if world.referee.penalty.time_over {
        world.referee.penalty.time_over = false;
        change(world, PlayMode::TimeOver, None, sink);
        return;
    }
    let mut ok_l = check_players(world, Side::Left);
    let mut ok_r = check_players(world, Side::Right);
    let coach = world.profile.server.pen_coach_moves_players;
    if coach && (is_ready(mode) || is_taken(mode)) {
        (ok_l, ok_r) = put_back(world, ok_l, ok_r);
    }
    if world.referee.penalty.timer <= 0 {
        timeout(world, ok_l, ok_r, sink);
    } else {
        timer(world, ok_l, ok_r, sink);
    }
}

fn timeout(world: &mut World, mut ok_l: bool, mut ok_r: bool, sink: &mut impl EventSink) {
    let mode = world.play_mode;
    if world.profile.server.pen_coach_moves_players && is_setup(mode) {
        (ok_l, ok_r) = put_back(world, ok_l, ok_r);
    }
    let t = taker(world);
    if is_over(mode) {
        init_kick(world, sink);
    } else if ok_l && ok_r {
        if is_setup(mode) {
            change(world, ready(t), None, sink);
        } else {
            // Ready or taken and the time is up: a miss.
            record(world, t, false, sink);
        }
    } else {
        let ok_taker = if t == Side::Left { ok_l } else { ok_r };
        foul(world, if ok_taker { t.opponent() } else { t }, sink);
    }
}

fn timer(world: &mut World, ok_l: bool, ok_r: bool, sink: &mut impl EventSink) {
    let mode = world.play_mode;
    world.referee.penalty.timer -= 1;
    if is_over(mode) {
        freeze_ball(world);
        return;
    }
    let t = taker(world);
    if ok_l && ok_r {
        let b = world.ball.pos;
        let limit_x = pitch::HALF_LENGTH + world.profile.server.ball_size;
        let limit_y = pitch::HALF_WIDTH + world.profile.server.ball_size;
        if crossed_goal_line(world) {
            if is_taken(mode) {
                record(world, t, true, sink);
            }
            freeze_ball(world);
        } else if b.x.abs() > limit_x || b.y.abs() > limit_y {
            freeze_ball(world);
            if is_taken(mode) {
                record(world, t, false, sink);
            }
        }
    } else if is_ready(mode) || is_taken(mode) {
        // Only reached without pen_coach_moves_players.
        let ok_taker = if t == Side::Left { ok_l } else { ok_r };
        foul(world, if ok_taker { t.opponent() } else { t }, sink);
    }
}

/// Referee::crossGoalLine for the goal used.
fn crossed_goal_line(world: &World) -> bool {
    let sp = &world.profile.server;
    let prev = world.referee.prev_ball;
    let now = world.ball.pos;
    let line = pitch::HALF_LENGTH + sp.ball_size;
    let mouth = sp.goal_width / 2.0 + pitch::POST_RADIUS;
    if prev.x == now.x || now.x.abs() <= line || prev.x.abs() > line {
        return false;
    }
    if now.x * goal_sign(world) <= 0.0 {
        return false;
    }
    if prev.y.abs() > mouth && prev.x.abs() > pitch::HALF_LENGTH {
        return false;
    }
    let grad = (now.y - prev.y) / (now.x - prev.x);
    let offset = prev.y - grad * prev.x;
    let y = grad * (line * goal_sign(world)) + offset;
    y.abs() <= mouth
}
