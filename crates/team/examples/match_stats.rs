//! Plays N full matches between two presets and prints goals, shots (the
//! teams' intents and mining's detector over the frames), what the detector
//! judged of each intent, catches and play-mode counts per match, and the
//! wall time per match.
//!
//! `cargo run --release -p goalmine-team --example match_stats -- [LEFT] [RIGHT] [N] [PROFILE] [SEED]`
//! (defaults: mid mid 10 v19 1).

use goalmine_core::{Frame, PlayMode, PlayerId, Profile, Side};
use goalmine_engine::{step, trainer, Event, EventSink, Observation, RefereeCall, World};
use goalmine_mining::{DetectorOptions, Fate, KickFate, Outcome, ShotDetector};
use goalmine_team::{preset, Team};
use std::collections::BTreeMap;
use std::time::Instant;

#[derive(Default)]
struct Stats {
    /// Print kicks and catches between these cycles (env TRACE=FROM-TO).
    trace: Option<(u32, u32)>,
    ball_x: f64,
    goals: [u32; 2],
    catches: [u32; 2],
    kicks: [u32; 2],
    modes: BTreeMap<&'static str, u32>,
    /// The last kicker, and per side: kicks followed by a kick of the same side.
    last: Option<(PlayerId, f64)>,
    retained: [u32; 2],
    /// Retention of kicks made in the attacking third.
    final_third: [u32; 2],
    final_third_kept: [u32; 2],
    /// Tackle commands per side, and those that won the ball.
    tackles: [u32; 2],
    tackles_won: [u32; 2],
    /// Of them, intentional fouls (`(tackle DIR on)` at a player who controls the ball).
    tackle_fouls: [u32; 2],
    ball_y: f64,
    /// Kicks in play by where the ball was, in the kicker's own coordinates:
    /// x 17.5-25-32-38-44-52.5 by |y| 0-5-10-15-20-25-30-40 (env HEAT=1 prints it).
    heat: [[u32; 7]; 5],
}

impl EventSink for Stats {
    fn event(&mut self, t: u32, _s: u32, e: &Event) {
        if self.trace.is_some_and(|(a, b)| (a..=b).contains(&t)) {
            match e {
                Event::Kick { .. } | Event::Catch { .. } | Event::Goal { .. } | Event::Referee(_) | Event::Tackle { .. } => {
                    println!("    {t}: {e:?}")
                }
                _ => {}
            }
        }
        match *e {
            Event::Goal { side } => self.goals[side.index()] += 1,
            Event::Tackle { player, success, foul } => {
                self.tackles[player.side.index()] += 1;
                self.tackle_fouls[player.side.index()] += u32::from(foul);
                self.tackles_won[player.side.index()] += u32::from(success);
            }
            Event::Catch { player, success: true, .. } => self.catches[player.side.index()] += 1,
            Event::Kick { player, .. } => {
                self.kicks[player.side.index()] += 1;
                let x = self.ball_x * player.side.sign();
                let xb = [17.5, 25.0, 32.0, 38.0, 44.0, 52.6].windows(2).position(|w| (w[0]..w[1]).contains(&x));
                let yb = [0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0].windows(2).position(|w| (w[0]..w[1]).contains(&self.ball_y.abs()));
                if let (Some(i), Some(j)) = (xb, yb) {
                    self.heat[i][j] += 1;
                }
                if let Some((prev, x)) = self.last {
                    let s = prev.side.index();
                    let kept = prev.side == player.side;
                    if kept {
                        self.retained[s] += 1;
                    }
                    if x * prev.side.sign() > 17.5 {
                        self.final_third[s] += 1;
                        if kept {
                            self.final_third_kept[s] += 1;
                        }
                    }
                }
                self.last = Some((player, self.ball_x));
            }
            Event::Referee(RefereeCall::PlayMode(m, _)) => {
                let name = match m {
                    PlayMode::KickInL | PlayMode::KickInR => "kick_in",
                    PlayMode::CornerKickL | PlayMode::CornerKickR => "corner_kick",
                    PlayMode::GoalKickL | PlayMode::GoalKickR => "goal_kick",
                    PlayMode::FreeKickL | PlayMode::FreeKickR => "free_kick",
                    PlayMode::OffsideL | PlayMode::OffsideR => "offside",
                    PlayMode::BackPassL | PlayMode::BackPassR => "back_pass",
                    PlayMode::FreeKickFaultL | PlayMode::FreeKickFaultR => "free_kick_fault",
                    PlayMode::CatchFaultL | PlayMode::CatchFaultR => "catch_fault",
                    PlayMode::FoulChargeL | PlayMode::FoulChargeR => "foul",
                    PlayMode::DropBall => "drop_ball",
                    PlayMode::KickOffL | PlayMode::KickOffR => "kick_off",
                    PlayMode::IndFreeKickL | PlayMode::IndFreeKickR => "indirect",
                    _ => return,
                };
                *self.modes.entry(name).or_default() += 1;
            }
            _ => {}
        }
    }
}

/// The detector's judgement of the intents (`[goal, caught, out, blocked, other]`).
fn fate_counts(fates: &[KickFate]) -> [u32; 5] {
    let mut n = [0; 5];
    for k in fates {
        let i = match k.fate {
            Fate::Ended { outcome: Outcome::Goal, .. } => 0,
            Fate::Ended { outcome: Outcome::Caught, .. } => 1,
            Fate::Ended { outcome: Outcome::OutLeft | Outcome::OutRight, .. } => 2,
            Fate::Ended { outcome: Outcome::Blocked, .. } => 3,
            _ => 4,
        };
        n[i] += 1;
    }
    n
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let left_name = args.get(1).map_or("mid", |s| s.as_str());
    let right_name = args.get(2).map_or("mid", |s| s.as_str());
    let n: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(10);
    let profile_name = args.get(4).map_or("v19", |s| s.as_str());
    let seed0: u64 = args.get(5).and_then(|s| s.parse().ok()).unwrap_or(1);
    let (Some(left), Some(right)) = (preset(left_name), preset(right_name)) else {
        eprintln!("unknown preset; known: {:?}", goalmine_team::preset_names());
        std::process::exit(2);
    };
    let profile = match Profile::by_name(profile_name) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let mut total = Stats::default();
    let mut shots = [0usize; 2];
    let mut wins = [0u32; 3];
    let mut seconds = 0.0;
    let mut detected_total = [0u32; 2];
    let mut kicks_total = [0u32; 2];
    let mut outcomes = [0u32; 5];
    // Shots by the ball's distance to the attacked goal (5 m bins) and its |y|.
    let mut shot_dist = [0u32; 8];
    let mut shot_abs_y = 0.0;
    let mut tackles = [0u32; 2];
    // The ball's |y| in play_on by its distance to either goal (`goalmine compare`'s bins 10-15,
    // 15-20, 20-25, 25-30, 30-40 m): real attacks come down the wings.
    let mut near_goal_y: [Vec<f64>; 5] = Default::default();
    // Play_on cycles with the ball beside the goal by the byline (within 6 m of a goal line,
    // 5 < |y| < 22), and on a wing (|y| > 22), and all play_on cycles: real helios-base and
    // Cyrus2D attacks run down the wings to the byline and shoot at the near post from there.
    let (mut byline, mut wing, mut play_on) = (0u64, 0u64, 0u64);
    // Intents and goals by the ball's distance to the goal (5 m bins), by the detector's fate.
    let mut dist_goals = [[0u32; 2]; 8];
    for m in 0..n {
        let seed = seed0 + m;
        let mut world = World::new(profile.clone(), seed).expect("profile");
        world.connect_all();
        let mut teams = [Team::new(Side::Left, &left, seed * 2 + 1), Team::new(Side::Right, &right, seed * 2 + 2)];
        let mut frame = Frame::empty();
        let trace = std::env::var("TRACE").ok().and_then(|v| {
            let (a, b) = v.split_once('-')?;
            Some((a.parse().ok()?, b.parse().ok()?))
        });
        let mut stats = Stats { trace, ..Stats::default() };
        let mut commands = [goalmine_core::ClientCommand::NONE; 22];
        let mut waited = 0;
        let start = Instant::now();
        let mut steps = 0;
        let mut hist = [0u32; 11];
        // Mining's shot detector over the frames a log would hold, following every shot intent.
        let mut detector = ShotDetector::new(&world.profile, DetectorOptions::default()).with_player_types(world.player_types.clone());
        let mut s = [0usize; 2];
        let mut intent_bins: Vec<((u32, PlayerId), usize)> = Vec::new();
        while world.play_mode != PlayMode::TimeOver && steps < 20_000 {
            if world.play_mode == PlayMode::BeforeKickOff {
                waited += 1;
                if waited > 5 {
                    trainer::start(&mut world, &mut stats);
                    waited = 0;
                }
            }
            world.write_frame(&mut frame);
            detector.push(&frame);
            for (i, c) in commands.iter_mut().enumerate() {
                *c = goalmine_core::ClientCommand::NONE;
                if world.players[i].enabled {
                    let me = PlayerId::from_index(i);
                    let obs = Observation { frame: &frame, me, profile: &world.profile, player_types: &world.player_types };
                    *c = teams[me.side.index()].act(&obs);
                }
            }
            stats.ball_x = world.ball.pos.x;
            stats.ball_y = world.ball.pos.y;
            // Intents of this cycle: the next frame shows their kicks.
            for t in teams.iter_mut() {
                for intent in t.take_intents() {
                    detector.follow(intent.shooter);
                    s[intent.shooter.side.index()] += 1;
                    let b = world.ball.pos;
                    let d = b.dist(goalmine_core::Vec2::new(intent.shooter.side.sign() * goalmine_core::pitch::HALF_LENGTH, 0.0));
                    shot_dist[((d / 5.0) as usize).min(7)] += 1;
                    intent_bins.push(((intent.time, intent.shooter), ((d / 5.0) as usize).min(7)));
                    shot_abs_y += b.y.abs();
                }
            }
            step(&mut world, &commands, &mut stats);
            steps += 1;
            if stats.trace.is_some_and(|(a, b)| (a..=b).contains(&world.time)) {
                let b = world.ball.pos;
                let near = world.players.iter().min_by(|p, q| p.pos.dist(b).total_cmp(&q.pos.dist(b))).unwrap();
                println!("  t {} {} ball ({:.1},{:.1}) v ({:.2},{:.2}) nearest {}{} {:.1}", world.time, world.play_mode, b.x, b.y, world.ball.vel.x, world.ball.vel.y, near.id.side.letter(), near.id.unum, near.pos.dist(b));
            }
            if world.play_mode == PlayMode::PlayOn {
                hist[((world.ball.pos.x + 55.0) / 10.0).clamp(0.0, 10.0) as usize] += 1;
                let b = world.ball.pos;
                play_on += 1;
                byline += u64::from(b.x.abs() > goalmine_core::pitch::HALF_LENGTH - 6.0 && (5.0..22.0).contains(&b.y.abs()));
                wing += u64::from(b.y.abs() >= 22.0);
                for gx in [-goalmine_core::pitch::HALF_LENGTH, goalmine_core::pitch::HALF_LENGTH] {
                    let d = b.dist(goalmine_core::Vec2::new(gx, 0.0));
                    let bin = [10.0, 15.0, 20.0, 25.0, 30.0, 40.0].windows(2).position(|w| (w[0]..w[1]).contains(&d));
                    if let Some(i) = bin {
                        near_goal_y[i].push(b.y.abs());
                    }
                }
            }
        }
        world.write_frame(&mut frame);
        detector.push(&frame);
        seconds += start.elapsed().as_secs_f64();
        let found = detector.finish();
        let mut detected = [0u32; 2];
        for shot in &found.shots {
            detected[shot.shooter.side.index()] += 1;
        }
        if std::env::var_os("TEAM_STATS").is_some() {
            println!(
                "  kept after kick: {:.2} {:.2}; in the final third {:.2} {:.2} ({} {})",
                stats.retained[0] as f64 / stats.kicks[0] as f64,
                stats.retained[1] as f64 / stats.kicks[1] as f64,
                stats.final_third_kept[0] as f64 / stats.final_third[0].max(1) as f64,
                stats.final_third_kept[1] as f64 / stats.final_third[1].max(1) as f64,
                stats.final_third[0],
                stats.final_third[1]
            );
            println!("  left {:?}\n  right {:?}\n  ball x histogram (10 m bins) {:?}", teams[0].stats(), teams[1].stats(), hist);
        }
        println!(
            "match {m}: {}-{} shots {}-{} catches {}-{} kicks {}-{} time {} {:?}",
            world.score[0], world.score[1], s[0], s[1], stats.catches[0], stats.catches[1], stats.kicks[0], stats.kicks[1], world.time, stats.modes
        );
        wins[match world.score[0].cmp(&world.score[1]) {
            std::cmp::Ordering::Greater => 0,
            std::cmp::Ordering::Less => 2,
            std::cmp::Ordering::Equal => 1,
        }] += 1;
        for i in 0..2 {
            detected_total[i] += detected[i];
            kicks_total[i] += stats.kicks[i];
            total.goals[i] += world.score[i];
            total.catches[i] += stats.catches[i];
            tackles[i] += stats.tackles[i];
            total.tackles_won[i] += stats.tackles_won[i];
            total.tackle_fouls[i] += stats.tackle_fouls[i];
            shots[i] += s[i];
        }
        for k in &found.fates {
            if let Some((_, bin)) = intent_bins.iter().find(|(key, _)| *key == (k.cycle, k.shooter)) {
                dist_goals[*bin][0] += 1;
                dist_goals[*bin][1] += u32::from(matches!(k.fate, Fate::Ended { outcome: Outcome::Goal, .. }));
            }
        }
        for (total, o) in outcomes.iter_mut().zip(fate_counts(&found.fates)) {
            *total += o;
        }
        for (i, row) in stats.heat.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                total.heat[i][j] += v;
            }
        }
        for (k, v) in stats.modes {
            *total.modes.entry(k).or_default() += v;
        }
    }
    let nf = n as f64;
    println!("{left_name} vs {right_name}, {n} matches, profile {profile_name}");
    println!(
        "goals/match {:.2} ({:.2}-{:.2}), shots/match {:.2} ({:.2}-{:.2}), catches/match {:.2}",
        (total.goals[0] + total.goals[1]) as f64 / nf,
        total.goals[0] as f64 / nf,
        total.goals[1] as f64 / nf,
        (shots[0] + shots[1]) as f64 / nf,
        shots[0] as f64 / nf,
        shots[1] as f64 / nf,
        (total.catches[0] + total.catches[1]) as f64 / nf
    );
    println!(
        "detected shots/match (mining's shot detector) {:.2}, kicks/match {:.0}",
        (detected_total[0] + detected_total[1]) as f64 / nf,
        (kicks_total[0] + kicks_total[1]) as f64 / nf
    );
    println!(
        "intents per match by the detector's fate: goal {:.2}, caught {:.2}, out {:.2}, blocked {:.2}, other {:.2}",
        outcomes[0] as f64 / nf,
        outcomes[1] as f64 / nf,
        outcomes[2] as f64 / nf,
        outcomes[3] as f64 / nf,
        outcomes[4] as f64 / nf
    );
    let all: u32 = shot_dist.iter().sum();
    let share = |a: usize, b: usize| shot_dist[a..b].iter().sum::<u32>() as f64 / f64::from(all.max(1));
    println!(
        "shots by distance: <15 m {:.2}, 15-20 m {:.2}, 20-25 m {:.2}, >= 25 m {:.2}; mean |y| of the ball {:.1} m",
        share(0, 3),
        share(3, 4),
        share(4, 5),
        share(5, 8),
        shot_abs_y / f64::from(all.max(1))
    );
    let rates: Vec<String> = dist_goals
        .iter()
        .enumerate()
        .filter(|(_, g)| g[0] > 0)
        .map(|(i, g)| format!("{}-{} m {}/{} = {:.2}", i * 5, i * 5 + 5, g[1], g[0], f64::from(g[1]) / f64::from(g[0])))
        .collect();
    println!("intents' goal rate by distance: {}", rates.join(", "));
    println!(
        "tackles/match {:.1} ({:.1}-{:.1}), won {:.1}, intentional fouls {:.1}",
        f64::from(tackles[0] + tackles[1]) / nf,
        f64::from(tackles[0]) / nf,
        f64::from(tackles[1]) / nf,
        f64::from(total.tackles_won[0] + total.tackles_won[1]) / nf,
        f64::from(total.tackle_fouls[0] + total.tackle_fouls[1]) / nf
    );
    let medians: Vec<String> = near_goal_y
        .iter_mut()
        .map(|v| {
            v.sort_by(f64::total_cmp);
            v.get(v.len() / 2).map_or("-".into(), |m| format!("{m:.1}"))
        })
        .collect();
    println!("median ball |y| (m) in play_on, ball 10-15/15-20/20-25/25-30/30-40 m from a goal: {}", medians.join(" / "));
    let share = |c: u64| 100.0 * c as f64 / play_on.max(1) as f64;
    println!("ball by the byline beside the goal {:.2} % of play_on cycles, on a wing (|y| > 22) {:.2} % (real 7.8 / 53.4, scripts/byline_shots.py)", share(byline), share(wing));
    println!("left wins {} draws {} right wins {}", wins[0], wins[1], wins[2]);
    let modes: Vec<String> = total.modes.iter().map(|(k, v)| format!("{k} {:.1}", *v as f64 / nf)).collect();
    println!("per match: {}", modes.join(", "));
    if std::env::var_os("HEAT").is_some() {
        println!("kicks per match by the ball's x (rows 17.5-25-32-38-44-52.5) and |y| (0-5-10-15-20-25-30-40), attacking direction");
        for row in &total.heat {
            println!("  {}", row.iter().map(|v| format!("{:6.1}", f64::from(*v) / nf)).collect::<Vec<_>>().join(" "));
        }
    }
    println!("seconds/match {:.3}", seconds / nf);
}
