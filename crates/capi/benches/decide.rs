//! libgoalmine through its extern "C" functions, on the scene of
//! goalmine-team's shoot_decision bench (a goalie and four defenders):
//! `gm_decide` with the fixture MLP over 15 targets (the worst case, p_min 0:
//! every target scored, and the paper's options), `gm_decide_kok`, and
//! `gm_features` for one target. Goals: gm_decide <= 20 us, gm_features <= 2 us.
//! Beside them, at the same moment (the machine is shared, so only
//! side-by-side numbers compare), the Rust calls they wrap: goalmine-team's
//! PaperPolicy::decide and goalmine-mining's shot_features_for_kicks.
//! `cargo bench -p goalmine-capi --bench decide`

#[path = "../tests/support/mod.rs"]
mod support;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use goalmine::*;
use goalmine_core::{PlayMode, PlayerId, Profile, Side, Vec2};
use goalmine_engine::{trainer, Observation, World};
use goalmine_mining::{shot_features_for_kicks, ShotContext, N_FEATURES};
use goalmine_team::{load_bound_model, PaperOptions, PaperPolicy, ShootPolicy};
use std::ffi::CString;

fn world() -> World {
    let mut w = World::new(Profile::v19(), 7).expect("v19 validates");
    let players = [
        (PlayerId::new(Side::Left, 9), Vec2::new(33.0, 4.0), 10.0),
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

fn load(name: &str) -> *mut gm_model {
    let path =
        CString::new(support::model_fixture(name).to_str().expect("UTF-8 path")).expect("no NUL");
    // SAFETY: a valid path; err may be NULL.
    let m = unsafe { gm_model_load(path.as_ptr(), std::ptr::null_mut()) };
    assert!(!m.is_null(), "fixture {name} loads");
    m
}

fn bench(c: &mut Criterion) {
    let w = world();
    let frame = w.to_frame();
    let shooter = PlayerId::new(Side::Left, 9);
    let scene = support::scene_of(&frame, shooter, &w.player_types);
    let v19 = CString::new("v19").expect("no NUL");
    // SAFETY: a valid name; err may be NULL.
    let params = unsafe { gm_params_default(v19.as_ptr(), std::ptr::null_mut()) };
    let (mlp, lda) = (load("mlp.model.json"), load("lda.model.json"));
    let worst = gm_options {
        p_min: 0.0,
        ..gm_options_default()
    };
    let paper = gm_options_default();
    let mut out = gm_decision::default();
    // SAFETY (every call below): valid handles, scene, options and outputs.
    assert_eq!(
        unsafe { gm_decide(mlp, params, &scene, &worst, &mut out) },
        gm_status::GM_OK
    );
    assert_eq!(out.evaluated, 1, "the scene is a shooting situation");
    let target = out.target;
    let kick = Vec2::polar(out.kick_speed, out.kick_direction.to_radians());
    let mut features = [0.0; GM_FEATURE_COUNT];
    let mut g = c.benchmark_group("capi");
    g.bench_function("gm_decide_mlp_15_targets_all_scored", |b| {
        b.iter(|| unsafe { gm_decide(mlp, params, black_box(&scene), &worst, &mut out) })
    });
    g.bench_function("gm_decide_mlp_15_targets", |b| {
        b.iter(|| unsafe { gm_decide(mlp, params, black_box(&scene), &paper, &mut out) })
    });
    g.bench_function("gm_decide_kok_lda_15_targets", |b| {
        b.iter(|| unsafe { gm_decide_kok(lda, params, black_box(&scene), &paper, &mut out) })
    });
    g.bench_function("gm_features_one_target", |b| {
        b.iter(|| unsafe {
            gm_features(
                params,
                black_box(&scene),
                target,
                GM_KICK_SPEED_MAX,
                GM_SIGMA_KOK,
                features.as_mut_ptr(),
                features.len(),
            )
        })
    });
    // The Rust calls underneath, on the same world.
    let obs = Observation {
        frame: &frame,
        me: shooter,
        profile: &w.profile,
        player_types: &w.player_types,
    };
    let bound = load_bound_model(&support::model_fixture("mlp.model.json")).expect("fixture mlp");
    let mut rust_worst = PaperPolicy::new(
        bound,
        PaperOptions {
            p_min: 0.0,
            ..Default::default()
        },
    )
    .expect("options");
    g.bench_function("rust_paper_policy_15_targets_all_scored", |b| {
        b.iter(|| black_box(rust_worst.decide(black_box(&obs), shooter)))
    });
    let velocity = [kick];
    let mut ctx = ShotContext::new(&frame, shooter, frame.ball.pos, frame.ball.vel, &w.profile);
    ctx.player_types = &w.player_types;
    let mut rust_features = [[0.0; N_FEATURES]];
    g.bench_function("rust_shot_features_for_kicks_one_target", |b| {
        b.iter(|| shot_features_for_kicks(black_box(&ctx), &velocity, &mut rust_features))
    });
    g.finish();
    // SAFETY: handles from the library, freed once.
    unsafe {
        gm_model_free(mlp);
        gm_model_free(lda);
        gm_params_free(params);
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
