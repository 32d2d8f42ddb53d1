//! The paper's and Kok's model policies on hand-made scenes, with hand-built
//! model files whose output is known, and the policy parser.

// Hand-computed truths use std's functions, independent of goalmine_core::math; compared within tolerances.
#![allow(clippy::disallowed_methods)]

use crate::support::*;
use goalmine_core::{PlayerId, Profile, Side, Vec2};
use goalmine_engine::{Observation, World};
use goalmine_mining::{normal_cdf, shot_features, ShotContext, FEATURE_NAMES};
use goalmine_team::{
    goal_targets, load_bound_model, paper_view, policy_from_str, preset, preset_names, KokOptions, KokPolicy, PaperOptions, PaperPolicy, PolicySource,
    PolicySpec, ShootPolicy, SigmaChoice,
};
use std::path::{Path, PathBuf};

const L: Side = Side::Left;
const R: Side = Side::Right;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../model/tests/fixtures").join(name)
}

/// A scratch directory of this test process.
fn scratch() -> PathBuf {
    let d = std::env::temp_dir().join(format!("goalmine-team-policies-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A logistic model file: sigmoid(intercept + sum coef_i x_i), no scaling.
fn logistic(name: &str, features: &[&str], coef: &[f64], intercept: f64) -> PathBuf {
    let n = features.len();
    let doc = serde_json::json!({
        "format_version": 1, "kind": "logistic", "name": name, "features": features,
        "preprocessing": {"impute": vec![0.0; n], "mean": vec![0.0; n], "scale": vec![1.0; n]},
        "params": {"coef": coef, "intercept": intercept},
        "output": {"raw": "log_odds", "link": "sigmoid", "calibration": null},
        "training": {"hand_built": true}
    });
    let path = scratch().join(format!("{name}.model.json"));
    std::fs::write(&path, serde_json::to_string(&doc).unwrap()).unwrap();
    path
}

/// A world with the shooter (facing the goal, ball touching straight ahead),
/// the opposing goalie and defenders.
fn scene(shooter: PlayerId, ball: Vec2, goalie: Option<Vec2>, defenders: &[Vec2]) -> World {
    let s = shooter.side.sign();
    let body = if s > 0.0 { 0.0 } else { 180.0 };
    let mut players = vec![(shooter, ball - Vec2::new(0.5 * s, 0.0), body)];
    let opp = shooter.side.opponent();
    if let Some(g) = goalie {
        players.push((pid(opp, 1), g, body + 180.0));
    }
    for (i, &d) in defenders.iter().enumerate() {
        players.push((pid(opp, 2 + i as u8), d, body + 180.0));
    }
    let mut w = world_with(Profile::v19(), &players);
    goalmine_engine::trainer::place_ball(&mut w, ball, Vec2::ZERO);
    w
}

fn with_obs<T>(w: &World, shooter: PlayerId, f: impl FnOnce(&Observation<'_>) -> T) -> T {
    let frame = frame_of(w);
    let obs = Observation { frame: &frame, me: shooter, profile: &w.profile, player_types: &w.player_types };
    f(&obs)
}

#[test]
fn target_points_span_the_mouth_inset_by_the_ball_radius() {
    let sp = Profile::v19().server;
    let mut t = Vec::new();
    goal_targets(&sp, 52.5, 15, &mut t);
    assert_eq!(t.len(), 15);
    // goal_width 14.02, ball_size 0.085: from -6.925 to 6.925, 13.85/14 apart.
    assert!((t[0].y + 6.925).abs() < 1e-12 && (t[14].y - 6.925).abs() < 1e-12, "{t:?}");
    assert!((t[1].y - t[0].y - 13.85 / 14.0).abs() < 1e-12);
    assert!(t[7].y.abs() < 1e-12 && t.iter().all(|p| p.x == 52.5));
    goal_targets(&sp, -52.5, 1, &mut t);
    assert_eq!(t, vec![Vec2::new(-52.5, 0.0)]);
}

#[test]
fn paper_shoots_at_the_open_side_against_a_goalie_at_one_post() {
    // Score grows with the angle at the ball between goalie and target.
    let model = logistic("angle", &["angle_ball_goalie_target"], &[0.1], -0.5);
    for (goalie_y, open_sign) in [(-6.5, 1.0), (6.5, -1.0)] {
        let shooter = pid(L, 9);
        let w = scene(shooter, Vec2::new(38.0, 0.0), Some(Vec2::new(51.5, goalie_y)), &[]);
        let mut paper = PaperPolicy::from_file(&model, PaperOptions::default()).unwrap();
        let plan = with_obs(&w, shooter, |o| paper.decide(o, shooter)).expect("an open side: shoots");
        assert_eq!(plan.target.x, 52.5);
        assert_eq!(plan.target.y.signum(), open_sign, "goalie at y={goalie_y}: {plan:?}");
        // The widest angle among the points that keep p >= 0.7 (a corner
        // point itself has p ~ 0.5: half its kicks go wide of the post).
        let rows = with_obs(&w, shooter, |o| paper.evaluate(o, shooter));
        let widest = rows.iter().filter(|r| r.1 >= 0.7).map(|r| r.0.y * open_sign).fold(f64::MIN, f64::max);
        assert!((plan.target.y * open_sign - widest).abs() < 1e-12 && widest > 4.0, "{plan:?} {rows:?}");
        assert!(rows.iter().all(|r| r.0.y.abs() < 6.9 || r.1 < 0.7), "corners fail the p cut: {rows:?}");
        // The strongest one kick of a ball touching straight ahead, a little
        // less off the body's axis: at most ball_accel_max 2.7 (v19).
        assert!(plan.speed > 2.4 && plan.speed <= 2.7 + 1e-9, "{plan:?}");
    }
    // The right team attacks the left goal.
    let shooter = pid(R, 9);
    let w = scene(shooter, Vec2::new(-38.0, 0.0), Some(Vec2::new(-51.5, 6.5)), &[]);
    let mut paper = PaperPolicy::from_file(&model, PaperOptions::default()).unwrap();
    let plan = with_obs(&w, shooter, |o| paper.decide(o, shooter)).unwrap();
    assert_eq!(plan.target.x, -52.5);
    assert!(plan.target.y < -4.0, "{plan:?}");
}

#[test]
fn the_fixture_mlp_also_prefers_the_open_side() {
    let shooter = pid(L, 9);
    let w = scene(shooter, Vec2::new(38.0, 0.0), Some(Vec2::new(51.5, -6.5)), &[]);
    let mut paper = PaperPolicy::from_file(&fixture("mlp.model.json"), PaperOptions { score_min: 0.0, ..Default::default() }).unwrap();
    let rows = with_obs(&w, shooter, |o| paper.evaluate(o, shooter));
    let best = rows.iter().filter(|r| r.2.is_finite()).max_by(|a, b| a.2.total_cmp(&b.2)).unwrap();
    assert!(best.0.y > 0.0, "a trained model aims away from the goalie: {rows:?}");
}

#[test]
fn paper_refuses_when_every_point_is_unlikely_to_stay_inside_the_posts() {
    // A model that would always shoot: only the p >= 0.7 cut can stop it.
    let always = logistic("always", &["kick_speed"], &[0.0], 10.0);
    let opts = PaperOptions { max_distance: 60.0, ..Default::default() };
    let shooter = pid(L, 9);
    // A sharp angle by the goal line: the mouth is a sliver seen from the ball.
    let w = scene(shooter, Vec2::new(50.5, 22.0), Some(Vec2::new(51.5, 3.0)), &[]);
    let mut paper = PaperPolicy::from_file(&always, opts).unwrap();
    let rows = with_obs(&w, shooter, |o| paper.evaluate(o, shooter));
    assert_eq!(rows.len(), 15);
    assert!(rows.iter().all(|r| r.1.is_nan() || r.1 < 0.7), "{rows:?}");
    assert!(with_obs(&w, shooter, |o| paper.decide(o, shooter)).is_none());
    // Far away (44 m straight ahead): sigma(44) = 7.2 m, p <= 0.67 even at the centre.
    let w = scene(shooter, Vec2::new(8.5, 0.0), None, &[]);
    let rows = with_obs(&w, shooter, |o| paper.evaluate(o, shooter));
    assert!(rows.iter().all(|r| r.1.is_nan() || r.1 < 0.7), "{rows:?}");
    assert!(with_obs(&w, shooter, |o| paper.decide(o, shooter)).is_none());
    // The same scene 20 m out: the same model shoots.
    let w = scene(shooter, Vec2::new(32.5, 0.0), None, &[]);
    assert!(with_obs(&w, shooter, |o| paper.decide(o, shooter)).is_some());
    // And beyond max_distance nothing is evaluated.
    let mut near = PaperPolicy::from_file(&always, PaperOptions { max_distance: 15.0, ..Default::default() }).unwrap();
    assert!(with_obs(&w, shooter, |o| near.evaluate(o, shooter)).is_empty());
    assert!(with_obs(&w, shooter, |o| near.decide(o, shooter)).is_none());
}

#[test]
fn paper_refuses_when_no_score_exceeds_the_threshold() {
    let shooter = pid(L, 9);
    let w = scene(shooter, Vec2::new(40.0, 0.0), Some(Vec2::new(51.5, -6.5)), &[]);
    // sigmoid(0) = 0.5 exactly: not > 0.5.
    let half = logistic("half", &["kick_speed"], &[0.0], 0.0);
    let mut paper = PaperPolicy::from_file(&half, PaperOptions::default()).unwrap();
    let rows = with_obs(&w, shooter, |o| paper.evaluate(o, shooter));
    assert!(rows.iter().filter(|r| r.1 >= 0.7).all(|r| r.2 == 0.5), "{rows:?}");
    assert!(rows.iter().any(|r| r.1 >= 0.7));
    assert!(with_obs(&w, shooter, |o| paper.decide(o, shooter)).is_none());
    let low = logistic("low", &["kick_speed"], &[0.0], -3.0);
    let mut paper = PaperPolicy::from_file(&low, PaperOptions::default()).unwrap();
    assert!(with_obs(&w, shooter, |o| paper.decide(o, shooter)).is_none());
    // With score_min lowered below the constant, it shoots.
    let mut paper = PaperPolicy::from_file(&low, PaperOptions { score_min: 0.04, ..Default::default() }).unwrap();
    assert!(with_obs(&w, shooter, |o| paper.decide(o, shooter)).is_some());
}

#[test]
fn paper_scores_exactly_minings_variables_of_the_planned_kick() {
    // A model of p_inside_posts alone: sigmoid is monotone, so the score
    // order is the p order, and each p is mining's for that very kick.
    let model = logistic("p-only", &["p_inside_posts"], &[1.0], 0.0);
    let shooter = pid(L, 9);
    let ball = Vec2::new(24.0, -9.0);
    let w = scene(shooter, ball, Some(Vec2::new(51.0, 1.0)), &[Vec2::new(40.0, -4.0)]);
    let mut paper = PaperPolicy::from_file(&model, PaperOptions { p_min: 0.0, ..Default::default() }).unwrap();
    let rows = with_obs(&w, shooter, |o| paper.evaluate(o, shooter));
    assert_eq!(rows.len(), 15);
    let frame = frame_of(&w);
    let p_col = FEATURE_NAMES.iter().position(|n| *n == "p_inside_posts").unwrap();
    for (target, p, score) in &rows {
        assert!((score - 1.0 / (1.0 + (-p).exp())).abs() < 1e-12, "score = sigmoid(p)");
        // Independently: the one-kick speed of a ball touching straight ahead
        // is ball_accel_max whatever the direction within reach... recompute
        // through mining's own entry point with the plan's velocity.
        let dir = (*target - ball).angle();
        let plan_speed = with_obs(&w, shooter, |o| {
            let me = o.frame.player(shooter);
            let st = goalmine_team::kick::KickState {
                me_pos: me.pos,
                me_vel: me.vel,
                me_body: me.body.to_radians(),
                ball_pos: o.frame.ball.pos,
                ball_vel: o.frame.ball.vel,
            };
            goalmine_team::kick::max_speed_toward(&o.profile.server, &o.player_types[0], &st, dir)
        });
        let mut ctx = ShotContext::new(&frame, shooter, ball, Vec2::polar(plan_speed, dir), &w.profile);
        ctx.player_types = &w.player_types;
        let f = shot_features(&ctx);
        assert_eq!(f[p_col].to_bits(), p.to_bits(), "target {target:?}");
    }
    // Kok's eqs. by hand for the nearest-post target: sigma(d) = -1.88 ln(1 - d/45),
    // posts' offsets from the shot line.
    let (t, p, _) = rows[0];
    let d = ball.dist(t);
    let sigma = -1.88 * (1.0 - d / 45.0).ln();
    let e = (t - ball) / d;
    let off = |post: Vec2| e.x * (post - ball).y - e.y * (post - ball).x;
    let (a, b) = (off(Vec2::new(52.5, -7.01)), off(Vec2::new(52.5, 7.01)));
    let want = normal_cdf(a.max(b) / sigma) - normal_cdf(a.min(b) / sigma);
    assert!((p - want).abs() < 1e-12, "{p} vs {want}");
    let best = rows.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    let plan = with_obs(&w, shooter, |o| paper.decide(o, shooter)).unwrap();
    assert_eq!(plan.target, best.0, "the highest p is the highest score");
}

#[test]
fn a_refit_sigma_is_used_on_request() {
    let model = logistic("p-only-2", &["p_inside_posts"], &[1.0], 0.0);
    let shooter = pid(L, 9);
    let w = scene(shooter, Vec2::new(20.0, 5.0), None, &[]);
    let mut kok = PaperPolicy::from_file(&model, PaperOptions { p_min: 0.0, ..Default::default() }).unwrap();
    let mut refit = PaperPolicy::from_file(&model, PaperOptions { p_min: 0.0, sigma: SigmaChoice::Refit, ..Default::default() }).unwrap();
    let a = with_obs(&w, shooter, |o| kok.evaluate(o, shooter));
    let b = with_obs(&w, shooter, |o| refit.evaluate(o, shooter));
    let s = goalmine_team::refit_sigma(&w.profile);
    // `goalmine physics kick-noise --profile v19 --trials 5000 --json` (seed 1): A = 1.171, D_max = 45.
    assert!((s.a - 1.171).abs() < 0.03 && (s.d_max - 45.0).abs() < 1e-6, "{s:?}");
    assert_ne!(s, goalmine_mining::SigmaModel::KOK);
    assert!(a.iter().zip(&b).any(|(x, y)| (x.1 - y.1).abs() > 1e-6), "different sigma, different p");
}

#[test]
fn kok_shoots_at_the_best_product_above_its_threshold() {
    let shooter = pid(L, 9);
    let w = scene(shooter, Vec2::new(38.0, 3.0), Some(Vec2::new(50.0, -2.0)), &[]);
    let mut kok = KokPolicy::from_file(&fixture("lda.model.json"), KokOptions { threshold: 0.0, ..Default::default() }).unwrap();
    let rows = with_obs(&w, shooter, |o| kok.evaluate(o, shooter));
    assert_eq!(rows.len(), 15);
    for r in &rows {
        assert!((r.3 - r.1 * r.2).abs() < 1e-15 && (0.0..=1.0).contains(&r.2));
    }
    let best = rows.iter().max_by(|a, b| a.3.total_cmp(&b.3)).unwrap();
    let plan = with_obs(&w, shooter, |o| kok.decide(o, shooter)).unwrap();
    assert_eq!(plan.target, best.0);
    let just_below = KokOptions { threshold: best.3 - 1e-9, ..Default::default() };
    let just_above = KokOptions { threshold: best.3 + 1e-9, ..Default::default() };
    let mut below = KokPolicy::from_file(&fixture("lda.model.json"), just_below).unwrap();
    let mut above = KokPolicy::from_file(&fixture("lda.model.json"), just_above).unwrap();
    assert_eq!(with_obs(&w, shooter, |o| below.decide(o, shooter)).map(|p| p.target), Some(best.0));
    assert!(with_obs(&w, shooter, |o| above.decide(o, shooter)).is_none());
}

#[test]
fn kok_needs_an_lda_model() {
    let e = KokPolicy::from_file(&fixture("mlp.model.json"), KokOptions::default()).unwrap_err();
    assert!(e.0.contains("kind lda") && e.0.contains("mlp.model.json") && e.0.contains("mlp model"), "{e}");
}

#[test]
fn policies_parse_with_options_and_defaults() {
    assert_eq!(policy_from_str("naive").unwrap(), PolicySpec::Naive { max_distance: 16.0 });
    assert_eq!(policy_from_str("naive?max_distance=20").unwrap(), PolicySpec::Naive { max_distance: 20.0 });
    assert_eq!(policy_from_str("reach").unwrap(), PolicySpec::Reach { targets: 9, max_distance: 24.0, safety: 0.0 });
    let PolicySpec::Paper { model, options } = policy_from_str("paper:/m/mlp.json?points=9&p_min=0.6&score_min=0.4&sigma=refit").unwrap()
    else {
        panic!("a paper spec")
    };
    assert_eq!(model, Path::new("/m/mlp.json"));
    assert_eq!(options, PaperOptions { points: 9, p_min: 0.6, score_min: 0.4, sigma: SigmaChoice::Refit, max_distance: 35.0 });
    let PolicySpec::Kok { options, .. } = policy_from_str("kok:lda.json").unwrap() else { panic!("a kok spec") };
    assert_eq!(options, KokOptions::default());
    // Round trip through serde (the spec travels in JSON).
    let spec = policy_from_str("kok:lda.json?threshold=0.3").unwrap();
    let back: PolicySpec = serde_json::from_str(&serde_json::to_string(&spec).unwrap()).unwrap();
    assert_eq!(back, spec);
}

#[test]
fn a_policy_without_options_is_the_mid_presets() {
    assert_eq!(preset("mid").unwrap().shoot, policy_from_str("naive").unwrap());
    assert_eq!(preset("mid_reach").unwrap().shoot, policy_from_str("reach").unwrap());
    assert_eq!(preset_names(), ["novice", "weak", "club", "mid", "mid_reach", "strong", "elite"]);
    assert!(preset("nobody").is_none());
}

#[test]
fn policy_errors_name_the_problem() {
    let err = |s: &str| policy_from_str(s).unwrap_err().0;
    let e = err("magic");
    assert!(e.contains("unknown policy \"magic\"") && e.contains("naive, reach, paper, kok"), "{e}");
    let e = err("paper");
    assert!(e.contains("paper needs a model file"), "{e}");
    let e = err("paper:m.json?pmin=0.7");
    assert!(e.contains("unknown option \"pmin\"") && e.contains("p_min"), "{e}");
    let e = err("paper:m.json?p_min=high");
    assert!(e.contains("p_min must be a number"), "{e}");
    let e = err("paper:m.json?p_min=1.5");
    assert!(e.contains("p_min must be in [0, 1]"), "{e}");
    let e = err("kok:m.json?points=0");
    assert!(e.contains("points must be a positive integer"), "{e}");
    let e = err("kok:m.json?sigma=gauss");
    assert!(e.contains("sigma must be kok or refit"), "{e}");
    let e = err("naive:m.json");
    assert!(e.contains("takes no model file"), "{e}");
    let e = err("paper:m.json?p_min");
    assert!(e.contains("not key=value"), "{e}");
    // Model files: missing, not a model, features that are not shot variables.
    let e = PolicySource::parse("paper:/no/such/model.json").unwrap_err().0;
    assert!(e.contains("/no/such/model.json"), "{e}");
    let junk = scratch().join("junk.json");
    std::fs::write(&junk, "{ not json").unwrap();
    let e = PolicySource::parse(&format!("paper:{}", junk.display())).unwrap_err().0;
    assert!(e.contains("junk.json"), "{e}");
    let alien = logistic("alien", &["moon_phase"], &[1.0], 0.0);
    let e = PolicySource::parse(&format!("paper:{}", alien.display())).unwrap_err().0;
    assert!(e.contains("moon_phase") && e.contains("alien.model.json"), "{e}");
    // PolicySpec::try_build reports the same; build of a good spec works.
    let spec = policy_from_str("kok:/no/such/lda.json").unwrap();
    assert!(spec.try_build().err().is_some_and(|e| e.0.contains("/no/such/lda.json")));
    let good = PolicySource::parse(&format!("kok:{}", fixture("lda.model.json").display())).unwrap();
    assert_eq!((good.name(), good.build().name()), ("kok", "kok"));
}

#[test]
fn the_planned_shot_is_made_in_one_kick_at_the_planned_velocity() {
    // What the team does with a ShotPlan (field.rs: kick::kick_to with the
    // plan's target and speed) gives exactly the kick whose variables were scored.
    let model = logistic("angle-2", &["angle_ball_goalie_target"], &[0.1], -0.5);
    let shooter = pid(L, 9);
    for (ball, ball_vel, body) in [
        (Vec2::new(38.0, 0.0), Vec2::ZERO, 0.0),
        (Vec2::new(36.0, -4.0), Vec2::new(0.4, 0.3), 40.0),
        (Vec2::new(40.0, 6.0), Vec2::new(-0.2, 0.1), -70.0),
    ] {
        let mut w = scene(shooter, ball, Some(Vec2::new(51.0, -3.0)), &[]);
        goalmine_engine::trainer::place_player(&mut w, shooter, ball - Vec2::new(0.5, 0.2), Vec2::ZERO, body);
        goalmine_engine::trainer::place_ball(&mut w, ball, ball_vel);
        let mut paper = PaperPolicy::from_file(&model, PaperOptions { score_min: 0.0, p_min: 0.0, ..Default::default() }).unwrap();
        let (plan, act) = with_obs(&w, shooter, |o| {
            let plan = paper.decide(o, shooter).expect("some target");
            let me = o.frame.player(shooter);
            let st = goalmine_team::kick::KickState {
                me_pos: me.pos,
                me_vel: me.vel,
                me_body: me.body.to_radians(),
                ball_pos: o.frame.ball.pos,
                ball_vel: o.frame.ball.vel,
            };
            let act = goalmine_team::kick::kick_to(&o.profile.server, &o.player_types[0], &st, plan.target, plan.speed, true).unwrap();
            (plan, act)
        });
        assert!(act.final_kick, "one kick: {plan:?} {act:?}");
        let planned = Vec2::polar(plan.speed, (plan.target - ball).angle());
        assert!(act.ball_vel.dist(planned) < 1e-6, "{:?} vs {planned:?}", act.ball_vel);
    }
}

#[test]
fn the_policies_refit_is_the_engine_one_that_mining_uses() {
    // Shot extraction (`goalmine._core.extract_files(sigma="refit")`) reads
    // `lab::kick_noise_fit` too: one measurement, one A per profile.
    for profile in [goalmine_core::Profile::v19(), goalmine_core::Profile::v11()] {
        let s = goalmine_team::refit_sigma(&profile);
        let (a, d_max) = goalmine_engine::lab::kick_noise_fit(&profile);
        assert_eq!((s.a, s.d_max), (a, d_max), "{}", profile.name);
        let r = goalmine_engine::lab::kick_noise(&profile, goalmine_team::REFIT_TRIALS, goalmine_team::REFIT_SEED, &goalmine_engine::lab::REFIT_DISTANCES, goalmine_engine::lab::KickSource::Kick).unwrap();
        assert_eq!(s.a, r.fit_a, "{}", profile.name);
    }
}

#[test]
fn the_shooters_type_is_found_by_id_as_mining_finds_it() {
    // A type list out of id order (a log may list its player_type lines so):
    // the policies must read the shooter's and the goalie's types by id.
    let shooter = pid(L, 9);
    let mut w = scene(shooter, Vec2::new(30.0, 4.0), Some(Vec2::new(50.0, 1.0)), &[Vec2::new(40.0, 2.0)]);
    w.player_mut(shooter).player_type = 3;
    w.player_mut(pid(R, 1)).player_type = 5;
    let ordered = w.player_types.clone();
    let mut shuffled = ordered.clone();
    shuffled.reverse();
    assert_ne!(shuffled[3], ordered[3], "the test needs type 3 to differ from the one at index 3 of the shuffled list");
    let frame = frame_of(&w);
    let obs_with = |types: &[goalmine_core::PlayerType]| -> (Vec<(Vec2, f64, f64)>, Option<goalmine_team::ShotPlan>) {
        let obs = Observation { frame: &frame, me: shooter, profile: &w.profile, player_types: types };
        let model = logistic("p-only-types", &["p_inside_posts"], &[1.0], 0.0);
        let mut paper = PaperPolicy::from_file(&model, PaperOptions { p_min: 0.0, ..Default::default() }).unwrap();
        let rows = paper.evaluate(&obs, shooter);
        (rows, goalmine_team::ReachPolicy::new(11, 35.0, -100.0).decide(&obs, shooter))
    };
    let (rows, reach) = obs_with(&ordered);
    let (rows_shuffled, reach_shuffled) = obs_with(&shuffled);
    assert_eq!(rows.len(), 15);
    assert_eq!(rows, rows_shuffled, "paper policy");
    assert!(reach.is_some());
    assert_eq!(reach, reach_shuffled, "reach policy");
    // The features the paper policy scored are mining's for the shooter's
    // type 3, however the list is ordered.
    let pt = goalmine_core::player_type_of(&shuffled, 3).unwrap();
    assert_eq!(pt.id, 3);
    assert_eq!(pt, &ordered[3]);
}

#[test]
fn paper_view_explains_the_decision_the_policy_takes() {
    let model = logistic("angle_view", &["angle_ball_goalie_target"], &[0.1], -0.5);
    let bound = load_bound_model(&model).unwrap();
    let shooter = pid(L, 9);
    let w = scene(shooter, Vec2::new(38.0, 0.0), Some(Vec2::new(51.5, -6.5)), &[]);
    let opts = PaperOptions::default();
    let mut paper = PaperPolicy::new(bound.clone(), opts).unwrap();
    let plan = with_obs(&w, shooter, |o| paper.decide(o, shooter)).expect("shoots");
    let rows = with_obs(&w, shooter, |o| paper.evaluate(o, shooter));
    let view = with_obs(&w, shooter, |o| paper_view(o, shooter, &opts, Some(&bound))).unwrap();
    assert!(view.in_range);
    assert_eq!(view.targets.len(), 15);
    let chosen = &view.targets[view.chosen.expect("the view chooses as the policy does")];
    assert_eq!(chosen.point, plan.target);
    assert!((chosen.velocity.norm() - plan.speed).abs() < 1e-12);
    for (t, r) in view.targets.iter().zip(&rows) {
        assert_eq!(t.point, r.0);
        assert!(t.p_inside_posts == r.1 || (t.p_inside_posts.is_nan() && r.1.is_nan()));
        assert_eq!(t.kept, r.1 >= opts.p_min);
        // evaluate scores the kept targets only; the view scores every shot.
        if t.kept {
            assert_eq!(t.score, r.2);
        }
        let p = FEATURE_NAMES.iter().position(|n| *n == "p_inside_posts").unwrap();
        assert!(t.features[p] == t.p_inside_posts || t.p_inside_posts.is_nan());
    }
    // Without a model: the same targets and P, no scores, no choice.
    let bare = with_obs(&w, shooter, |o| paper_view(o, shooter, &opts, None)).unwrap();
    assert_eq!(bare.targets.len(), 15);
    assert!(bare.chosen.is_none() && bare.targets.iter().all(|t| t.score.is_nan()));
    // Beyond max_distance the policy does not look, but the view still draws the targets.
    let far = PaperOptions { max_distance: 10.0, ..opts };
    let view = with_obs(&w, shooter, |o| paper_view(o, shooter, &far, Some(&bound))).unwrap();
    assert!(!view.in_range && view.chosen.is_none() && view.targets.len() == 15);
}
