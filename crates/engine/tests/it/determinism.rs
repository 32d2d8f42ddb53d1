//! One seed, one match, bit for bit; bad input is counted, never a crash.

use crate::support::*;
use goalmine_core::{BodyCommand, ClientCommand, Frame, PlayMode, Profile, ServerParams};
use goalmine_engine::{scripted::scripted_commands, step, trainer, Recorder, World};

fn play(seed: u64, profile: Profile, cycles: usize) -> Vec<Frame> {
    let mut w = World::new(profile, seed).unwrap();
    w.connect_all();
    let mut rec = Recorder::with_frames();
    let mut cmds = [ClientCommand::NONE; 22];
    for _ in 0..cycles {
        if w.play_mode == PlayMode::BeforeKickOff {
            trainer::start(&mut w, &mut rec);
        }
        scripted_commands(&w, &mut cmds);
        step(&mut w, &cmds, &mut rec);
    }
    rec.frames
}

fn bits(frames: &[Frame]) -> Vec<u64> {
    frames
        .iter()
        .flat_map(|f| {
            let mut v = vec![f.time as u64, f.ball.pos.x.to_bits(), f.ball.pos.y.to_bits(), f.ball.vel.x.to_bits()];
            for p in &f.players {
                v.extend([p.pos.x.to_bits(), p.pos.y.to_bits(), p.body.to_bits(), p.stamina.to_bits(), p.state as u64]);
            }
            v
        })
        .collect()
}

#[test]
fn same_seed_same_match_bit_for_bit() {
    for profile in [Profile::v19(), Profile::v11()] {
        let a = play(99, profile.clone(), 1500);
        let b = play(99, profile.clone(), 1500);
        assert_eq!(bits(&a), bits(&b));
        let c = play(100, profile, 1500);
        assert_ne!(bits(&a), bits(&c), "another seed gives another match");
    }
}

#[test]
fn a_full_scripted_match_reaches_time_over_with_sane_state() {
    let frames = play(5, Profile::v19(), 12000);
    let last = frames.last().unwrap();
    assert_eq!(last.play_mode, PlayMode::TimeOver);
    assert_eq!(last.time, 6000);
    for f in &frames {
        assert!(f.ball.pos.is_finite());
        for p in &f.players {
            assert!(p.pos.x.abs() <= 57.5 + 1e-9 && p.pos.y.abs() <= 39.0 + 1e-9);
            assert!(p.vel.norm() <= 1.05 * 1.0 + 1e-9, "speed cap");
            assert!(p.stamina >= 0.0 && p.stamina <= 8000.0);
            assert!(p.neck.abs() <= 90.0 + 1e-9);
        }
    }
}

#[test]
fn nan_and_infinite_arguments_are_ignored_and_counted() {
    let mut w = world_with(Profile::v19(), &[(pid(L, 2), goalmine_core::Vec2::ZERO, 0.0)]);
    trainer::place_ball(&mut w, goalmine_core::Vec2::new(0.4, 0.0), goalmine_core::Vec2::ZERO);
    let before = w.clone();
    let mut rec = Recorder::default();
    for c in [
        BodyCommand::Kick { power: f64::NAN, dir: 0.0 },
        BodyCommand::Dash { power: f64::INFINITY, dir: 0.0 },
        BodyCommand::Turn { moment: f64::NEG_INFINITY },
        BodyCommand::Move { x: f64::NAN, y: 1.0 },
    ] {
        step_with(&mut w, &[(pid(L, 2), c)], &mut rec);
    }
    let mut cmds = [ClientCommand::NONE; 22];
    cmds[pid(L, 2).index()] = ClientCommand { body: None, turn_neck: Some(f64::NAN) };
    step(&mut w, &cmds, &mut rec);
    assert_eq!(w.stats.malformed_commands, 5);
    assert_eq!(w.ball.pos, before.ball.pos);
    assert_eq!(w.player(pid(L, 2)).pos, before.player(pid(L, 2)).pos);
    assert!(w.players.iter().all(|p| p.pos.is_finite()));
}

#[test]
fn out_of_range_parameters_are_refused_naming_the_parameter() {
    let mut p = Profile::v19();
    p.server.ball_decay = -0.5;
    let err = World::new(p, 1).unwrap_err();
    assert!(err.to_string().contains("ball_decay"), "{err}");
    let p = Profile { server: ServerParams { goal_width: 0.0, ..ServerParams::default() }, ..Profile::v19() };
    let err = World::new(p, 1).unwrap_err();
    assert!(err.to_string().contains("goal_width"), "{err}");
}

#[test]
fn only_one_body_command_and_moves_only_before_kick_off() {
    // A move in play_on is ignored.
    let mut w = world_with(Profile::v19(), &[(pid(L, 2), goalmine_core::Vec2::ZERO, 0.0)]);
    step_with(&mut w, &[(pid(L, 2), BodyCommand::Move { x: -10.0, y: 5.0 })], &mut Recorder::default());
    assert!(w.player(pid(L, 2)).pos.norm() < 1e-9);
    // A right-team move is mirrored by the server.
    let mut w = World::new(Profile::v19(), 1).unwrap();
    w.connect_all();
    step_with(&mut w, &[(pid(R, 5), BodyCommand::Move { x: -10.0, y: 5.0 })], &mut Recorder::default());
    assert_eq!(w.player(pid(R, 5)).pos, goalmine_core::Vec2::new(10.0, -5.0));
}

/// FNV-1a of `bits(play(99, v19, 1500))`, the scripted match above, written on one machine. The
/// engine alone (no team): when the play crate's pinned log bytes change and this does not,
/// the change is in the teams or the log writer.
const PINNED_SCRIPTED_FNV: u64 = 0x9cae_ef73_bd38_6aa0;

#[test]
fn the_same_scripted_match_on_every_machine() {
    let got = bits(&play(99, Profile::v19(), 1500))
        .iter()
        .fold(0xcbf2_9ce4_8422_2325_u64, |h, &w| (h ^ w).wrapping_mul(0x0100_0000_01b3));
    assert_eq!(
        got, PINNED_SCRIPTED_FNV,
        "the scripted match of seed 99 changed ({got:#018x}). If the engine changed on purpose, pin the new \
         value and say so in the commit; if nothing changed, a result depends on the machine (docs/DETERMINISM.md)"
    );
}
