//! Whole matches between presets: soccer-like statistics, intents that
//! match real kicks, determinism.

use crate::support::*;
use goalmine_core::{PlayMode, Profile, Side};
use goalmine_engine::{Event, EventSink};
use goalmine_team::{preset, Team};

fn mid_pair(seed: u64) -> (Team, Team) {
    let mid = preset("mid").unwrap();
    (Team::new(Side::Left, &mid, seed * 2 + 1), Team::new(Side::Right, &mid, seed * 2 + 2))
}

#[test]
fn full_mid_vs_mid_matches_look_like_soccer() {
    // Six matches with fixed seeds. Real HELIOS matches have 6.5 goals, ~17
    // shots, ~5 catches and ~40 tackles; mid vs mid over 100 matches has
    // 3.6 goals, 11.1 shots, 7.3 catches and 56 tackles (BENCHMARKS.md, "Releasing the ball under pressure").
    let (mut goals, mut shots, mut catches, mut kick_ins, mut goal_kicks, mut corners) = (0, 0, 0, 0, 0, 0);
    let mut tackles = 0;
    let mut longest = 0;
    for seed in 11..=16 {
        let (mut l, mut r) = mid_pair(seed);
        let (w, tally, longest_still) = play_match(&mut l, &mut r, Profile::v19(), seed);
        assert_eq!(w.play_mode, PlayMode::TimeOver);
        assert!(w.time >= 6000);
        assert_eq!(tally.goals[0] + tally.goals[1], w.score[0] + w.score[1]);
        goals += w.score[0] + w.score[1];
        shots += l.take_intents().len() + r.take_intents().len();
        catches += tally.catches[0] + tally.catches[1];
        tackles += tally.tackles[0] + tally.tackles[1];
        kick_ins += tally.count(|m| matches!(m, PlayMode::KickInL | PlayMode::KickInR));
        goal_kicks += tally.count(|m| matches!(m, PlayMode::GoalKickL | PlayMode::GoalKickR));
        corners += tally.count(|m| matches!(m, PlayMode::CornerKickL | PlayMode::CornerKickR));
        longest = longest.max(longest_still);
        assert!(l.stats().passes > 50 && r.stats().passes > 50, "{:?} {:?}", l.stats(), r.stats());
        assert!(l.stats().possession_cycles > 200 && r.stats().possession_cycles > 200);
    }
    let summary = format!(
        "goals {goals} shots {shots} catches {catches} tackles {tackles} kick-ins {kick_ins} goal kicks {goal_kicks} corners {corners} still {longest}"
    );
    assert!(goals >= 6, "{summary}");
    assert!(shots >= 36 && shots as u32 >= goals, "{summary}");
    assert!(catches >= 6, "{summary}");
    // Defenders win the ball by tackling, as real ones do (>= 15 a match).
    assert!(tackles >= 90, "{summary}");
    assert!(kick_ins >= 4 && goal_kicks + corners >= 2, "{summary}");
    // Nobody freezes in play for long (a player at its formation spot may idle a little).
    assert!(longest < 400, "{summary}");
}

#[test]
fn defenders_foul_on_purpose_and_the_referee_calls_about_half() {
    // HELIOS sends 32 of its 42 tackles of a match as intentional fouls and 13 are called; ours
    // foul only where a fair tackle is unlikely to win the ball, and the referee sees each with
    // foul_detect_probability 0.5. A fair tackle that charges a dashing carrier is called too.
    let (mut fouls, mut attempts, mut called, mut bookings) = (0, 0, 0, 0);
    for seed in 21..=23 {
        let (mut l, mut r) = mid_pair(seed);
        let (w, tally, _) = play_match(&mut l, &mut r, Profile::v19(), seed);
        fouls += tally.foul_tackles[0] + tally.foul_tackles[1];
        attempts += tally.tackle_attempts[0] + tally.tackle_attempts[1];
        called += tally.count(|m| matches!(m, PlayMode::FoulChargeL | PlayMode::FoulChargeR)) as u32;
        bookings += w.players.iter().filter(|p| p.yellow_card).count();
        assert!(w.players.iter().all(|p| !p.red_card), "a booked player never fouls again");
    }
    assert!(fouls >= 15, "{fouls} intentional fouls in 3 matches");
    assert!(called as f64 >= 0.3 * fouls as f64 && called <= attempts, "{called} called, {fouls} fouls of {attempts} tackles");
    // A fair tackle is called only when it charges, and then only when seen (p 0.5).
    assert!(called as f64 <= fouls as f64 + 0.5 * (attempts - fouls) as f64, "{called} called, {fouls} fouls of {attempts} tackles");
    assert!(bookings <= called as usize);
}

#[derive(Default)]
struct Kicks(Vec<(u32, goalmine_core::PlayerId)>);
impl EventSink for Kicks {
    fn event(&mut self, t: u32, _s: u32, e: &Event) {
        if let Event::Kick { player, .. } = e {
            self.0.push((t, *player));
        }
    }
}

#[test]
fn every_shot_intent_is_a_kick_of_its_shooter_in_that_cycle() {
    // Two attacking presets, until ten shots (the first half at most).
    let strong = preset("strong").unwrap();
    let mut l = Team::new(Side::Left, &strong, 5);
    let mut r = Team::new(Side::Right, &strong, 6);
    let mut w = goalmine_engine::World::new(Profile::v19(), 5).unwrap();
    w.connect_all();
    let mut frame = goalmine_core::Frame::empty();
    let mut kicks = Kicks::default();
    goalmine_engine::trainer::start(&mut w, &mut kicks);
    let mut intents = Vec::new();
    while w.time < 3000 && intents.len() < 10 {
        w.write_frame(&mut frame);
        let mut cmds = [goalmine_core::ClientCommand::NONE; 22];
        for (i, c) in cmds.iter_mut().enumerate() {
            let me = goalmine_core::PlayerId::from_index(i);
            let obs = goalmine_engine::Observation { frame: &frame, me, profile: &w.profile, player_types: &w.player_types };
            *c = if me.side == Side::Left { l.act(&obs) } else { r.act(&obs) };
        }
        goalmine_engine::step(&mut w, &cmds, &mut kicks);
        intents.extend(l.take_intents());
        intents.extend(r.take_intents());
    }
    // Nine on this seed: a floor, so the check never quietly runs on none.
    assert!(intents.len() >= 3, "only {} shot intents", intents.len());
    for i in &intents {
        assert!(kicks.0.contains(&(i.time, i.shooter)), "intent without its kick: {i:?}");
        assert!((i.target.x.abs() - 52.5).abs() < 1e-9 && i.target.y.abs() < 7.01, "{i:?}");
        assert!(i.speed > 0.5 && i.speed <= w.profile.server.ball_speed_max + 1e-9);
        assert_eq!(i.target.x.signum(), i.shooter.side.sign(), "at the opponents' goal");
    }
}

#[test]
fn same_seed_same_match() {
    let run = || {
        let (mut l, mut r) = mid_pair(3);
        let mut w = goalmine_engine::World::new(Profile::v11(), 3).unwrap();
        w.connect_all();
        let mut frame = goalmine_core::Frame::empty();
        let mut tally = Tally::default();
        goalmine_engine::trainer::start(&mut w, &mut tally);
        while w.time < 1200 {
            cycle(&mut w, &mut frame, &mut [&mut l, &mut r], &mut tally);
        }
        (w.ball.pos, w.score, tally.kicks, l.take_intents(), r.stats())
    };
    assert_eq!(run(), run());
}

#[test]
fn the_order_players_are_asked_in_does_not_matter() {
    let run = |reverse: bool| {
        let (mut l, mut r) = mid_pair(8);
        let mut w = goalmine_engine::World::new(Profile::v19(), 8).unwrap();
        w.connect_all();
        let mut frame = goalmine_core::Frame::empty();
        goalmine_engine::trainer::start(&mut w, &mut ());
        while w.time < 800 {
            w.write_frame(&mut frame);
            let mut cmds = [goalmine_core::ClientCommand::NONE; 22];
            let order: Vec<usize> = if reverse { (0..22).rev().collect() } else { (0..22).collect() };
            for i in order {
                let me = goalmine_core::PlayerId::from_index(i);
                let obs = goalmine_engine::Observation { frame: &frame, me, profile: &w.profile, player_types: &w.player_types };
                cmds[i] = if me.side == Side::Left { l.act(&obs) } else { r.act(&obs) };
            }
            goalmine_engine::step(&mut w, &cmds, &mut ());
        }
        (w.ball.pos, w.score, l.stats(), r.stats())
    };
    assert_eq!(run(false), run(true));
}

#[test]
fn kick_off_is_taken_without_number_ten() {
    let (mut l, mut r) = mid_pair(4);
    let mut w = goalmine_engine::World::new(Profile::v19(), 4).unwrap();
    for i in 0..22 {
        let id = goalmine_core::PlayerId::from_index(i);
        if id != pid(Side::Left, 10) {
            w.connect(id, id.unum == 1);
        }
    }
    let mut frame = goalmine_core::Frame::empty();
    let mut tally = Tally::default();
    for _ in 0..5 {
        cycle(&mut w, &mut frame, &mut [&mut l, &mut r], &mut tally);
    }
    goalmine_engine::trainer::start(&mut w, &mut tally);
    assert_eq!(w.play_mode, PlayMode::KickOffL);
    for _ in 0..60 {
        cycle(&mut w, &mut frame, &mut [&mut l, &mut r], &mut tally);
    }
    assert_eq!(w.play_mode, PlayMode::PlayOn, "{:?}", tally.modes);
    assert!(tally.kicks[0] >= 1);
}
