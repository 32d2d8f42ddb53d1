//! Times full matches over loopback UDP (goalmine serve --synch + 22
//! clients, all in this process) and in-process, by wall clock and by the
//! CPU time the process used (getrusage: user + system), which a busy
//! machine does not inflate as much.
//!
//! Run: `cargo run --release -p goalmine-net --example udp_match_time -- [MATCHES] [CYCLES]`

#[path = "../tests/it/loopback.rs"]
mod loopback;

use goalmine_core::Profile;
use goalmine_play::{play_preset_match, MatchConfig};
use std::time::Instant;

fn usage() -> libc::rusage {
    // SAFETY: getrusage fills the struct it is given.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) };
    u
}

fn cpu_seconds() -> f64 {
    let u = usage();
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(u.ru_utime) + t(u.ru_stime)
}

/// Voluntary context switches so far (a thread going to sleep to wait):
/// what a synch-mode cycle costs in wake-ups, which a busy machine turns
/// into waiting for a core.
fn sleeps() -> i64 {
    usage().ru_nvcsw
}

fn main() {
    let args: Vec<u64> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let matches = args.first().copied().unwrap_or(3);
    let cycles = args.get(1).copied().unwrap_or(6000) as u32;
    let mid = goalmine_team::preset("mid").unwrap();
    for seed in 1..=matches {
        let (w, c, z) = (Instant::now(), cpu_seconds(), sleeps());
        let m = loopback::udp_match(seed, cycles, None);
        let (udp_wall, udp_cpu) = (w.elapsed().as_secs_f64(), cpu_seconds() - c);
        let udp_sleeps = sleeps() - z;
        if !(m.server.finished && m.server.missed_cycles == 0 && m.teams.iter().all(|t| t.finished)) {
            println!("seed {seed}: server finished {} missed {} teams finished {:?}", m.server.finished, m.server.missed_cycles, m.teams.iter().map(|t| t.finished).collect::<Vec<_>>());
        }
        let t = m.server.timing;
        let us = |d: std::time::Duration| 1e6 * d.as_secs_f64() / m.server.steps as f64;
        println!(
            "seed {seed}: per step: server thread {:.0} us CPU (step {:.0}, sensors {:.0}, receive {:.0} us wall), teams {:.0} + {:.0} us CPU",
            1e6 * m.thread_cpu[0] / m.server.steps as f64,
            us(t.step),
            us(t.sense),
            us(t.receive),
            1e6 * m.thread_cpu[1] / m.server.steps as f64,
            1e6 * m.thread_cpu[2] / m.server.steps as f64,
        );
        let (w, c) = (Instant::now(), cpu_seconds());
        let cfg = MatchConfig::new(Profile::v19(), seed).with_cycles(cycles).unwrap();
        let r = play_preset_match(&cfg, &mid, &mid, &mut ()).unwrap();
        let (in_wall, in_cpu) = (w.elapsed().as_secs_f64(), cpu_seconds() - c);
        let per = |x: f64, steps: u64| 1e6 * x / steps as f64;
        println!(
            "seed {seed}: UDP {:.2} s wall, {:.2} s CPU, {} steps ({:.0} us CPU/step, {:.1} sleeps/step); in-process {:.2} s wall, {:.2} s CPU, {} steps ({:.0} us CPU/step); protocol {:.0} us CPU/step",
            udp_wall,
            udp_cpu,
            m.server.steps,
            per(udp_cpu, m.server.steps),
            udp_sleeps as f64 / m.server.steps as f64,
            in_wall,
            in_cpu,
            r.steps,
            per(in_cpu, r.steps),
            per(udp_cpu, m.server.steps) - per(in_cpu, r.steps)
        );
    }
}
