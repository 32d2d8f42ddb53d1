//! The replay loop: every cycle of every match stepped `draws` times from its
//! recorded frame, on worker threads; each recorded next-frame value placed
//! in the draws (PIT, z) and the deterministic quantities compared.

use crate::error::ReplayError;
use crate::groups::{ball_group, player_group, Group, COLLIDED};
use crate::input::{Cycle, MatchInput};
use crate::pit::{outside_99, randomized_pit};
use crate::stats::{Case, Check, Quantity, Tally};
use goalmine_core::show_precision::{significant_unit, unit, ANGLE_DECIMALS, POS_DECIMALS, VEL_DECIMALS};
use goalmine_core::{normalize_deg, BodyCommand, Frame, PlayerType, Profile, Rng};
use goalmine_engine::replay::{ReplayStart, Rounding};
use goalmine_engine::World;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// How to replay.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayOptions {
    /// Engine draws per cycle.
    pub draws: usize,
    /// Seed of the draws and of the PIT's tie-breaking.
    pub seed: u64,
    /// Worker threads (0 = as many as the machine has).
    pub threads: usize,
    /// Replay every play mode but before_kick_off, not only play_on.
    pub all_modes: bool,
    /// Parameters to change in the engine against the log's (name, value
    /// text): a server parameter, or a player-type one set on every type.
    pub overrides: Vec<(String, String)>,
    /// Worst cases kept per group.
    pub worst_per_group: usize,
    /// Draw the positions' printed rounding afresh in every draw (the
    /// velocities' and angles' always are); off takes the printed
    /// positions as exact.
    pub position_rounding: bool,
}

impl Default for ReplayOptions {
    fn default() -> Self {
        ReplayOptions { draws: 200, seed: 1, threads: 0, all_modes: false, overrides: Vec::new(), worst_per_group: 10, position_rounding: true }
    }
}

/// Object slots per cycle: 22 players then the ball.
pub(crate) const OBJECTS: usize = 23;
const BALL: usize = 22;
const SLOTS: usize = OBJECTS * Quantity::COUNT;

/// The engine's parameters for a match: the log's, with the overrides.
fn engine_params(input: &MatchInput, opts: &ReplayOptions) -> Result<(Profile, Vec<PlayerType>), ReplayError> {
    let mut profile = input.profile.clone();
    let mut types = input.player_types.clone();
    types.sort_by_key(|t| t.id);
    for (name, value) in &opts.overrides {
        let mut known = profile.server.set_by_name(name, value)?;
        for t in types.iter_mut() {
            known |= t.set_by_name(name, value)?;
        }
        if !known {
            return Err(ReplayError::UnknownParameter { name: name.clone() });
        }
    }
    Ok((profile, types))
}

/// The recorded value of slot `q` of object `j` in `f` (None if not shown).
fn recorded(f: &Frame, j: usize, q: Quantity) -> Option<f64> {
    if j == BALL {
        let b = &f.ball;
        return match q {
            Quantity::X => Some(b.pos.x),
            Quantity::Y => Some(b.pos.y),
            Quantity::Vx => Some(b.vel.x),
            Quantity::Vy => Some(b.vel.y),
            Quantity::Body => None,
        };
    }
    let p = &f.players[j];
    if !p.is_enabled() {
        return None;
    }
    Some(match q {
        Quantity::X => p.pos.x,
        Quantity::Y => p.pos.y,
        Quantity::Vx => p.vel.x,
        Quantity::Vy => p.vel.y,
        Quantity::Body => p.body,
    })
}

fn engine_value(w: &World, j: usize, q: Quantity) -> f64 {
    let (pos, vel) = if j == BALL { (w.ball.pos, w.ball.vel) } else { (w.players[j].pos, w.players[j].vel) };
    match q {
        Quantity::X => pos.x,
        Quantity::Y => pos.y,
        Quantity::Vx => vel.x,
        Quantity::Vy => vel.y,
        Quantity::Body => w.players[j].body.to_degrees(),
    }
}

fn grid(q: Quantity) -> f64 {
    match q {
        Quantity::X | Quantity::Y => unit(POS_DECIMALS),
        Quantity::Vx | Quantity::Vy => unit(VEL_DECIMALS),
        Quantity::Body => unit(ANGLE_DECIMALS),
    }
}

/// What one worker accumulates.
pub(crate) struct WorkerTally {
    pub tally: Tally,
    draws: Vec<f64>,
    /// Each draw's group per object (draw-major, [`OBJECTS`] a draw).
    draw_groups: Vec<Group>,
    frame: Frame,
    scratch: Option<World>,
}

impl WorkerTally {
    pub fn new(opts: &ReplayOptions) -> Self {
        WorkerTally {
            tally: Tally::new(opts.worst_per_group),
            draws: vec![0.0; opts.draws * SLOTS],
            draw_groups: vec![Group::Idle; opts.draws * OBJECTS],
            frame: Frame::empty(),
            scratch: None,
        }
    }
}

/// Object `j`'s group in the step from `now` to `next` (None: a player not
/// on the pitch in both frames); `mode_change`: the referee changed the
/// play mode in the step.
fn object_group(now: &Frame, next: &Frame, cycle: &Cycle, j: usize, mode_change: bool) -> Option<Group> {
    if j == BALL {
        return Some(ball_group(now, next, mode_change));
    }
    if !now.players[j].is_enabled() || !next.players[j].is_enabled() {
        return None;
    }
    let h = &cycle.hidden[j];
    Some(player_group(now, next, j, &cycle.commands[j], h.tackle_cycles > 0 || h.foul_cycles > 0, mode_change))
}

/// Replays one cycle into `w`.
fn replay_cycle(
    input: &MatchInput,
    params: &(Profile, Vec<PlayerType>),
    cycle: &Cycle,
    opts: &ReplayOptions,
    w: &mut WorkerTally,
) -> Result<(), ReplayError> {
    let (now, next) = (&input.frames[cycle.index], &input.frames[cycle.index + 1]);
    let mut start = ReplayStart::new(&params.0, &params.1, now, &cycle.hidden)?;
    start.set_last_touch(cycle.last_touch);
    let seed = opts.seed ^ (u64::from(now.time) << 20) ^ (cycle.index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    let draws = &mut w.draws;
    let draw_groups = &mut w.draw_groups;
    let frame = &mut w.frame;
    let mut first: Option<World> = None;
    let mut rounding = Rounding::show_record();
    if !opts.position_rounding {
        rounding.pos = 0.0;
    }
    start.step_draws(&cycle.commands, opts.draws, seed, rounding, &mut w.scratch, |k, world| {
        let row = &mut draws[k * SLOTS..(k + 1) * SLOTS];
        for j in 0..OBJECTS {
            for q in Quantity::ALL {
                if j == BALL && q == Quantity::Body {
                    continue;
                }
                row[j * Quantity::COUNT + q.index()] = engine_value(world, j, q);
            }
        }
        world.write_frame(frame);
        let mode_change = frame.play_mode != now.play_mode;
        for j in 0..OBJECTS {
            draw_groups[k * OBJECTS + j] = object_group(now, frame, cycle, j, mode_change).unwrap_or(Group::Idle);
        }
        if k == 0 {
            first = Some(world.clone());
        }
    });
    let mut ties = Rng::new(seed ^ 0x0050_4954);
    let n = opts.draws;
    let mut units = Vec::with_capacity(n);
    let mut kept = Vec::with_capacity(n);
    for j in 0..OBJECTS {
        let Some(group) = object_group(now, next, cycle, j, cycle.mode_change) else { continue };
        // The group is what happened in the log (a tackle that got the ball,
        // a collision, no foul called...), so the real value is compared with
        // the draws in which the same happened: the engine's distribution
        // given the group. Where no draw reproduced it, all draws are used
        // (and counted); a mode change (which the rcl may show without the
        // frames, a drop ball back to play_on) is compared with all draws.
        kept.clear();
        if group == Group::ModeChange {
            kept.extend(0..n);
        } else {
            kept.extend((0..n).filter(|&k| w.draw_groups[k * OBJECTS + j] == group));
        }
        let reproduced = kept.len();
        if kept.is_empty() {
            kept.extend(0..n);
        }
        w.tally.add_object(group, reproduced as f64 / n as f64);
        let m = kept.len();
        for q in Quantity::ALL {
            let Some(real) = recorded(next, j, q) else { continue };
            let g = grid(q);
            let mut sum = 0.0;
            let mut sum_sq = 0.0;
            units.clear();
            for &k in &kept {
                let mut d = w.draws[k * SLOTS + j * Quantity::COUNT + q.index()];
                if q == Quantity::Body {
                    d = real + normalize_deg(d - real);
                }
                sum += d;
                sum_sq += d * d;
                units.push((d / g).round() as i64);
            }
            let mean = sum / m as f64;
            let std = ((sum_sq / m as f64 - mean * mean).max(0.0) * m as f64 / (m.max(2) - 1) as f64).sqrt();
            let pit = randomized_pit((real / g).round() as i64, &units, ties.unit());
            let err = real - mean;
            let case = Case {
                match_name: input.name.clone(),
                time: now.time,
                object: object_name(now, j),
                group: group.name(),
                quantity: q.name(),
                predicted: mean,
                std,
                actual: real,
                pit,
            };
            w.tally.add_sample(group, q, pit, err, std, g, outside_99(pit), || case);
        }
    }
    if let Some(engine) = first {
        deterministic_checks(input, params, cycle, &engine, &mut w.tally);
    }
    Ok(())
}

pub(crate) fn object_name(f: &Frame, j: usize) -> String {
    if j == BALL {
        "ball".into()
    } else {
        let p = &f.players[j];
        format!("{}{}", p.side.letter(), p.unum)
    }
}

/// The quantities the server computes without noise, compared exactly (to
/// the log's printed precision): decay of the recorded velocity, a still
/// player staying put, the body of a player who did not turn, and the
/// engine's neck and stamina bookkeeping.
fn deterministic_checks(input: &MatchInput, params: &(Profile, Vec<PlayerType>), cycle: &Cycle, engine: &World, t: &mut Tally) {
    let (now, next) = (&input.frames[cycle.index], &input.frames[cycle.index + 1]);
    if cycle.mode_change {
        return;
    }
    let pos_u = unit(POS_DECIMALS);
    let vel_u = unit(VEL_DECIMALS);
    let ang_u = unit(ANGLE_DECIMALS);
    let case = |check: Check, j: usize, predicted: f64, actual: f64| Case {
        match_name: input.name.clone(),
        time: now.time,
        object: object_name(now, j),
        group: check.name(),
        quantity: check.name(),
        predicted,
        std: 0.0,
        actual,
        pit: f64::NAN,
    };
    // The recorded velocity is the move's displacement times the decay.
    let decay_check = |t: &mut Tally, check: Check, j: usize, decay: f64, a: (f64, f64), b: (f64, f64), v: (f64, f64)| {
        let tol = 0.5 * vel_u + decay * pos_u + 1e-9;
        for (pa, pb, vb) in [(a.0, b.0, v.0), (a.1, b.1, v.1)] {
            let predicted = decay * (pb - pa);
            t.add_check(check, vb - predicted, tol, || case(check, j, predicted, vb));
        }
    };
    let sp = &params.0.server;
    if ball_group(now, next, cycle.mode_change) == Group::BallFree {
        let (a, b) = (now.ball.pos, next.ball.pos);
        decay_check(t, Check::BallDecay, BALL, sp.ball_decay, (a.x, a.y), (b.x, b.y), (next.ball.vel.x, next.ball.vel.y));
    }
    for j in 0..22 {
        let (pa, pb) = (&now.players[j], &next.players[j]);
        if !pa.is_enabled() || !pb.is_enabled() {
            continue;
        }
        let h = &cycle.hidden[j];
        let frozen = h.tackle_cycles > 0 || h.foul_cycles > 0;
        let group = player_group(now, next, j, &cycle.commands[j], frozen, cycle.mode_change);
        // A collision moves a player whatever its group (a tackler that collided, say).
        let moved = matches!(group, Group::Catching | Group::Colliding) || pb.state & COLLIDED != 0;
        let Some(pt) = params.1.get(pa.player_type as usize) else { continue };
        if !moved {
            decay_check(t, Check::PlayerDecay, j, pt.player_decay, (pa.pos.x, pa.pos.y), (pb.pos.x, pb.pos.y), (pb.vel.x, pb.vel.y));
        }
        let pushed = matches!(group, Group::DashForward | Group::DashSide | Group::DashBack);
        if !moved && !pushed && pa.vel.x == 0.0 && pa.vel.y == 0.0 {
            for (a, b) in [(pa.pos.x, pb.pos.x), (pa.pos.y, pb.pos.y)] {
                t.add_check(Check::StillPlayer, b - a, pos_u + 1e-9, || case(Check::StillPlayer, j, a, b));
            }
        }
        let turned = !frozen
            && matches!(cycle.commands[j].body, Some(BodyCommand::Turn { .. } | BodyCommand::DashBipedal { .. } | BodyCommand::Catch { .. }));
        if !turned && group != Group::Catching {
            t.add_check(Check::BodyWithoutTurn, normalize_deg(pb.body - pa.body), ang_u + 1e-9, || case(Check::BodyWithoutTurn, j, pa.body, pb.body));
        }
        let e = &engine.players[j];
        t.add_check(Check::Neck, e.neck.to_degrees() - pb.neck, ang_u + 1e-9, || case(Check::Neck, j, e.neck.to_degrees(), pb.neck));
        let sig = |real: f64, before: f64| 0.5 * (significant_unit(real) + significant_unit(before)) + 1e-9;
        t.add_check(Check::Stamina, e.stamina - pb.stamina, sig(pb.stamina, pa.stamina), || case(Check::Stamina, j, e.stamina, pb.stamina));
        t.add_check(Check::Effort, e.effort - pb.effort, sig(pb.effort, pa.effort), || case(Check::Effort, j, e.effort, pb.effort));
        t.add_check(Check::Recovery, e.recovery - pb.recovery, sig(pb.recovery, pa.recovery), || case(Check::Recovery, j, e.recovery, pb.recovery));
        if let (Some(real), Some(before)) = (pb.capacity, pa.capacity) {
            t.add_check(Check::Capacity, e.capacity - real, sig(real, before), || case(Check::Capacity, j, e.capacity, real));
        }
    }
}

/// Replays every cycle of `matches` on `opts.threads` threads; calls
/// `progress(done, total)` now and then (false = stop).
pub(crate) fn replay_all(
    matches: &[MatchInput],
    opts: &ReplayOptions,
    progress: &(dyn Fn(usize, usize) -> bool + Sync),
) -> Result<Tally, ReplayError> {
    let params = matches.iter().map(|m| engine_params(m, opts)).collect::<Result<Vec<_>, _>>()?;
    let jobs: Vec<(usize, usize)> = matches.iter().enumerate().flat_map(|(m, mi)| (0..mi.cycles.len()).map(move |c| (m, c))).collect();
    let total = jobs.len();
    let threads = if opts.threads == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { opts.threads }.clamp(1, total.max(1));
    let done = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let results: Vec<Result<WorkerTally, ReplayError>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|w| {
                let (jobs, params, done, stop) = (&jobs, &params, &done, &stop);
                s.spawn(move || {
                    let mut tally = WorkerTally::new(opts);
                    for &(m, c) in jobs.iter().skip(w).step_by(threads) {
                        if stop.load(Ordering::Relaxed) {
                            return Err(ReplayError::Cancelled);
                        }
                        replay_cycle(&matches[m], &params[m], &matches[m].cycles[c], opts, &mut tally)?;
                        let d = done.fetch_add(1, Ordering::Relaxed) + 1;
                        if (d % 128 == 0 || d == total) && !progress(d, total) {
                            stop.store(true, Ordering::Relaxed);
                        }
                    }
                    Ok(tally)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))).collect()
    });
    let mut out = Tally::new(opts.worst_per_group);
    for r in results {
        out.merge(r?.tally);
    }
    if stop.load(Ordering::Relaxed) {
        return Err(ReplayError::Cancelled);
    }
    Ok(out)
}
