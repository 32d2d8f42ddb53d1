//! The goalie benchmark: deterministic, outcomes add up, the bound holds.

use goalmine_core::Profile;
use goalmine_play::{bench_goalie, BenchOutcome, GoalieBenchConfig, MatchError};

fn config(workers: usize) -> GoalieBenchConfig {
    GoalieBenchConfig::new(Profile::v19(), vec![10.0, 25.0], 12, 7, workers)
}

#[test]
fn same_seed_same_shots_whatever_the_workers() {
    let elite = goalmine_team::preset("elite").unwrap();
    let one = bench_goalie(&elite, &config(1), &|_, _| true).unwrap();
    let two = bench_goalie(&elite, &config(2), &|_, _| true).unwrap();
    assert_eq!(one, two);
    assert_eq!(one.shots.len(), 24);
    for row in &one.rows {
        assert_eq!(row.shots, 12);
        assert_eq!(row.goals + row.caught + row.cleared + row.out, row.shots);
        assert!(row.saved_saveable <= row.saveable && row.saveable <= row.on_target);
    }
}

#[test]
fn shots_go_where_they_are_aimed_and_the_bound_holds() {
    let elite = goalmine_team::preset("elite").unwrap();
    let report = bench_goalie(&elite, &config(1), &|_, _| true).unwrap();
    let hw = Profile::v19().server.goal_half_width();
    for s in &report.shots {
        assert!(s.angle_deg.abs() <= 50.0 && s.target_y.abs() < hw);
        assert!(
            (s.ball.dist(goalmine_core::Vec2::new(
                -goalmine_core::pitch::HALF_LENGTH,
                0.0
            )) - s.distance)
                .abs()
                < 1e-9
        );
        // Kick noise is small from 10-25 m: the crossing is near the aim.
        if s.on_target {
            assert!((s.cross_y - s.target_y).abs() < 4.0, "{s:?}");
        }
        // A ball the bound says no goalie could reach cannot be caught.
        if s.catch_cycle.is_none() {
            assert_ne!(
                s.outcome,
                BenchOutcome::Caught,
                "caught beyond the bound: {s:?}"
            );
        }
    }
}

#[test]
fn zero_shots_and_cancelling_are_refused() {
    let mid = goalmine_team::preset("mid").unwrap();
    let mut cfg = config(1);
    cfg.shots = 0;
    assert!(matches!(
        bench_goalie(&mid, &cfg, &|_, _| true),
        Err(MatchError::Zero { .. })
    ));
    let cancelled = bench_goalie(&mid, &config(1), &|done, _| done < 3);
    assert!(
        matches!(cancelled, Err(MatchError::Cancelled { .. })),
        "{cancelled:?}"
    );
}
