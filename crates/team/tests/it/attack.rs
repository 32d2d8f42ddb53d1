//! The attack near the box on hand-made scenes: who runs into the area,
//! where the ball goes from the wing.

use crate::support::*;
use goalmine_core::{pitch, Frame, Profile, Side, Vec2};
use goalmine_team::{preset, Team};

const L: Side = Side::Left;
const R: Side = Side::Right;

#[test]
fn with_the_ball_on_the_wing_the_striker_the_far_winger_and_a_midfielder_reach_the_area() {
    // The left side's right winger (unum 11) on the ball at x 38 by the
    // touchline; a back four at x 44 and the goalie. Real attacks then have
    // two or three in the area (helios-base: 2.0 while the ball is 12-28 m
    // from the goal): the striker, the far winger and, late, a midfielder.
    let carrier = pid(L, 11);
    let mut players = vec![
        (pid(L, 1), Vec2::new(-50.0, 0.0), 0.0),
        (carrier, Vec2::new(37.6, -22.2), 0.0),
        (pid(L, 10), Vec2::new(31.0, -2.0), 0.0),
        (pid(L, 9), Vec2::new(30.0, 14.0), 0.0),
        (pid(L, 7), Vec2::new(24.0, 0.0), 0.0),
        (pid(L, 8), Vec2::new(25.0, -12.0), 0.0),
        (pid(R, 1), Vec2::new(51.0, -2.0), 180.0),
    ];
    for (u, y) in [(2, -14.0), (3, -5.0), (4, 4.0), (5, 13.0)] {
        players.push((pid(R, u), Vec2::new(44.0, y), 180.0));
    }
    let mut w = world_with(quiet(Profile::v19()), &players);
    goalmine_engine::trainer::place_ball(&mut w, Vec2::new(38.0, -22.0), Vec2::ZERO);
    let (mut left, mut right) = (Team::new(L, &preset("elite").unwrap(), 1), Team::new(R, &preset("elite").unwrap(), 2));
    let mut frame = Frame::empty();
    let mut tally = Tally::default();
    let runners = [pid(L, 10), pid(L, 9), pid(L, 7)];
    let mut arrived = [None; 3];
    for t in 0..30 {
        cycle(&mut w, &mut frame, &mut [&mut left, &mut right], &mut tally);
        if w.play_mode != goalmine_core::PlayMode::PlayOn {
            break;
        }
        for (i, r) in runners.iter().enumerate() {
            if arrived[i].is_none() && pitch::in_penalty_area(w.players[r.index()].pos, 1.0, 0.0) {
                arrived[i] = Some(t);
            }
        }
    }
    for (i, r) in runners.iter().enumerate() {
        assert!(arrived[i].is_some(), "{r:?} never reached the area (at {:?}); arrivals {arrived:?}", w.players[r.index()].pos);
    }
}
