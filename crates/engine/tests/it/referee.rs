//! rcss-physics.md 12, items 12-15, and section 9: the referee's decisions
//! in constructed situations.

use crate::support::*;
use goalmine_core::{BodyCommand, ClientCommand, PlayMode, PlayerId, Profile, Side, Vec2};
use goalmine_engine::{step, trainer, Event, Recorder, RefereeCall, World};

fn ball_only(profile: Profile, ball: Vec2, vel: Vec2) -> World {
    // Two far-away players so that the teams exist.
    let mut w = world_with(profile, &[(pid(L, 1), Vec2::new(-50.0, -30.0), 0.0), (pid(R, 1), Vec2::new(50.0, -30.0), 180.0)]);
    trainer::place_ball(&mut w, ball, vel);
    w
}

#[test]
fn item_12_ball_hits_a_stationary_player() {
    let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 2), Vec2::new(0.0, 0.0), 0.0)]);
    trainer::place_ball(&mut w, Vec2::new(-1.2, 0.0), Vec2::new(1.0, 0.0));
    let mut rec = Recorder::default();
    idle(&mut w, 1, &mut rec);
    let p = w.player(pid(L, 2));
    assert!(close(w.ball.pos.dist(p.pos), 0.385, 1e-8), "separated to 0.385 + eps: {}", w.ball.pos.dist(p.pos));
    // Ball velocity after the move is 0.94 (decayed), then * -0.1.
    assert!(close(w.ball.vel.x, -0.094, 1e-12), "{:?}", w.ball.vel);
    assert!(close(p.vel.x, 0.0, 1e-12));
    // The midpoint was kept: ball moved to -0.2 overlapping; both pushed symmetrically.
    assert!(close((w.ball.pos.x + p.pos.x) / 2.0, (-0.2 + 0.0) / 2.0, 1e-9));
    assert!(rec.events.iter().any(|(_, _, e)| matches!(e, Event::BallCollision { .. })));
}

#[test]
fn item_13_goal_between_posts_post_hit_and_wide() {
    // Between the posts: goal for the left team (ball into the right goal).
    let mut w = ball_only(quiet(Profile::v19()), Vec2::new(51.0, 6.9), Vec2::new(2.0, 0.0));
    idle(&mut w, 1, &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::GoalL);
    assert_eq!(w.score, [1, 0]);
    // Inside 6.925 never touches a post: goal.
    let mut w = ball_only(quiet(Profile::v19()), Vec2::new(-51.0, -6.92), Vec2::new(-2.0, 0.0));
    idle(&mut w, 1, &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::GoalR);
    // A post-centre hit at y = 7.07 reflects: no goal, ball comes back.
    let mut w = ball_only(quiet(Profile::v19()), Vec2::new(51.0, 7.07), Vec2::new(2.0, 0.0));
    idle(&mut w, 1, &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::PlayOn);
    assert!(w.ball.vel.x < 0.0);
    // Wide (|y| > 7.07 + 0.145): goal kick for the defenders.
    let mut w = ball_only(quiet(Profile::v19()), Vec2::new(51.0, 8.0), Vec2::new(2.0, 0.0));
    idle(&mut w, 1, &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::GoalKickR);
}

#[test]
fn item_14_corner_or_goal_kick_by_last_toucher_and_kick_in() {
    // Last touched by the right team (the defenders of x > 0): corner for the left team.
    let mut w = world_with(quiet(Profile::v19()), &[(pid(R, 4), Vec2::new(50.0, 15.0), 0.0), (pid(L, 9), Vec2::new(0.0, 0.0), 0.0)]);
    trainer::place_ball(&mut w, Vec2::new(50.5, 15.0), Vec2::ZERO);
    step_with(&mut w, &[(pid(R, 4), BodyCommand::Kick { power: 100.0, dir: 0.0 })], &mut Recorder::default());
    idle(&mut w, 2, &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::CornerKickL);
    assert!(close(w.ball.pos.x, 51.5, 1e-12) && close(w.ball.pos.y, 33.0, 1e-12), "{:?}", w.ball.pos);
    // Last touched by the attackers: goal kick at (47, +-9.16) on the ball's side.
    let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 9), Vec2::new(50.0, -15.0), 0.0), (pid(R, 4), Vec2::new(0.0, 0.0), 0.0)]);
    trainer::place_ball(&mut w, Vec2::new(50.5, -15.0), Vec2::ZERO);
    step_with(&mut w, &[(pid(L, 9), BodyCommand::Kick { power: 100.0, dir: 0.0 })], &mut Recorder::default());
    idle(&mut w, 2, &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::GoalKickR);
    assert!(close(w.ball.pos.x, 47.0, 1e-12) && close(w.ball.pos.y, -9.16, 1e-12));
    // Over the touch line: kick-in for the other team at the clamped point.
    let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 9), Vec2::new(10.0, 32.5), 90.0), (pid(R, 4), Vec2::new(0.0, 0.0), 0.0)]);
    trainer::place_ball(&mut w, Vec2::new(10.0, 33.0), Vec2::ZERO);
    step_with(&mut w, &[(pid(L, 9), BodyCommand::Kick { power: 50.0, dir: 0.0 })], &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::KickInR);
    assert!(close(w.ball.pos.y, 34.0, 1e-12) && close(w.ball.pos.x, 10.0, 1e-12));
}

#[test]
fn item_15_goal_waits_50_steps_then_kick_off_for_the_conceding_side() {
    let mut w = ball_only(quiet(Profile::v19()), Vec2::new(51.0, 0.0), Vec2::new(2.0, 0.0));
    let mut rec = Recorder::with_frames();
    idle(&mut w, 60, &mut rec);
    let goal_time = rec.frames[0].time;
    let frozen = rec.frames.iter().filter(|f| f.time == goal_time).count();
    assert_eq!(frozen, 51, "the goal cycle is shown 51 times, as in real logs");
    let ko = rec.frames.iter().find(|f| f.play_mode == PlayMode::KickOffR).unwrap();
    assert_eq!(ko.time, goal_time + 1);
    assert_eq!(ko.ball.pos, Vec2::ZERO);
    // During the stoppage the ball stays frozen in the goal.
    assert!(rec.frames[1..50].iter().all(|f| f.ball.pos == rec.frames[1].ball.pos && f.ball.vel == Vec2::ZERO));
}

#[test]
fn item_15_free_kick_not_taken_in_time_is_a_drop_ball() {
    for (profile, wait) in [(Profile::v19(), 100), (Profile::v11(), 200)] {
        let mut w = ball_only(quiet(profile), Vec2::new(10.0, 10.0), Vec2::ZERO);
        trainer::change_mode(&mut w, PlayMode::FreeKickL, &mut ());
        let mut rec = Recorder::default();
        idle(&mut w, wait - 1, &mut rec);
        assert_eq!(w.play_mode, PlayMode::FreeKickL);
        idle(&mut w, 1, &mut rec);
        assert_eq!(w.play_mode, PlayMode::PlayOn, "after the drop ball");
        let drops = rec.events.iter().filter(|(_, _, e)| matches!(e, Event::Referee(goalmine_engine::RefereeCall::PlayMode(PlayMode::DropBall, _)))).count();
        assert_eq!(drops, 1);
    }
}

#[test]
fn drop_ball_inside_a_penalty_area_moves_to_its_corner() {
    let call = goalmine_engine::referee::touch::drop_ball(Vec2::new(45.0, 3.0));
    assert_eq!(call.ball, Some(Vec2::new(36.0, 20.16)));
}

/// A left attacker beyond the second-last defender when a teammate passes.
fn offside_setup(profile: Profile) -> World {
    let mut w = world_with(
        quiet(profile),
        &[
            (pid(L, 7), Vec2::new(10.0, 0.0), 0.0),
            (pid(L, 9), Vec2::new(30.0, 0.0), 0.0),
            (pid(R, 1), Vec2::new(50.0, 0.0), 180.0),
            (pid(R, 2), Vec2::new(20.0, 10.0), 180.0),
        ],
    );
    trainer::place_ball(&mut w, Vec2::new(10.5, 0.0), Vec2::ZERO);
    w
}

#[test]
fn offside_candidate_is_called_when_it_plays_the_ball() {
    let mut w = offside_setup(Profile::v19());
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Kick { power: 90.0, dir: 0.0 })], &mut Recorder::default());
    // Line = max(second-last defender 20, ball 10.5, 0) = 20; l9 at 30 is a candidate.
    assert_eq!(w.referee.is_candidate(pid(L, 9).index()), Some(Vec2::new(20.0, 0.0)));
    assert!(w.referee.is_candidate(pid(L, 7).index()).is_none());
    let mut rec = Recorder::default();
    for _ in 0..20 {
        if w.play_mode != PlayMode::PlayOn {
            break;
        }
        let near = w.ball.pos.dist(w.player(pid(L, 9)).pos) < 1.0;
        let cmd = if near { BodyCommand::Kick { power: 50.0, dir: 0.0 } } else { BodyCommand::Turn { moment: 0.0 } };
        step_with(&mut w, &[(pid(L, 9), cmd)], &mut rec);
    }
    assert_eq!(w.play_mode, PlayMode::OffsideL);
    idle(&mut w, 31, &mut rec);
    assert_eq!(w.play_mode, PlayMode::FreeKickR);
    assert!(close(w.ball.pos.x, 20.0, 1e-9), "free kick at the mark: {:?}", w.ball.pos);
}

#[test]
fn onside_player_behind_the_line_is_not_a_candidate() {
    let mut w = offside_setup(Profile::v19());
    trainer::place_player(&mut w, pid(L, 9), Vec2::new(19.0, 0.0), Vec2::ZERO, 0.0);
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Kick { power: 90.0, dir: 0.0 })], &mut Recorder::default());
    assert!(w.referee.offside_marks.iter().all(|m| m.is_none()));
}

#[test]
fn v11_offside_is_called_when_a_candidate_comes_near() {
    let mut w = offside_setup(Profile::v11());
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Kick { power: 90.0, dir: 0.0 })], &mut Recorder::default());
    let mut n = 0;
    while w.play_mode == PlayMode::PlayOn && n < 20 {
        idle(&mut w, 1, &mut Recorder::default());
        n += 1;
    }
    assert_eq!(w.play_mode, PlayMode::OffsideL, "called without the candidate kicking");
}

#[test]
fn back_pass_to_the_goalie_is_an_indirect_free_kick() {
    let mut w = world_with(
        quiet(Profile::v19()),
        &[(pid(L, 1), Vec2::new(-50.0, 0.0), 0.0), (pid(L, 4), Vec2::new(-40.0, 0.0), 180.0), (pid(R, 9), Vec2::new(0.0, 20.0), 0.0)],
    );
    trainer::place_ball(&mut w, Vec2::new(-40.385, 0.0), Vec2::ZERO);
    step_with(&mut w, &[(pid(L, 4), BodyCommand::Kick { power: 30.0, dir: 0.0 })], &mut Recorder::default());
    let mut rec = Recorder::default();
    for _ in 0..40 {
        let g = w.player(pid(L, 1));
        if w.ball.pos.dist(g.pos) < 1.0 {
            step_with(&mut w, &[(pid(L, 1), BodyCommand::Catch { dir: 0.0 })], &mut rec);
            break;
        }
        idle(&mut w, 1, &mut rec);
    }
    assert_eq!(w.play_mode, PlayMode::BackPassL);
    assert!(w.to_frame().player(pid(L, 1)).has(goalmine_core::state::BACK_PASS));
    idle(&mut w, 31, &mut rec);
    assert_eq!(w.play_mode, PlayMode::IndFreeKickR);
    // Out of the goal area.
    assert!(w.ball.pos.x >= -47.0 - 1e-9 || w.ball.pos.y.abs() > 9.16);
}

#[test]
fn free_kick_fault_when_the_taker_dashes_and_kicks_again() {
    let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 7), Vec2::new(0.0, 0.0), 0.0), (pid(R, 9), Vec2::new(30.0, 20.0), 0.0)]);
    trainer::place_ball(&mut w, Vec2::new(0.4, 0.0), Vec2::ZERO);
    trainer::change_mode(&mut w, PlayMode::FreeKickL, &mut ());
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Kick { power: 10.0, dir: 0.0 })], &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::PlayOn);
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Dash { power: 60.0, dir: 0.0 })], &mut Recorder::default());
    for _ in 0..5 {
        let cmd = if w.ball.pos.dist(w.player(pid(L, 7)).pos) < 1.0 { BodyCommand::Kick { power: 10.0, dir: 0.0 } } else { BodyCommand::Dash { power: 60.0, dir: 0.0 } };
        step_with(&mut w, &[(pid(L, 7), cmd)], &mut Recorder::default());
        if w.play_mode != PlayMode::PlayOn {
            break;
        }
    }
    assert_eq!(w.play_mode, PlayMode::FreeKickFaultL);
}

#[test]
fn kick_off_and_free_kick_keep_opponents_away() {
    let mut w = World::new(Profile::v19(), 3).unwrap();
    w.connect_all();
    for i in 0..22 {
        let id = goalmine_core::PlayerId::from_index(i);
        trainer::place_player(&mut w, id, Vec2::new(id.side.sign() * 2.0, i as f64 - 11.0), Vec2::ZERO, 0.0);
    }
    trainer::start(&mut w, &mut ());
    assert_eq!(w.play_mode, PlayMode::KickOffL);
    for p in &w.players {
        let own = -p.id.side.sign();
        assert!(p.pos.x * own >= -1e-9, "everyone in its own half: {:?} {:?}", p.id, p.pos);
        if p.id.side == R {
            assert!(p.pos.norm() >= 9.15 + 0.3 - 1e-9, "defenders out of the circle");
        }
    }
}

#[test]
fn half_time_full_time_and_the_clock() {
    let mut w = ball_only(quiet(Profile::v19()), Vec2::new(0.0, 0.0), Vec2::ZERO);
    // Keep the ball from getting stuck: nobody moves it, so put timing first.
    w.profile.server.ball_stuck_area = -1.0;
    w.referee.half = 1;
    let mut rec = Recorder::default();
    let cmds = [ClientCommand::NONE; 22];
    while w.time < 3000 {
        step(&mut w, &cmds, &mut rec);
    }
    assert_eq!(w.play_mode, PlayMode::BeforeKickOff);
    trainer::start(&mut w, &mut rec);
    assert_eq!(w.play_mode, PlayMode::KickOffR, "the right team kicks off the second half");
    trainer::change_mode(&mut w, PlayMode::PlayOn, &mut rec);
    while w.play_mode != PlayMode::TimeOver {
        step(&mut w, &cmds, &mut rec);
    }
    assert_eq!(w.time, 6000);
    assert!(rec.events.iter().any(|(_, _, e)| matches!(e, Event::Referee(goalmine_engine::RefereeCall::TimeUp))));
}

/// A ball rolling into the right goal, so that it crosses the line in the
/// cycle after the next.
fn goal_bound(w: &mut World) {
    trainer::place_ball(w, Vec2::new(50.8, 0.0), Vec2::new(1.5, 0.0));
}

#[test]
fn a_goal_in_the_last_cycles_ends_the_match_one_cycle_late_as_in_rcssserver() {
    // rcssserver's TimeRef skips the stoppage modes and the restart's clock
    // tick comes after the referees ran: the kick-off cycle is the first one
    // the clock is judged in again, at 6001.
    let mut w = ball_only(quiet(Profile::v19()), Vec2::ZERO, Vec2::ZERO);
    w.profile.server.ball_stuck_area = -1.0;
    w.referee.half = 2;
    w.time = 5997;
    goal_bound(&mut w);
    let mut rec = Recorder::default();
    while w.play_mode != PlayMode::TimeOver {
        step(&mut w, &[ClientCommand::NONE; 22], &mut rec);
    }
    let goal = rec.events.iter().find(|(_, _, e)| matches!(e, Event::Goal { .. })).map(|&(t, s, _)| (t, s));
    assert_eq!(goal, Some((5999, 0)));
    let time_up = rec.events.iter().find(|(_, _, e)| matches!(e, Event::Referee(goalmine_engine::RefereeCall::TimeUp)));
    assert_eq!(time_up.map(|&(t, s, _)| (t, s)), Some((6001, 0)));
}

#[test]
fn a_goal_at_the_end_of_the_first_half_does_not_shorten_the_second() {
    // rcssserver's callHalfTime sets the clock back to half_time * halves.
    let mut w = ball_only(quiet(Profile::v19()), Vec2::ZERO, Vec2::ZERO);
    w.profile.server.ball_stuck_area = -1.0;
    w.referee.half = 1;
    w.time = 2997;
    goal_bound(&mut w);
    let mut rec = Recorder::default();
    let cmds = [ClientCommand::NONE; 22];
    while w.play_mode != PlayMode::BeforeKickOff {
        step(&mut w, &cmds, &mut rec);
    }
    let half_time = rec.events.iter().find(|(_, _, e)| matches!(e, Event::Referee(goalmine_engine::RefereeCall::HalfTime)));
    assert_eq!(half_time.map(|&(t, _, _)| t), Some(3001), "called in the kick-off cycle after the goal");
    assert_eq!(w.time, 3000, "and the clock set back to the half's end");
    trainer::start(&mut w, &mut rec);
    trainer::change_mode(&mut w, PlayMode::PlayOn, &mut rec);
    let mut cycles = 0;
    while w.play_mode != PlayMode::TimeOver {
        step(&mut w, &cmds, &mut rec);
        cycles += 1;
    }
    assert_eq!((w.time, cycles), (6000, 3000), "a full second half");
}

#[test]
fn no_extra_time_without_a_second_team() {
    // rcssserver's TimeRef: at the end of normal time, a missing team ends the match
    // (time_up_without_a_team) where two level teams would go to extra time.
    let mut w = world_with(quiet(Profile::v19().with_extra_time(2, true)), &[(pid(L, 1), Vec2::new(-50.0, -30.0), 0.0)]);
    w.profile.server.ball_stuck_area = -1.0;
    w.referee.half = 2;
    w.time = 5990;
    let mut rec = Recorder::default();
    idle(&mut w, 10, &mut rec);
    assert_eq!((w.play_mode, w.time), (PlayMode::TimeOver, 6000));
    assert!(rec.events.iter().any(|(_, _, e)| matches!(e, Event::Referee(goalmine_engine::RefereeCall::TimeUpWithoutATeam))));
}

#[test]
fn extra_time_when_level_and_enabled() {
    let mut w = ball_only(quiet(Profile::v19().with_extra_time(2, false)), Vec2::ZERO, Vec2::ZERO);
    w.profile.server.ball_stuck_area = -1.0;
    w.referee.half = 2;
    w.time = 5990;
    idle(&mut w, 10, &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::BeforeKickOff);
    trainer::start(&mut w, &mut ());
    assert_eq!(w.play_mode, PlayMode::KickOffL);
    trainer::change_mode(&mut w, PlayMode::PlayOn, &mut ());
    while w.play_mode == PlayMode::PlayOn {
        idle(&mut w, 1, &mut Recorder::default());
    }
    assert_eq!(w.time, 7000, "an extra half lasts extra_half_time = 1000 cycles");
}

fn foul_setup() -> World {
    // l7 tackles r5, who has the ball at its feet between them.
    let mut w = world_with(
        quiet(Profile::v19()),
        &[(pid(L, 7), Vec2::new(0.0, 0.0), 0.0), (pid(R, 5), Vec2::new(0.7, 0.0), 0.0), (pid(R, 1), Vec2::new(50.0, 0.0), 180.0)],
    );
    w.player_types[0].foul_detect_probability = 1.0;
    trainer::place_ball(&mut w, Vec2::new(1.2, 0.0), Vec2::ZERO);
    w
}

#[test]
fn intentional_foul_freezes_the_victim_and_gives_a_free_kick() {
    let mut w = foul_setup();
    let mut rec = Recorder::default();
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Tackle { power_or_dir: 0.0, foul: true })], &mut rec);
    assert!(rec.events.iter().any(|(_, _, e)| matches!(e, Event::Tackle { success: true, foul: true, .. })));
    assert_eq!(w.play_mode, PlayMode::FoulChargeL);
    let victim = w.player(pid(R, 5));
    assert!(victim.foul_cycles > 0 && w.to_frame().player(pid(R, 5)).has(goalmine_core::state::FOUL_CHARGED));
    // A frozen player's commands are ignored.
    let before = w.player(pid(R, 5)).body;
    step_with(&mut w, &[(pid(R, 5), BodyCommand::Turn { moment: 90.0 })], &mut rec);
    assert_eq!(w.player(pid(R, 5)).body, before);
    // Not dashing: no card.
    assert!(!w.player(pid(L, 7)).yellow_card);
    idle(&mut w, 31, &mut rec);
    assert_eq!(w.play_mode, PlayMode::FreeKickR);
}

/// rcssserver's `dashed()` is `M_dash_cycles >= 0`: the victim's dash of
/// the cycle before still counts, so an intentional foul on a carrier who
/// dashed and now stands is a charge: a yellow card; the second yellow is
/// announced before the red (Stadium::yellowCard).
#[test]
fn a_dash_the_cycle_before_counts_for_the_charge_and_cards() {
    let mut w = foul_setup();
    let mut rec = Recorder::default();
    step_with(&mut w, &[(pid(R, 5), BodyCommand::Dash { power: 0.0, dir: 0.0 })], &mut rec);
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Tackle { power_or_dir: 0.0, foul: true })], &mut rec);
    assert_eq!(w.play_mode, PlayMode::FoulChargeL);
    assert!(w.player(pid(L, 7)).yellow_card && !w.player(pid(L, 7)).red_card);
    let cards: Vec<RefereeCall> = rec.events.iter().filter_map(|(_, _, e)| match e {
        Event::Referee(c @ (RefereeCall::YellowCard(_) | RefereeCall::RedCard(_))) => Some(*c),
        _ => None,
    }).collect();
    assert_eq!(cards, [RefereeCall::YellowCard(pid(L, 7))]);
    // The foul is called first, then the card, as the real rcl has them.
    let calls: Vec<String> = rec.events.iter().filter_map(|(_, _, e)| match e {
        Event::Referee(c) => Some(c.to_string()),
        _ => None,
    }).collect();
    assert_eq!(calls, ["foul_charge_l", "yellow_card_l_7"]);
    // Two cycles after the dash it no longer counts.
    let mut w = foul_setup();
    step_with(&mut w, &[(pid(R, 5), BodyCommand::Dash { power: 0.0, dir: 0.0 })], &mut rec);
    step_with(&mut w, &[], &mut rec);
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Tackle { power_or_dir: 0.0, foul: true })], &mut rec);
    assert!(!w.player(pid(L, 7)).yellow_card);
    // A second yellow: yellow_card, then red_card.
    let mut w = foul_setup();
    w.player_mut(pid(L, 7)).yellow_card = true;
    let mut rec = Recorder::default();
    step_with(&mut w, &[(pid(R, 5), BodyCommand::Dash { power: 0.0, dir: 0.0 })], &mut rec);
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Tackle { power_or_dir: 0.0, foul: true })], &mut rec);
    let cards: Vec<RefereeCall> = rec.events.iter().filter_map(|(_, _, e)| match e {
        Event::Referee(c @ (RefereeCall::YellowCard(_) | RefereeCall::RedCard(_))) => Some(*c),
        _ => None,
    }).collect();
    assert_eq!(cards, [RefereeCall::YellowCard(pid(L, 7)), RefereeCall::RedCard(pid(L, 7))]);
    assert!(w.player(pid(L, 7)).red_card && !w.player(pid(L, 7)).enabled);
}

#[test]
fn plain_tackle_on_a_standing_player_is_no_foul() {
    let mut w = foul_setup();
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Tackle { power_or_dir: 0.0, foul: false })], &mut Recorder::default());
    assert_eq!(w.play_mode, PlayMode::PlayOn);
    assert_eq!(w.player(pid(L, 7)).tackle_cycles, 9, "frozen for tackle_cycles, counted down once");
    assert!(w.player(pid(R, 5)).foul_cycles == 0);
}

#[test]
fn tackle_behind_always_fails_in_v19() {
    // tackle_back_dist = 0: a ball behind the player can never be tackled.
    let mut w = world_with(quiet(Profile::v19()), &[(pid(L, 7), Vec2::ZERO, 0.0)]);
    trainer::place_ball(&mut w, Vec2::new(-0.5, 0.0), Vec2::ZERO);
    for _ in 0..20 {
        w.player_mut(pid(L, 7)).tackle_cycles = 0;
        let mut rec = Recorder::default();
        step_with(&mut w, &[(pid(L, 7), BodyCommand::Tackle { power_or_dir: 0.0, foul: false })], &mut rec);
        assert!(rec.events.iter().any(|(_, _, e)| matches!(e, Event::Tackle { success: false, .. })));
    }
}

/// The referee's calls of a run, as the rcl names them.
fn calls_of(rec: &Recorder) -> Vec<String> {
    rec.events.iter().filter_map(|(_, _, e)| match e {
        Event::Referee(c) => Some(c.to_string()),
        _ => None,
    }).collect()
}

/// l7's intentional foul on r5 (who dashed the cycle before) placed at
/// `victim` with body `body` degrees, the ball at (1.2, 0): the calls.
fn intentional_foul_on(victim: Vec2, body: f64, red_card_probability: f64, foul: bool) -> (World, Vec<String>) {
    let mut w = world_with(
        quiet(Profile::v19()),
        &[(pid(L, 7), Vec2::new(0.0, 0.0), 0.0), (pid(R, 5), victim, body), (pid(R, 1), Vec2::new(50.0, 0.0), 180.0)],
    );
    w.player_types[0].foul_detect_probability = 1.0;
    w.profile.server.red_card_probability = red_card_probability;
    trainer::place_ball(&mut w, Vec2::new(1.2, 0.0), Vec2::ZERO);
    let mut rec = Recorder::default();
    step_with(&mut w, &[(pid(R, 5), BodyCommand::Dash { power: 0.0, dir: 0.0 })], &mut rec);
    step_with(&mut w, &[(pid(L, 7), BodyCommand::Tackle { power_or_dir: 0.0, foul })], &mut rec);
    assert!(rec.events.iter().any(|(_, _, e)| matches!(e, Event::Tackle { success: true, .. })), "the tackle succeeds");
    let calls = calls_of(&rec);
    (w, calls)
}

/// rcssserver's `Referee::checkFoul`: a victim counts as charged from
/// behind only if it is no farther from the tackler than the ball
/// (`player_rel.r2() > ball_dist2` skips it), even when it stands inside
/// the corridor of the two players' sizes along the tackler's line to the
/// ball. The foul is still called (the intentional foul was seen), without a card.
#[test]
fn a_victim_farther_than_the_ball_gets_no_card_for_the_tackler() {
    // (1.1, 0.6): 1.1 along the line (short of the ball's 1.2), 0.6 across
    // (= 0.3 + 0.3, the sizes), but 1.25 from the tackler (> 1.2).
    let (w, calls) = intentional_foul_on(Vec2::new(1.1, 0.6), 0.0, 0.0, true);
    assert_eq!(calls, ["foul_charge_l"]);
    assert!(!w.player(pid(L, 7)).yellow_card);
    // (0.7, 0.5): 0.86 from the tackler, 0.5 across: a charge from behind.
    let (w, calls) = intentional_foul_on(Vec2::new(0.7, 0.5), 0.0, 0.0, true);
    assert_eq!(calls, ["foul_charge_l", "yellow_card_l_7"]);
    assert!(w.player(pid(L, 7)).yellow_card);
}

/// checkFoul skips a victim only when its body is more than 90 degrees off
/// the tackler's line to the ball (`body_diff > M_PI*0.5`): side-on is
/// still facing away.
#[test]
fn a_victim_side_on_to_the_tackler_is_charged_from_behind() {
    let (_, calls) = intentional_foul_on(Vec2::new(0.7, 0.0), 90.0, 0.0, true);
    assert_eq!(calls, ["foul_charge_l", "yellow_card_l_7"]);
    let (_, calls) = intentional_foul_on(Vec2::new(0.7, 0.0), 91.0, 0.0, true);
    assert_eq!(calls, ["foul_charge_l"]);
    let (_, calls) = intentional_foul_on(Vec2::new(0.7, 0.0), -90.0, 0.0, true);
    assert_eq!(calls, ["foul_charge_l", "yellow_card_l_7"]);
}

/// `red_card_probability` (0 by default): a seen intentional charge from
/// behind is then a straight red card (FoulRef::callRedCard: the foul,
/// then Stadium::redCard, no yellow first), and, as checkFoul has it, a
/// seen plain-tackle charge a yellow one.
#[test]
fn red_card_probability_turns_the_charge_into_a_red_card() {
    let (w, calls) = intentional_foul_on(Vec2::new(0.7, 0.0), 0.0, 1.0, true);
    assert_eq!(calls, ["foul_charge_l", "red_card_l_7"]);
    let p = w.player(pid(L, 7));
    assert!(p.red_card && !p.yellow_card && !p.enabled);
    let (w, calls) = intentional_foul_on(Vec2::new(0.7, 0.0), 0.0, 1.0, false);
    assert_eq!(calls, ["foul_charge_l", "yellow_card_l_7"]);
    assert!(w.player(pid(L, 7)).yellow_card);
    // By default a plain tackle's charge is a foul without a card.
    let (w, calls) = intentional_foul_on(Vec2::new(0.7, 0.0), 0.0, 0.0, false);
    assert_eq!(calls, ["foul_charge_l"]);
    assert!(!w.player(pid(L, 7)).yellow_card);
}

/// One intentional foul of the real rcssserver 19 logs in
/// shared/data/real-logs/rcssserver-19 (M1 = 20261213191635-HELIOS_A_3-vs-HELIOS_B_3,
/// M2 = 20261213192515-HELIOS_A_4-vs-HELIOS_B_3, M3 = 20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4,
/// M4 = 20261213193738-HELIOS_A_7-vs-HELIOS_B_1): the rcl's `(tackle P on)`
/// and `foul_charge_*` of cycle `time`, the tackler's, the kickable
/// victim's and the ball's positions and the victim's body (deg) from the
/// rcg's show of that cycle, whether the victim's dash came in that cycle
/// before the tackle or in the cycle before (rcl), and whether the rcl has
/// a `yellow_card_*` with the foul.
struct Foul {
    log: &'static str,
    time: u32,
    tackler: (Side, u8),
    at: (f64, f64),
    victim: (Side, u8),
    victim_at: (f64, f64),
    victim_body: f64,
    ball: (f64, f64),
    dashed: bool,
    dashed_before: bool,
    yellow: bool,
}

const M1: &str = "M1";
const M2: &str = "M2";
const M3: &str = "M3";
const M4: &str = "M4";

/// Every one of the 44 foul_charge calls of the four real helios-base
/// matches in which the victim had dashed (the 24 below; in the other 20
/// it had not, and none has a card): the engine's referee gives the card
/// exactly where rcssserver gave it (5 yellows), and only the foul elsewhere.
#[test]
fn the_real_servers_intentional_fouls_get_the_same_cards() {
    let fouls = [
    Foul { log: M1, time: 309, tackler: (R, 11), at: (-51.0085, -18.94), victim: (L, 4), victim_at: (-50.3126, -17.7436), victim_body: -156.036, ball: (-50.8308, -17.7392), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M1, time: 580, tackler: (R, 10), at: (-15.8153, -31.5147), victim: (L, 4), victim_at: (-16.9899, -31.1109), victim_body: -62.021, ball: (-16.9604, -31.5556), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M1, time: 2637, tackler: (L, 5), at: (-24.2911, 30.9681), victim: (R, 9), victim_at: (-23.5007, 31.9726), victim_body: 166.201, ball: (-24.6209, 32.1929), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M1, time: 3066, tackler: (L, 4), at: (-20.6362, -30.1324), victim: (R, 10), victim_at: (-19.4429, -31.4912), victim_body: -178.073, ball: (-20.4868, -31.507), dashed: true, dashed_before: false, yellow: false },
    Foul { log: M1, time: 3503, tackler: (R, 6), at: (26.3517, -0.7875), victim: (L, 11), victim_at: (27.3333, -0.2017), victim_body: 36.931, ball: (27.7141, -0.1448), dashed: false, dashed_before: true, yellow: true },
    Foul { log: M1, time: 3630, tackler: (L, 11), at: (-4.4593, -2.7012), victim: (R, 11), victim_at: (-3.6524, -1.5334), victim_body: 138.577, ball: (-4.353, -1.3086), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M1, time: 4220, tackler: (R, 11), at: (-13.3011, -15.5251), victim: (L, 2), victim_at: (-14.1992, -15.3964), victim_body: -26.524, ball: (-14.0166, -16.3624), dashed: true, dashed_before: true, yellow: false },
    Foul { log: M1, time: 4264, tackler: (R, 5), at: (9.735, -27.9254), victim: (L, 9), victim_at: (8.6712, -29.6397), victim_body: 9.515, ball: (9.4983, -29.3484), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M1, time: 4361, tackler: (L, 6), at: (-14.8941, -15.6562), victim: (R, 11), victim_at: (-15.0863, -16.7881), victim_body: -139.053, ball: (-15.3335, -17.0832), dashed: false, dashed_before: true, yellow: true },
    Foul { log: M2, time: 773, tackler: (L, 6), at: (-23.9, -1.7049), victim: (R, 11), victim_at: (-22.5979, -2.1823), victim_body: -134.149, ball: (-23.4493, -2.8336), dashed: true, dashed_before: true, yellow: false },
    Foul { log: M2, time: 1309, tackler: (R, 6), at: (17.9451, 16.0747), victim: (L, 11), victim_at: (17.3397, 15.837), victim_body: -37.578, ball: (17.7872, 15.0254), dashed: false, dashed_before: true, yellow: true },
    Foul { log: M2, time: 3443, tackler: (L, 4), at: (-10.4971, -27.2118), victim: (R, 10), victim_at: (-8.7724, -27.2611), victim_body: 167.748, ball: (-9.3946, -27.3677), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M2, time: 3839, tackler: (L, 6), at: (-4.3658, -7.5861), victim: (R, 11), victim_at: (-4.5157, -8.9419), victim_body: 134.408, ball: (-5.2818, -8.2335), dashed: true, dashed_before: true, yellow: false },
    Foul { log: M2, time: 4298, tackler: (R, 3), at: (14.2156, -18.1103), victim: (L, 9), victim_at: (12.3333, -18.8171), victim_body: 1.59, ball: (13.144, -18.9112), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M2, time: 5211, tackler: (R, 5), at: (14.8108, -30.2502), victim: (L, 9), victim_at: (14.4679, -30.7859), victim_body: -87.705, ball: (14.5646, -31.421), dashed: false, dashed_before: true, yellow: true },
    Foul { log: M3, time: 488, tackler: (R, 5), at: (-1.1797, -23.946), victim: (L, 9), victim_at: (-2.5238, -25.0126), victim_body: -31.238, ball: (-2.1389, -25.0075), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M3, time: 2105, tackler: (R, 3), at: (32.4211, -4.4884), victim: (L, 11), victim_at: (30.2734, -4.338), victim_body: 15.106, ball: (30.9052, -4.2808), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M3, time: 2534, tackler: (L, 2), at: (-18.5568, -13.9838), victim: (R, 11), victim_at: (-16.8292, -14.1124), victim_body: -148.717, ball: (-17.1549, -14.5684), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M4, time: 46, tackler: (L, 11), at: (4.888, -1.7126), victim: (R, 6), victim_at: (6.5905, -1.9082), victim_body: -140.291, ball: (6.1548, -2.4997), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M4, time: 2412, tackler: (L, 4), at: (-30.1905, -25.7966), victim: (R, 10), victim_at: (-29.1858, -27.8093), victim_body: -156.334, ball: (-29.9857, -27.3321), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M4, time: 2550, tackler: (R, 10), at: (-51.6037, -6.3108), victim: (L, 4), victim_at: (-51.568, -5.4024), victim_body: 177.351, ball: (-52.4421, -5.3367), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M4, time: 2717, tackler: (L, 11), at: (44.9595, -12.0451), victim: (R, 5), victim_at: (44.7398, -12.6034), victim_body: 157.197, ball: (43.8074, -12.261), dashed: false, dashed_before: true, yellow: true },
    Foul { log: M4, time: 4031, tackler: (L, 5), at: (-31.6178, 22.0332), victim: (R, 11), victim_at: (-29.5497, 21.7824), victim_body: 160.355, ball: (-30.1357, 21.81), dashed: false, dashed_before: true, yellow: false },
    Foul { log: M4, time: 5233, tackler: (R, 11), at: (-50.3676, -9.8226), victim: (L, 1), victim_at: (-50.2986, -8.6687), victim_body: -70.257, ball: (-49.3001, -9.0597), dashed: false, dashed_before: true, yellow: false },
    ];
    for f in &fouls {
        let t = pid(f.tackler.0, f.tackler.1);
        let v = pid(f.victim.0, f.victim.1);
        let mut w = world_with(quiet(Profile::v19()), &[(t, Vec2::new(f.at.0, f.at.1), 0.0), (v, Vec2::new(f.victim_at.0, f.victim_at.1), f.victim_body)]);
        // rcl: the foul was seen.
        w.player_types[0].foul_detect_probability = 1.0;
        trainer::place_ball(&mut w, Vec2::new(f.ball.0, f.ball.1), Vec2::ZERO);
        w.player_mut(v).dashed = f.dashed;
        w.player_mut(v).dashed_before = f.dashed_before;
        let mut rec = Recorder::default();
        goalmine_engine::referee::foul::judge_tackle(&mut w, t.index(), true, &[v.index()], &mut rec);
        let calls = calls_of(&rec);
        let card = format!("yellow_card_{}_{}", t.side.letter(), t.unum);
        let want: Vec<String> = std::iter::once(format!("foul_charge_{}", t.side.letter())).chain(f.yellow.then_some(card)).collect();
        assert_eq!(calls, want, "{} cycle {}", f.log, f.time);
    }
}

/// A seen intentional foul by the tackler at `at` on an opponent 0.7 m ahead
/// with the ball between them (judged as in the cycle of the tackle): the ball
/// as the referee places it, and the play mode 31 cycles later.
fn foul_placement(tackler: PlayerId, at: Vec2) -> (Vec2, PlayMode) {
    let ahead = Vec2::new(tackler.side.sign() * 0.7, 0.0);
    let victim = PlayerId { side: tackler.side.opponent(), unum: 9 };
    let mut w = world_with(quiet(Profile::v19()), &[(tackler, at, 0.0), (victim, at + ahead, 0.0)]);
    w.player_types[0].foul_detect_probability = 1.0;
    trainer::place_ball(&mut w, at + ahead * 0.5, Vec2::ZERO);
    let mut rec = Recorder::default();
    goalmine_engine::referee::foul::judge_tackle(&mut w, tackler.index(), true, &[victim.index()], &mut rec);
    assert_eq!(w.play_mode, PlayMode::foul_charge(tackler.side));
    let placed = w.ball.pos;
    idle(&mut w, 31, &mut rec);
    assert_eq!(w.ball.pos, placed, "the free kick is taken where the foul put the ball");
    (placed, w.play_mode)
}

/// rcssserver's FoulRef::callFoul puts the ball where the tackler stood, on
/// the pitch, out of both goal areas and out of the fouled team's penalty
/// area (to its front corner). The cases are real: the tackler's position in
/// the rcg's show before the foul and the ball in the foul's show, from
/// shared/data/real-logs/rcssserver-19 (rcg prints 4 decimals).
#[test]
fn the_foul_puts_the_ball_where_the_real_server_puts_it() {
    let real = [
        // M1 3503: r6 in midfield -> the ball at r6.
        (pid(R, 6), (26.3517, -0.7875), (26.3517, -0.7875)),
        // M1 309: r11 in the left penalty area (the fouled team's) -> its corner.
        (pid(R, 11), (-51.0085, -18.94), (-36.0, -20.16)),
        // M4 2550: r10 in the left goal area -> out of it, then out of the area.
        (pid(R, 10), (-51.6037, -6.3108), (-36.0, -20.16)),
        // M4 2717: l11 in the right penalty area.
        (pid(L, 11), (44.9595, -12.0451), (36.0, -20.16)),
        // 20261213193640 4264: r9 just wide of the left area (|y| 20.2425 > 20.16) -> stays.
        (pid(R, 9), (-50.7981, 20.2425), (-50.7981, 20.2425)),
    ];
    for (tackler, at, want) in real {
        let (ball, mode) = foul_placement(tackler, Vec2::new(at.0, at.1));
        assert!((ball.x - want.0).abs() < 1e-4 && (ball.y - want.1).abs() < 1e-4, "{tackler:?} at {at:?}: ball {ball:?}, real {want:?}");
        assert_eq!(mode, PlayMode::free_kick(tackler.side.opponent()), "{tackler:?}");
    }
    // A foul in the tackler's own penalty area: an indirect free kick there
    // (rcssserver awards no penalty kick); in its goal area, moved out along x.
    let (ball, mode) = foul_placement(pid(L, 4), Vec2::new(-45.0, 5.0));
    assert_eq!((ball, mode), (Vec2::new(-45.0, 5.0), PlayMode::IndFreeKickR));
    let (ball, mode) = foul_placement(pid(L, 4), Vec2::new(-50.0, -3.0));
    assert!((ball.x + 47.0).abs() < 1e-9 && ball.y == -3.0 && ball.x > -47.0, "{ball:?}");
    assert_eq!(mode, PlayMode::IndFreeKickR);
}
