//! Followed kicks on hand-made frame streams: the fate of a kick is the
//! detector's outcome of the same kick when it is a candidate, and is judged
//! by the same rules when it is not (wide, slow, blocked, a dribble).

// Hand-computed truths use std's functions, independent of goalmine_core::math; compared within tolerances.
#![allow(clippy::disallowed_methods)]

use super::super::tests::{base, kick_stream, L9, R1, R5};
use crate::{DetectorOptions, Detections, Fate, Outcome, ShotDetector, TouchKind};
use goalmine_core::{state, Frame, PlayMode, PlayerId, Profile, Side, Vec2};

/// Pushes `frames`, following a kick by `shooter` shown in frame `kick` (an
/// intent reported before that frame).
fn follow(frames: &[Frame], follows: &[(usize, PlayerId)]) -> Detections {
    let mut d = ShotDetector::new(&Profile::v19(), DetectorOptions::default());
    for (i, f) in frames.iter().enumerate() {
        for &(_, who) in follows.iter().filter(|(k, _)| *k == i) {
            d.follow(who);
        }
        d.push(f);
    }
    d.finish()
}

fn goal(g: &mut Frame) {
    g.play_mode = PlayMode::GoalL;
    g.score = [1, 0];
}

#[test]
fn a_goal_directed_kick_has_the_fate_of_the_shot_detected() {
    let frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 6, goal);
    let d = follow(&frames, &[(1, L9)]);
    assert_eq!(d.shots.len(), 1);
    let k = d.fates[0];
    assert_eq!(k.fate, Fate::Ended { outcome: d.shots[0].outcome, touch: None, end_mode: Some(PlayMode::GoalL) });
    assert_eq!((k.shooter, k.cycle, k.kick_frame, k.fate_frame, k.fate_cycle), (L9, 100, 1, 7, d.shots[0].outcome_cycle));
    assert!(k.goal_directed && k.within_margin && k.fate.is_shot() && k.fate.name() == "goal");
    // From (40, 0) at (2.5, 0.5): y = 0.5 * 12.5 / 2.5 at the line; the speed
    // falls by (1 - 0.94) per metre of a 12.5 / cos path.
    let v = 2.5f64.hypot(0.5);
    assert!((k.path_y - 2.5).abs() < 1e-12, "{k:?}");
    assert!((k.goal_line_speed - (v - 0.06 * 12.5f64.hypot(2.5))).abs() < 1e-12, "{k:?}");
}

#[test]
fn a_wide_kick_is_no_candidate_but_its_fate_is_judged() {
    // Heading for y = 12.5 > 7.01 + 2: a goal kick follows.
    let frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 2.5), 6, |g| g.play_mode = PlayMode::GoalKickR);
    let d = follow(&frames, &[(1, L9)]);
    assert!(d.shots.is_empty() && d.blocked.is_empty());
    let k = d.fates[0];
    assert!(!k.goal_directed && !k.within_margin && (k.path_y - 12.5).abs() < 1e-12);
    assert_eq!(k.fate.name(), "out_right");
    assert!(k.fate.is_shot(), "over the goal line untouched: an outcome of the shot rule");
}

#[test]
fn a_kick_at_the_right_goal_is_normalised_as_the_shooter_sees_it() {
    // r9 kicks from (-40, 3) towards -x, crossing x = -52.5 at global y = 5.5:
    // for a shooter attacking -x that is y = -5.5.
    let r9 = PlayerId::new(Side::Right, 9);
    let frames = kick_stream(r9, Vec2::new(-40.0, 3.0), Vec2::new(-2.5, 0.5), 6, |g| {
        g.play_mode = PlayMode::GoalR;
        g.score = [0, 1];
    });
    let k = follow(&frames, &[(1, r9)]).fates[0];
    assert!((k.path_y + 5.5).abs() < 1e-12 && k.goal_directed && k.fate.name() == "goal", "{k:?}");
}

#[test]
fn no_kick_a_dribble_and_a_block_are_told_apart() {
    // No kick shown: the intent's kick failed.
    let mut frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 6, goal);
    let d = follow(&frames, &[(3, L9)]);
    assert_eq!((d.fates[0].fate, d.fates[0].kick_frame, d.fates[0].fate_frame), (Fate::NoKick, 3, 3));
    // The shooter kicks again two shows later: a dribble (the detector keeps the later kick).
    let p = &mut frames[3].players[L9.index()];
    p.state |= state::KICK;
    p.counters.kick = 2;
    let d = follow(&frames, &[(1, L9), (3, L9)]);
    assert_eq!(d.fates[0].fate, Fate::Retouched);
    assert_eq!(d.fates[1].fate.name(), "goal");
    // A defender's kick first: blocked, by r5's kick.
    let mut frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 6, goal);
    frames[3].players[R5.index()].state |= state::KICK;
    frames[3].players[R5.index()].counters.kick = 7;
    let d = follow(&frames, &[(1, L9)]);
    let Fate::Ended { outcome: Outcome::Blocked, touch: Some(t), .. } = d.fates[0].fate else { panic!("{:?}", d.fates[0]) };
    assert_eq!((t.kind, t.by, d.fates[0].fate_frame), (TouchKind::Kick, Some(R5), 3));
    assert_eq!(d.blocked[0].touch, Some(t), "the same touch as the detector's blocked kick");
}

#[test]
fn the_goalie_s_catch_after_a_block_is_no_catch_of_the_shot() {
    // l9 shoots; r5 collides with the ball; r1 then catches it.
    let mut frames = kick_stream(L9, Vec2::new(40.0, 0.0), Vec2::new(2.5, 0.5), 4, |g| {
        g.players[R1.index()].state |= state::CATCH;
        g.play_mode = PlayMode::FreeKickR;
    });
    frames[2].players[R5.index()].state |= state::BALL_TO_PLAYER;
    assert_eq!(follow(&frames, &[(1, L9)]).fates[0].fate.name(), "blocked");
    // Without the collision the catch is the shot's: caught.
    frames[2].players[R5.index()].state = base(0).players[R5.index()].state;
    assert_eq!(follow(&frames, &[(1, L9)]).fates[0].fate.name(), "caught");
}

#[test]
fn a_kick_still_rolling_when_the_stream_ends_is_interrupted_there() {
    let frames = kick_stream(L9, Vec2::new(20.0, 0.0), Vec2::new(1.5, 0.0), 4, |_| {});
    let d = follow(&frames, &[(1, L9)]);
    let Fate::Ended { outcome: Outcome::Interrupted, touch: Some(t), .. } = d.fates[0].fate else { panic!("{:?}", d.fates[0]) };
    assert_eq!(t.kind, TouchKind::EndOfStream);
    // From 32.5 m at 1.5 m/cycle the noise-free ball stops short (1.5 - 0.06 x 32.5 < 0): no candidate.
    assert!(d.fates[0].goal_line_speed < 0.0 && d.fates[0].within_margin && !d.fates[0].goal_directed);
    // Asked for before the first frame: nothing can show that kick.
    let d = follow(&frames[1..], &[(0, L9)]);
    assert_eq!(d.fates[0].fate, Fate::NoKick);
}
