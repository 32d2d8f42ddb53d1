//! The detector on the real rcssserver-19 logs (HELIOS vs HELIOS) of
//! shared/data/real-logs, against truth computed here independently:
//! goals from the play modes and the score, catches from the goalie's CATCH
//! flag and the last ball mover before it.

use goalmine_core::{state, Frame, PlayerId, Vec2};
use goalmine_log::{RcgReader, ReadOptions, Record};
use goalmine_mining::{DetectorOptions, Detections, Outcome, ShotDetector, DEFAULT_MIN_GOAL_LINE_SPEED};
use std::path::PathBuf;

fn logs() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/real-logs/rcssserver-19");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.to_string_lossy().contains(".rcg")).collect())
        .unwrap_or_default();
    v.sort();
    v
}

fn read(path: &PathBuf) -> (Vec<Frame>, Detections) {
    let (frames, mut d) = read_with(path, &[DetectorOptions::default()]);
    (frames, d.remove(0))
}

/// The frames of a log and what one detector per option set found in them.
fn read_with(path: &PathBuf, opts: &[DetectorOptions]) -> (Vec<Frame>, Vec<Detections>) {
    let mut reader = RcgReader::open(path, ReadOptions::default()).unwrap();
    let mut frames = vec![];
    let mut det: Vec<ShotDetector> = vec![];
    while let Some(r) = reader.next() {
        let Record::Show(f) = r.unwrap() else { continue };
        if det.is_empty() {
            let h = reader.header();
            let profile = h.profile();
            det = opts.iter().map(|o| ShotDetector::new(&profile, *o).with_player_types(h.player_types.clone())).collect();
        }
        for d in det.iter_mut() {
            d.push(&f);
        }
        frames.push(*f);
    }
    (frames, det.into_iter().map(ShotDetector::finish).collect())
}

/// The players who last moved the ball (kick, or tackle rising edge) before
/// show `i`: the show of that step and every mover in it (kicks in one step add up).
fn last_movers(frames: &[Frame], i: usize) -> Option<(usize, Vec<PlayerId>)> {
    (1..i).rev().find_map(|j| {
        let movers: Vec<PlayerId> = frames[j]
            .players
            .iter()
            .zip(frames[j - 1].players.iter())
            .filter(|(p, b)| {
                let tackle = p.has(state::TACKLE) && !b.has(state::TACKLE) && !p.has(state::TACKLE_FAULT);
                // JSON logs drop the counters (all 0): the flag alone then.
                let kick = p.kicked() && (p.counters.kick == 0 || p.counters.kick != b.counters.kick);
                kick || tackle
            })
            .map(|(p, _)| p.id())
            .collect();
        (!movers.is_empty()).then_some((j, movers))
    })
}

/// Whether the straight path of the ball leaving show `j - 1` crosses the
/// goal line x = goal_x within |y| <= 9.01 (posts + 2 m).
fn heads_for_goal(frames: &[Frame], j: usize, goal_x: f64) -> bool {
    let (b, v): (Vec2, Vec2) = (frames[j - 1].ball.pos, frames[j].ball.pos - frames[j - 1].ball.pos);
    (goal_x - b.x) * v.x > 0.0 && (b.y + (goal_x - b.x) * v.y / v.x).abs() <= 9.01
}

/// The speed the noise-free ball leaving show `j - 1` has when it reaches
/// the line x = goal_x, by stepping the ball (pos += v, v *= 0.94) rather
/// than the detector's closed form; negative infinity if it stops short.
fn speed_at_goal_line(frames: &[Frame], j: usize, goal_x: f64) -> f64 {
    let (mut b, mut v): (Vec2, Vec2) = (frames[j - 1].ball.pos, frames[j].ball.pos - frames[j - 1].ball.pos);
    for _ in 0..200 {
        let next = b + v;
        if (next.x - goal_x) * (b.x - goal_x) <= 0.0 {
            // Within the step: the speed falls linearly with the distance covered.
            let t = (goal_x - b.x) / v.x;
            return v.norm() * (1.0 - 0.06 * t);
        }
        b = next;
        v *= 0.94;
    }
    f64::NEG_INFINITY
}

#[test]
fn goals_and_catches_become_shots() {
    let paths = logs();
    if paths.is_empty() {
        eprintln!("SKIPPED: shared/data/real-logs/rcssserver-19 not found");
        return;
    }
    let (mut goals, mut goals_found, mut catches, mut catches_found) = (0, 0, 0, 0);
    // The paper's rule as written (no goal-line speed test): every catch.
    let (mut all_catches, mut all_catches_found) = (0, 0);
    let paper = DetectorOptions { min_goal_line_speed: 0.0, ..DetectorOptions::default() };
    for path in &paths {
        let (frames, mut ds) = read_with(path, &[DetectorOptions::default(), paper]);
        let (d, d_paper) = (ds.remove(0), ds.remove(0));
        for i in 1..frames.len() {
            let (prev, f) = (&frames[i - 1], &frames[i]);
            // Goals of open play (the score goes up with a goal_l / goal_r mode).
            if f.play_mode.is_goal() && prev.play_mode != f.play_mode {
                let side = f.play_mode.side().unwrap();
                let Some((_, movers)) = last_movers(&frames, i) else { continue };
                if movers.iter().all(|m| m.side != side) {
                    continue; // an own goal
                }
                goals += 1;
                let found = d.shots.iter().any(|s| s.outcome == Outcome::Goal && s.outcome_cycle == f.time && s.shooter.side == side);
                goals_found += usize::from(found);
                if !found {
                    eprintln!("{}: goal at {} not detected", path.display(), f.time);
                }
            }
            // Catches that follow an opponent's kick heading for the goal.
            for g in f.players.iter().filter(|p| p.is_goalie() && p.caught()) {
                let Some((j, movers)) = last_movers(&frames, i) else { continue };
                let goal_x = if g.side == goalmine_core::Side::Left { -52.5 } else { 52.5 };
                let Some(&mover) = movers.iter().find(|m| m.side != g.side) else { continue }; // a back pass
                if !heads_for_goal(&frames, j, goal_x) {
                    continue; // e.g. a cross, or a kick wide of the posts + 2 m
                }
                let caught_shot = |d: &Detections| {
                    d.shots.iter().any(|s| s.outcome == Outcome::Caught && s.outcome_cycle == f.time && s.shooter == mover && !s.goal())
                };
                all_catches += 1;
                all_catches_found += usize::from(caught_shot(&d_paper));
                if speed_at_goal_line(&frames, j, goal_x) < DEFAULT_MIN_GOAL_LINE_SPEED - 1e-6 {
                    eprintln!("{}: catch at {} after {mover}: ball too slow at the goal line, no shot", path.display(), f.time);
                    continue; // a pass or a long ball that dies in the goalie's hands
                }
                catches += 1;
                let found = caught_shot(&d);
                catches_found += usize::from(found);
                if !found {
                    eprintln!("{}: catch at {} after {mover} not a shot", path.display(), f.time);
                }
            }
        }
    }
    eprintln!("goals {goals_found}/{goals}, catches {catches_found}/{catches}, paper's rule: {all_catches_found}/{all_catches}");
    assert!(goals >= 20, "the five matches have 28 goals; found {goals}");
    assert!(goals_found * 100 >= goals * 95, "goals detected {goals_found}/{goals}");
    // 13: 4 + 2 + 0 + 5 + 2 in the five matches; the other goalie catches
    // follow a back pass or a kick whose path misses the posts + 2 m.
    assert!(all_catches >= 13 && all_catches_found == all_catches, "catches {all_catches_found}/{all_catches}");
    // 3 of them are no kicks at the goal by the goal-line speed test: a long
    // ball from 47 m right after kick-off (3.05 m/cycle, 0.22 at the line),
    // a 1.32 m/cycle ball from 36 m, y = -8 (0.33) and a 2.69 m/cycle ball
    // from 35 m, y = -13, on a 38 m path (0.41).
    assert!(catches >= 10 && catches_found == catches, "catches {catches_found}/{catches}");
}

#[test]
fn shoot_out_kicks_are_flagged_and_scored() {
    let Some(path) = logs().into_iter().find(|p| p.to_string_lossy().contains("HELIOS_A_1_2")) else {
        eprintln!("SKIPPED: the shoot-out log is absent");
        return;
    };
    let (_, d) = read(&path);
    let pens: Vec<_> = d.shots.iter().filter(|s| s.penalty_shootout).collect();
    // Penalties 2-4: left 2 of 3, right 4 of 4 (the last one ends in time_over).
    let goals = |side| pens.iter().filter(|s| s.shooter.side == side && s.goal()).count();
    assert_eq!((goals(goalmine_core::Side::Left), goals(goalmine_core::Side::Right)), (2, 4), "{pens:?}");
    assert!(d.shots.iter().filter(|s| !s.penalty_shootout).all(|s| !s.set_play || s.outcome != Outcome::PenaltyMiss));
}
