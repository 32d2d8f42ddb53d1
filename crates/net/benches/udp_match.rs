//! A full 6000-cycle match over loopback UDP in synch mode: `goalmine serve`
//! and goalmine's 22 clients (two processes' worth of threads in one), no
//! log; and the same match in-process, to price the protocol per cycle.
//!
//! Run: `cargo bench -p goalmine-net --bench udp_match`

#[path = "../tests/it/loopback.rs"]
mod loopback;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use goalmine_core::Profile;
use goalmine_play::{play_preset_match, MatchConfig};
use std::time::Duration;

fn bench_udp_match(c: &mut Criterion) {
    let mut g = c.benchmark_group("udp_match");
    g.sample_size(10).measurement_time(Duration::from_secs(40)).warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(6000));
    let mut seed = 0u64;
    g.bench_function("serve_synch_22_clients_6000_cycles", |b| {
        b.iter(|| {
            seed += 1;
            let m = loopback::udp_match(seed, 6000, None);
            // A speed figure: the match must be whole; that no think is missed is the tests' business
            // (on a machine loaded to 10+, a 1.25 s synch timeout can happen).
            assert!(m.server.finished && m.teams.iter().all(|t| t.finished));
            m.server.steps
        })
    });
    let mid = goalmine_team::preset("mid").unwrap();
    g.bench_function("in_process_6000_cycles", |b| {
        b.iter(|| {
            seed += 1;
            let r = play_preset_match(&MatchConfig::new(Profile::v19(), seed), &mid, &mid, &mut ()).unwrap();
            r.steps
        })
    });
    g.finish();
}

criterion_group!(benches, bench_udp_match);
criterion_main!(benches);
