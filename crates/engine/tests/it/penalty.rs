//! The penalty shoot-out (rcssserver's PenaltyRef).
//!
//! Numbers read from the real rcssserver 19 log
//! shared/data/real-logs/rcssserver-19/20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4
//! (half_time 30, so 2 x 300 + 2 x 1000 = 2600 cycles, then penalties 2-4):
//!
//! * 2600 `penalty_onfield_r`, `penalty_setup_l`; ball at (10, 0), i.e.
//!   52.5 - pen_dist_x (42.5) in front of the right goal; l1 moved to (42.5, 10);
//! * setup -> ready: 2600 -> 2670 (70, the first time), then 71 each time
//!   (2692 -> 2763, 2840 -> 2911, 2960 -> 3031, ...): pen_setup_wait 70 + 1;
//! * ready -> miss without a kick: 2670 -> 2681 (11 = pen_ready_wait 10 + 1);
//! * miss/score -> next setup: 2681 -> 2692, 2829 -> 2840, ... (11 =
//!   pen_before_setup_wait 10 + 1);
//! * a kick in ready -> taken in the same cycle (rcl 2767 taken, rcg shows it
//!   from 2768); a miss when the ball goes out (3187: ball at (53.33, -7.81));
//! * kickers alternate l, r, l, r, ...; after 4 kicks each it is 2-4 and the
//!   left side cannot catch up: at 3591 `penalty_score_r`, `penalty_winner_r`
//!   and `time_over` in the same cycle; team line `1 1 2 2 4 0`.

use crate::support::*;
use goalmine_core::{BodyCommand, PlayMode, PlayerId, Profile, Side, Vec2};
use goalmine_engine::referee::penalty::{in_shoot_out, PenaltyEnd};
use goalmine_engine::{trainer, Event, Recorder, RefereeCall, World};

/// 2 halves + 2 extra halves of 10 cycles each.
const END: u32 = 40;

fn profile() -> Profile {
    let mut p = quiet(Profile::v19().with_extra_time(2, true));
    p.server.half_time = 1;
    p.server.extra_half_time = 1;
    p
}

/// Plays the (goalless) match until the shoot-out starts.
fn to_shoot_out(profile: Profile, seed: u64) -> (World, Recorder) {
    let mut w = World::new(profile, seed).unwrap();
    w.connect_all();
    for i in 0..22 {
        let id = PlayerId::from_index(i);
        let own = -id.side.sign();
        let pos = if id.unum == 1 {
            Vec2::new(own * 50.0, 0.0)
        } else {
            Vec2::new(own * 3.0, (id.unum as f64 - 6.0) * 1.2)
        };
        trainer::place_player(&mut w, id, pos, Vec2::ZERO, 0.0);
    }
    let mut rec = Recorder::default();
    while !in_shoot_out(w.play_mode) {
        if w.play_mode == PlayMode::BeforeKickOff {
            trainer::start(&mut w, &mut rec);
        }
        idle(&mut w, 1, &mut rec);
        assert!(w.time <= END, "no shoot-out by {}", w.time);
    }
    (w, rec)
}

fn is_ready(m: PlayMode) -> bool {
    matches!(m, PlayMode::PenaltyReadyL | PlayMode::PenaltyReadyR)
}
fn is_taken(m: PlayMode) -> bool {
    matches!(m, PlayMode::PenaltyTakenL | PlayMode::PenaltyTakenR)
}

/// The x sign of the goal used.
fn goal_sign(w: &World) -> f64 {
    -w.referee.penalty.goal.unwrap().sign()
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Shot {
    /// Nobody kicks: the ready time runs out.
    NoKick,
    /// Full power straight at the goal.
    Score,
    /// Full power 14 degrees off: out over the goal line beside the post.
    Wide,
    /// A soft kick, then the defending goalie catches the ball.
    Caught,
    /// A soft kick that never arrives: pen_taken_wait runs out.
    Soft,
    /// A soft kick and a second touch by the kicker.
    Twice,
}

/// Runs to the next ready, then takes one penalty with kicker `unum`.
fn take(w: &mut World, rec: &mut Recorder, unum: u8, shot: Shot) {
    let mut guard = 0;
    while !is_ready(w.play_mode) {
        assert!(in_shoot_out(w.play_mode), "{:?} at {}", w.play_mode, w.time);
        idle(w, 1, rec);
        guard += 1;
        assert!(guard < 200);
    }
    let taker = w.play_mode.side().unwrap();
    let gs = goal_sign(w);
    let ball = w.ball.pos;
    assert!(close(ball.x, gs * 10.0, 1e-9) && ball.y == 0.0, "ball on the spot: {ball:?}");
    let defender = pid(taker.opponent(), 1);
    let face_field = if gs > 0.0 { 180.0 } else { 0.0 };
    trainer::place_player(w, defender, Vec2::new(gs * 51.5, 6.0), Vec2::ZERO, face_field);
    if shot == Shot::NoKick {
        return;
    }
    let k = pid(taker, unum);
    let size = w.player_types[w.player(k).player_type].player_size;
    let reach = size + w.profile.server.ball_size;
    let face_goal = if gs > 0.0 { 0.0 } else { 180.0 };
    trainer::place_player(w, k, ball - Vec2::new(gs * reach, 0.0), Vec2::ZERO, face_goal);
    let (power, dir) = match shot {
        Shot::Score => (100.0, 0.0),
        Shot::Wide => (100.0, 14.0),
        Shot::Twice => (5.0, 0.0),
        _ => (15.0, 0.0),
    };
    step_with(w, &[(k, BodyCommand::Kick { power, dir })], rec);
    assert!(is_taken(w.play_mode), "{:?}", w.play_mode);
    match shot {
        Shot::Caught => {
            let g = w.player(defender).pos;
            trainer::place_ball(w, g + Vec2::new(-gs * 0.5, 0.0), Vec2::ZERO);
            step_with(w, &[(defender, BodyCommand::Catch { dir: 0.0 })], rec);
        }
        Shot::Twice => step_with(w, &[(k, BodyCommand::Kick { power, dir })], rec),
        _ => {}
    }
}

/// Runs until the current kick is decided (a miss or a score) or time_over.
fn settle(w: &mut World, rec: &mut Recorder) {
    let mut guard = 0;
    while is_ready(w.play_mode) || is_taken(w.play_mode) {
        idle(w, 1, rec);
        guard += 1;
        assert!(guard < 200);
    }
}

/// The play mode changes, with the time of each.
fn modes(rec: &Recorder) -> Vec<(u32, PlayMode)> {
    rec.events
        .iter()
        .filter_map(|(t, _, e)| match e {
            Event::Referee(RefereeCall::PlayMode(m, _)) => Some((*t, *m)),
            _ => None,
        })
        .collect()
}

fn time_of(ms: &[(u32, PlayMode)], from: usize, m: PlayMode) -> (usize, u32) {
    let k = ms[from..].iter().position(|(_, x)| *x == m).unwrap_or_else(|| panic!("no {m:?} after {from}: {ms:?}")) + from;
    (k, ms[k].0)
}

fn mode(kind: &str, s: Side) -> PlayMode {
    PlayMode::from_name(&format!("penalty_{kind}_{}", s.letter())).unwrap()
}

#[test]
fn shoot_out_starts_on_the_spot_with_the_far_goalie_moved() {
    let (w, rec) = to_shoot_out(profile(), 3);
    assert_eq!(w.time, END);
    assert_eq!(w.penalty_score, Some([0, 0]));
    let first = w.play_mode.side().unwrap();
    assert_eq!(w.play_mode, mode("setup", first));
    let ms = modes(&rec);
    assert_eq!(*ms.last().unwrap(), (END, mode("setup", first)));
    let gs = goal_sign(&w);
    assert_eq!(w.ball.pos, Vec2::new(gs * 10.0, 0.0));
    // The goalie of the team that does not defend that goal: (+-42.5, 10), as l1 in the log.
    let far = w.referee.penalty.goal.unwrap().opponent();
    assert_eq!(w.player(pid(far, 1)).pos, Vec2::new(gs * 42.5, 10.0));
}

#[test]
fn mode_sequence_and_waits_match_the_real_log() {
    let (mut w, mut rec) = to_shoot_out(profile(), 1);
    let a = w.play_mode.side().unwrap();
    let b = a.opponent();
    // Kick 1 (a): no kick. Kick 2 (b): score. Kick 3 (a): wide.
    // Kick 4 (b): caught. Kick 5 (a): soft, the taken time runs out.
    take(&mut w, &mut rec, 2, Shot::NoKick);
    settle(&mut w, &mut rec);
    take(&mut w, &mut rec, 2, Shot::Score);
    settle(&mut w, &mut rec);
    take(&mut w, &mut rec, 3, Shot::Wide);
    settle(&mut w, &mut rec);
    take(&mut w, &mut rec, 3, Shot::Caught);
    settle(&mut w, &mut rec);
    take(&mut w, &mut rec, 4, Shot::Soft);
    settle(&mut w, &mut rec);
    let ms = modes(&rec);
    let (k, t0) = time_of(&ms, 0, mode("setup", a));
    assert_eq!(t0, END);
    // Kick 1: setup 70 (the first time), ready 11 without a kick (log 2600/2670/2681).
    let (k, t) = time_of(&ms, k, mode("ready", a));
    assert_eq!(t - t0, 70);
    let (k, t1) = time_of(&ms, k, mode("miss", a));
    assert_eq!(t1 - t, 11);
    // Kick 2: 11 to the next setup, 71 of setup (log 2681/2692/2763).
    let (k, t2) = time_of(&ms, k, mode("setup", b));
    assert_eq!(t2 - t1, 11);
    let (k, t) = time_of(&ms, k, mode("ready", b));
    assert_eq!(t - t2, 71);
    // The kick in the step after ready: taken at once, stamped with the kick's time.
    let (k, tk) = time_of(&ms, k, mode("taken", b));
    assert_eq!(tk, t);
    let (k, ts) = time_of(&ms, k, mode("score", b));
    assert!(ts > tk && ts - tk < 60, "full-power kick from 42.5 m: {}", ts - tk);
    // Kick 3: wide -> miss when the ball leaves the pitch.
    let (k, t3) = time_of(&ms, k, mode("setup", a));
    assert_eq!(t3 - ts, 11);
    let (k, tk) = time_of(&ms, k, mode("taken", a));
    let (k, tm) = time_of(&ms, k, mode("miss", a));
    assert!(tm - tk < 70, "out, not the taken timeout: {}", tm - tk);
    // Kick 4: the goalie's catch is a miss at once (in the cycle of the catch).
    let (k, t4) = time_of(&ms, k, mode("setup", b));
    assert_eq!(t4 - tm, 11);
    let (k, tk) = time_of(&ms, k, mode("taken", b));
    let (k, tc) = time_of(&ms, k, mode("miss", b));
    assert_eq!(tc, tk + 1);
    // Kick 5: taken, then pen_taken_wait 150 + 1 cycles to the miss.
    let (k, _) = time_of(&ms, k, mode("setup", a));
    let (k, tk) = time_of(&ms, k, mode("taken", a));
    let (_, tm) = time_of(&ms, k, mode("miss", a));
    assert_eq!(tm - tk, 151);
    let mut score = [0, 0];
    score[b.index()] = 1;
    assert_eq!(w.penalty_score, Some(score));
    let mut misses = [0, 0];
    misses[a.index()] = 3;
    misses[b.index()] = 1;
    assert_eq!(w.referee.penalty.misses, misses);
    assert_eq!(w.referee.penalty.kicks, 5);
    // The catch of kick 4 succeeded, but CatchRef stays out of the shoot-out:
    // no goalie_catch_ball call and no free kick.
    assert!(rec.events.iter().any(|(_, _, e)| matches!(e, Event::Catch { success: true, .. })));
    assert!(!rec.events.iter().any(|(_, _, e)| matches!(e, Event::Referee(RefereeCall::GoalieCatch(_)))));
    assert!(!ms.iter().any(|(_, m)| matches!(m, PlayMode::FreeKickL | PlayMode::FreeKickR)));
    // The frame carries the penalty score.
    assert_eq!(w.to_frame().penalty_score, Some(score));
}

#[test]
fn ends_as_soon_as_one_side_cannot_catch_up() {
    let mut first_takers = Vec::new();
    let mut goals = Vec::new();
    for seed in [1, 2, 5, 6] {
        let (mut w, mut rec) = to_shoot_out(profile(), seed);
        let a = w.play_mode.side().unwrap();
        first_takers.push(a);
        goals.push(w.referee.penalty.goal.unwrap());
        let b = a.opponent();
        for (n, miss) in [(2, Shot::Caught), (3, Shot::Wide), (4, Shot::Soft)] {
            take(&mut w, &mut rec, n, Shot::Score);
            settle(&mut w, &mut rec);
            assert_ne!(w.play_mode, PlayMode::TimeOver);
            take(&mut w, &mut rec, n, miss);
            settle(&mut w, &mut rec);
        }
        // 3-0 after 3 kicks each: b can reach 2 at most.
        let last = modes(&rec).iter().rev().find(|(_, m)| *m == mode("miss", b)).unwrap().0;
        if w.play_mode != PlayMode::TimeOver {
            // The left side wins: rcssserver ends one cycle later.
            assert_eq!(a, Side::Left);
            idle(&mut w, 1, &mut rec);
        }
        assert_eq!(w.play_mode, PlayMode::TimeOver);
        let over = modes(&rec).last().unwrap().0;
        // Winner right: score/miss and time_over in the same cycle (log 3591).
        assert_eq!(over - last, if a == Side::Right { 0 } else { 1 }, "seed {seed}");
        let mut score = [0, 0];
        score[a.index()] = 3;
        assert_eq!(w.penalty_score, Some(score));
        assert_eq!(w.referee.penalty.end, Some(PenaltyEnd::Winner(a)));
        // Announced as in the real rcl: penalty_onfield_x first, penalty_winner_x once.
        let calls: Vec<String> = rec
            .events
            .iter()
            .filter_map(|(_, _, e)| match e {
                Event::Referee(c @ (RefereeCall::PenaltyWinner(_) | RefereeCall::PenaltyOnField(_))) => Some(c.to_string()),
                _ => None,
            })
            .collect();
        assert_eq!(calls, vec![format!("penalty_onfield_{}", goals.last().unwrap().letter()), format!("penalty_winner_{}", a.letter())]);
        assert_eq!(w.referee.penalty.kicks, 6);
        // time_over stays.
        idle(&mut w, 5, &mut rec);
        assert_eq!(w.play_mode, PlayMode::TimeOver);
    }
    // The seeds cover both first kickers (both end branches) and both goals.
    assert!(first_takers.contains(&Side::Left) && first_takers.contains(&Side::Right), "{first_takers:?}");
    assert!(goals.contains(&Side::Left) && goals.contains(&Side::Right), "{goals:?}");
}

#[test]
fn sudden_death_after_five_each() {
    let (mut w, mut rec) = to_shoot_out(profile(), 4);
    let a = w.play_mode.side().unwrap();
    for n in 2..=6 {
        for _ in 0..2 {
            take(&mut w, &mut rec, n, Shot::Score);
            settle(&mut w, &mut rec);
            assert_ne!(w.play_mode, PlayMode::TimeOver);
        }
    }
    assert_eq!(w.penalty_score, Some([5, 5]));
    // Sixth pair: a scores, b misses.
    take(&mut w, &mut rec, 7, Shot::Score);
    settle(&mut w, &mut rec);
    assert_ne!(w.play_mode, PlayMode::TimeOver);
    take(&mut w, &mut rec, 7, Shot::Wide);
    settle(&mut w, &mut rec);
    // Sudden death is decided after the pair; time_over follows one cycle later.
    assert_eq!(w.play_mode, mode("miss", a.opponent()));
    idle(&mut w, 1, &mut rec);
    assert_eq!(w.play_mode, PlayMode::TimeOver);
    let mut score = [5, 5];
    score[a.index()] = 6;
    assert_eq!(w.penalty_score, Some(score));
    assert_eq!(w.referee.penalty.end, Some(PenaltyEnd::Winner(a)));
    assert_eq!(w.referee.penalty.kicks, 12);
}

#[test]
fn second_touch_is_a_miss_without_pen_allow_mult_kicks() {
    let mut p = profile();
    p.server.pen_allow_mult_kicks = false;
    let (mut w, mut rec) = to_shoot_out(p, 1);
    let a = w.play_mode.side().unwrap();
    take(&mut w, &mut rec, 2, Shot::Twice);
    assert_eq!(w.play_mode, mode("miss", a));
    assert_eq!(w.referee.penalty.fouls[a.index()], 1);
    assert_eq!(w.ball.vel, Vec2::ZERO);
    // Allowed by default: the second touch keeps the kick going.
    let (mut w, mut rec) = to_shoot_out(profile(), 1);
    take(&mut w, &mut rec, 2, Shot::Twice);
    assert_eq!(w.play_mode, mode("taken", a));
}

#[test]
fn a_kick_during_setup_is_a_foul() {
    let (mut w, mut rec) = to_shoot_out(profile(), 1);
    let a = w.play_mode.side().unwrap();
    let gs = goal_sign(&w);
    let k = pid(a, 2);
    let ball = w.ball.pos;
    let reach = w.player_types[w.player(k).player_type].player_size + w.profile.server.ball_size;
    trainer::place_player(&mut w, k, ball - Vec2::new(gs * reach, 0.0), Vec2::ZERO, if gs > 0.0 { 0.0 } else { 180.0 });
    step_with(&mut w, &[(k, BodyCommand::Kick { power: 100.0, dir: 0.0 })], &mut rec);
    assert_eq!(w.play_mode, mode("miss", a));
    assert_eq!(w.ball.vel, Vec2::ZERO);
}

#[test]
fn level_match_without_penalties_ends_at_6000() {
    let mut w = World::new(Profile::v19(), 9).unwrap();
    assert!(!w.profile.server.penalty_shoot_outs);
    w.connect_all();
    let mut rec = Recorder::default();
    while w.play_mode != PlayMode::TimeOver {
        if w.play_mode == PlayMode::BeforeKickOff {
            trainer::start(&mut w, &mut rec);
        }
        idle(&mut w, 1, &mut rec);
        assert!(!in_shoot_out(w.play_mode));
        assert!(w.time <= 6000);
    }
    assert_eq!(w.time, 6000);
    assert_eq!(w.score, [0, 0]);
    assert_eq!(w.penalty_score, None);
}

#[test]
fn level_after_extra_time_without_penalties_ends_there() {
    let mut p = profile();
    p.server.penalty_shoot_outs = false;
    let mut w = World::new(p, 2).unwrap();
    w.connect_all();
    let mut rec = Recorder::default();
    while w.play_mode != PlayMode::TimeOver {
        if w.play_mode == PlayMode::BeforeKickOff {
            trainer::start(&mut w, &mut rec);
        }
        idle(&mut w, 1, &mut rec);
        assert!(!in_shoot_out(w.play_mode));
    }
    assert_eq!(w.time, END);
    assert_eq!(w.penalty_score, None);
}

#[test]
fn a_kick_by_a_defending_field_player_counts_as_a_goal() {
    let (mut w, mut rec) = to_shoot_out(profile(), 1);
    let a = w.play_mode.side().unwrap();
    while !is_ready(w.play_mode) {
        idle(&mut w, 1, &mut rec);
    }
    let gs = goal_sign(&w);
    let d = pid(a.opponent(), 5);
    let ball = w.ball.pos;
    let reach = w.player_types[w.player(d).player_type].player_size + w.profile.server.ball_size;
    trainer::place_player(&mut w, d, ball + Vec2::new(gs * reach, 0.0), Vec2::ZERO, if gs > 0.0 { 180.0 } else { 0.0 });
    step_with(&mut w, &[(d, BodyCommand::Kick { power: 100.0, dir: 0.0 })], &mut rec);
    assert_eq!(w.play_mode, mode("score", a));
    assert_eq!(w.referee.penalty.fouls[a.opponent().index()], 1);
    let mut score = [0, 0];
    score[a.index()] = 1;
    assert_eq!(w.penalty_score, Some(score));
}

#[test]
fn without_pen_coach_moves_players_a_misplaced_side_is_a_foul() {
    // The kicking side's goalie stands in its own goal (to_shoot_out puts it
    // at x = +-50), not beside the goal used as PenaltyRef wants.
    for coach in [true, false] {
        let mut p = profile();
        p.server.pen_coach_moves_players = coach;
        let (mut w, mut rec) = to_shoot_out(p, 1);
        let t = w.play_mode.side().unwrap();
        while matches!(w.play_mode, PlayMode::PenaltySetupL | PlayMode::PenaltySetupR) {
            idle(&mut w, 1, &mut rec);
        }
        if coach {
            // The referee moved the goalie beside the goal: the kick goes ahead.
            assert_eq!(w.play_mode, mode("ready", t));
            let g = w.players.iter().find(|q| q.goalie && q.id.side == t).unwrap();
            assert!(g.pos.x.abs() > 52.5 && g.pos.y.abs() > 20.0, "{:?}", g.pos);
            assert_eq!(w.referee.penalty.fouls, [0, 0]);
        } else {
            assert_eq!(w.play_mode, mode("miss", t), "a foul of the kicking side is a miss");
            assert_eq!(w.referee.penalty.fouls[t.index()], 1);
        }
    }
}
