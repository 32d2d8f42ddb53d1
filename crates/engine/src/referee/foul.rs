//! Fouls by tackles (v14+, rcss-physics.md 6.3) and the cards they bring.

use super::{placement, Call};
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

/// The "charge" conditions of rcssserver's `Referee::checkFoul`: the
/// victim was dashing (in this cycle, or in the cycle before as rcssserver
/// counts it), is no farther from the tackler than the ball, stands in
/// front of the tackler along the line to the ball within the two players'
/// sizes of it, and faces within 90 degrees of that line's direction (away
/// from the tackler: a tackle from behind).
fn is_charge(world: &World, tackler: usize, victim: usize) -> bool {
    let t = &world.players[tackler];
    let v = &world.players[victim];
    if !v.dashed && !v.dashed_before {
        return false;
    }
    let to_ball = world.ball.pos - t.pos;
    let rel = v.pos - t.pos;
    if rel.norm_sq() > to_ball.norm_sq() {
        return false;
    }
    let ball_angle = to_ball.angle();
    let rel = rel.rotate(-ball_angle);
    let sizes = world.player_types[t.player_type].player_size + world.player_types[v.player_type].player_size;
    if rel.x < 0.0 || rel.y.abs() > sizes {
        return false;
    }
    normalize_angle(v.body - ball_angle).abs() <= std::f64::consts::FRAC_PI_2
}

/// A draw that is true with probability `p`; none is drawn for p <= 0
/// (as boost's bernoulli_distribution, which rcssserver's referee uses).
fn chance(world: &mut World, p: f64) -> bool {
    p > 0.0 && world.rng.unit() < p
}

/// Judges a successful tackle by `tackler` against the opponents who could
/// kick the ball, by rcssserver's rule (`Referee::checkFoul`, then
/// `FoulRef::tackleTaken`), victim by victim:
///
/// * intentional (`(tackle P on)`): every victim is foul-charged (lies
///   down); the referee sees it with the tackler's `foul_detect_probability`
///   (a foul_charge). A seen foul on a victim who also meets the charge
///   conditions ([`is_charge`]: a tackle from behind on a dashing player)
///   is a yellow card, or a red one with `red_card_probability`;
/// * plain tackle: only a victim who meets the charge conditions can make
///   it a foul, again if seen (and, as rcssserver has it, a yellow card
///   with `red_card_probability`).
///
/// The foul is called first, then the card; a second yellow is announced,
/// then the red (`Stadium::yellowCard`).
pub fn judge_tackle(world: &mut World, tackler: usize, intentional: bool, victims: &[usize], sink: &mut impl EventSink) {
    if victims.is_empty() || world.play_mode != PlayMode::PlayOn {
        return;
    }
    let foul_cycles = world.profile.server.foul_cycles.max(0) as u32;
    let detect = world.player_types[world.players[tackler].player_type].foul_detect_probability;
    let red_p = world.profile.server.red_card_probability;
    let (mut foul, mut yellow, mut red) = (false, false, false);
    for &v in victims {
        let mut seen = false;
        if intentional {
            world.players[v].foul_cycles = foul_cycles;
            world.players[v].state |= state::FOUL_CHARGED;
            seen = chance(world, detect);
            foul |= seen;
        }
        if !is_charge(world, tackler, v) {
            continue;
        }
        if intentional {
            if seen {
                if chance(world, red_p) {
                    red = true;
                } else {
                    yellow = true;
                }
            }
        } else if chance(world, detect) {
            foul = true;
            yellow |= chance(world, red_p);
        }
    }
    if !(foul || yellow || red) {
        return;
    }
    let offender = world.players[tackler].id;
    let side = offender.side;
    // rcssserver's FoulRef::callFoul puts the ball where the tackler stands (on the
    // pitch, out of both goal areas and out of the fouled team's penalty area);
    // a foul in the tackler's own area gives an indirect free kick there.
    let at = placement::truncate_to_pitch(world.players[tackler].pos);
    let at = placement::out_of_penalty_area(placement::out_of_goal_area(at, None), Some(side.sign()));
    let in_own_area = pitch::in_penalty_area(at, -side.sign(), world.profile.server.ball_size);
    let next = if in_own_area { PlayMode::indirect_free_kick(side.opponent()) } else { PlayMode::free_kick(side.opponent()) };
    // The foul first, then the card (FoulRef::callYellowCard / callRedCard:
    // callFoul, then Stadium::yellowCard / redCard; the real rcl has
    // `foul_charge_r`, then `yellow_card_r_6`, in the same cycle).
    super::apply_call(world, Call::at(PlayMode::foul_charge(side), at).then(next, Some(at)), sink);
    let p = &mut world.players[tackler];
    if red {
        p.red_card = true;
        p.state |= state::RED_CARD | state::DISCARD;
        sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::RedCard(offender)));
        send_off(world, tackler);
    } else if yellow {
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
