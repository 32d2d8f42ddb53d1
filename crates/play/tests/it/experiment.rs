//! The paper's experiment runner: determinism across workers, the paired
//! schedule's side swap, both teams of one preset, and the rows against the
//! matches played by hand.

use goalmine_core::{Profile, Side};
use goalmine_play::{paired_schedule, play_experiment, play_match, ExperimentConfig, MatchConfig, MatchSeeds, ScheduledMatch, Team};
use goalmine_team::{policy_from_str, preset, PolicySource};

fn short_profile(cycles: u32) -> Profile {
    MatchConfig::new(Profile::v19(), 0).with_cycles(cycles).unwrap().profile
}

fn config(workers: usize, schedule: Vec<ScheduledMatch>) -> ExperimentConfig {
    ExperimentConfig {
        profile: short_profile(1000),
        preset: preset("mid").unwrap(),
        a: PolicySource::parse("naive?max_distance=30").unwrap(),
        b: PolicySource::parse("reach").unwrap(),
        schedule,
        workers,
        log: None,
    }
}

#[test]
fn rows_do_not_depend_on_the_number_of_workers_and_pairs_swap_sides() {
    let schedule = paired_schedule(4, 11).unwrap();
    let one = play_experiment(&config(1, schedule.clone()), &|_, _| true).unwrap();
    let two = play_experiment(&config(2, schedule.clone()), &|_, _| true).unwrap();
    assert_eq!(one, two);
    assert_eq!(one.len(), 4);
    for (row, m) in one.iter().zip(&schedule) {
        assert_eq!((row.pair, row.seed, row.a_side), (m.pair, m.seed, m.a_side));
        assert_eq!(row.cycles, 1000);
        assert!(row.caught_a <= row.kicks_a && row.caught_b <= row.kicks_b, "{row:?}");
    }
    assert_eq!((one[0].seed, one[0].a_side, one[1].a_side), (one[1].seed, Side::Left, Side::Right));
    assert_ne!(one[0].seed, one[2].seed);
}

#[test]
fn each_row_is_the_match_of_two_mid_teams_differing_only_in_their_policy() {
    let schedule = paired_schedule(2, 5).unwrap();
    let cfg = config(2, schedule.clone());
    let rows = play_experiment(&cfg, &|_, _| true).unwrap();
    let mid = preset("mid").unwrap();
    for (row, m) in rows.iter().zip(&schedule) {
        // By hand: A = naive (30 m), B = reach, both with mid's skills, A on the scheduled side.
        let seeds = MatchSeeds::derive(m.seed);
        let a_policy = policy_from_str("naive?max_distance=30").unwrap().try_build().ok().unwrap();
        let b_policy = policy_from_str("reach").unwrap().try_build().ok().unwrap();
        let (lp, rp) = if m.a_side == Side::Left { (a_policy, b_policy) } else { (b_policy, a_policy) };
        let left = Team::with_policy(Side::Left, mid.skill.clone(), lp, seeds.left);
        let right = Team::with_policy(Side::Right, mid.skill.clone(), rp, seeds.right);
        let r = play_match(&MatchConfig::new(cfg.profile.clone(), m.seed), left, right, &mut ()).unwrap();
        let (a, b) = (m.a_side.index(), m.a_side.opponent().index());
        assert_eq!((row.goals_a, row.goals_b), (r.score[a], r.score[b]), "{row:?}");
        assert_eq!((row.kicks_a, row.kicks_b), (r.stats[a].shots, r.stats[b].shots));
        // A shot caught by B's goalie is one of B's goalie catches.
        assert!(row.caught_a <= r.stats[b].goalie_catches && row.caught_b <= r.stats[a].goalie_catches, "{row:?}");
    }
}

#[test]
fn refuses_what_cannot_be_played_and_reports_progress() {
    let e = play_experiment(&config(0, paired_schedule(2, 0).unwrap()), &|_, _| true).unwrap_err();
    assert_eq!(e.kind(), "zero_count");
    let e = play_experiment(&config(1, Vec::new()), &|_, _| true).unwrap_err();
    assert!(e.to_string().contains("scheduled matches"), "{e}");
    let mut cfg = config(1, paired_schedule(4, 1).unwrap());
    cfg.profile = short_profile(200);
    let e = play_experiment(&cfg, &|done, _| done < 2).unwrap_err();
    assert_eq!(e.kind(), "cancelled");
}

#[test]
fn a_logged_experiment_match_is_the_same_match() {
    let schedule = paired_schedule(2, 5).unwrap();
    let dir = std::env::temp_dir().join(format!("goalmine-play-experiment-log-{}", std::process::id()));
    let plain = play_experiment(&config(1, schedule[..1].to_vec()), &|_, _| true).unwrap();
    let logged_cfg = ExperimentConfig { log: Some(goalmine_play::LogOptions::new(&dir)), ..config(1, schedule[..1].to_vec()) };
    let logged = play_experiment(&logged_cfg, &|_, _| true).unwrap();
    assert_eq!(plain, logged);
    let rcgs: Vec<_> = std::fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).filter(|e| e.path().extension().is_some_and(|x| x == "rcg")).collect();
    assert_eq!(rcgs.len(), 1, "one match, one game log");
    std::fs::remove_dir_all(&dir).unwrap();
}
