//! The detector on hand-made frame streams: goal, catch, out, block,
//! dribble, own goal, set play, and the no-leakage check.

// Hand-computed truths use std's functions, independent of goalmine_core::math; compared within tolerances.
#![allow(clippy::disallowed_methods)]

use super::*;
use crate::features::FEATURE_NAMES;
use goalmine_core::{state, Vec2};

pub(super) const L9: PlayerId = PlayerId { side: Side::Left, unum: 9 };
pub(super) const R1: PlayerId = PlayerId { side: Side::Right, unum: 1 };
pub(super) const R5: PlayerId = PlayerId { side: Side::Right, unum: 5 };
const R3: PlayerId = PlayerId { side: Side::Right, unum: 3 };

pub(super) fn base(time: u32) -> Frame {
    let mut f = Frame::empty();
    f.time = time;
    f.play_mode = PlayMode::PlayOn;
    for (i, p) in f.players.iter_mut().enumerate() {
        let id = PlayerId::from_index(i);
        p.state = state::STAND | if id.unum == 1 { state::GOALIE } else { 0 };
        p.pos = Vec2::new(id.side.sign() * -20.0, f64::from(id.unum) * 3.0 - 18.0);
    }
    f.players[L9.index()].pos = Vec2::new(39.5, 0.0);
    f.players[R1.index()].pos = Vec2::new(51.0, 3.0);
    f
}

/// Frames of a kick by `kicker` from `from` with post-kick velocity `v`:
/// the show before the kick (time 100), the kick show, then free flight,
/// `flight` shows long; `end` edits the last show (the outcome).
pub(super) fn kick_stream(kicker: PlayerId, from: Vec2, v: Vec2, flight: usize, end: impl Fn(&mut Frame)) -> Vec<Frame> {
    let mut out = vec![];
    let mut f = base(100);
    f.ball.pos = from;
    out.push(f.clone());
    let (mut pos, mut vel) = (from, v);
    for k in 0..=flight {
        let mut g = base(101 + k as u32);
        pos += vel;
        vel *= 0.94;
        g.ball.pos = pos;
        g.ball.vel = vel;
        if k == 0 {
            let p = &mut g.players[kicker.index()];
            p.state |= state::KICK;
            p.counters.kick = 1;
        }
        if k == flight {
            end(&mut g);
        }
        out.push(g);
    }
    out
}

fn run(frames: &[Frame]) -> Detections {
    let mut d = ShotDetector::new(&Profile::v19(), DetectorOptions::default());
    for f in frames {
        d.push(f);
    }
    d.finish()
}

fn feature(rec: &ShotRecord, name: &str) -> f64 {
    rec.features[FEATURE_NAMES.iter().position(|n| *n == name).unwrap()]
}

#[test]
fn goal_is_a_shot_labelled_one() {
    let frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 6, |g| {
        g.play_mode = PlayMode::GoalL;
        g.score = [1, 0];
    });
    let d = run(&frames);
    assert_eq!(d.shots.len(), 1, "{d:?}");
    let s = &d.shots[0];
    assert_eq!((s.cycle, s.shooter, s.outcome, s.outcome_cycle), (100, L9, Outcome::Goal, 107));
    assert!(s.goal() && !s.set_play && !s.penalty_shootout);
    assert!((feature(s, "target_y") - 2.5).abs() < 1e-9);
    assert!((feature(s, "kick_speed") - 2.5f64.hypot(0.5)).abs() < 1e-9);
    assert!(d.blocked.is_empty());
}

#[test]
fn catch_by_the_opposing_goalie_is_labelled_zero() {
    let frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 3, |g| {
        g.players[R1.index()].state |= state::CATCH | state::BALL_TO_PLAYER;
        g.play_mode = PlayMode::FreeKickR;
    });
    let d = run(&frames);
    assert_eq!(d.shots.len(), 1);
    assert_eq!(d.shots[0].outcome, Outcome::Caught);
    assert!(!d.shots[0].goal());
}

#[test]
fn goalie_collision_then_catch_is_still_caught() {
    let mut frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 4, |g| {
        g.players[R1.index()].state |= state::CATCH;
        g.play_mode = PlayMode::FreeKickR;
    });
    let n = frames.len();
    frames[n - 2].players[R1.index()].state |= state::BALL_TO_PLAYER | state::BALL_COLLIDE;
    assert_eq!(run(&frames).shots[0].outcome, Outcome::Caught);
}

#[test]
fn wide_shot_over_the_goal_line_is_out_on_the_right() {
    // Heading for y = 8.5: outside the post (7.01), within the 2 m margin.
    let frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 1.7), 6, |g| {
        g.play_mode = PlayMode::GoalKickR;
        g.ball.pos = Vec2::new(47.0, 9.16);
    });
    let d = run(&frames);
    assert_eq!(d.shots.len(), 1, "{d:?}");
    assert_eq!(d.shots[0].outcome, Outcome::OutRight);
}

#[test]
fn kick_outside_the_margin_is_no_candidate() {
    // Heading for y = 12.5 > 7.01 + 2.
    let frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 2.5), 6, |g| g.play_mode = PlayMode::GoalKickR);
    let d = run(&frames);
    assert!(d.shots.is_empty() && d.blocked.is_empty(), "{d:?}");
}

#[test]
fn defender_kick_first_makes_a_blocked_kick() {
    let mut frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 5, |g| {
        g.play_mode = PlayMode::GoalL;
        g.score = [1, 0];
    });
    frames[3].players[R5.index()].state |= state::KICK;
    frames[3].players[R5.index()].counters.kick = 7;
    let d = run(&frames);
    // r5's kick sends the ball on into its own goal: an own goal by r5.
    assert_eq!(d.shots.len(), 1);
    assert!(d.shots[0].own_goal() && d.shots[0].shooter == R5);
    assert_eq!(d.blocked.len(), 1);
    let b = &d.blocked[0];
    assert_eq!(b.outcome, Outcome::Blocked);
    assert_eq!(b.touch.map(|t| (t.kind, t.by)), Some((TouchKind::Kick, Some(R5))));
    // The ball still went in: a deflected goal.
    assert!(b.then_goal);
}

#[test]
fn dribble_keeps_only_the_last_kick() {
    let mut frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 6, |g| {
        g.play_mode = PlayMode::GoalL;
        g.score = [1, 0];
    });
    // A second kick by the same player two shows later (counter up).
    let p = &mut frames[3].players[L9.index()];
    p.state |= state::KICK;
    p.counters.kick = 2;
    let d = run(&frames);
    assert_eq!(d.shots.len(), 1);
    assert_eq!(d.shots[0].cycle, 102);
}

#[test]
fn own_goal_is_flagged() {
    // r3 kicks at its own goal (x = +52.5), then the left side scores.
    let frames = kick_stream(R3, Vec2::new(45.0, 0.0), Vec2::new(2.0, 0.0), 4, |g| {
        g.play_mode = PlayMode::GoalL;
        g.score = [1, 0];
    });
    let d = run(&frames);
    assert_eq!(d.shots.len(), 1);
    let s = &d.shots[0];
    assert!(s.own_goal() && !s.goal());
    assert_eq!(s.shooter, R3);
}

#[test]
fn set_play_kick_is_flagged() {
    let mut frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 6, |g| {
        g.play_mode = PlayMode::GoalL;
        g.score = [1, 0];
    });
    frames[0].play_mode = PlayMode::FreeKickL;
    let d = run(&frames);
    assert!(d.shots[0].set_play);
}

#[test]
fn streaming_drain_gives_resolved_shots_early() {
    let frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 6, |g| {
        g.play_mode = PlayMode::GoalL;
        g.score = [1, 0];
    });
    let mut d = ShotDetector::new(&Profile::v19(), DetectorOptions::default());
    for f in &frames[..frames.len() - 1] {
        d.push(f);
    }
    assert!(d.take_shots().is_empty());
    d.push(frames.last().unwrap());
    assert_eq!(d.take_shots().len(), 1);
    assert!(d.finish().shots.is_empty());
}

#[test]
fn no_leakage_future_frames_do_not_change_the_variables() {
    let frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 6, |g| {
        g.play_mode = PlayMode::GoalL;
        g.score = [1, 0];
    });
    let mut moved = frames.clone();
    let mut rng = goalmine_core::Rng::new(7);
    for (k, f) in moved.iter_mut().enumerate().skip(1) {
        // Everything after the kick: players anywhere (not touching the ball),
        // the ball's later path bent; only the outcome is kept.
        for p in f.players.iter_mut() {
            p.pos += Vec2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
            p.body = rng.uniform(-180.0, 180.0);
            p.stamina = rng.uniform(0.0, 8000.0);
        }
        if k >= 2 {
            f.ball.pos += Vec2::new(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
            f.ball.vel += Vec2::new(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
        }
    }
    let (a, b) = (run(&frames), run(&moved));
    assert_eq!(a.shots.len(), 1);
    assert_eq!(b.shots.len(), 1);
    for (i, n) in FEATURE_NAMES.iter().enumerate() {
        let (x, y) = (a.shots[0].features[i], b.shots[0].features[i]);
        assert!(x == y || (x.is_nan() && y.is_nan()), "{n} changed: {x} -> {y}");
    }
}

#[test]
fn goalie_deflection_over_the_line_is_a_shot_out() {
    // The goalie parries (collision) and the ball goes over the line: a corner.
    let mut frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, -0.3), 5, |g| {
        g.play_mode = PlayMode::CornerKickL;
        g.ball.pos = Vec2::new(51.5, -33.0);
    });
    let n = frames.len();
    frames[n - 2].players[R1.index()].state |= state::BALL_TO_PLAYER;
    let d = run(&frames);
    assert_eq!(d.shots.len(), 1, "{d:?}");
    assert_eq!(d.shots[0].outcome, Outcome::OutLeft);
}

#[test]
fn kick_in_after_a_goal_directed_kick_is_deflected() {
    let frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 4, |g| g.play_mode = PlayMode::KickInR);
    let d = run(&frames);
    assert!(d.shots.is_empty());
    assert_eq!(d.blocked[0].outcome, Outcome::Deflected);
    assert_eq!(d.blocked[0].touch.map(|t| t.kind), Some(TouchKind::KickIn));
}

/// `frames` continued by `n` shows that keep the last one's play mode, score
/// and ball (flags cleared), then one show in `then`.
fn continue_stream(mut frames: Vec<Frame>, n: u32, then: PlayMode) -> Vec<Frame> {
    let last = frames.last().unwrap().clone();
    for k in 1..=n + 1 {
        let mut g = base(last.time + k);
        g.play_mode = if k <= n { last.play_mode } else { then };
        g.score = last.score;
        g.ball.pos = last.ball.pos;
        g.players[R1.index()].pos = last.players[R1.index()].pos;
        frames.push(g);
    }
    frames
}

#[test]
fn goal_in_the_kick_step_is_a_goal_with_the_displacement_as_velocity() {
    // From 1.5 m before the line: the kick frame already shows goal_l, the
    // ball frozen 2.5 m on (in the goal).
    let kick = kick_stream(L9, Vec2::new(51.0, 1.0), Vec2::new(2.5, 0.5), 0, |g| {
        g.play_mode = PlayMode::GoalL;
        g.score = [1, 0];
        g.ball.vel = Vec2::ZERO;
    });
    let d = run(&continue_stream(kick, 5, PlayMode::KickOffR));
    assert_eq!(d.shots.len(), 1, "{d:?}");
    let s = &d.shots[0];
    assert_eq!((s.cycle, s.shooter, s.outcome, s.outcome_cycle), (100, L9, Outcome::Goal, 101));
    assert_eq!(s.end_mode, Some(PlayMode::GoalL));
    assert!((feature(s, "kick_speed") - 2.5f64.hypot(0.5)).abs() < 1e-9);
    // y = 1 + 1.5 * 0.5 / 2.5.
    assert!((feature(s, "target_y") - 1.3).abs() < 1e-9);
    assert!(d.blocked.is_empty(), "{d:?}");
}

#[test]
fn goal_in_the_kick_step_with_the_ball_reset_has_no_velocity() {
    // A server that puts the ball on the centre spot at once: the
    // displacement is not the kick.
    let kick = kick_stream(L9, Vec2::new(51.0, 1.0), Vec2::new(2.5, 0.5), 0, |g| {
        g.play_mode = PlayMode::GoalL;
        g.score = [1, 0];
        g.ball.pos = Vec2::ZERO;
        g.ball.vel = Vec2::ZERO;
    });
    let d = run(&continue_stream(kick, 5, PlayMode::KickOffR));
    assert_eq!(d.shots.len(), 1, "{d:?}");
    let s = &d.shots[0];
    assert_eq!((s.outcome, s.outcome_cycle), (Outcome::Goal, 101));
    assert!(feature(s, "kick_speed").is_nan() && feature(s, "target_y").is_nan());
    // What does not depend on the kick is still there.
    assert_eq!((feature(s, "ball_x"), feature(s, "ball_y")), (51.0, 1.0));
    assert!((feature(s, "dist_ball_goal_centre") - 1.5f64.hypot(1.0)).abs() < 1e-9);
}

#[test]
fn catch_in_the_kick_step_is_caught() {
    // The goalie, 1 m from the ball, catches it before it moves: the kick
    // frame shows the ball where it was, in the goalie's hands.
    let kick = kick_stream(L9, Vec2::new(48.0, 2.0), Vec2::new(2.5, 0.5), 0, |g| {
        g.ball.pos = Vec2::new(48.0, 2.0);
        g.ball.vel = Vec2::ZERO;
        g.players[R1.index()].pos = Vec2::new(49.0, 2.0);
        g.players[R1.index()].state |= state::CATCH;
        g.play_mode = PlayMode::FreeKickR;
    });
    let frames = continue_stream(kick, 3, PlayMode::PlayOn);
    let d = run(&frames);
    assert_eq!(d.shots.len(), 1, "{d:?}");
    let s = &d.shots[0];
    assert_eq!((s.cycle, s.shooter, s.outcome, s.outcome_cycle), (100, L9, Outcome::Caught, 101));
    assert!(!s.goal());
    assert!(feature(s, "kick_speed").is_nan() && feature(s, "kick_direction").is_nan());
    assert_eq!((feature(s, "ball_x"), feature(s, "goalie_x")), (48.0, 51.0));
    assert!(d.blocked.is_empty(), "{d:?}");
}

#[test]
fn catch_in_the_kick_step_of_a_defenders_kick_is_no_shot() {
    // r5 clears and its own goalie catches in the same step: nothing.
    let kick = kick_stream(R5, Vec2::new(48.0, 2.0), Vec2::new(0.5, 0.0), 0, |g| {
        g.ball.pos = Vec2::new(48.0, 2.0);
        g.players[R1.index()].state |= state::CATCH;
        g.play_mode = PlayMode::FreeKickR;
    });
    let d = run(&continue_stream(kick, 3, PlayMode::PlayOn));
    assert!(d.shots.is_empty(), "{d:?}");
}
