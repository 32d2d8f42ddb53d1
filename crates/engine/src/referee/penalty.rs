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
//! Known difference: foul calls are kept in
//! [`PenaltyState`] (there is no `RefereeCall` for them); and the shoot-out
//! ends level after `pen_nr_kicks + pen_max_extra_kicks` kicks each (in
//! rcssserver 19 that branch is unreachable and sudden death never ends).

use super::{apply_call, Call};
use crate::events::{Event, EventSink, RefereeCall};
use crate::world::World;
use goalmine_core::{pitch, PlayMode, Side, Vec2};
use serde::{Deserialize, Serialize};

const HALF_LENGTH: f64 = 52.5;
const HALF_WIDTH: f64 = 34.0;
const PENALTY_AREA_HALF_WIDTH: f64 = 20.16;
const KICK_OFF_CLEAR_DISTANCE: f64 = 9.15;
/// rcssserver's `pen_coach_moves_players` (default on, and on in the real log);
/// not in goalmine's ServerParams yet.
const PEN_COACH_MOVES_PLAYERS: bool = true;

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
fn miss(s: Side) -> PlayMode {
    PlayMode::sided(s, PlayMode::PenaltyMissL, PlayMode::PenaltyMissR)
}
fn score(s: Side) -> PlayMode {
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
    // The goal of the left team is at x = -52.5.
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
        p.pos = Vec2::new(gs * (HALF_LENGTH - 10.0), 10.0);
        p.vel = Vec2::ZERO;
        p.accel = Vec2::ZERO;
    }
    init_kick(world, sink);
}

/// The next kick: the other side sets up, the ball on the spot (penalty_init).
fn init_kick(world: &mut World, sink: &mut impl EventSink) {
    let next = taker(world).opponent();
    world.referee.penalty.taker = Some(next);
    let spot = Vec2::new(goal_sign(world) * (HALF_LENGTH - world.profile.server.pen_dist_x), 0.0);
    change(world, setup(next), Some(spot), sink);
}

fn record(world: &mut World, side: Side, scored: bool, sink: &mut impl EventSink) {
    let mode = if scored { score(side) } else { miss(side) };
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
fn foul(world: &mut World, side: Side, sink: &mut impl EventSink) {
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
    let coach = PEN_COACH_MOVES_PLAYERS;
    if coach && (is_ready(mode) || is_taken(mode)) {
        (ok_l, ok_r) = put_back(world, ok_l, ok_r);
    }
    if world.referee.penalty.timer <= 0 {
        timeout(world, ok_l, ok_r, sink);
    } else {
        timer(world, ok_l, ok_r, sink);
    }
}

/// pen_coach_moves_players: the referee puts each side's misplaced players
/// back; both sides are then in place.
fn put_back(world: &mut World, ok_l: bool, ok_r: bool) -> (bool, bool) {
    if !ok_l {
        place_all(world, Side::Left);
    }
    if !ok_r {
        place_all(world, Side::Right);
    }
    (true, true)
}

fn timeout(world: &mut World, mut ok_l: bool, mut ok_r: bool, sink: &mut impl EventSink) {
    let mode = world.play_mode;
    if PEN_COACH_MOVES_PLAYERS && is_setup(mode) {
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
        let limit_x = HALF_LENGTH + world.profile.server.ball_size;
        let limit_y = HALF_WIDTH + world.profile.server.ball_size;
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
    let line = HALF_LENGTH + sp.ball_size;
    let mouth = sp.goal_width / 2.0 + pitch::POST_RADIUS;
    if prev.x == now.x || now.x.abs() <= line || prev.x.abs() > line {
        return false;
    }
    if now.x * goal_sign(world) <= 0.0 {
        return false;
    }
    if prev.y.abs() > mouth && prev.x.abs() > HALF_LENGTH {
        return false;
    }
    let grad = (now.y - prev.y) / (now.x - prev.x);
    let offset = prev.y - grad * prev.x;
    let y = grad * (line * goal_sign(world)) + offset;
    y.abs() <= mouth
}

fn in_circle(p: Vec2, c: Vec2, r: f64) -> bool {
    p.dist(c) <= r
}

fn nearest_edge(p: Vec2, c: Vec2, r: f64) -> Vec2 {
    let d = p - c;
    let n = d.norm();
    if n < 1e-12 {
        c + Vec2::new(r, 0.0)
    } else {
        c + d * (r / n)
    }
}

/// penalty_check_players: are the players of `side` where they must be?
fn check_players(world: &World, side: Side) -> bool {
    let mode = world.play_mode;
    if is_over(mode) {
        return true;
    }
    let ball = world.ball.pos;
    let mut outside = 0;
    let mut outside_player: Option<usize> = None;
    let mut goalie: Option<usize> = None;
    for (i, p) in world.players.iter().enumerate() {
        if !p.enabled || p.id.side != side {
            continue;
        }
        if p.goalie {
            goalie = Some(i);
            continue;
        }
        let r = KICK_OFF_CLEAR_DISTANCE - world.player_types[p.player_type].player_size;
        if !in_circle(p.pos, Vec2::ZERO, r) {
            outside += 1;
            outside_player = Some(i);
        }
    }
    let Some(g) = goalie else { return false };
    let gp = world.players[g].pos;
    let mut ok = true;
    if side == taker(world) {
        if outside == 0 {
            if is_setup(mode) && gp.dist(ball) <= 2.0 {
                outside_player = Some(g);
            }
        } else {
            // Its goalie off the pitch beside the goal, only the kicker out
            // of the circle, and in setup the kicker next to the ball.
            let goalie_off = gp.x.abs() < HALF_LENGTH - 1.5 || gp.y.abs() < PENALTY_AREA_HALF_WIDTH - 1.5;
            let kicker_away =
                is_setup(mode) && outside == 1 && outside_player.is_some_and(|o| world.players[o].pos.dist(ball) > 2.0);
            if goalie_off || outside > 1 || kicker_away {
                ok = false;
            }
        }
    } else {
        let sp = &world.profile.server;
        if !is_taken(mode) && (gp.x.abs() < HALF_LENGTH - sp.pen_max_goalie_dist_x || gp.y.abs() > sp.goal_width * 0.5) {
            ok = false;
        }
        if outside != 0 {
            ok = false;
        }
    }
    if ok {
        if let Some(o) = outside_player {
            let unum = world.players[o].id.unum;
            if mode == setup(side) && world.referee.penalty.taken_by[side.index()].contains(&unum) {
                ok = false;
            }
        }
    }
    ok
}

fn move_to(world: &mut World, i: usize, pos: Vec2) {
    let p = &mut world.players[i];
    p.pos = pos;
    p.vel = Vec2::ZERO;
    p.accel = Vec2::ZERO;
}

/// penalty_place_all_players (pen_coach_moves_players).
fn place_all(world: &mut World, side: Side) {
    if side == taker(world) {
        place_taker_team(world);
    } else {
        place_other_team(world);
    }
}

fn place_taker_team(world: &mut World) {
    let t = taker(world);
    let after_kick = is_taken(world.play_mode);
    let kicker = world.referee.penalty.last_taker.or_else(|| candidate_taker(world));
    let gs = goal_sign(world);
    let wait_b = Vec2::new(gs * (HALF_LENGTH + 2.0), 25.0);
    let wait_t = Vec2::new(gs * (HALF_LENGTH + 2.0), -25.0);
    let ball = world.ball.pos;
    for i in 0..world.players.len() {
        let p = &world.players[i];
        if !p.enabled || p.id.side != t {
            continue;
        }
        let pos = p.pos;
        if Some(i) == kicker {
            if !after_kick && pos.dist(ball) > 2.0 {
                move_to(world, i, nearest_edge(pos, ball, 2.0));
            }
        } else if p.goalie {
            let c = if pos.y > 0.0 { wait_b } else { wait_t };
            if !in_circle(pos, c, 2.0) {
                move_to(world, i, nearest_edge(pos, c, 2.0));
            }
        } else {
            let r = KICK_OFF_CLEAR_DISTANCE - world.player_types[p.player_type].player_size;
            if !in_circle(pos, Vec2::ZERO, r) {
                move_to(world, i, nearest_edge(pos, Vec2::ZERO, r));
            }
        }
    }
}

fn place_other_team(world: &mut World) {
    let t = taker(world);
    let after_kick = is_taken(world.play_mode);
    let gs = goal_sign(world);
    let line = gs * (HALF_LENGTH - world.profile.server.pen_max_goalie_dist_x);
    for i in 0..world.players.len() {
        let p = &world.players[i];
        if !p.enabled || p.id.side == t {
            continue;
        }
        let pos = p.pos;
        if p.goalie {
            // The goalie may not stand further out than the line.
            if !after_kick && gs * (pos.x - line) < 0.0 {
                move_to(world, i, Vec2::new(line + gs * 1.5, 0.0));
            }
        } else {
            let r = KICK_OFF_CLEAR_DISTANCE - world.player_types[p.player_type].player_size;
            if !in_circle(pos, Vec2::ZERO, r) {
                move_to(world, i, nearest_edge(pos, Vec2::ZERO, r));
            }
        }
    }
}

/// The closest player of the taker's team to the ball who has not kicked yet
/// (the goalie only if nobody else is left).
fn candidate_taker(world: &World) -> Option<usize> {
    let t = taker(world);
    let done = &world.referee.penalty.taken_by[t.index()];
    let ball = world.ball.pos;
    let mut best: Option<(f64, usize)> = None;
    let mut goalie = None;
    for (i, p) in world.players.iter().enumerate() {
        if !p.enabled || p.id.side != t || done.contains(&p.id.unum) {
            continue;
        }
        if p.goalie {
            goalie = Some(i);
            continue;
        }
        let d = p.pos.dist(ball);
        if best.is_none_or(|(b, _)| d < b) {
            best = Some((d, i));
        }
    }
    best.map(|(_, i)| i).or(goalie)
}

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
