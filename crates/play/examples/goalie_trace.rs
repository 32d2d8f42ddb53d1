//! The goalie benchmark's conceded saveable shots, cycle by cycle: what the
//! goalie did after the kick next to the bound's fastest catch plan.
//! `cargo run --release -p goalmine-play --example goalie_trace -- PRESET DISTANCE SHOTS [SEED] [left|right] [all]`
//! (`all`: every saveable shot, not only the goals).

use goalmine_core::{pitch, Profile, Vec2};
use goalmine_play::{trace_goalie_shot, BenchOutcome, GoalieBenchConfig};
use goalmine_team::reach::{Mover, ReachModel, MAX_CYCLES};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let preset = goalmine_team::preset(args.get(1).map_or("elite", |s| s.as_str())).expect("a preset name");
    let distance: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(15.0);
    let shots: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(200);
    let seed = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(0);
    let right = args.get(5).is_some_and(|s| s == "right");
    let all = args.get(6).is_some_and(|s| s == "all");
    let profile = Profile::v19();
    let mut cfg = GoalieBenchConfig::new(profile.clone(), vec![distance], shots, seed, 1);
    if right {
        cfg.goalie_side = goalmine_core::Side::Right;
    }
    let model = ReachModel::new(&profile, &[]);
    let reach = model.motion(0).catch_reach;
    let summary = args.get(6).is_some_and(|s| s == "summary");
    for i in 0..shots {
        let (shot, trace) = trace_goalie_shot(&preset, &cfg, i).expect("the shot runs");
        if !shot.saveable() || (!all && !summary && shot.outcome != BenchOutcome::Goal) {
            continue;
        }
        let t0 = &trace[0];
        let body = t0.goalie_body.to_radians();
        let mover = Mover { pos: t0.goalie, vel: t0.goalie_vel, body, player_type: 0, effort: 1.0 };
        let mut path = [Vec2::ZERO; MAX_CYCLES + 1];
        let n = model.ball_path(t0.ball, t0.ball_vel, Vec2::new(57.5, 39.0), &mut path);
        if summary {
            // The smallest catch radius with which the bound still saves the shot:
            // how deep inside the region the best run can have the ball.
            let saves = |r: f64| {
                path[..n].iter().enumerate().skip(1).take_while(|(_, b)| b.x > -pitch::HALF_LENGTH).any(|(t, &b)| {
                    pitch::in_penalty_area(b, -1.0, 0.0) && model.catch_plan_at(&mover, b, t, reach, r).is_some()
                })
            };
            let (mut lo, mut hi) = (-0.5, reach);
            for _ in 0..20 {
                let mid = 0.5 * (lo + hi);
                if saves(mid) { lo = mid } else { hi = mid }
            }
            let catches = trace.iter().filter(|s| matches!(s.command, Some(goalmine_core::BodyCommand::Catch { .. }))).count();
            let first = trace.iter().find(|s| s.command.is_some()).and_then(|s| s.command).map(|c| format!("{c:?}").chars().take(4).collect::<String>()).unwrap_or_default();
            // The same bound on the ball the server really moved (its noise
            // known in advance: no goalie can do better than this oracle).
            let real: Vec<Vec2> = trace.iter().map(|s| s.ball).collect();
            let oracle = model.first_catch_cycle(&mover, &real, -pitch::HALF_LENGTH, |b| pitch::in_penalty_area(b, -1.0, 0.0));
            let stance = goalmine_core::normalize_angle(body - (t0.ball - t0.goalie).angle()).to_degrees();
            println!("{i} depth {lo:.3} oracle {oracle:?} outcome {} catch_cmds {catches} first {first} cycle {:?} ball_cycles {:?} stance {stance:.0} goalie_depth {:.2}", shot.outcome.name(), shot.catch_cycle, shot.ball_cycles, t0.goalie.x + pitch::HALF_LENGTH);
            continue;
        }
        let c = shot.catch_cycle.unwrap_or(0) as usize;
        let plan = model.plan_catch(&mover, model.inertia_point(&mover), path[c.min(n - 1)], reach);
        println!(
            "# shot {i}: angle {:.1} target_y {:.2} cross_y {:.2} goalie ({:.2},{:.2}) body {:.0} vel ({:.2},{:.2}) ball_cycles {:?} bound cycle {c} at ({:.2},{:.2}) plan {plan:?} -> {}",
            shot.angle_deg,
            shot.target_y,
            shot.cross_y,
            t0.goalie.x,
            t0.goalie.y,
            t0.goalie_body,
            t0.goalie_vel.x,
            t0.goalie_vel.y,
            shot.ball_cycles,
            path[c.min(n - 1)].x,
            path[c.min(n - 1)].y,
            shot.outcome.name()
        );
        for s in &trace {
            let rel = (s.ball - s.goalie).rotate(-s.goalie_body.to_radians());
            let noise_free = path.get(s.t as usize).copied().unwrap_or(Vec2::new(f64::NAN, f64::NAN));
            println!(
                "  t {:>2} ball ({:>7.2},{:>6.2}) [free ({:>7.2},{:>6.2})] goalie ({:>7.2},{:>6.2}) v ({:>5.2},{:>5.2}) body {:>6.1} rel ({:>5.2},{:>5.2}) |{:.2}| cmd {:?}",
                s.t,
                s.ball.x,
                s.ball.y,
                noise_free.x,
                noise_free.y,
                s.goalie.x,
                s.goalie.y,
                s.goalie_vel.x,
                s.goalie_vel.y,
                s.goalie_body,
                rel.x,
                rel.y,
                rel.norm(),
                s.command
            );
            if std::env::var_os("TRACE_DEPTH").is_some() {
                // What the goalie's model sees from this frame: the depth it can have each path point at.
                let m = Mover { pos: s.goalie, vel: s.goalie_vel, body: s.goalie_body.to_radians(), player_type: 0, effort: 1.0 };
                let mut p = [Vec2::ZERO; MAX_CYCLES + 1];
                let n = model.ball_path(s.ball, s.ball_vel, Vec2::new(57.5, 39.0), &mut p);
                for (t, &b) in p[..n].iter().enumerate().skip(1).take(8) {
                    if b.x < -pitch::HALF_LENGTH {
                        break;
                    }
                    if let Some((d, plan)) = model.catch_depth(&m, b, t, reach * 0.9875, 1.5) {
                        println!("      +{t} ({:.2},{:.2}) depth {d:.2} turns {} body {:.0} end ({:.2},{:.2}) cycles {}", b.x, b.y, plan.turns, plan.body.to_degrees(), plan.end.x, plan.end.y, plan.cycles);
                    }
                }
            }
            if s.ball.x < -pitch::HALF_LENGTH {
                break;
            }
        }
    }
}
