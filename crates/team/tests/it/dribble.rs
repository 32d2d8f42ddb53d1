//! Dribbling on hand-made scenes: a dribble is a self-pass the carrier must
//! reach before every opponent.

use crate::support::*;
use goalmine_core::{Frame, Profile, Side, Vec2};
use goalmine_engine::Event;
use goalmine_team::{preset, Team};

const L: Side = Side::Left;
const R: Side = Side::Right;

/// Who touched the ball first after the carrier's first kick.
#[derive(Default)]
struct Touches(Vec<(u32, goalmine_core::PlayerId)>);

impl goalmine_engine::EventSink for Touches {
    fn event(&mut self, t: u32, _s: u32, e: &Event) {
        match *e {
            Event::Kick { player, .. } | Event::Tackle { player, success: true, .. } => self.0.push((t, player)),
            _ => {}
        }
    }
}

#[test]
fn a_carrier_dribbles_round_a_defender_in_its_way_and_keeps_the_ball() {
    // Midfield, out of shooting range, no mate to pass to: the carrier must
    // dribble. A defender stands 3.5 m ahead on the line to the goal; the
    // right side's team plays it (it chases and tackles).
    let carrier = pid(L, 9);
    let defender = pid(R, 2);
    let mut w = world_with(
        quiet(Profile::v19()),
        &[(carrier, Vec2::new(10.0, 0.0), 0.0), (defender, Vec2::new(14.0, 0.0), 180.0), (pid(R, 1), Vec2::new(51.0, 0.0), 180.0)],
    );
    goalmine_engine::trainer::place_ball(&mut w, Vec2::new(10.5, 0.0), Vec2::ZERO);
    let (touches, first_dir) = play_elite_teams(&mut w, 30, carrier);
    let v = first_dir.expect("the carrier kicks the ball");
    // Not at the defender: the ball goes off the line to it by more than the
    // tackle's reach allows at that distance (1.25 m wide at 3.5 m: ~20 deg).
    assert!(v.y.abs() > v.x.abs() * 0.35, "the dribble goes at the defender: ball velocity {v:?}");
    assert!(v.x > 0.0, "the dribble goes upfield: {v:?}");
    // The next touch after the carrier's own kicks is the carrier's again.
    let first_other = touches.0.iter().position(|t| t.1 != carrier);
    let own_kicks = first_other.unwrap_or(touches.0.len());
    assert!(own_kicks >= 2, "the carrier kicked the ball {own_kicks} time(s) before {:?} got it", touches.0.get(own_kicks));
}

#[test]
fn a_carrier_pressed_within_3_m_passes_before_the_tackle_reaches_it() {
    // A defender 2.8 m in front closes about 1 m a cycle and its tackle
    // reaches 2 m ahead of it (>= 0.8 success within 1.5 m), so it tackles
    // next cycle or the one after. The carrier has room to dribble sideways
    // but a free mate 11 m back: it gives the ball to the mate, as real
    // carriers do (helios-base's have an opponent within 3 m in 13 % of
    // their cycles on the ball), and the mate is the next to touch it.
    let carrier = pid(L, 7);
    let mate = pid(L, 6);
    let defender = pid(R, 8);
    let mut w = world_with(
        quiet(Profile::v19()),
        &[
            (carrier, Vec2::new(0.0, 0.0), 0.0),
            (mate, Vec2::new(-8.0, -8.0), 45.0),
            (defender, Vec2::new(2.8, 0.0), 180.0),
            (pid(R, 1), Vec2::new(51.0, 0.0), 180.0),
        ],
    );
    goalmine_engine::trainer::place_ball(&mut w, Vec2::new(0.5, 0.0), Vec2::ZERO);
    let (touches, first_kick) = play_elite_teams(&mut w, 25, carrier);
    let v = first_kick.expect("the carrier kicks the ball");
    // Towards the mate (-8, -8) from the ball (0.5, 0): within 25 deg.
    let to_mate = Vec2::new(-8.5, -8.0);
    let cos = v.dot(to_mate) / (v.norm() * to_mate.norm());
    assert!(cos > goalmine_core::math::cos(25f64.to_radians()), "the carrier's first kick is not the pass to the mate: ball velocity {v:?}");
    let first_other = touches.0.iter().find(|t| t.1 != carrier).map(|t| t.1);
    assert_eq!(first_other, Some(mate), "the next to touch the ball after the carrier: {:?}", touches.0);
}

/// `cycles` steps of two `elite` teams playing the scene `w`: every touch of
/// the ball, and the ball's velocity after `carrier`'s first kick.
fn play_elite_teams(w: &mut goalmine_engine::World, cycles: u32, carrier: goalmine_core::PlayerId) -> (Touches, Option<Vec2>) {
    let (mut left, mut right) = (Team::new(L, &preset("elite").unwrap(), 1), Team::new(R, &preset("elite").unwrap(), 2));
    let mut frame = Frame::empty();
    let mut touches = Touches::default();
    let mut first_kick = None;
    for _ in 0..cycles {
        w.write_frame(&mut frame);
        let mut commands = [goalmine_core::ClientCommand::NONE; 22];
        for (i, c) in commands.iter_mut().enumerate() {
            if w.players[i].enabled {
                let me = goalmine_core::PlayerId::from_index(i);
                let obs = goalmine_engine::Observation { frame: &frame, me, profile: &w.profile, player_types: &w.player_types };
                *c = if me.side == L { left.act(&obs) } else { right.act(&obs) };
            }
        }
        let before = touches.0.len();
        goalmine_engine::step(w, &commands, &mut touches);
        if first_kick.is_none() && touches.0[before..].iter().any(|t| t.1 == carrier) {
            first_kick = Some(w.ball.vel);
        }
    }
    (touches, first_kick)
}
