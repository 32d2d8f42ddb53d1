//! The dashes of one group (`dash_back`, `dash_side`, `dash_forward`) in
//! real matches, along and across the push: the engine's draws (200 from
//! the recorded frame, as the replay sets it) next to the recorded next
//! velocity. Prints, over the dashes: the mean z of the real velocity along
//! and across the push, the KS distance of their PITs from uniform, the
//! share outside the central 99 %, and the median ratio of the push the
//! log implies (v[t+1] / decay - v[t]) to the engine's mean push.
//!
//! `cargo run --release -p goalmine-replay --example dash_probe -- dash_back A.rcg.gz A.rcl.gz [B.rcg.gz B.rcl.gz ...]`

use goalmine_core::{BodyCommand, Vec2};
use goalmine_engine::replay::{ReplayStart, Rounding};
use goalmine_replay::groups::player_group;
use goalmine_replay::load_match;
use goalmine_replay::pit::{ks_uniform, outside_99};
use std::path::PathBuf;

fn mean_sd(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let m = xs.iter().sum::<f64>() / n;
    (m, (xs.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0).max(1.0)).sqrt())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some((group, logs)) = args.split_first().filter(|(_, l)| !l.is_empty() && l.len() % 2 == 0) else {
        eprintln!("usage: dash_probe GROUP RCG RCL [RCG RCL ...]");
        std::process::exit(2)
    };
    let (mut z, mut pits, mut ratios) = ([Vec::new(), Vec::new()], Vec::new(), Vec::new());
    for pair in logs.chunks(2) {
        let m = load_match(&PathBuf::from(&pair[0]), &PathBuf::from(&pair[1]), false).unwrap_or_else(|e| {
            eprintln!("{e}");
            std::process::exit(2)
        });
        let mut types = m.player_types.clone();
        types.sort_by_key(|t| t.id);
        for c in &m.cycles {
            let (now, next) = (&m.frames[c.index], &m.frames[c.index + 1]);
            for j in 0..22 {
                let (a, b) = (&now.players[j], &next.players[j]);
                let Some(BodyCommand::Dash { power, dir }) = c.commands[j].body else { continue };
                let frozen = c.hidden[j].tackle_cycles > 0 || c.hidden[j].foul_cycles > 0;
                if !a.is_enabled() || !b.is_enabled() || player_group(now, next, j, &c.commands[j], frozen, c.mode_change).name() != group {
                    continue;
                }
                let start = ReplayStart::new(&m.profile, &types, now, &c.hidden).expect("a frame of the log");
                let mut vs = Vec::with_capacity(200);
                start.step_draws(&c.commands, 200, c.index as u64, Rounding::show_record(), &mut None, |_, w| vs.push(w.players[j].vel));
                let decay = types[a.player_type as usize].player_decay;
                let along = Vec2::polar(1.0, (a.body + dir + if power < 0.0 { 180.0 } else { 0.0 }).to_radians());
                let across = Vec2::new(-along.y, along.x);
                for (k, u) in [along, across].into_iter().enumerate() {
                    let d: Vec<f64> = vs.iter().map(|v| v.dot(u)).collect();
                    let (m, sd) = mean_sd(&d);
                    let real = b.vel.dot(u);
                    if sd > 0.0 {
                        z[k].push((real - m) / sd);
                    }
                    pits.push(((d.iter().filter(|&&x| x < real).count() as f64 + 0.5) / (d.len() as f64 + 1.0)) as f32);
                }
                let engine_push = vs.iter().fold(Vec2::ZERO, |s, &v| s + v) / vs.len() as f64 / decay - a.vel;
                if engine_push.norm() > 0.05 {
                    ratios.push((b.vel / decay - a.vel).norm() / engine_push.norm());
                }
            }
        }
    }
    let n = z[0].len();
    if n == 0 {
        println!("no {group} dashes");
        return;
    }
    pits.sort_by(f32::total_cmp);
    ratios.sort_by(f64::total_cmp);
    let (za, sa) = mean_sd(&z[0]);
    let (zc, sc) = mean_sd(&z[1]);
    let out = pits.iter().filter(|&&p| outside_99(p as f64)).count() as f64 / pits.len() as f64;
    println!(
        "{group}: {n} dashes; z along the push {za:+.3} (sd {sa:.2}, se {:.3}), across {zc:+.3} (sd {sc:.2}); KS D of the {} PITs {:.4} (5 % critical {:.4}); {:.2} % outside 99 %; push real/engine median {:.4}",
        sa / (n as f64).sqrt(),
        pits.len(),
        ks_uniform(&pits).0,
        1.36 / (pits.len() as f64).sqrt(),
        100.0 * out,
        ratios.get(ratios.len() / 2).copied().unwrap_or(f64::NAN)
    );
}
