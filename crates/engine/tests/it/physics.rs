//! rcss-physics.md 12, items 1-10: ball and player kinematics, noise, stamina.

// Hand-computed truths use std's functions, independent of goalmine_core::math; compared within tolerances.
#![allow(clippy::disallowed_methods)]

use crate::support::*;
use goalmine_core::{kinematics, BodyCommand, Profile, Vec2};
use goalmine_engine::lab::{kick_noise, KickSource};
use goalmine_engine::{trainer, Recorder};

fn kick_from_rest(profile: Profile, ball_vel: Vec2) -> goalmine_engine::World {
    let p0 = Vec2::new(-30.0, 0.0);
    let mut w = world_with(quiet(profile), &[(pid(L, 2), p0, 0.0)]);
    let b = ball_touching(&w, p0);
    trainer::place_ball(&mut w, b, ball_vel);
    step_with(&mut w, &[(pid(L, 2), BodyCommand::Kick { power: 100.0, dir: 0.0 })], &mut Recorder::default());
    w
}

#[test]
fn item_1_full_kick_from_rest_travels_45_m() {
    let mut w = kick_from_rest(Profile::v19(), Vec2::ZERO);
    let x0 = -30.0 + 0.385;
    assert!(close(w.ball.pos.x - x0, 2.7, 1e-9), "first displacement {}", w.ball.pos.x - x0);
    w.profile.server.ball_stuck_area = -1.0; // no drop ball while it crawls
    idle(&mut w, 400, &mut Recorder::default());
    assert!(close(w.ball.pos.x - x0, 45.0, 1e-6), "total {}", w.ball.pos.x - x0);
}

#[test]
fn item_1_kick_on_a_moving_ball_is_capped_at_speed_max() {
    // A ball already moving at 1.0 m/cycle (trainer-set), kicked with 2.7 more:
    // v19 caps at 3.0 (limit 50 m), v11 at 2.7 (45 m).
    for (profile, cap) in [(Profile::v19(), 3.0), (Profile::v11(), 2.7)] {
        let w = kick_from_rest(profile, Vec2::new(1.0, 0.0));
        assert!(close(w.ball.vel.x, cap * 0.94, 1e-9), "cap {cap}: v {}", w.ball.vel.x);
    }
}

#[test]
fn item_2_and_3_distance_and_speed_after_n_cycles() {
    let mut w = kick_from_rest(Profile::v19(), Vec2::ZERO);
    let x0 = -30.0 + 0.385;
    let mut n = 1;
    for target in [5, 10, 20, 50] {
        idle(&mut w, target - n, &mut Recorder::default());
        n = target;
        let d = kinematics::ball_travel(2.7, 0.94, n as f64);
        assert!(close(w.ball.pos.x - x0, d, 1e-9), "n={n}");
        // The reported speed has been decayed once more: 0.94^(n) * v0 after n moves.
        assert!(close(w.ball.vel.x, 2.7 * 0.94f64.powi(n as i32), 1e-9));
    }
    // Below 0.01 m/cycle after about 90.5 cycles.
    let n = (0.01f64 / 2.7).ln() / 0.94f64.ln();
    assert!(close(n, 90.5, 0.1));
}

#[test]
fn item_4_kick_power_factor_at_the_edge() {
    // Edge straight ahead: factor 0.75 -> 2.025; edge behind: 0.5 -> 1.35.
    for (offset, want) in [(Vec2::new(1.085, 0.0), 2.025), (Vec2::new(-1.085, 0.0), 1.35)] {
        let p0 = Vec2::new(0.0, 0.0);
        let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 2), p0, 0.0)]);
        trainer::place_ball(&mut w, p0 + offset, Vec2::ZERO);
        let mut rec = Recorder::default();
        step_with(&mut w, &[(pid(L, 2), BodyCommand::Kick { power: 100.0, dir: 0.0 })], &mut rec);
        // (A ball kicked from behind then runs into the kicker: read the kick itself.)
        let accel = rec.events.iter().find_map(|(_, _, e)| match e {
            goalmine_engine::Event::Kick { accel, .. } => Some(*accel),
            _ => None,
        });
        let accel = accel.expect("the kick succeeded");
        assert!(close(accel.x, want, 1e-9) && close(accel.y, 0.0, 1e-12), "want {want}, got {accel:?}");
    }
    assert!(close(Profile::v19().server.kickable_area(), 1.085, 1e-12));
}

#[test]
fn item_5_mean_first_cycle_speed_of_a_real_kick() {
    // A real (kick 100 0) with a 1 mm gap: expected mean about 2.683 (measured 2.6845).
    let mut w = world_with(Profile::v19(), &[(pid(L, 2), Vec2::ZERO, 0.0)]);
    w.profile.server.ball_stuck_area = -1.0; // the ball is re-placed at one spot each trial
    w.profile.server.half_time = -1; // and the trials outlast a half
    let n = 4000;
    let mut sum = 0.0;
    for _ in 0..n {
        trainer::place_player(&mut w, pid(L, 2), Vec2::ZERO, Vec2::ZERO, 0.0);
        trainer::place_ball(&mut w, Vec2::new(0.386, 0.0), Vec2::ZERO);
        step_with(&mut w, &[(pid(L, 2), BodyCommand::Kick { power: 100.0, dir: 0.0 })], &mut Recorder::default());
        sum += w.ball.vel.norm() / 0.94;
    }
    let mean = sum / n as f64;
    assert!(close(mean, 2.684, 0.004), "mean first speed {mean}");
}

fn distances() -> Vec<f64> {
    (1..=8).map(|k| 5.0 * k as f64).collect()
}

/// Measured on the real rcssserver 19 (rcss-physics.md 12.6, first run) and
/// the v11 model's Monte Carlo; the engine must be within 8 %.
#[test]
fn item_6_lateral_spread_matches_the_real_server_within_8_percent() {
    let cases: [(Profile, KickSource, [f64; 8]); 3] = [
        (Profile::v19(), KickSource::TrainerVelocity, [0.112, 0.283, 0.498, 0.751, 1.038, 1.365, 1.734, 2.148]),
        (Profile::v19(), KickSource::Kick, [0.135, 0.317, 0.545, 0.811, 1.124, 1.483, 1.882, 2.284]),
        (Profile::v11(), KickSource::Kick, [0.159, 0.390, 0.688, 1.049, 1.471, 1.955, 2.505, 3.033]),
    ];
    for (profile, source, want) in cases {
        let r = kick_noise(&profile, 3000, 11, &distances(), source).unwrap();
        for (k, (&got, &w)) in r.std.iter().zip(&want).enumerate() {
            let rel = got / w - 1.0;
            assert!(rel.abs() <= 0.08, "{} {:?} at {} m: {got:.3} vs {w:.3} ({:+.1}%)", r.profile, source, r.distances[k], rel * 100.0);
        }
    }
}

#[test]
fn item_6_a_wrong_noise_model_fails_the_same_check() {
    // The square model under v19 rules is sqrt(2) too wide: the check must catch it.
    let mut p = Profile::v19();
    p.rules.noise_model = goalmine_core::NoiseModel::Square;
    let r = kick_noise(&p, 3000, 11, &[20.0], KickSource::TrainerVelocity).unwrap();
    assert!(r.std[0] / 0.751 - 1.0 > 0.08, "square noise gave {}", r.std[0]);
}

#[test]
fn item_7_no_bias() {
    let r = kick_noise(&Profile::v19(), 3000, 5, &[10.0], KickSource::TrainerVelocity).unwrap();
    let se = r.std[0] / (r.reached[0] as f64).sqrt();
    assert!(r.mean[0].abs() < 4.0 * se, "mean {} se {}", r.mean[0], se);
}

#[test]
fn item_8_dash_from_rest() {
    let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 2), Vec2::ZERO, 0.0)]);
    let mut prev = 0.0;
    let mut steps = vec![];
    for _ in 0..10 {
        step_with(&mut w, &[(pid(L, 2), BodyCommand::Dash { power: 100.0, dir: 0.0 })], &mut Recorder::default());
        let x = w.player(pid(L, 2)).pos.x;
        steps.push(x - prev);
        prev = x;
    }
    for (got, want) in steps.iter().zip([0.6, 0.84, 0.936, 0.9744]) {
        assert!(close(*got, want, 1e-9), "{steps:?}");
    }
    assert!(close(prev, 10.0 - (2.0 / 3.0) * (1.0 - 0.4f64.powi(10)), 1e-9), "10 dashes: {prev}");
    assert!(close(prev, 9.33, 0.005));
}

#[test]
fn item_9_stamina_of_continuous_full_dashes() {
    let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 2), Vec2::new(-50.0, 0.0), 0.0)]);
    let mut reached = None;
    for n in 1..=400 {
        // Keep the player on the pitch: dash back and forth is not needed, the
        // stamina model does not care where the player is.
        trainer::place_player(&mut w, pid(L, 2), Vec2::new(-50.0, 0.0), Vec2::ZERO, 0.0);
        step_with(&mut w, &[(pid(L, 2), BodyCommand::Dash { power: 100.0, dir: 0.0 })], &mut Recorder::default());
        let p = w.player(pid(L, 2));
        if n == 1 {
            assert!(close(p.stamina, 8000.0 - 100.0 + 45.0, 1e-9), "net 55 per cycle: {}", p.stamina);
        }
        if reached.is_none() && p.stamina <= 2400.0 {
            reached = Some(n);
        }
    }
    let n = reached.unwrap();
    assert!((101..=103).contains(&n), "2400 reached after {n} cycles");
    let p = w.player(pid(L, 2));
    assert!(close(p.effort, 0.6, 1e-9), "effort floor: {}", p.effort);
    assert!(p.recovery < 1.0 && p.recovery >= 0.5);
    // Capacity: 130600 covers about 2902 cycles of 45.
    assert!(close(130600.0 / 45.0, 2902.0, 1.0));
}

#[test]
fn item_9_v11_effort_quirk_recovers_above_1200() {
    let mut w = world_with(quiet(Profile::v11()), &[(pid(L, 2), Vec2::ZERO, 0.0)]);
    trainer::set_stamina(&mut w, pid(L, 2), 1300.0);
    w.player_mut(pid(L, 2)).effort = 0.7;
    idle(&mut w, 1, &mut Recorder::default());
    assert!(close(w.player(pid(L, 2)).effort, 0.71, 1e-9), "v11 raises effort above 0.3 * 4000");
    let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 2), Vec2::ZERO, 0.0)]);
    trainer::set_stamina(&mut w, pid(L, 2), 3000.0);
    w.player_mut(pid(L, 2)).effort = 0.7;
    idle(&mut w, 1, &mut Recorder::default());
    assert!(close(w.player(pid(L, 2)).effort, 0.7, 1e-9), "v19 waits for 0.6 * 8000");
}

#[test]
fn item_10_turn_depends_on_speed() {
    for (speed, want) in [(0.0, 180.0), (0.5, 180.0 / 3.5), (1.0, 30.0)] {
        let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 2), Vec2::ZERO, 0.0)]);
        trainer::place_player(&mut w, pid(L, 2), Vec2::ZERO, Vec2::new(0.0, speed), 0.0);
        step_with(&mut w, &[(pid(L, 2), BodyCommand::Turn { moment: if speed == 0.0 { 179.999 } else { 180.0 } })], &mut Recorder::default());
        let body = w.player(pid(L, 2)).body.to_degrees();
        let want = if speed == 0.0 { 179.999 } else { want };
        assert!(close(body, want, 1e-6), "speed {speed}: turned {body}");
    }
    // With noise: 180 * (1 +- 0.1), never more.
    let mut w = world_with(Profile::v19(), &[(pid(L, 2), Vec2::ZERO, 0.0)]);
    for _ in 0..200 {
        trainer::place_player(&mut w, pid(L, 2), Vec2::ZERO, Vec2::ZERO, 0.0);
        step_with(&mut w, &[(pid(L, 2), BodyCommand::Turn { moment: 100.0 })], &mut Recorder::default());
        let b = w.player(pid(L, 2)).body.to_degrees();
        assert!((90.0 - 1e-9..=110.0 + 1e-9).contains(&b), "{b}");
    }
}

#[test]
fn dash_direction_rates() {
    // Side dash at 90 deg: 0.4 of a forward dash; backward 180: 0.7.
    for (dir, rate) in [(90.0, 0.4), (180.0, 0.7), (-90.0, 0.4)] {
        let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 2), Vec2::ZERO, 0.0)]);
        step_with(&mut w, &[(pid(L, 2), BodyCommand::Dash { power: 100.0, dir })], &mut Recorder::default());
        let moved = w.player(pid(L, 2)).pos.norm();
        assert!(close(moved, 0.6 * rate, 1e-9), "dir {dir}: {moved}");
    }
}

#[test]
fn the_refit_of_kok_sigma_is_the_fixed_measurement_and_its_cache_tells_profiles_apart() {
    use goalmine_engine::lab::{kick_noise_fit, REFIT_DISTANCES, REFIT_SEED, REFIT_TRIALS};
    for profile in [Profile::v19(), Profile::v11()] {
        let r = kick_noise(&profile, REFIT_TRIALS, REFIT_SEED, &REFIT_DISTANCES, KickSource::Kick).unwrap();
        assert_eq!(kick_noise_fit(&profile), (r.fit_a, r.d_max), "{}", profile.name);
        assert_eq!(kick_noise_fit(&profile), (r.fit_a, r.d_max), "{} (cached)", profile.name);
    }
    // A parameter the old extraction cache left out: a cached v19 refit must
    // not answer for a profile whose left kickers are noisier.
    let mut noisy = Profile::v19();
    noisy.server.kick_rand_factor_l *= 4.0;
    let (a19, _) = kick_noise_fit(&Profile::v19());
    let (a_noisy, _) = kick_noise_fit(&noisy);
    assert!(a_noisy > a19 * 1.05, "noisier kicks, A {a_noisy} vs {a19}");
}
