//! The naive and reach shoot policies on hand-made scenes.

use crate::support::*;
use goalmine_core::{Profile, Side, Vec2};
use goalmine_engine::Observation;
use goalmine_team::{NaivePolicy, ReachPolicy, ShootPolicy};

const L: Side = Side::Left;
const R: Side = Side::Right;

#[test]
fn naive_picks_the_corner_away_from_the_goalie() {
    for (goalie_y, want_sign) in [(-2.0, 1.0), (2.5, -1.0)] {
        let shooter = pid(L, 9);
        let mut w = world_with(
            Profile::v19(),
            &[(shooter, Vec2::new(35.0, 0.0), 0.0), (pid(R, 1), Vec2::new(51.0, goalie_y), 180.0)],
        );
        goalmine_engine::trainer::place_ball(&mut w, Vec2::new(35.5, 0.0), Vec2::ZERO);
        let f = frame_of(&w);
        let obs = Observation { frame: &f, me: shooter, profile: &w.profile, player_types: &w.player_types };
        let plan = NaivePolicy { max_distance: 25.0 }.decide(&obs, shooter).expect("within 25 m: shoots");
        assert_eq!(plan.target.x, 52.5);
        assert_eq!(plan.target.y.signum(), want_sign, "goalie at y={goalie_y}: {plan:?}");
        assert!(plan.target.y.abs() > 5.0 && plan.target.y.abs() < 7.01);
        assert_eq!(plan.speed, w.profile.server.ball_speed_max);
        // Out of range: no shot.
        goalmine_engine::trainer::place_ball(&mut w, Vec2::new(20.0, 0.0), Vec2::ZERO);
        let f = frame_of(&w);
        let obs = Observation { frame: &f, me: shooter, profile: &w.profile, player_types: &w.player_types };
        assert!(NaivePolicy { max_distance: 25.0 }.decide(&obs, shooter).is_none());
    }
}

#[test]
fn naive_shoots_at_the_left_goal_for_the_right_team() {
    let shooter = pid(R, 10);
    let mut w = world_with(Profile::v19(), &[(shooter, Vec2::new(-35.0, 0.0), 180.0), (pid(L, 1), Vec2::new(-51.0, 3.0), 0.0)]);
    goalmine_engine::trainer::place_ball(&mut w, Vec2::new(-35.5, 0.0), Vec2::ZERO);
    let f = frame_of(&w);
    let obs = Observation { frame: &f, me: shooter, profile: &w.profile, player_types: &w.player_types };
    let plan = NaivePolicy { max_distance: 25.0 }.decide(&obs, shooter).unwrap();
    assert_eq!(plan.target.x, -52.5);
    assert!(plan.target.y < -5.0, "{plan:?}");
}

#[test]
fn naive_does_not_shoot_from_the_byline_where_the_goal_mouth_is_a_sliver() {
    // From (51, 14), 14.1 m out: the posts at y = +-7.01 are 8.0 deg apart
    // (atan(21.01 / 1.5) - atan(6.99 / 1.5)); from (44, 10), 13.1 m out, 44.1 deg
    // (atan(17.01 / 8.5) - atan(2.99 / 8.5)).
    let shooter = pid(L, 9);
    let decide = |ball: Vec2| {
        let mut w = world_with(Profile::v19(), &[(shooter, ball - Vec2::new(0.5, 0.0), 0.0), (pid(R, 1), Vec2::new(51.0, 6.0), 180.0)]);
        goalmine_engine::trainer::place_ball(&mut w, ball, Vec2::ZERO);
        let f = frame_of(&w);
        let obs = Observation { frame: &f, me: shooter, profile: &w.profile, player_types: &w.player_types };
        NaivePolicy { max_distance: 25.0 }.decide(&obs, shooter)
    };
    assert!(decide(Vec2::new(51.0, 14.0)).is_none(), "a shot from the byline at an 8.0 deg mouth");
    assert!(decide(Vec2::new(44.0, 10.0)).is_some(), "no shot at a 44.1 deg mouth 13 m out");
    // Either side of the 15 deg limit, 12 m out: (50.4, 11.8) sees 17.3 deg, (50.8, 11.9) 14.0 deg.
    assert!(decide(Vec2::new(50.4, 11.8)).is_some(), "no shot at a 17.3 deg mouth");
    assert!(decide(Vec2::new(50.8, 11.9)).is_none(), "a shot at a 14.0 deg mouth");
}

fn reach_decision(goalie: Vec2, defenders: &[Vec2], ball: Vec2) -> Option<goalmine_team::ShotPlan> {
    let shooter = pid(L, 9);
    let mut players = vec![(shooter, ball - Vec2::new(0.5, 0.0), 0.0), (pid(R, 1), goalie, 180.0)];
    for (i, &d) in defenders.iter().enumerate() {
        players.push((pid(R, 2 + i as u8), d, 180.0));
    }
    let mut w = world_with(Profile::v19(), &players);
    goalmine_engine::trainer::place_ball(&mut w, ball, Vec2::ZERO);
    let f = frame_of(&w);
    let obs = Observation { frame: &f, me: shooter, profile: &w.profile, player_types: &w.player_types };
    ReachPolicy::new(11, 30.0, 0.0).decide(&obs, shooter)
}

#[test]
fn reach_takes_an_open_shot_away_from_the_goalie() {
    // Goalie far off its line on one side: the other side of the mouth is open.
    let plan = reach_decision(Vec2::new(50.5, -5.5), &[], Vec2::new(40.0, 0.0)).expect("an open target");
    assert!(plan.target.y > 3.0, "aims away from the goalie: {plan:?}");
    assert_eq!(plan.target.x, 52.5);
    assert!(plan.speed > 2.0);
}

#[test]
fn reach_aims_where_the_kick_noise_keeps_the_ball_in() {
    // From 25 m the kick noise spreads the ball by about 1.5 m (Kok's law),
    // so a target at the post inset (6.0 m) goes wide about a quarter of
    // the time. The goalie stands beside its goal and reaches no target on
    // this side in time: the shot goes where it stays in, well inside the
    // post, not to the point farthest from the goalie (the old tie-break
    // took y = 6.01).
    let plan = reach_decision(Vec2::new(51.5, -9.0), &[], Vec2::new(27.5, 0.0)).expect("an open target");
    assert!(plan.target.y > 1.0, "aims away from the goalie: {plan:?}");
    assert!(plan.target.y < 5.0, "aims well inside the post: {plan:?}");
}

#[test]
fn reach_refuses_a_shot_the_goalie_reaches() {
    // A goalie 3.5 m in front of the ball covers the whole mouth (the ball
    // is within its catch reach after two cycles whatever the target).
    assert!(reach_decision(Vec2::new(39.5, 0.0), &[], Vec2::new(36.0, 0.0)).is_none());
    // The same goalie on its line, and the shooter 12 m out: open.
    assert!(reach_decision(Vec2::new(51.5, 0.0), &[], Vec2::new(40.5, 0.0)).is_some());
    // And a wall of defenders right in front of the ball blocks everything.
    let wall: Vec<Vec2> = (-3..=3).map(|i| Vec2::new(38.5, i as f64 * 1.0)).collect();
    assert!(reach_decision(Vec2::new(51.5, 0.0), &wall, Vec2::new(36.0, 0.0)).is_none());
    // Out of range.
    assert!(reach_decision(Vec2::new(51.5, 6.0), &[], Vec2::new(10.0, 0.0)).is_none());
}
