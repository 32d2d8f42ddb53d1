//! Fouls by tackles (v14+, rcss-physics.md 6.3) and the cards they bring.

use super::Call;
use crate::events::{Event, EventSink, RefereeCall};
use crate::world::World;
use goalmine_core::{normalize_angle, pitch, state, PlayMode, Vec2};

/// Opponents of player `i` who can kick the ball now.
pub fn opponents_controlling_ball(world: &World, i: usize) -> Vec<usize> {
    let side = world.players[i].id.side;
    let sp = &world.profile.server;
    world
        .players
        .iter()
        .enumerate()
        .filter(|(_, p)| p.enabled && p.id.side != side)
        .filter(|(_, p)| p.pos.dist(world.ball.pos) <= world.player_types[p.player_type].kickable_area(sp))
        .map(|(j, _)| j)
        .collect()
}

/// The "charge" conditions: the victim was dashing (in this cycle, or in
/// the cycle before as rcssserver counts it), stands between the tackler
/// and the ball, and faces away from the tackler.
fn is_charge(world: &World, tackler: usize, victim: usize) -> bool {
    let t = &world.players[tackler];
    let v = &world.players[victim];
    if !v.dashed && !v.dashed_before {
        return false;
    }
    let to_ball = world.ball.pos - t.pos;
    let len = to_ball.norm();
    if len <= 0.0 {
        return false;
    }
    let u = to_ball / len;
    let rel = v.pos - t.pos;
    let along = rel.dot(u);
    let across = rel.cross(u).abs();
    let sizes = world.player_types[t.player_type].player_size + world.player_types[v.player_type].player_size;
    let between = along > 0.0 && along < len && across <= sizes;
    let facing_away = normalize_angle(v.body - u.angle()).abs() < std::f64::consts::FRAC_PI_2;
    between && facing_away
}

/// Judges a successful tackle by `tackler` against the opponents who could kick the ball.
pub fn judge_tackle(world: &mut World, tackler: usize, intentional: bool, victims: &[usize], sink: &mut impl EventSink) {
    if victims.is_empty() || world.play_mode != PlayMode::PlayOn {
        return;
    }
    let foul_cycles = world.profile.server.foul_cycles.max(0) as u32;
    let mut foul = false;
    let mut dangerous = false;
    for &v in victims {
        let charge = is_charge(world, tackler, v);
        if intentional {
            world.players[v].foul_cycles = foul_cycles;
            world.players[v].state |= state::FOUL_CHARGED;
            foul = true;
            dangerous |= charge;
        } else if charge {
            foul = true;
        }
    }
    if !foul {
        return;
    }
    let detect = world.player_types[world.players[tackler].player_type].foul_detect_probability;
    if world.rng.unit() >= detect {
        return;
    }
    let offender = world.players[tackler].id;
    let side = offender.side;
    let at = world.ball.pos;
    let in_own_area = pitch::in_penalty_area(at, -side.sign(), 0.0);
    let next = if in_own_area { PlayMode::indirect_free_kick(side.opponent()) } else { PlayMode::free_kick(side.opponent()) };
    // The foul first, then the card (FoulRef::callYellowCard: callFoul,
    // then Stadium::yellowCard; the real rcl has `foul_charge_r`, then
    // `yellow_card_r_6`, in the same cycle).
    super::apply_call(world, Call::at(PlayMode::foul_charge(side), at).then(next, Some(at)), sink);
    if intentional && dangerous {
        let p = &mut world.players[tackler];
        if p.yellow_card {
            p.red_card = true;
            p.state |= state::RED_CARD | state::DISCARD;
            // rcssserver's Stadium::yellowCard announces the second yellow, then the red.
            sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::YellowCard(offender)));
            sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::RedCard(offender)));
            send_off(world, tackler);
        } else {
            p.yellow_card = true;
            p.state |= state::YELLOW_CARD;
            sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::YellowCard(offender)));
        }
    }
}

/// A red card removes the player from the match.
fn send_off(world: &mut World, i: usize) {
    let p = &mut world.players[i];
    p.enabled = false;
    p.pos = Vec2::new(-p.id.side.sign() * (3.0 * p.id.unum as f64), -37.0);
    p.vel = Vec2::ZERO;
    p.accel = Vec2::ZERO;
}
