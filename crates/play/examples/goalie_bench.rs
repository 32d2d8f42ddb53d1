//! The goalie benchmark from the command line (the CLI is `goalmine bench goalie`):
//! `cargo run --release -p goalmine-play --example goalie_bench -- PRESET SHOTS [SEED] [PROFILE] [left|right]`.
//! Diagnostics: `NO_BALL_NOISE=1` / `NO_PLAYER_NOISE=1` run it without the
//! ball's / the players' movement noise (ball_rand / player_rand = 0): the
//! bound is noise-free, so this shows how much of a shortfall the noise makes.

use goalmine_core::Profile;
use goalmine_play::{bench_goalie, GoalieBenchConfig};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let preset =
        goalmine_team::preset(args.get(1).map_or("mid", |s| s.as_str())).expect("a preset name");
    let shots = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100);
    let seed = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(0);
    let mut profile = Profile::by_name(args.get(4).map_or("v19", |s| s.as_str())).expect("v19 or v11");
    if std::env::var_os("NO_BALL_NOISE").is_some() {
        profile.server.ball_rand = 0.0;
    }
    if std::env::var_os("NO_PLAYER_NOISE").is_some() {
        profile.server.player_rand = 0.0;
    }
    let workers = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut cfg = GoalieBenchConfig::new(profile, vec![10.0, 15.0, 20.0, 25.0, 30.0], shots, seed, workers);
    if args.get(5).is_some_and(|s| s == "right") {
        cfg.goalie_side = goalmine_core::Side::Right;
    }
    let report = bench_goalie(&preset, &cfg, &|_, _| true).expect("the benchmark runs");
    println!(
        "{:>5} {:>6} {:>6} {:>8} {:>6} {:>6} {:>6} {:>6} {:>5} {:>6} {:>6} {:>6}",
        "d", "shots", "target", "saveable", "saved", "goals", "caught", "clear", "out", "eff", "sv_sv", "sv_out"
    );
    for r in &report.rows {
        println!(
            "{:>5} {:>6} {:>6} {:>8} {:>6} {:>6} {:>6} {:>6} {:>5} {:>6.3} {:>6} {:>6}",
            r.distance,
            r.shots,
            r.on_target,
            r.saveable,
            r.saved,
            r.goals,
            r.caught,
            r.cleared,
            r.out,
            r.efficiency,
            r.saved_saveable,
            r.saveable_wide
        );
    }
}
