//! rcss-physics.md 12, item 11, and section 7: the goalie's catch.

use crate::support::*;
use goalmine_core::{pitch, state, BodyCommand, PlayMode, Profile, Vec2};
use goalmine_engine::{trainer, Event, Recorder, World};

const GOALIE_POS: Vec2 = Vec2::new(-50.0, 0.0);

fn goalie_world(profile: Profile, ball: Vec2) -> World {
    let mut w = world_with(profile, &[(pid(L, 1), GOALIE_POS, 0.0), (pid(R, 9), Vec2::new(-30.0, 5.0), 180.0)]);
    trainer::place_ball(&mut w, ball, Vec2::ZERO);
    w
}

fn try_catch(w: &mut World, dir: f64) -> Recorder {
    let mut rec = Recorder::default();
    step_with(w, &[(pid(L, 1), BodyCommand::Catch { dir })], &mut rec);
    rec
}

fn caught(rec: &Recorder) -> bool {
    rec.events.iter().any(|(_, _, e)| matches!(e, Event::Catch { success: true, .. }))
}

#[test]
fn catch_rectangle_is_1_2_by_1_0_and_reaches_1_30() {
    let reach = (1.2f64 * 1.2 + 0.5 * 0.5).sqrt();
    assert!(close(reach, 1.30, 0.005));
    // Just inside the far corner of the rectangle: caught; just outside: not.
    for (ball, want) in [
        (Vec2::new(1.19, 0.49), true),
        (Vec2::new(1.21, 0.0), false),
        (Vec2::new(0.6, 0.51), false),
        (Vec2::new(-0.3, 0.0), false),
    ] {
        let mut w = goalie_world(Profile::v19(), GOALIE_POS + ball);
        assert_eq!(caught(&try_catch(&mut w, 0.0)), want, "ball at {ball:?}");
    }
}

#[test]
fn successful_catch_gives_free_kick_ball_held_and_ban() {
    let mut w = goalie_world(Profile::v19(), GOALIE_POS + Vec2::new(0.8, 0.3));
    let rec = try_catch(&mut w, 0.0);
    assert!(caught(&rec));
    assert_eq!(w.play_mode, PlayMode::FreeKickL);
    let g = w.player(pid(L, 1));
    assert!(close(w.ball.pos.dist(g.pos), 0.385, 1e-9), "held 0.385 m in front");
    assert!(close(goalmine_core::normalize_angle((w.ball.pos - g.pos).angle() - g.body), 0.0, 1e-9));
    assert_eq!(w.to_frame().player(pid(L, 1)).state & (state::CATCH | state::CATCH_FAULT), state::CATCH);
    // Ban of 5 cycles, counted down once per step (one already gone).
    assert_eq!(g.catch_ban, 4);
    assert!(rec.events.iter().any(|(_, _, e)| matches!(e, Event::Referee(goalmine_engine::RefereeCall::GoalieCatch(_)))));
}

#[test]
fn no_catch_behind_the_shoulders_since_v17() {
    // dir is clipped to [-90, 90]: a ball straight behind cannot be caught.
    let mut w = goalie_world(Profile::v19(), GOALIE_POS + Vec2::new(-0.8, 0.0));
    assert!(!caught(&try_catch(&mut w, 180.0)));
}

#[test]
fn v11_catch_area_is_2_0_long() {
    let mut w = goalie_world(Profile::v11(), GOALIE_POS + Vec2::new(1.9, 0.0));
    assert!(caught(&try_catch(&mut w, 0.0)));
    let mut w = goalie_world(Profile::v19(), GOALIE_POS + Vec2::new(1.9, 0.0));
    assert!(!caught(&try_catch(&mut w, 0.0)));
}

#[test]
fn stretch_1_3_probability_falls_to_one_half_at_1_2() {
    // Reliable up to 1.2 * 0.7 = 0.84, none beyond 1.56, 0.5 at 1.2.
    let mut p = Profile::v19();
    p.server.ball_rand = 0.0;
    let mut w = goalie_world(p, GOALIE_POS);
    w.player_types[0].catchable_area_l_stretch = 1.3;
    let trials = 4000;
    for (x, want) in [(0.8, 1.0), (1.2, 0.5), (1.55, 0.0278), (1.57, 0.0)] {
        let mut n = 0;
        for _ in 0..trials {
            trainer::change_mode(&mut w, PlayMode::PlayOn, &mut ());
            trainer::place_player(&mut w, pid(L, 1), GOALIE_POS, Vec2::ZERO, 0.0);
            w.player_mut(pid(L, 1)).catch_ban = 0;
            trainer::place_ball(&mut w, GOALIE_POS + Vec2::new(x, 0.0), Vec2::ZERO);
            if caught(&try_catch(&mut w, 0.0)) {
                n += 1;
            }
        }
        let rate = n as f64 / trials as f64;
        assert!(close(rate, want, 0.03), "x = {x}: caught {rate}, want {want}");
    }
}

#[test]
fn catch_during_ban_or_outside_play_on_is_a_fault() {
    let mut w = goalie_world(Profile::v19(), GOALIE_POS + Vec2::new(0.5, 0.0));
    w.player_mut(pid(L, 1)).catch_ban = 3;
    assert!(!caught(&try_catch(&mut w, 0.0)));
    assert!(w.to_frame().player(pid(L, 1)).has(state::CATCH_FAULT));
    let mut w = goalie_world(Profile::v19(), GOALIE_POS + Vec2::new(0.5, 0.0));
    trainer::change_mode(&mut w, PlayMode::KickInL, &mut ());
    assert!(!caught(&try_catch(&mut w, 0.0)));
    // A field player cannot catch.
    let mut w = goalie_world(Profile::v19(), Vec2::new(-29.5, 5.0));
    let mut rec = Recorder::default();
    step_with(&mut w, &[(pid(R, 9), BodyCommand::Catch { dir: 0.0 })], &mut rec);
    assert!(!caught(&rec));
}

#[test]
fn catch_outside_the_penalty_area_is_catch_fault() {
    let x = -52.5 + pitch::PENALTY_AREA_LENGTH + 1.0; // 1 m outside the area
    let mut w = world_with(Profile::v19(), &[(pid(L, 1), Vec2::new(x - 0.5, 0.0), 0.0), (pid(R, 9), Vec2::new(0.0, 0.0), 0.0)]);
    trainer::place_ball(&mut w, Vec2::new(x, 0.0), Vec2::ZERO);
    let rec = try_catch(&mut w, 0.0);
    assert!(caught(&rec));
    assert_eq!(w.play_mode, PlayMode::CatchFaultL);
    // 30 steps later: free kick for the other side, outside the area.
    idle(&mut w, 31, &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::FreeKickR);
    assert!(!pitch::in_penalty_area(w.ball.pos, -1.0, 0.0));
}

#[test]
fn failed_catch_in_the_stretch_zone_punches_the_ball() {
    let mut p = Profile::v19();
    p.server.ball_rand = 0.0;
    let mut w = goalie_world(p, GOALIE_POS);
    w.player_types[0].catchable_area_l_stretch = 1.3;
    // At x = 1.55 the catch nearly always fails; the ball coming at the goalie
    // along -x is sent back along +x.
    let mut punched = 0;
    for _ in 0..50 {
        trainer::change_mode(&mut w, PlayMode::PlayOn, &mut ());
        trainer::place_player(&mut w, pid(L, 1), GOALIE_POS, Vec2::ZERO, 0.0);
        w.player_mut(pid(L, 1)).catch_ban = 0;
        trainer::place_ball(&mut w, GOALIE_POS + Vec2::new(1.55, 0.0), Vec2::new(-0.5, 0.0));
        let rec = try_catch(&mut w, 0.0);
        if rec.events.iter().any(|(_, _, e)| matches!(e, Event::Catch { success: false, punched: true, .. })) {
            punched += 1;
            assert!(w.ball.vel.x > 0.0, "punched back: {:?}", w.ball.vel);
        }
    }
    assert!(punched > 40);
}
