//! gm_decide, gm_decide_kok and gm_features, called through their extern "C"
//! functions on several hundred fixture scenes (a real rcssserver-19 log, an
//! engine match, both attacking directions, no goalie, edge positions), equal
//! goalmine-team's PaperPolicy / KokPolicy and goalmine-mining's
//! shot_features_for_kicks on the same worlds to 1e-12. The cases and the
//! expected values are also written for the C programs (tests/c/).

mod support;

use goalmine::*;
use goalmine_core::{Frame, PlayerId, PlayerType, Vec2};
use goalmine_engine::Observation;
use goalmine_mining::{shot_features_for_kicks, ShotContext, N_FEATURES};
use goalmine_team::kick::{max_speed_toward, KickState};
use goalmine_team::{
    goal_targets, load_bound_model, KokOptions, KokPolicy, PaperOptions, PaperPolicy, ShootPolicy,
};
use std::ffi::{CStr, CString};
use std::fmt::Write as _;
use support::{fixtures, model_fixture, scene_of, Case, WorldParams};

const TOL: f64 = 1e-12;

fn same(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || (a - b).abs() <= TOL
}

fn last_error() -> String {
    // SAFETY: gm_last_error returns a valid NUL-terminated string.
    unsafe { CStr::from_ptr(gm_last_error()) }
        .to_string_lossy()
        .into_owned()
}

fn params_of(w: &WorldParams) -> *mut gm_params {
    let mut err = gm_status::GM_OK;
    let p = if let Some(line) = w.source.strip_prefix("server_param ") {
        let line = CString::new(line).unwrap();
        // SAFETY: valid strings and status.
        unsafe { gm_params_from_server_param(line.as_ptr(), std::ptr::null(), &mut err) }
    } else {
        let name = CString::new(w.source.trim_start_matches("profile ")).unwrap();
        // SAFETY: valid string and status.
        unsafe { gm_params_default(name.as_ptr(), &mut err) }
    };
    assert!(
        !p.is_null() && err == gm_status::GM_OK,
        "{}: {}",
        w.name,
        last_error()
    );
    p
}

fn load(name: &str) -> *mut gm_model {
    let path = CString::new(model_fixture(name).to_str().unwrap()).unwrap();
    let mut err = gm_status::GM_ERR_INTERNAL;
    // SAFETY: valid string and status.
    let m = unsafe { gm_model_load(path.as_ptr(), &mut err) };
    assert!(
        !m.is_null() && err == gm_status::GM_OK,
        "{name}: {}",
        last_error()
    );
    m
}

/// The reference: the Rust policies and mining on the case's own world.
struct Reference {
    paper: Option<goalmine_team::ShotPlan>,
    /// (target, p, score) of every point.
    paper_points: Vec<(Vec2, f64, f64)>,
    kok: Option<goalmine_team::ShotPlan>,
    kok_points: Vec<(Vec2, f64, f64, f64)>,
}

fn reference(paper: &mut PaperPolicy, kok: &mut KokPolicy, c: &Case, w: &WorldParams) -> Reference {
    let obs = Observation {
        frame: &c.frame,
        me: c.kicker,
        profile: &w.profile,
        player_types: &w.types,
    };
    Reference {
        paper: paper.decide(&obs, c.kicker),
        paper_points: paper.evaluate(&obs, c.kicker),
        kok: kok.decide(&obs, c.kicker),
        kok_points: kok.evaluate(&obs, c.kicker),
    }
}

/// Mining's variables of the fastest one-kick shot at `target` (what gm_features computes with GM_KICK_SPEED_MAX).
fn mining_features(
    frame: &Frame,
    kicker: PlayerId,
    w: &WorldParams,
    target: Vec2,
) -> [f64; N_FEATURES] {
    let me = frame.player(kicker);
    let pt = goalmine_core::player_type_of(&w.types, me.player_type)
        .cloned()
        .unwrap_or_else(|| PlayerType::default_of(&w.profile.server));
    let state = KickState {
        me_pos: me.pos,
        me_vel: me.vel,
        me_body: me.body.to_radians(),
        ball_pos: frame.ball.pos,
        ball_vel: frame.ball.vel,
    };
    let dir = (target - frame.ball.pos).angle();
    let v = [Vec2::polar(
        max_speed_toward(&w.profile.server, &pt, &state, dir),
        dir,
    )];
    let mut ctx = ShotContext::new(frame, kicker, frame.ball.pos, frame.ball.vel, &w.profile);
    ctx.player_types = &w.types;
    let mut out = [[f64::NAN; N_FEATURES]];
    shot_features_for_kicks(&ctx, &v, &mut out);
    out[0]
}

fn decide_c(
    kok: bool,
    model: *const gm_model,
    params: *const gm_params,
    scene: &gm_scene,
) -> gm_decision {
    let mut out = gm_decision {
        shoot: -7,
        evaluated: -7,
        best_index: -7,
        target: gm_vec2::default(),
        kick_speed: 0.0,
        kick_direction: 0.0,
        p_inside_posts: 0.0,
        score: 0.0,
        value: 0.0,
    };
    // SAFETY: valid handles, scene and output.
    let status = unsafe {
        if kok {
            gm_decide_kok(model, params, scene, std::ptr::null(), &mut out)
        } else {
            gm_decide(model, params, scene, std::ptr::null(), &mut out)
        }
    };
    assert_eq!(status, gm_status::GM_OK, "{}", last_error());
    out
}

fn check_decision(
    what: &str,
    d: &gm_decision,
    plan: Option<goalmine_team::ShotPlan>,
    best: Option<(usize, Vec2, f64, f64, f64)>,
) {
    match plan {
        Some(p) => {
            assert_eq!(d.shoot, 1, "{what}: the policy shoots");
            assert!(
                same(d.target.x, p.target.x) && same(d.target.y, p.target.y),
                "{what}: target {:?} vs {:?}",
                d.target,
                p.target
            );
            assert!(
                same(d.kick_speed, p.speed),
                "{what}: speed {} vs {}",
                d.kick_speed,
                p.speed
            );
        }
        None => assert_eq!(d.shoot, 0, "{what}: the policy does not shoot"),
    }
    match best {
        Some((i, target, p, score, value)) => {
            assert_eq!(
                (d.evaluated, d.best_index),
                (1, i as i32),
                "{what}: best index"
            );
            assert!(
                same(d.target.x, target.x) && same(d.target.y, target.y),
                "{what}: best target"
            );
            assert!(
                same(d.p_inside_posts, p) && same(d.score, score) && same(d.value, value),
                "{what}: {d:?} vs p {p} score {score} value {value}"
            );
        }
        None => assert_eq!(
            (d.evaluated, d.best_index),
            (0, -1),
            "{what}: nothing evaluated"
        ),
    }
}

/// The best point of the paper's rule from its evaluation: the first highest score among p >= p_min.
fn paper_best(points: &[(Vec2, f64, f64)]) -> Option<(usize, Vec2, f64, f64, f64)> {
    let mut best: Option<(usize, Vec2, f64, f64, f64)> = None;
    for (i, &(t, p, s)) in points.iter().enumerate() {
        if !s.is_nan() && best.is_none_or(|b| s > b.3) {
            best = Some((i, t, p, s, s));
        }
    }
    best
}

fn kok_best(points: &[(Vec2, f64, f64, f64)]) -> Option<(usize, Vec2, f64, f64, f64)> {
    let mut best: Option<(usize, Vec2, f64, f64, f64)> = None;
    for (i, &(t, p, g, prod)) in points.iter().enumerate() {
        if !p.is_nan() && p > 0.0 && !prod.is_nan() && best.is_none_or(|b| prod > b.4) {
            best = Some((i, t, p, g, prod));
        }
    }
    best
}

fn fmt_f(out: &mut String, v: f64) {
    let _ = write!(out, " {v:?}");
}

/// The case as the C programs read it (tests/c/fixture.h).
fn write_case(
    out: &mut String,
    c: &Case,
    s: &gm_scene,
    paper: &gm_decision,
    kok: &gm_decision,
    target: Vec2,
    features: &[f64],
) {
    let _ = writeln!(out, "case {} {}", c.world, c.name.replace(' ', "_"));
    let _ = write!(
        out,
        "scene {} {} {} {}",
        s.attacks_positive_x, s.kicker_unum, s.cycle, s.play_mode
    );
    for v in [s.ball_pos.x, s.ball_pos.y, s.ball_vel.x, s.ball_vel.y] {
        fmt_f(out, v);
    }
    let _ = writeln!(out, " {} {}", s.n_players, s.n_player_types);
    for p in &s.players[..s.n_players as usize] {
        let _ = write!(out, "p {} {}", p.side, p.unum);
        for v in [p.pos.x, p.pos.y, p.vel.x, p.vel.y, p.body, p.neck] {
            fmt_f(out, v);
        }
        let _ = writeln!(out, " {} {} {}", p.type_id, p.goalie, p.seen);
    }
    for t in &s.player_types[..s.n_player_types as usize] {
        let _ = write!(out, "t {}", t.id);
        let g = *t;
        for v in [
            g.player_speed_max,
            g.stamina_inc_max,
            g.player_decay,
            g.inertia_moment,
            g.dash_power_rate,
            g.player_size,
            g.kickable_margin,
            g.kick_rand,
            g.extra_stamina,
            g.effort_max,
            g.effort_min,
            g.kick_power_rate,
            g.foul_detect_probability,
            g.catchable_area_l_stretch,
        ] {
            fmt_f(out, v);
        }
        out.push('\n');
    }
    for (tag, d) in [("paper", paper), ("kok", kok)] {
        let _ = write!(out, "{tag} {} {} {}", d.shoot, d.evaluated, d.best_index);
        for v in [
            d.target.x,
            d.target.y,
            d.kick_speed,
            d.kick_direction,
            d.p_inside_posts,
            d.score,
            d.value,
        ] {
            fmt_f(out, v);
        }
        out.push('\n');
    }
    let _ = write!(out, "features");
    for v in [target.x, target.y].iter().chain(features) {
        fmt_f(out, *v);
    }
    out.push_str("\nend\n");
}

#[test]
fn decisions_and_variables_through_the_c_functions_equal_the_rust_policies_and_mining() {
    let fx = fixtures(160);
    assert!(
        fx.cases.len() >= 200,
        "several hundred fixture scenes: {}",
        fx.cases.len()
    );
    let mlp = load("mlp.model.json");
    let lda = load("lda.model.json");
    let extra = [load("gbm.model.json"), load("logistic_platt.model.json")];
    let mut paper = PaperPolicy::new(
        load_bound_model(&model_fixture("mlp.model.json")).unwrap(),
        PaperOptions::default(),
    )
    .unwrap();
    let mut kok = KokPolicy::new(
        load_bound_model(&model_fixture("lda.model.json")).unwrap(),
        KokOptions::default(),
    )
    .unwrap();
    let mut others: Vec<PaperPolicy> = ["gbm.model.json", "logistic_platt.model.json"]
        .iter()
        .map(|n| {
            PaperPolicy::new(
                load_bound_model(&model_fixture(n)).unwrap(),
                PaperOptions::default(),
            )
            .unwrap()
        })
        .collect();
    let params: Vec<*mut gm_params> = fx.worlds.iter().map(params_of).collect();
    let mut text = String::new();
    for (i, w) in fx.worlds.iter().enumerate() {
        let _ = writeln!(text, "world {i} {}", w.source);
    }
    let (mut shots, mut sides, mut no_goalie) = (0, [0, 0], 0);
    for c in &fx.cases {
        let w = &fx.worlds[c.world];
        let p = params[c.world];
        let scene = scene_of(&c.frame, c.kicker, &w.types);
        let r = reference(&mut paper, &mut kok, c, w);
        let dp = decide_c(false, mlp, p, &scene);
        check_decision(
            &format!("{}: paper", c.name),
            &dp,
            r.paper,
            paper_best(&r.paper_points),
        );
        let dk = decide_c(true, lda, p, &scene);
        check_decision(
            &format!("{}: kok", c.name),
            &dk,
            r.kok,
            kok_best(&r.kok_points),
        );
        for (m, policy) in extra.iter().zip(others.iter_mut()) {
            let obs = Observation {
                frame: &c.frame,
                me: c.kicker,
                profile: &w.profile,
                player_types: &w.types,
            };
            let d = decide_c(false, *m, p, &scene);
            check_decision(
                &format!("{}: paper {}", c.name, policy.name()),
                &d,
                policy.decide(&obs, c.kicker),
                paper_best(&policy.evaluate(&obs, c.kicker)),
            );
        }
        // The variables at the decision's target, else at the goal centre.
        let mut centre = Vec::new();
        goal_targets(
            &w.profile.server,
            c.kicker.side.sign() * goalmine_core::pitch::HALF_LENGTH,
            1,
            &mut centre,
        );
        let target = if dp.evaluated == 1 {
            Vec2::new(dp.target.x, dp.target.y)
        } else {
            centre[0]
        };
        let mut got = [0.0; N_FEATURES];
        // SAFETY: valid handles, scene and a buffer of N_FEATURES doubles.
        let status = unsafe {
            gm_features(
                p,
                &scene,
                gm_vec2 {
                    x: target.x,
                    y: target.y,
                },
                GM_KICK_SPEED_MAX,
                GM_SIGMA_KOK,
                got.as_mut_ptr(),
                got.len(),
            )
        };
        assert_eq!(status, gm_status::GM_OK, "{}", last_error());
        let want = mining_features(&c.frame, c.kicker, w, target);
        for (k, (a, b)) in got.iter().zip(want.iter()).enumerate() {
            assert!(
                same(*a, *b),
                "{}: {} is {a} through C, {b} in mining",
                c.name,
                goalmine_mining::FEATURE_NAMES[k]
            );
        }
        shots += dp.shoot;
        sides[c.kicker.side.index()] += 1;
        no_goalie += usize::from(c.frame.goalie(c.kicker.side.opponent()).is_none());
        write_case(&mut text, c, &scene, &dp, &dk, target, &got);
    }
    assert!(
        sides[0] >= 20 && sides[1] >= 20,
        "both attacking directions: {sides:?}"
    );
    assert!(no_goalie >= 20, "scenes without a goalie: {no_goalie}");
    assert!(
        shots >= 5 && (shots as usize) < fx.cases.len(),
        "the fixtures hold shots and non-shots: {shots} of {}",
        fx.cases.len()
    );
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("capi-fixtures");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("cases.txt"), text).unwrap();
    eprintln!(
        "{} cases ({shots} paper shots), written to {}",
        fx.cases.len(),
        dir.join("cases.txt").display()
    );
    // SAFETY: handles from the library, freed once.
    unsafe {
        for m in [mlp, lda].into_iter().chain(extra) {
            gm_model_free(m);
        }
        for p in params {
            gm_params_free(p);
        }
    }
}

#[test]
fn a_refitted_sigma_is_the_policys_refit() {
    let fx = fixtures(160);
    let w = fx.worlds.last().expect("the engine world");
    let world = fx.worlds.len() - 1;
    let p = params_of(w);
    let mlp = load("mlp.model.json");
    let options = PaperOptions {
        sigma: goalmine_team::SigmaChoice::Refit,
        p_min: 0.0,
        ..PaperOptions::default()
    };
    let mut paper = PaperPolicy::new(
        load_bound_model(&model_fixture("mlp.model.json")).unwrap(),
        options,
    )
    .unwrap();
    let c_options = gm_options {
        sigma: GM_SIGMA_REFIT,
        p_min: 0.0,
        ..gm_options_default()
    };
    let mut evaluated = 0;
    for c in fx.cases.iter().filter(|c| c.world == world) {
        let scene = scene_of(&c.frame, c.kicker, &w.types);
        let obs = Observation {
            frame: &c.frame,
            me: c.kicker,
            profile: &w.profile,
            player_types: &w.types,
        };
        let mut d = gm_decision::default();
        // SAFETY: valid handles, scene, options and output.
        assert_eq!(
            unsafe { gm_decide(mlp, p, &scene, &c_options, &mut d) },
            gm_status::GM_OK,
            "{}",
            last_error()
        );
        check_decision(
            &format!("{}: refit", c.name),
            &d,
            paper.decide(&obs, c.kicker),
            paper_best(&paper.evaluate(&obs, c.kicker)),
        );
        evaluated += d.evaluated;
    }
    assert!(evaluated >= 10, "{evaluated} decisions scored targets");
    // SAFETY: handles from the library, freed once.
    unsafe {
        gm_model_free(mlp);
        gm_params_free(p);
    }
}
