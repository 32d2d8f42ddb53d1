//! Hand-computed values of the shot variables in simple scenes.

// Hand-computed truths use std's functions, independent of goalmine_core::math; compared within tolerances.
#![allow(clippy::disallowed_methods)]

use super::*;
use goalmine_core::{state, Frame, PlayerId, Profile, Side};

fn index(name: &str) -> usize {
    FEATURE_NAMES.iter().position(|n| *n == name).unwrap_or_else(|| panic!("no feature {name}"))
}

/// A frame with only the given players connected (pos, body), ball at `ball`.
fn frame(players: &[(Side, u8, Vec2, f64)], ball: Vec2) -> Frame {
    let mut f = Frame::empty();
    f.time = 1234;
    f.ball.pos = ball;
    for &(side, unum, pos, body) in players {
        let p = &mut f.players[PlayerId::new(side, unum).index()];
        p.state = state::STAND | if unum == 1 { state::GOALIE } else { 0 };
        p.pos = pos;
        p.body = body;
    }
    f
}

fn features(f: &Frame, shooter: PlayerId, vel: Vec2, profile: &Profile) -> Features {
    shot_features(&ShotContext::new(f, shooter, f.ball.pos, vel, profile))
}

#[test]
fn kok_variables_of_a_3_4_5_triangle() {
    // Goalie at (3, 4) from the ball, target at (5, 0): 5 m away, at acos(15 / 25) = 53.13 degrees.
    let (angle, dist) = kok_variables(Vec2::new(10.0, 2.0), Vec2::new(13.0, 6.0), Vec2::new(15.0, 2.0));
    assert!((dist - 5.0).abs() < 1e-12, "{dist}");
    assert!((angle - math::acos(0.6).to_degrees()).abs() < 1e-9, "{angle}");
    assert!(kok_variables(Vec2::new(0.0, 0.0), Vec2::new(f64::NAN, 0.0), Vec2::new(52.5, 0.0)).0.is_nan());
}

#[test]
fn names_are_unique_snake_case_and_paper_count_is_24() {
    assert_eq!(FEATURE_NAMES.len(), N_FEATURES);
    assert_eq!(PAPER_FEATURE_NAMES.len(), 24);
    for (i, n) in FEATURE_NAMES.iter().enumerate() {
        assert!(n.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'), "{n}");
        assert!(!FEATURE_NAMES[..i].contains(n), "duplicate {n}");
        assert_eq!(FEATURES[i].paper, i < N_PAPER_FEATURES, "{n}");
    }
}

#[test]
fn straight_shot_at_the_goal_centre() {
    let p = Profile::v19();
    let l9 = PlayerId::new(Side::Left, 9);
    let f = frame(&[(Side::Left, 9, Vec2::new(39.5, 0.0), 0.0), (Side::Right, 1, Vec2::new(51.0, 2.0), 180.0)], Vec2::new(40.0, 0.0));
    let x = features(&f, l9, Vec2::new(2.5, 0.0), &p);
    let get = |n: &str| x[index(n)];
    let close = |n: &str, want: f64| assert!((get(n) - want).abs() < 1e-9, "{n}: {} vs {want}", get(n));
    close("ball_x", 40.0);
    close("ball_y", 0.0);
    close("goalie_x", 51.0);
    close("goalie_y", 2.0);
    close("view_angle", 0.0);
    close("goal_opening_angle", 2.0 * (7.01f64 / 12.5).atan().to_degrees());
    close("kick_speed", 2.5);
    close("kick_direction", 0.0);
    close("target_y", 0.0);
    close("angle_ball_goalie_target", (2.0f64 / 11.0).atan().to_degrees());
    close("time", 1234.0);
    close("defenders_in_zone", 0.0);
    assert!(get("defender_1_x").is_nan() && get("defender_6_y").is_nan());
    close("dist_ball_target", 12.5);
    close("dist_ball_goal_centre", 12.5);
    close("dist_ball_goalie", (121.0f64 + 4.0).sqrt());
    close("goalie_dist_to_shot_line", 2.0);
    close("goalie_along_shot_line", 11.0);
    close("target_post_margin", 7.01);
    let sigma = -1.88 * (1.0 - 12.5 / 45.0f64).ln();
    assert!((get("p_inside_posts") - (2.0 * normal_cdf(7.01 / sigma) - 1.0)).abs() < 1e-12);
    close("ball_cycles_to_goal_line", (1.0 - 12.585 * 0.06 / 2.5f64).ln() / 0.94f64.ln());
    close("defenders_in_shot_triangle", 0.0);
    assert!(get("nearest_defender_dist_to_shot_line").is_nan());
    // The goalie (catch reach hypot(1.2, 0.5) = 1.3 m) shadows an interval
    // around its direction, projected on the goal line 12.5 m ahead.
    let (d, r) = ((121.0f64 + 4.0).sqrt(), 1.2f64.hypot(0.5));
    let centre = (2.0f64 / 11.0).atan();
    let half = (r / d).asin();
    let covered = 12.5 * ((centre + half).tan() - (centre - half).tan());
    close("free_goal_fraction", 1.0 - covered / 14.02);
    // A 1 m-from-the-line goalie 2 m off the path: the ball needs ~4.9
    // cycles to pass, the goalie < 1 to reach: it gets there first.
    assert!(get("goalie_reach_margin") < -3.0, "{}", get("goalie_reach_margin"));
}

#[test]
fn right_side_shooter_is_normalised() {
    let p = Profile::v19();
    let l = frame(
        &[
            (Side::Left, 9, Vec2::new(30.0, -5.0), 20.0),
            (Side::Right, 1, Vec2::new(50.0, 1.0), 180.0),
            (Side::Right, 4, Vec2::new(40.0, -3.0), 0.0),
            (Side::Right, 5, Vec2::new(45.0, 4.0), 0.0),
        ],
        Vec2::new(30.5, -5.0),
    );
    // The same scene with the teams swapped and the pitch turned by 180 degrees.
    let r = frame(
        &[
            (Side::Right, 9, Vec2::new(-30.0, 5.0), -160.0),
            (Side::Left, 1, Vec2::new(-50.0, -1.0), 0.0),
            (Side::Left, 4, Vec2::new(-40.0, 3.0), 180.0),
            (Side::Left, 5, Vec2::new(-45.0, -4.0), 180.0),
        ],
        Vec2::new(-30.5, 5.0),
    );
    let a = features(&l, PlayerId::new(Side::Left, 9), Vec2::new(2.6, 0.5), &p);
    let b = features(&r, PlayerId::new(Side::Right, 9), Vec2::new(-2.6, -0.5), &p);
    for (i, n) in FEATURE_NAMES.iter().enumerate() {
        assert!(a[i] == b[i] || (a[i].is_nan() && b[i].is_nan()) || (a[i] - b[i]).abs() < 1e-9, "{n}: {} vs {}", a[i], b[i]);
    }
    assert_eq!(a[index("defenders_in_zone")], 2.0);
    assert_eq!((a[index("defender_1_x")], a[index("defender_1_y")]), (40.0, -3.0));
    assert_eq!((a[index("defender_2_x")], a[index("defender_2_y")]), (45.0, 4.0));
    assert!((a[index("view_angle")] - 20.0).abs() < 1e-9);
}

#[test]
fn zone_triangle_and_shot_line_defenders() {
    let p = Profile::v19();
    let l9 = PlayerId::new(Side::Left, 9);
    let f = frame(
        &[
            (Side::Left, 9, Vec2::new(39.5, 0.0), 0.0),
            (Side::Right, 2, Vec2::new(46.0, 0.5), 0.0),  // in the zone and the triangle, 0.5 m off the path
            (Side::Right, 3, Vec2::new(45.0, 25.0), 0.0), // outside the zone (|y| > 20.16)
            (Side::Right, 4, Vec2::new(30.0, 0.0), 0.0),  // behind the ball
            (Side::Right, 5, Vec2::new(50.0, -10.0), 0.0), // in the zone, outside the triangle
        ],
        Vec2::new(40.0, 0.0),
    );
    let x = features(&f, l9, Vec2::new(2.5, 0.0), &p);
    assert_eq!(x[index("defenders_in_zone")], 2.0);
    assert_eq!((x[index("defender_1_x")], x[index("defender_1_y")]), (46.0, 0.5));
    assert_eq!((x[index("defender_2_x")], x[index("defender_2_y")]), (50.0, -10.0));
    assert!(x[index("defender_3_x")].is_nan());
    assert_eq!(x[index("defenders_in_shot_triangle")], 1.0);
    assert!((x[index("nearest_defender_dist_to_shot_line")] - 0.5).abs() < 1e-12);
    assert!(x[index("goalie_x")].is_nan() && x[index("goalie_reach_margin")].is_nan());
    // A defender 0.5 m from the path covers the mouth's centre.
    assert!(x[index("free_goal_fraction")] < 1.0);
}

#[test]
fn ball_moving_away_has_no_target() {
    let p = Profile::v19();
    let f = frame(&[(Side::Left, 9, Vec2::new(0.0, 0.0), 0.0)], Vec2::new(0.5, 0.0));
    let x = features(&f, PlayerId::new(Side::Left, 9), Vec2::new(-1.0, 0.3), &p);
    for n in ["target_y", "dist_ball_target", "p_inside_posts", "ball_cycles_to_goal_line", "target_post_margin"] {
        assert!(x[index(n)].is_nan(), "{n}");
    }
}

#[test]
fn dash_cycles_inverts_the_dash_model() {
    for n in 3..30 {
        let d = goalmine_core::kinematics::dash_travel(0.6, 0.4, n);
        assert!((dash_cycles(d, 0.6, 0.4, 1.05) - n as f64).abs() < 0.02, "n={n}");
    }
    assert_eq!(dash_cycles(0.0, 0.6, 0.4, 1.05), 0.0);
}

#[test]
fn the_reach_margins_lower_bound_never_exceeds_the_dash_cycles() {
    // The bound lets the reach margin skip points; one above the value would
    // skip a point that lowers the minimum.
    for (accel, decay, v_max) in [(0.6, 0.4, 1.05), (0.6, 0.5, 1.2), (0.45, 0.35, 1.0), (1.0, 0.6, 1.3)] {
        let m = DashModel::new(accel, decay, v_max);
        for k in 0..4000 {
            let dist = 0.001 * f64::from(k) * f64::from(k) / 100.0;
            let (lo, n) = (m.cycles_lower_bound(dist), m.cycles(dist));
            assert!(lo <= n, "decay {decay}, dist {dist}: bound {lo} > {n}");
            assert!(n - lo < m.c + 1e-9, "the bound is within c of the value: {lo} vs {n}");
        }
    }
}

#[test]
fn goalie_far_from_the_path_is_beaten() {
    let p = Profile::v19();
    let f = frame(&[(Side::Left, 9, Vec2::new(39.5, 0.0), 0.0), (Side::Right, 1, Vec2::new(50.0, -20.0), 90.0)], Vec2::new(40.0, 5.0));
    let x = features(&f, PlayerId::new(Side::Left, 9), Vec2::new(2.7, 0.0), &p);
    // 20 m from the path's end point: ~21 cycles of dashing vs ~5 of ball flight.
    assert!(x[index("goalie_reach_margin")] > 10.0, "{}", x[index("goalie_reach_margin")]);
    assert_eq!(x[index("free_goal_fraction")], 1.0);
}

#[test]
fn many_kicks_from_one_scene_match_single_calls() {
    let p = Profile::v19();
    let f = frame(
        &[(Side::Right, 9, Vec2::new(-40.0, 3.0), 180.0), (Side::Left, 1, Vec2::new(-51.0, 1.0), 0.0), (Side::Left, 3, Vec2::new(-45.0, -2.0), 0.0)],
        Vec2::new(-40.5, 3.0),
    );
    let shooter = PlayerId::new(Side::Right, 9);
    let vels: Vec<Vec2> = (0..15).map(|i| Vec2::new(-2.7, -1.0 + 0.14 * f64::from(i))).collect();
    let mut many = vec![[0.0; N_FEATURES]; 15];
    let ctx = ShotContext::new(&f, shooter, f.ball.pos, Vec2::ZERO, &p);
    shot_features_for_kicks(&ctx, &vels, &mut many);
    for (v, got) in vels.iter().zip(&many) {
        let one = features(&f, shooter, *v, &p);
        for i in 0..N_FEATURES {
            assert!(one[i] == got[i] || (one[i].is_nan() && got[i].is_nan()), "{}", FEATURE_NAMES[i]);
        }
    }
}

#[test]
fn situation_variables_do_not_read_the_kick() {
    // What `shot_features_for_kicks` computes once per scene must be the same
    // for any kick, a ball at rest and an unobserved (NaN) kick included;
    // each kick variable must change with some kick.
    let p = Profile::v19();
    let f = frame(
        &[(Side::Left, 9, Vec2::new(30.0, 3.0), 0.0), (Side::Right, 1, Vec2::new(50.0, 1.0), 180.0),
          (Side::Right, 3, Vec2::new(40.0, -2.0), 0.0), (Side::Right, 4, Vec2::new(45.0, 6.0), 0.0)],
        Vec2::new(30.5, 3.0),
    );
    let l9 = PlayerId::new(Side::Left, 9);
    let kicks = [Vec2::new(2.7, -0.3), Vec2::new(1.0, 0.6), Vec2::ZERO, Vec2::new(-1.0, 0.2), Vec2::new(f64::NAN, f64::NAN)];
    let all: Vec<Features> = kicks.iter().map(|v| features(&f, l9, *v, &p)).collect();
    for (i, feat) in FEATURES.iter().enumerate() {
        let same = all.iter().all(|x| x[i] == all[0][i] || (x[i].is_nan() && all[0][i].is_nan()));
        assert_eq!(same, !feat.kick, "{}: {:?}", feat.name, all.iter().map(|x| x[i]).collect::<Vec<_>>());
    }
}

mod symmetry {
    use super::*;
    use proptest::prelude::*;

    fn mirrored(f: &Frame) -> Frame {
        let mut g = f.clone();
        g.ball.pos.y = -g.ball.pos.y;
        for p in g.players.iter_mut() {
            p.pos.y = -p.pos.y;
            p.body = -p.body;
        }
        g
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]
        /// Mirroring the pitch in y keeps every distance, angle size, count and
        /// probability, and negates the y coordinates and directions.
        #[test]
        fn mirroring_y(bx in 20.0f64..50.0, by in -15.0f64..15.0, vx in 0.5f64..3.0, vy in -1.0f64..1.0,
                       gx in 45.0f64..52.4, gy in -6.0f64..6.0,
                       dx in proptest::collection::vec((25.0f64..52.0, -20.0f64..20.0), 0..8)) {
            let mut players = vec![(Side::Left, 9, Vec2::new(bx - 0.5, by), 0.0), (Side::Right, 1, Vec2::new(gx, gy), 180.0)];
            for (k, &(x, y)) in dx.iter().enumerate() {
                players.push((Side::Right, k as u8 + 2, Vec2::new(x, y), 0.0));
            }
            let f = frame(&players, Vec2::new(bx, by));
            let p = Profile::v19();
            let l9 = PlayerId::new(Side::Left, 9);
            let a = features(&f, l9, Vec2::new(vx, vy), &p);
            let b = features(&mirrored(&f), l9, Vec2::new(vx, -vy), &p);
            for (i, name) in FEATURE_NAMES.iter().enumerate() {
                let flips = name.ends_with("_y") || *name == "kick_direction" || *name == "view_angle";
                let (x, y) = (a[i], if flips { -b[i] } else { b[i] });
                prop_assert!(x == y || (x.is_nan() && y.is_nan()) || (x - y).abs() < 1e-9 * (1.0 + x.abs()),
                    "{}: {} vs {}", name, a[i], b[i]);
            }
        }
    }
}

#[test]
fn a_kick_at_a_post_stays_in_half_the_time_and_the_frame_does_not_matter() {
    // Aimed at the left post from 20 m straight out (x = 32.5): the post is
    // on the path and the other one 14.02 m to its side, so
    // P = Phi(14.02 / sigma(20)) - Phi(0) = 0.5 - Phi(-14.02 / sigma(20)).
    let ball = Vec2::new(32.5, -7.01);
    let target = Vec2::new(52.5, -7.01);
    let posts = (Vec2::new(52.5, -7.01), Vec2::new(52.5, 7.01));
    let dir = Vec2::new(1.0, 0.0);
    let sigma = -1.88 * (1.0 - 20.0 / 45.0f64).ln();
    let want = 0.5 - normal_cdf(-14.02 / sigma);
    let got = p_between_posts(ball, dir, target, posts, &SigmaModel::KOK);
    assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    // The same kick mirrored to the left goal (the frame of a right-side shooter).
    let m = |v: Vec2| Vec2::new(-v.x, -v.y);
    let mirrored = p_between_posts(m(ball), m(dir), m(target), (m(posts.0), m(posts.1)), &SigmaModel::KOK);
    assert!((mirrored - got).abs() < 1e-12);
    // Past the distance where Kok's spread diverges: no probability.
    assert!(p_between_posts(Vec2::new(0.0, 0.0), dir, Vec2::new(52.5, 0.0), posts, &SigmaModel::KOK).is_nan());
}
