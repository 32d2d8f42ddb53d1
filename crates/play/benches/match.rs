//! Full matches: one 6000-cycle match between two mid presets without a log
//! (one core), the same with a gzipped rcg + rcl (the cost of the log), and
//! tournament throughput on 1 and 2 workers.
//!
//! Run: `cargo bench -p goalmine-play --bench match`

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use goalmine_core::Profile;
use goalmine_play::{play_preset_match, play_tournament, LogOptions, MatchConfig, Preset, TournamentConfig};
use std::time::Duration;

fn mid() -> Preset {
    goalmine_team::preset("mid").expect("the mid preset, the reference team")
}

fn bench_match(c: &mut Criterion) {
    let mid = mid();
    let mut g = c.benchmark_group("match");
    g.sample_size(10).measurement_time(Duration::from_secs(10)).warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(6000));
    let mut seed = 0u64;
    g.bench_function("mid_vs_mid_6000_cycles_no_log", |b| {
        b.iter(|| {
            seed += 1;
            let r = play_preset_match(&MatchConfig::new(Profile::v19(), seed), &mid, &mid, &mut ()).unwrap();
            assert_eq!(r.cycles, 6000);
            r
        })
    });
    let dir = std::env::temp_dir().join(format!("goalmine-play-bench-{}", std::process::id()));
    for gzip in [false, true] {
        let name = if gzip { "mid_vs_mid_6000_cycles_gz_log" } else { "mid_vs_mid_6000_cycles_plain_log" };
        g.bench_function(name, |b| {
            b.iter(|| {
                seed += 1;
                let cfg = MatchConfig::new(Profile::v19(), seed).with_log(LogOptions::new(&dir).gzip(gzip));
                let r = play_preset_match(&cfg, &mid, &mid, &mut ()).unwrap();
                let files = r.log.clone().unwrap();
                std::fs::remove_file(&files.rcg).unwrap();
                if let Some(rcl) = files.rcl {
                    std::fs::remove_file(rcl).unwrap();
                }
                r
            })
        });
    }
    let _ = std::fs::remove_dir_all(&dir);
    g.finish();
}

fn bench_tournament(c: &mut Criterion) {
    let teams = [mid(), mid()];
    let mut g = c.benchmark_group("tournament");
    g.sample_size(10).measurement_time(Duration::from_secs(20)).warm_up_time(Duration::from_secs(1));
    // 2 rounds of one pair on both sides: 4 matches.
    g.throughput(Throughput::Elements(4));
    for workers in [1, 2] {
        g.bench_function(format!("4_matches_{workers}_workers"), |b| {
            b.iter(|| {
                let cfg = TournamentConfig::new(Profile::v19(), 2, 1, workers);
                play_tournament(&cfg, &teams, &|_, _| true).unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench_match, bench_tournament);
criterion_main!(benches);
