//! One shoot decision on one core: the paper's policy (15 target points, the
//! 36 shot variables per kick, the fixture paper MLP), Kok's (the same
//! scan, the fixture LDA) and the HELIOS-style reach policy (`elite`'s 15
//! targets, every one weighed), on a scene with a goalie and four defenders.
//! Goal: <= 20 us per paper decision.
//! `cargo bench -p goalmine-team --bench shoot_decision`

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use goalmine_core::{PlayMode, PlayerId, Profile, Side, Vec2};
use goalmine_engine::{trainer, Observation, World};
use goalmine_team::{KokOptions, KokPolicy, PaperOptions, PaperPolicy, ReachPolicy, ShootPolicy};
use std::path::PathBuf;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../model/tests/fixtures").join(name)
}

fn scene() -> World {
    let mut w = World::new(Profile::v19(), 7).expect("v19 validates");
    let shooter = PlayerId::new(Side::Left, 9);
    let players = [
        (shooter, Vec2::new(33.0, 4.0), 10.0),
        (PlayerId::new(Side::Right, 1), Vec2::new(50.0, 1.5), 180.0),
        (PlayerId::new(Side::Right, 2), Vec2::new(40.0, 2.0), 180.0),
        (PlayerId::new(Side::Right, 3), Vec2::new(42.0, -5.0), 180.0),
        (PlayerId::new(Side::Right, 4), Vec2::new(38.0, 9.0), 180.0),
        (PlayerId::new(Side::Right, 5), Vec2::new(30.0, -3.0), 180.0),
    ];
    for (id, pos, body) in players {
        w.connect(id, id.unum == 1);
        trainer::place_player(&mut w, id, pos, Vec2::ZERO, body);
    }
    trainer::place_ball(&mut w, Vec2::new(33.6, 4.1), Vec2::new(0.3, 0.0));
    trainer::change_mode(&mut w, PlayMode::PlayOn, &mut ());
    w
}

fn bench(c: &mut Criterion) {
    let w = scene();
    let frame = w.to_frame();
    let shooter = PlayerId::new(Side::Left, 9);
    let obs = Observation { frame: &frame, me: shooter, profile: &w.profile, player_types: &w.player_types };
    // The worst case: p_min = 0, every one of the 15 targets is scored by the MLP.
    let mlp = fixture("mlp.model.json");
    let mut worst = PaperPolicy::from_file(&mlp, PaperOptions { p_min: 0.0, ..Default::default() }).expect("fixture mlp");
    let scored = worst.evaluate(&obs, shooter).iter().filter(|t| t.2.is_finite()).count();
    assert_eq!(scored, 15, "the worst case scores every target");
    // The paper's options: the corner points (p ~ 0.5) are dropped before scoring.
    let mut paper = PaperPolicy::from_file(&mlp, PaperOptions::default()).expect("fixture mlp");
    let scored = paper.evaluate(&obs, shooter).iter().filter(|t| t.2.is_finite()).count();
    assert!(scored >= 11, "most targets pass p >= 0.7 here: {scored}");
    let mut kok = KokPolicy::from_file(&fixture("lda.model.json"), KokOptions::default()).expect("fixture lda");
    // Safety -100: every target and speed is weighed and one is chosen.
    let mut reach = ReachPolicy::new(15, 25.0, -100.0);
    assert!(reach.decide(&obs, shooter).is_some(), "the reach policy shoots from 20 m");
    let mut g = c.benchmark_group("shoot_decision");
    g.bench_function("paper_mlp_15_points_all_scored", |b| b.iter(|| black_box(worst.decide(black_box(&obs), shooter))));
    g.bench_function("paper_mlp_15_points", |b| b.iter(|| black_box(paper.decide(black_box(&obs), shooter))));
    g.bench_function("kok_lda_15_points", |b| b.iter(|| black_box(kok.decide(black_box(&obs), shooter))));
    g.bench_function("reach_15_targets", |b| b.iter(|| black_box(reach.decide(black_box(&obs), shooter))));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
