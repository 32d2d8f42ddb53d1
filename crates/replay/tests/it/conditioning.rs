//! A random outcome that decides the group (a tackle that got the ball, or
//! not): the real value is compared with the draws in which the same
//! happened, so a tackle the engine models right comes out calibrated
//! although the draws of the cycle mix successes and failures.

use goalmine_core::{state, BodyCommand, ClientCommand, Frame, PlayMode, PlayerId, Profile, Side, Vec2};
use goalmine_engine::replay::HiddenState;
use goalmine_engine::{trainer, World};
use goalmine_replay::input::Cycle;
use goalmine_replay::{replay_matches, MatchInput, ReplayOptions};

/// A tackler with the ball 1.78 m in front of it (rcssserver's failure
/// probability (1.78 / tackle_dist)^6 = 0.50), and `n` outcomes of the same
/// start with a successful tackle, each from its own seed.
fn tackles(n: usize) -> MatchInput {
    let profile = Profile::v19();
    let mut w = World::new(profile.clone(), 1).unwrap();
    let tackler = PlayerId::new(Side::Left, 6);
    let other = PlayerId::new(Side::Right, 6);
    w.connect(tackler, false);
    w.connect(other, false);
    trainer::place_player(&mut w, tackler, Vec2::new(0.0, 10.0), Vec2::ZERO, 0.0);
    trainer::place_player(&mut w, other, Vec2::new(-20.0, -10.0), Vec2::ZERO, 0.0);
    let fail = goalmine_core::math::powf(1.78 / profile.server.tackle_dist, profile.server.tackle_exponent);
    assert!((fail - 0.5).abs() < 0.01, "{fail}");
    trainer::place_ball(&mut w, Vec2::new(1.78, 10.0), Vec2::new(0.3, 0.1));
    trainer::change_mode(&mut w, PlayMode::PlayOn, &mut ());
    let start = w.to_frame();
    let mut commands = [ClientCommand::NONE; 22];
    commands[tackler.index()] = ClientCommand::body(BodyCommand::Tackle { power_or_dir: 30.0, foul: false });
    let mut frames: Vec<Frame> = Vec::new();
    let mut cycles = Vec::new();
    let mut seed = 0;
    while cycles.len() < n {
        seed += 1;
        let mut next = w.clone();
        next.rng = goalmine_core::Rng::new(seed);
        goalmine_engine::step(&mut next, &commands, &mut ());
        let f = next.to_frame();
        let p = f.player(tackler);
        if !p.has(state::TACKLE) || p.has(state::TACKLE_FAULT) {
            continue;
        }
        cycles.push(Cycle { index: frames.len(), commands, hidden: [HiddenState::default(); 22], mode_change: false, last_touch: None });
        frames.push(start.clone());
        frames.push(f);
    }
    MatchInput {
        name: "tackles".into(),
        profile,
        player_types: w.player_types.clone(),
        frames,
        cycles,
        command_agreement: 1.0,
        warnings: Vec::new(),
    }
}

#[test]
fn a_successful_tackle_is_compared_with_the_draws_where_it_succeeded() {
    let input = tackles(400);
    let opts = ReplayOptions { draws: 100, threads: 2, position_rounding: false, ..ReplayOptions::default() };
    let report = replay_matches(std::slice::from_ref(&input), &opts, &|_, _| true).unwrap();
    let ball = report.group("ball_tackled").expect("the ball's group");
    assert_eq!(ball.object_cycles, 400);
    // About half the draws of each cycle succeed, as in rcssserver.
    assert!((0.4..0.6).contains(&ball.reproduced_share), "{}", ball.reproduced_share);
    assert_eq!(ball.unreproduced, 0);
    // Given the success, the real ball is one more draw: uniform PITs.
    let s = &ball.summary;
    let d_max = 2.0 * 1.63 / (s.samples as f64).sqrt();
    assert!(s.ks_d < d_max && s.outside_99 < 0.025, "{s:?}");
    let tackler = report.group("tackle_success").expect("the tackler's group");
    assert!(tackler.summary.ks_d < 2.0 * 1.63 / (tackler.summary.samples as f64).sqrt(), "{:?}", tackler.summary);
}
