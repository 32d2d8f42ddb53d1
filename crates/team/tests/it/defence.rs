//! Defending near our own goal line: where a tackle sends the ball.

use crate::support::*;
use goalmine_core::{pitch, BodyCommand, ClientCommand, Frame, PlayMode, PlayerId, Profile, Side, Vec2};
use goalmine_engine::{Event, EventSink, Observation, World};
use goalmine_team::{preset, Team};

const L: Side = Side::Left;
const R: Side = Side::Right;

/// Every touch of the ball (kicks, won tackles, catches) in order.
#[derive(Default)]
struct Touches(Vec<(u32, PlayerId, &'static str)>);

impl EventSink for Touches {
    fn event(&mut self, t: u32, _s: u32, e: &Event) {
        match *e {
            Event::Kick { player, .. } => self.0.push((t, player, "kick")),
            Event::Tackle { player, success: true, .. } => self.0.push((t, player, "tackle")),
            Event::Catch { player, success: true, .. } => self.0.push((t, player, "catch")),
            _ => {}
        }
    }
}

/// Steps in which only the left side's `elite` team acts (the right side's
/// players stand still), at most `cycles`, until the first touch of the
/// ball or a stop of play: that touch.
fn run_left_only(w: &mut World, cycles: u32) -> Option<(u32, PlayerId, &'static str)> {
    let mut left = Team::new(L, &preset("elite").unwrap(), 1);
    let mut frame = Frame::empty();
    let mut touches = Touches::default();
    for _ in 0..cycles {
        w.write_frame(&mut frame);
        let mut commands = [ClientCommand::NONE; 22];
        for (i, c) in commands.iter_mut().enumerate() {
            let me = PlayerId::from_index(i);
            if w.players[i].enabled && me.side == L {
                let obs = Observation { frame: &frame, me, profile: &w.profile, player_types: &w.player_types };
                *c = left.act(&obs);
            }
        }
        goalmine_engine::step(w, &commands, &mut touches);
        if !touches.0.is_empty() || w.play_mode != PlayMode::PlayOn {
            break;
        }
    }
    touches.0.first().copied()
}

/// [`run_left_only`]'s first touch, and the ball's position and velocity
/// just after it.
fn first_touch_left_only(w: &mut World, cycles: u32) -> Option<((u32, PlayerId, &'static str), Vec2, Vec2)> {
    run_left_only(w, cycles).map(|t| (t, w.ball.pos, w.ball.vel))
}

#[test]
fn a_defender_tackling_at_its_byline_sends_the_ball_out_not_across_its_goal() {
    // An attacker has the ball 3.5 m from our goal line, 21.5 m wide of the
    // goal; the defender beside it faces the line, the ball 1.3 m ahead of
    // it (out of its kickable area, a ~0.9 tackle). Attackers wait upfield
    // and at the near post for the cut-back; the goalie holds the middle of
    // its goal. No attacker can be beaten to a ball tackled into the box or
    // upfield; the ball played over the goal line or the touch line is safe
    // (a corner or a throw-in: 27 of the 28 corners of the shared real logs
    // came from such tackles).
    let defender = pid(L, 2);
    let attackers = [
        Vec2::new(-49.6, -21.1),
        Vec2::new(-49.2, -13.0),
        Vec2::new(-44.0, -16.0),
        Vec2::new(-42.0, -26.0),
        Vec2::new(-38.0, -20.0),
    ];
    let mut players = vec![
        (pid(L, 1), Vec2::new(-51.5, 0.0), 0.0),
        (defender, Vec2::new(-47.7, -21.5), 180.0),
        (pid(L, 4), Vec2::new(-40.0, -4.0), 180.0),
    ];
    players.extend(attackers.iter().zip([9, 7, 10, 11, 8]).map(|(&p, u)| (pid(R, u), p, 180.0)));
    let mut w = world_with(quiet(Profile::v19()), &players);
    goalmine_engine::trainer::place_ball(&mut w, Vec2::new(-49.0, -21.5), Vec2::ZERO);
    let (touch, pos, vel) = first_touch_left_only(&mut w, 5).expect("someone touches the ball");
    assert_eq!((touch.1, touch.2), (defender, "tackle"), "the defender tackles first");
    // The ball's course, hand-computed (decay 0.94, no noise): it leaves the
    // pitch away from the goal mouth, and passes no attacker within the
    // distance an attacker covers (~1 m a cycle, plus its kickable area) by
    // the time the ball gets level with it.
    let decay = w.profile.server.ball_decay;
    let (mut p, mut v, mut t) = (pos, vel, 1.0);
    while p.x.abs() <= pitch::HALF_LENGTH && p.y.abs() <= pitch::HALF_WIDTH {
        for a in &attackers[1..] {
            assert!(p.dist(*a) > 1.2 + t, "attacker at {a:?} reaches the tackled ball at {p:?} (cycle {t}): velocity {vel:?}");
        }
        assert!(v.norm() > 0.1, "the ball stops on the pitch at {p:?}: velocity {vel:?}");
        p += v;
        v *= decay;
        t += 1.0;
    }
    assert!(p.x > -pitch::HALF_LENGTH || p.y.abs() > w.profile.server.goal_half_width() + 3.0, "towards our goal: {p:?}");
}

/// [`run_left_only`]'s first touch, and our field players' nearest
/// distance to the ball when it stopped.
fn closing_down(w: &mut World, cycles: u32) -> (Option<(u32, PlayerId, &'static str)>, f64) {
    let touch = run_left_only(w, cycles);
    let nearest = (1..11).map(|i| w.players[i].pos.dist(w.ball.pos)).fold(f64::MAX, f64::min);
    (touch, nearest)
}

/// An attacker holding the ball `ball`, 0.6 m goal-side of him; our left
/// back `back` (3.8 m from it in both scenes, towards our goal); two centre
/// backs and the goalie.
fn carrier_scene(ball: Vec2, back: Vec2) -> World {
    let players = [
        (pid(L, 1), Vec2::new(-51.5, 0.0), 0.0),
        (pid(L, 2), back, 90.0),
        (pid(L, 3), Vec2::new(-47.0, -8.0), 0.0),
        (pid(L, 4), Vec2::new(-47.0, 2.0), 0.0),
        (pid(R, 9), ball + Vec2::new(0.6, 0.0), 180.0),
        (pid(R, 10), Vec2::new(-40.0, 0.0), 180.0),
    ];
    let mut w = world_with(quiet(Profile::v19()), &players);
    goalmine_engine::trainer::place_ball(&mut w, ball, Vec2::ZERO);
    w
}

#[test]
fn a_winger_beside_our_area_is_let_run_and_a_carrier_in_front_of_it_is_closed_down() {
    // Beside the area, 10.3 m from our goal line and 25 m wide: nobody goes
    // at him (real defenders stand a median 4.5-8.5 m off such a carrier and
    // guard the area); our nearest man stays off and makes no tackle.
    let mut wide = carrier_scene(Vec2::new(-42.2, -25.0), Vec2::new(-44.5, -22.0));
    let (touch, nearest) = closing_down(&mut wide, 12);
    assert!(touch.is_none(), "a touch of the contained winger's ball: {touch:?}");
    assert!(nearest > 3.0, "our nearest man closed to {nearest:.2} m of a winger beside the area");
    // In front of the area, 16.3 m from the line and 8 m wide, the same
    // defender goes at the carrier (real ones stand a median 3 m off there).
    let mut central = carrier_scene(Vec2::new(-36.2, -8.0), Vec2::new(-38.5, -5.0));
    let (touch, nearest) = closing_down(&mut central, 12);
    assert!(touch.is_some() || nearest < 1.5, "nobody closed down a carrier in front of the area: {nearest:.2} m, {touch:?}");
}

/// A ball rolling across the pitch 1.6 m ahead of our centre back (in his
/// tackle reach, out of his kickable area), 6 m from our goal line shifted
/// `upfield` m, and an attacker at `attacker` (shifted too).
fn loose_ball_scene(upfield: f64, attacker: Vec2) -> World {
    let at = |p: Vec2| p + Vec2::new(upfield, 0.0);
    let players = [
        (pid(L, 1), Vec2::new(-51.5, 2.0), 0.0),
        (pid(L, 3), at(Vec2::new(-48.1, -6.0)), 0.0),
        (pid(R, 9), at(attacker), 180.0),
    ];
    let mut w = world_with(quiet(Profile::v19()), &players);
    goalmine_engine::trainer::place_ball(&mut w, at(Vec2::new(-46.5, -6.0)), Vec2::new(0.0, 0.5));
    w
}

/// The body command the left side's `elite` team gives `who` in the first cycle.
fn first_command(w: &mut World, who: PlayerId) -> Option<BodyCommand> {
    let mut left = Team::new(L, &preset("elite").unwrap(), 1);
    let mut frame = Frame::empty();
    w.write_frame(&mut frame);
    let mut mine = None;
    for i in 0..22 {
        let me = PlayerId::from_index(i);
        if w.players[i].enabled && me.side == L {
            let obs = Observation { frame: &frame, me, profile: &w.profile, player_types: &w.player_types };
            let c = left.act(&obs);
            if me == who {
                mine = c.body;
            }
        }
    }
    mine
}

#[test]
fn in_our_area_a_loose_ball_an_attacker_gets_first_is_tackled_away() {
    // The attacker 1.5 m up the ball's course gets to it before our centre
    // back can kick it: he tackles it at once (real defenders make 9.8
    // tackles a match within 16.5 m of their goal line, and 27 of the 28
    // real corners follow one). The command is checked, not its outcome:
    // the tackle succeeds with the server's probability (~0.74 here).
    let back = pid(L, 3);
    let attacker = Vec2::new(-46.5, -4.5);
    let cmd = first_command(&mut loose_ball_scene(0.0, attacker), back);
    assert!(matches!(cmd, Some(BodyCommand::Tackle { foul: false, .. })), "the centre back tackles the loose ball: {cmd:?}");
    // The same race 25 m upfield, out of our area: no tackle of a ball
    // nobody controls (a tackle freezes the tackler and may fail).
    let cmd = first_command(&mut loose_ball_scene(25.0, attacker), back);
    assert!(!matches!(cmd, Some(BodyCommand::Tackle { .. })), "a tackle of a loose ball away from our area: {cmd:?}");
    // With nobody near it he waits for it and kicks it.
    let mut w = loose_ball_scene(0.0, Vec2::new(-30.0, 0.0));
    assert!(!matches!(first_command(&mut w, back), Some(BodyCommand::Tackle { .. })), "a tackle of an uncontested ball");
    let touch = run_left_only(&mut w, 12).expect("a touch of the loose ball");
    assert_eq!((touch.1, touch.2), (back, "kick"), "the centre back plays an uncontested ball with a kick: {touch:?}");
}
