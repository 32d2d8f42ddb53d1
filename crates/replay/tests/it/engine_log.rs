//! A match of goalmine's engine, logged as rcssserver logs it (rcg v6 +
//! rcl), replayed through the harness: the engine predicts itself, so every
//! group is calibrated; a deliberately wrong parameter is flagged where it acts.

use crate::temp_dir;
use goalmine_core::Profile;
use goalmine_log::WriteVersion;
use goalmine_play::{play_preset_match, LogOptions, MatchConfig};
use goalmine_replay::{load_match, replay_matches, MatchInput, ReplayOptions, ReplayReport};
use std::sync::OnceLock;

/// One engine match of 1500 cycles between two `mid` teams, logged v6.
fn engine_match() -> &'static MatchInput {
    static INPUT: OnceLock<MatchInput> = OnceLock::new();
    INPUT.get_or_init(|| {
        let dir = temp_dir("engine");
        let mut log = LogOptions::new(&dir);
        log.version = WriteVersion::V6;
        log.start_unix_secs = Some(1_797_190_595);
        let cfg = MatchConfig::new(Profile::v19(), 11).with_cycles(1500).unwrap().with_log(log);
        let mid = goalmine_team::presets().into_iter().find(|p| p.name == "mid").unwrap();
        let res = play_preset_match(&cfg, &mid, &mid, &mut ()).unwrap();
        let files = res.log.unwrap();
        let input = load_match(&files.rcg, &files.rcl.unwrap(), false).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        input
    })
}

fn run(overrides: &[(&str, &str)]) -> ReplayReport {
    let opts = ReplayOptions {
        draws: 100,
        threads: 2,
        overrides: overrides.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect(),
        ..ReplayOptions::default()
    };
    replay_matches(std::slice::from_ref(engine_match()), &opts, &|_, _| true).unwrap()
}

#[test]
fn the_engines_own_log_comes_out_calibrated() {
    let input = engine_match();
    assert!(input.command_agreement > 0.99, "{}", input.command_agreement);
    let report = run(&[]);
    assert!(report.cycles > 1000, "{} cycles", report.cycles);
    let mut checked = 0;
    for g in &report.groups {
        let s = &g.summary;
        if s.samples < 2000 || s.name == "mode_change" {
            continue;
        }
        checked += 1;
        // 1 % expected outside the central 99 %; D of a uniform sample of n
        // is below 1.63 / sqrt(n) with 99 % probability (objects of one
        // cycle share the draws, so allow twice that).
        let d_max = 2.0 * 1.63 / (s.samples as f64).sqrt();
        assert!(s.ks_d < d_max, "{}: D = {} >= {d_max} (n = {})", s.name, s.ks_d, s.samples);
        assert!((0.003..0.02).contains(&s.outside_99), "{}: {} outside the 99 % region", s.name, s.outside_99);
    }
    assert!(checked >= 4, "groups with samples: {:?}", report.groups.iter().map(|g| (&g.summary.name, g.summary.samples)).collect::<Vec<_>>());
    for c in &report.checks {
        assert!(c.share_exact > 0.995, "{}: {} exact", c.check, c.share_exact);
    }
}

#[test]
fn a_wrong_player_decay_flags_the_dashes() {
    let good = run(&[]);
    let bad = run(&[("player_decay", "0.5")]);
    let (g, b) = (&good.group("dash_forward").unwrap().summary, &bad.group("dash_forward").unwrap().summary);
    assert!(g.ks_d < 0.03 && g.outside_99 < 0.02, "dashes calibrated with the right decay: {g:?}");
    assert!(b.ks_d > 0.1 && b.outside_99 > 0.1, "dashes flagged with player_decay 0.5: D = {}, outside = {}", b.ks_d, b.outside_99);
    // The deterministic decay check fails too.
    assert!(bad.check("player_decay").unwrap().share_exact < 0.5);
}

#[test]
fn a_wrong_ball_rand_flags_the_free_ball() {
    let good = run(&[]);
    let bad = run(&[("ball_rand", "0.1")]);
    let (g, b) = (&good.group("ball_free").unwrap().summary, &bad.group("ball_free").unwrap().summary);
    assert!(g.ks_d < 0.05 && g.outside_99 < 0.02, "calibrated with the right ball_rand: {g:?}");
    // Twice the noise: the real values crowd the middle of the draws.
    assert!(b.ks_d > 0.1, "ball_free flagged with ball_rand 0.1: D = {}", b.ks_d);
    assert!(b.mean_abs_z < 0.75 * g.mean_abs_z, "|z| {} vs {}", b.mean_abs_z, g.mean_abs_z);
    // Dashing players are not affected.
    let dash = &bad.group("dash_forward").unwrap().summary;
    assert!(dash.ks_d < 0.03, "{dash:?}");
}
