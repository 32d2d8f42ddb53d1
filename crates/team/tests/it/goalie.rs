//! The goalie: catches a slow straight shot, distributes after a catch, and
//! never catches a back pass.

use crate::support::*;
use goalmine_core::{math, normalize_angle, BodyCommand, ClientCommand, Frame, PlayMode, PlayerId, Profile, Side, Vec2};
use goalmine_engine::{step, trainer, Observation, World};
use goalmine_team::{preset, Team};

#[test]
fn goalie_catches_a_slow_straight_shot_and_distributes() {
    for profile in [Profile::v19(), Profile::v11()] {
        let keeper = pid(Side::Left, 1);
        let mate = pid(Side::Left, 6);
        let mut w = world_with(profile, &[(keeper, Vec2::new(-50.0, 0.0), 0.0), (mate, Vec2::new(-25.0, 10.0), 0.0)]);
        // A slow shot from 14 m, straight at the goal's left half.
        trainer::place_ball(&mut w, Vec2::new(-38.0, 2.0), Vec2::new(-1.3, -0.05));
        let mut team = Team::new(Side::Left, &preset("mid").unwrap(), 3);
        let mut frame = Frame::empty();
        let mut tally = Tally::default();
        for _ in 0..60 {
            cycle(&mut w, &mut frame, &mut [&mut team], &mut tally);
            if tally.catches[0] > 0 {
                break;
            }
        }
        assert_eq!(tally.catches[0], 1, "caught ({}): {:?}", w.profile.name, tally.modes);
        assert_eq!(w.play_mode, PlayMode::FreeKickL);
        // Then: a move, a wait, and a kick back into play (play_on) before the drop ball.
        for _ in 0..60 {
            cycle(&mut w, &mut frame, &mut [&mut team], &mut tally);
            if w.play_mode == PlayMode::PlayOn {
                break;
            }
        }
        assert_eq!(w.play_mode, PlayMode::PlayOn, "distributed: {:?}", tally.modes);
        assert!(w.player(keeper).counters.moves >= 1, "used its move");
        assert!(tally.kicks[0] >= 1);
        assert!(!tally.modes.iter().any(|m| matches!(m, PlayMode::CatchFaultL | PlayMode::FreeKickFaultL)));
    }
}

#[test]
fn goalie_does_not_catch_a_back_pass() {
    let keeper = pid(Side::Left, 1);
    let back = pid(Side::Left, 3);
    let mut w = world_with(Profile::v19(), &[(keeper, Vec2::new(-50.0, 0.0), 0.0), (back, Vec2::new(-35.0, 0.0), 180.0)]);
    trainer::place_ball(&mut w, Vec2::new(-35.5, 0.0), Vec2::ZERO);
    // The defender plays it back to the goalie (a real kick, so the referee knows).
    let mut cmds = [ClientCommand::NONE; 22];
    cmds[back.index()] = ClientCommand::body(BodyCommand::Kick { power: 60.0, dir: 0.0 });
    let mut tally = Tally::default();
    step(&mut w, &cmds, &mut tally);
    assert_eq!(tally.kicks[0], 1);
    let mut team = Team::new(Side::Left, &preset("mid").unwrap(), 3);
    let mut frame = Frame::empty();
    let mut goalie_kicked = false;
    for _ in 0..60 {
        w.write_frame(&mut frame);
        let obs = Observation { frame: &frame, me: keeper, profile: &w.profile, player_types: &w.player_types };
        let mut cmds = [ClientCommand::NONE; 22];
        cmds[keeper.index()] = team.act(&obs);
        goalie_kicked |= matches!(cmds[keeper.index()].body, Some(BodyCommand::Kick { .. }));
        step(&mut w, &cmds, &mut tally);
        if goalie_kicked {
            break;
        }
    }
    assert_eq!(tally.catches[0], 0, "no catch of a back pass");
    assert!(!tally.modes.contains(&PlayMode::BackPassL), "{:?}", tally.modes);
    assert!(goalie_kicked, "it played the ball with its feet instead");
}

#[test]
fn goalie_sets_against_an_attacker_with_the_ball_instead_of_charging_him() {
    // An attacker stands 12 m out with the ball at his feet (his team sends
    // nothing, so he keeps it). The goalie, 1.5 m from its line, drifts at
    // 0.35 m/cycle away from the middle of its goal, where its guard point
    // for a central ball lies. Real goalies are at rest at a kick (the
    // shared real logs: 88 % slower than 0.2 m/cycle at a shot): it brakes
    // at once, and waits near its line instead of running at the attacker,
    // who would shoot past it on the run.
    let keeper = pid(Side::Left, 1);
    let attacker = pid(Side::Right, 9);
    let mut w = world_with(quiet(Profile::v19()), &[(keeper, Vec2::new(-51.0, -1.0), 0.0), (attacker, Vec2::new(-40.2, 0.0), 180.0)]);
    trainer::place_player(&mut w, keeper, Vec2::new(-51.0, -1.0), Vec2::new(0.0, -0.35), 0.0);
    trainer::place_ball(&mut w, Vec2::new(-40.7, 0.0), Vec2::ZERO);
    let mut team = Team::new(Side::Left, &preset("elite").unwrap(), 5);
    let mut frame = Frame::empty();
    let mut tally = Tally::default();
    cycle(&mut w, &mut frame, &mut [&mut team], &mut tally);
    // Decay alone leaves 0.35 * 0.4 = 0.14 m/cycle; the brake cancels most of it.
    let v = w.player(keeper).vel.norm();
    assert!(v < 0.08, "it did not brake: {v} m/cycle");
    for _ in 0..20 {
        cycle(&mut w, &mut frame, &mut [&mut team], &mut tally);
        let p = w.player(keeper).pos;
        assert!(p.x < -52.5 + 4.0, "it ran out at the attacker: {p:?}");
    }
    assert!(w.player(keeper).vel.norm() < 0.2, "not set at the end: {:?}", w.player(keeper).vel);
}

#[test]
fn goalie_catches_a_shot_on_its_line_beside_it() {
    // Quiet physics, by hand: the ball rolls straight at the goal along
    // y = 4.0 at 2.5 m/cycle (decay 0.94): x = -45.29, -47.79, -50.14, -52.35
    // (0.15 m in front of the line), then -54.43 (a goal). The goalie waits on
    // its line at (-52.35, 2.85) facing +y: at frame 2 the ball is 2.49 m away
    // (no dash or turn brings it within the 1.30 m reach), at frame 3 it is
    // 1.15 m straight ahead, inside the 1.2 x 1.0 catch rectangle. The old
    // goalie would not catch within 0.3 m of its line and let it in.
    let profile = quiet(Profile::v19());
    let keeper = pid(Side::Left, 1);
    let mut w = world_with(profile, &[(keeper, Vec2::new(-52.35, 2.85), 90.0)]);
    trainer::place_ball(&mut w, Vec2::new(-45.29, 4.0), Vec2::new(-2.5, 0.0));
    let mut team = Team::new(Side::Left, &preset("elite").unwrap(), 3);
    let mut frame = Frame::empty();
    let mut tally = Tally::default();
    let mut caught_at = None;
    for c in 0..6 {
        cycle(&mut w, &mut frame, &mut [&mut team], &mut tally);
        if tally.catches[0] > 0 {
            caught_at = Some(c);
            break;
        }
    }
    // The catch is the command sent on seeing frame 3 (the fourth cycle).
    assert_eq!(caught_at, Some(3), "modes {:?}, goals {:?}", tally.modes, tally.goals);
    assert_eq!(tally.goals, [0, 0]);
}

/// Full `mid` teams; our goalie catches a ball at the edge of its six-yard
/// box with both teams in their shape for it: our back four in the area,
/// our midfield 16 m out, their forwards 20-23 m from our goal and their
/// midfield behind (the formation spots both teams hold for that ball).
/// What first touches the ball after the goalie's restart: a mate (true),
/// or an opponent or the play stopping (false).
fn goalie_restart_reaches_a_mate(seed: u64) -> bool {
    let profile = Profile::v19();
    let mut w = goalmine_engine::World::new(profile, seed).unwrap();
    w.connect_all();
    let ours = [(-47.0, 0.0), (-40.0, -10.0), (-40.0, -3.5), (-40.0, 3.5), (-40.0, 10.0), (-15.8, -11.2), (-18.8, 0.0),
        (-15.8, 11.2), (-1.7, -16.0), (1.4, 0.0), (-1.7, 16.0)];
    let theirs = [(50.0, 0.0), (0.4, 16.0), (2.4, 5.6), (2.4, -5.6), (0.4, -16.0), (-16.8, 11.2), (-13.8, 0.0),
        (-16.8, -11.2), (-29.7, 16.0), (-32.7, 0.0), (-29.7, -16.0)];
    for (side, spots) in [(Side::Left, ours), (Side::Right, theirs)] {
        for (u, (x, y)) in spots.into_iter().enumerate() {
            let body = if side == Side::Left { 0.0 } else { 180.0 };
            trainer::place_player(&mut w, pid(side, u as u8 + 1), Vec2::new(x, y), Vec2::ZERO, body);
        }
    }
    trainer::place_ball(&mut w, Vec2::new(-46.4, 0.0), Vec2::ZERO);
    trainer::change_mode(&mut w, PlayMode::PlayOn, &mut ());
    let mut left = Team::new(Side::Left, &preset("mid").unwrap(), seed * 2 + 1);
    let mut right = Team::new(Side::Right, &preset("mid").unwrap(), seed * 2 + 2);
    let mut frame = Frame::empty();
    let mut tally = Tally::default();
    let keeper = pid(Side::Left, 1);
    for _ in 0..5 {
        cycle(&mut w, &mut frame, &mut [&mut left, &mut right], &mut tally);
        if w.play_mode == PlayMode::FreeKickL {
            break;
        }
    }
    assert_eq!(w.play_mode, PlayMode::FreeKickL, "the goalie caught it: {:?}", tally.modes);
    let goalie_kicks = w.player(keeper).counters.kick;
    let mut kicked = false;
    for _ in 0..200 {
        let before: Vec<u32> = w.players.iter().map(|p| p.counters.kick + p.counters.tackle).collect();
        cycle(&mut w, &mut frame, &mut [&mut left, &mut right], &mut tally);
        kicked |= w.player(keeper).counters.kick > goalie_kicks;
        if !kicked {
            continue;
        }
        if w.play_mode != PlayMode::PlayOn {
            return false;
        }
        if let Some(i) = (0..22).find(|&i| i != keeper.index() && w.players[i].counters.kick + w.players[i].counters.tackle > before[i]) {
            return w.players[i].id.side == Side::Left;
        }
    }
    false
}

#[test]
fn after_a_catch_the_goalie_restarts_play_to_a_mate() {
    // Real goalies' restarts after a catch all reach a mate (35 of 35 in the
    // shared helios-base and Cyrus2D logs, a median 19 m to a midfielder
    // 25 m from their goal line): the back four and wide midfielders offer
    // themselves, and the goalie passes rather than hoofs it into touch.
    let reached = (1..=12).filter(|&seed| goalie_restart_reaches_a_mate(seed)).count();
    assert!(reached >= 10, "{reached} of 12 restarts reached a mate");
}

/// One cycle: our team acts, the attacker `att` runs at the ball at full
/// power (a dribbler chasing his own push); quiet physics.
fn chase_cycle(w: &mut World, frame: &mut Frame, team: &mut Team, att: PlayerId, tally: &mut Tally) {
    w.write_frame(frame);
    let mut cmds = [ClientCommand::NONE; 22];
    for (i, c) in cmds.iter_mut().enumerate() {
        let me = PlayerId::from_index(i);
        if w.players[i].enabled && me.side == team.side() {
            *c = team.act(&Observation { frame, me, profile: &w.profile, player_types: &w.player_types });
        }
    }
    let a = w.player(att);
    let to = w.ball.pos - a.pos;
    let dir = normalize_angle(math::atan2(to.y, to.x) - a.body).to_degrees();
    cmds[att.index()] = ClientCommand::body(BodyCommand::Dash { power: 100.0, dir });
    step(w, &cmds, tally);
}

#[test]
fn goalie_comes_out_for_a_pushed_ball_only_when_it_beats_the_dribbler_to_it() {
    // A dribbler 12 m out has pushed the ball 1.5 m ahead of him towards our
    // goal (0.7 m/cycle; it would roll to the goalie). Running at full speed
    // behind it he has it again in about two cycles; the goalie, 11 m away,
    // could meet it in about six. A goalie that runs out then arrives beside
    // him as he shoots, the ball passing it out of its catch angles (the
    // engine's shots with the goalie within 3 m of the ball scored 95 %,
    // the real logs have none): it keeps its guard point instead. With the
    // dribbler 8 m behind his push, the goalie gets there first and comes out.
    // (Quiet physics: the goalie that ran out stood 3.04 m off its line after
    // four cycles, the one that keeps its guard point 2.40 m.)
    let keeper = pid(Side::Left, 1);
    let attacker = pid(Side::Right, 9);
    for (gap, beaten) in [(1.5, true), (8.0, false)] {
        let ball = Vec2::new(-40.3, 0.0);
        let start = ball + Vec2::new(gap, 0.0);
        let mut w = world_with(quiet(Profile::v19()), &[(keeper, Vec2::new(-51.2, 0.0), 0.0), (attacker, start, 180.0)]);
        trainer::place_player(&mut w, attacker, start, Vec2::new(-0.6, 0.0), 180.0);
        trainer::place_ball(&mut w, ball, Vec2::new(-0.7, 0.0));
        let mut team = Team::new(Side::Left, &preset("elite").unwrap(), 5);
        let mut frame = Frame::empty();
        let mut tally = Tally::default();
        let mut deepest = f64::MIN;
        for _ in 0..4 {
            chase_cycle(&mut w, &mut frame, &mut team, attacker, &mut tally);
            deepest = deepest.max(w.player(keeper).pos.x + 52.5);
        }
        if beaten {
            assert!(deepest < 2.7, "it ran out at a ball the dribbler gets first: {deepest:.2} m off its line");
        } else {
            assert!(deepest > 3.0 || tally.catches[0] > 0, "it did not come out for a ball it gets first: {deepest:.2} m off its line");
        }
    }
}

#[test]
fn a_defender_goes_for_the_push_the_goalie_leaves_to_the_dribbler() {
    // As above, the dribbler 1.5 m behind his push: the goalie, though
    // quicker to the ball than our defender 9 m away, keeps its guard
    // point, so the defender goes for it (before, both left it to the
    // other, and the dribbler had the ball unchallenged). Quiet physics:
    // in four cycles the defender closes 9.82 -> 6.44 m; the old one,
    // holding its place in the shape, 9.82 -> 7.79 m.
    let keeper = pid(Side::Left, 1);
    let back = pid(Side::Left, 4);
    let attacker = pid(Side::Right, 9);
    let ball = Vec2::new(-40.3, 0.0);
    let start = ball + Vec2::new(1.5, 0.0);
    let mut w = world_with(quiet(Profile::v19()), &[(keeper, Vec2::new(-51.2, 0.0), 0.0), (back, Vec2::new(-46.0, 8.0), 90.0), (attacker, start, 180.0)]);
    trainer::place_player(&mut w, attacker, start, Vec2::new(-0.6, 0.0), 180.0);
    trainer::place_ball(&mut w, ball, Vec2::new(-0.7, 0.0));
    let mut team = Team::new(Side::Left, &preset("elite").unwrap(), 5);
    let mut frame = Frame::empty();
    let mut tally = Tally::default();
    let before = w.player(back).pos.dist(w.ball.pos);
    for _ in 0..4 {
        chase_cycle(&mut w, &mut frame, &mut team, attacker, &mut tally);
    }
    let after = w.player(back).pos.dist(w.ball.pos);
    assert!(after < before - 3.0, "the defender did not go for the ball: {before:.2} -> {after:.2} m");
}
