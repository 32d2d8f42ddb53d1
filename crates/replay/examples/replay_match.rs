//! Replays one match and prints the report as JSON:
//! `cargo run --release -p goalmine-replay --example replay_match -- RCG RCL [DRAWS] [NAME=VALUE...]`.

use goalmine_replay::{replay, ReplayOptions};
use std::path::PathBuf;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 {
        eprintln!("usage: replay_match RCG RCL [DRAWS] [NAME=VALUE...]");
        std::process::exit(2);
    }
    let mut opts = ReplayOptions::default();
    if let Some(d) = args.get(2) {
        opts.draws = d.parse().expect("DRAWS is a number");
    }
    for kv in args.iter().skip(3) {
        let (k, v) = kv.split_once('=').expect("NAME=VALUE");
        opts.overrides.push((k.into(), v.into()));
    }
    let t = std::time::Instant::now();
    let report = replay(&[(PathBuf::from(&args[0]), PathBuf::from(&args[1]))], &opts, &|_, _| true).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    eprintln!("{} cycles in {:.1} s", report.cycles, t.elapsed().as_secs_f64());
    for g in &report.groups {
        let s = &g.summary;
        eprintln!("{:16} n={:8} D={:.4} p={:.3} out99={:.4} mae={:.5} |z|={:.3}", s.name, s.samples, s.ks_d, s.ks_p, s.outside_99, s.mean_abs_error, s.mean_abs_z);
        for q in &g.by_quantity {
            eprintln!("    {:6} n={:8} D={:.4} out99={:.4} me={:+.5} mae={:.5}", q.name, q.samples, q.ks_d, q.outside_99, q.mean_error, q.mean_abs_error);
        }
    }
    for c in &report.checks {
        eprintln!("check {:18} n={:8} exact={:.4} worst={:.5} {:?}", c.check, c.samples, c.share_exact, c.worst_diff, c.worst.as_ref().map(|w| (w.time, &w.object, w.predicted, w.actual)));
    }
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    println!("{}", serde_json::to_string(&report).expect("serializable"));
}
