//! One simulation step, as named stages in rcssserver's order (rcss-physics.md 2.2).

use crate::collisions::resolve_collisions;
use crate::commands::apply_commands;
use crate::events::{Event, EventSink};
use crate::movement::{move_object, post_centres, MotionParams};
use crate::referee::{self, placement, Touch};
use crate::stamina::update_stamina;
use crate::world::World;
use goalmine_core::{state, ClientCommand, PlayMode, Vec2};

/// Advances the world by one cycle: the players' commands for this cycle
/// (indexed l1..l11, r1..r11; missing or `NONE` = nothing sent), then the
/// step. Emits events and, at the end, the frame to `sink`.
pub fn step(world: &mut World, commands: &[ClientCommand], sink: &mut impl EventSink) {
    begin_cycle(world);
    apply_commands(world, commands, sink);
    apply_leg_commands(world);
    let mode = world.play_mode;
    match mode {
        PlayMode::BeforeKickOff => {
            freeze_everything(world);
            placement::before_kick_off(world);
            // The clock stands still; rcssserver counts these steps as
            // stoppage (its logs stamp them 0,1 0,2 ... and 3000,1 ...).
            world.stoppage += 1;
            referee::judge_after_move(world, sink);
        }
        PlayMode::TimeOver => {}
        m if m.is_stoppage() => {
            world.referee.holder = None;
            move_objects(world, sink);
            world.stoppage += 1;
            referee::judge_after_move(world, sink);
            if world.play_mode != mode && world.profile.rules.clock_tick_leaving_stoppage {
                world.time += 1;
                world.stoppage = 0;
            }
        }
        _ => {
            move_objects(world, sink);
            world.time += 1;
            world.stoppage = 0;
            referee::judge_after_move(world, sink);
        }
    }
    world.referee.mode_steps = world.referee.mode_steps.saturating_add(1);
    update_stamina(world);
    world.stats.steps += 1;
    sink.frame(world);
}

/// Clears last cycle's one-shot state bits (tackle bits last while the
/// tackler is frozen) and per-cycle flags.
fn begin_cycle(world: &mut World) {
    world.referee.cycle_kick_accel = 0.0;
    for p in world.players.iter_mut() {
        let mut keep = state::PERSISTENT;
        if p.tackle_cycles > 0 {
            keep |= state::TACKLE | state::TACKLE_FAULT;
        }
        if p.foul_cycles > 0 {
            keep |= state::FOUL_CHARGED;
        }
        p.state &= keep;
        p.dashed_before = p.dashed;
        p.dashed = false;
    }
}

/// Stage 1: dashes become accelerations; freeze counters count down.
fn apply_leg_commands(world: &mut World) {
    for p in world.players.iter_mut() {
        if let Some(leg) = p.leg.take() {
            p.accel += leg.accel;
        }
        p.tackle_cycles = p.tackle_cycles.saturating_sub(1);
        p.foul_cycles = p.foul_cycles.saturating_sub(1);
    }
}

fn freeze_everything(world: &mut World) {
    world.ball.vel = Vec2::ZERO;
    world.ball.accel = Vec2::ZERO;
    for p in world.players.iter_mut() {
        p.vel = Vec2::ZERO;
        p.accel = Vec2::ZERO;
    }
}

/// Moves the ball and every enabled player in a random order, then resolves
/// collisions and keeps a held ball in front of its goalie.
fn move_objects(world: &mut World, sink: &mut impl EventSink) {
    world.referee.prev_ball = world.ball.pos;
    let sp = &world.profile.server;
    let noise = world.profile.rules.noise_model;
    let posts = post_centres(sp.goal_width);
    let ball_params = MotionParams {
        size: sp.ball_size,
        decay: sp.ball_decay,
        rand: sp.ball_rand,
        max_speed: sp.ball_speed_max,
        max_accel: sp.ball_accel_max,
    };
    let mut order: [u8; 23] = std::array::from_fn(|i| i as u8);
    world.rng.shuffle(&mut order);
    let holder = world.referee.holder;
    for &k in &order {
        let k = k as usize;
        if k == 22 {
            if holder.is_none() {
                let b = &mut world.ball;
                move_object(&mut b.pos, &mut b.vel, &mut b.accel, &ball_params, noise, &posts, &mut world.rng);
            }
            continue;
        }
        let p = &mut world.players[k];
        if !p.enabled {
            continue;
        }
        let pt = &world.player_types[p.player_type];
        let m = MotionParams {
            size: pt.player_size,
            decay: pt.player_decay,
            rand: sp.player_rand * sp.prand_factor(p.id.side),
            max_speed: pt.player_speed_max,
            max_accel: sp.player_accel_max,
        };
        if move_object(&mut p.pos, &mut p.vel, &mut p.accel, &m, noise, &posts, &mut world.rng) {
            p.state |= state::POST_COLLIDE;
        }
    }
    placement::confine(world);
    let play_on = world.play_mode == PlayMode::PlayOn;
    if resolve_collisions(world, play_on, holder) {
        for i in 0..world.players.len() {
            if world.players[i].state & state::BALL_COLLIDE != 0 && holder != Some(i) {
                let id = world.players[i].id;
                sink.event(world.time, world.stoppage, &Event::BallCollision { player: id });
                if play_on {
                    referee::on_touch(world, i, Touch::Collision, sink);
                }
            }
        }
    }
    referee::place_held_ball(world);
}
