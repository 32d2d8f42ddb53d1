//! Object-object collisions at the end of the move phase (rcss-physics.md 8).

use crate::world::World;
use goalmine_core::{state, Vec2};

/// A tiny separation added so that separated objects no longer overlap.
const EPS: f64 = 1.0e-10;
const MAX_PASSES: usize = 10;

/// Separates overlapping ball-player and player-player pairs: each object goes
/// to the average of the positions its pairs assign it, up to 10 passes; then
/// every object that collided gets v <- -0.1 v (the goalie holding the ball is
/// exempt). In play modes other than play_on the ball stays put and only the
/// player moves. Returns whether the ball collided with anyone.
pub fn resolve_collisions(world: &mut World, play_on: bool, holder: Option<usize>) -> bool {
    let n = world.players.len();
    let ball_size = world.profile.server.ball_size;
    let mut collided = [false; 23]; // 22 players + ball (index 22)
    let mut sum = [Vec2::ZERO; 23];
    let mut count = [0u32; 23];
    let mut any = false;
    for _ in 0..MAX_PASSES {
        sum.iter_mut().for_each(|s| *s = Vec2::ZERO);
        count.iter_mut().for_each(|c| *c = 0);
        let mut overlap = false;
        let ball_pos = world.ball.pos;
        for i in 0..n {
            let pi = &world.players[i];
            if !pi.enabled {
                continue;
            }
            let size_i = world.player_types[pi.player_type].player_size;
            // Ball-player.
            if holder != Some(i) {
                let d = ball_pos - pi.pos;
                let min = ball_size + size_i;
                let dist = d.norm();
                if dist < min {
                    overlap = true;
                    any = true;
                    collided[i] = true;
                    collided[22] = true;
                    let dir = if dist > 0.0 { d / dist } else { Vec2::new(1.0, 0.0) };
                    if play_on {
                        let mid = (ball_pos + pi.pos) * 0.5;
                        let half = (min + EPS) * 0.5;
                        sum[22] += mid + dir * half;
                        count[22] += 1;
                        sum[i] += mid - dir * half;
                    } else {
                        sum[i] += ball_pos - dir * (min + EPS);
                    }
                    count[i] += 1;
                    let ball_faster = world.ball.vel.norm() >= pi.vel.norm();
                    let bit = if ball_faster { state::BALL_TO_PLAYER } else { state::PLAYER_TO_BALL };
                    world.players[i].state |= bit | state::BALL_COLLIDE;
                }
            }
            // Player-player.
            for j in i + 1..n {
                let pj = &world.players[j];
                if !pj.enabled {
                    continue;
                }
                let size_j = world.player_types[pj.player_type].player_size;
                let pi = &world.players[i];
                let d = pj.pos - pi.pos;
                let min = size_i + size_j;
                let dist_sq = d.norm_sq();
                if dist_sq < min * min {
                    let dist = dist_sq.sqrt();
                    overlap = true;
                    collided[i] = true;
                    collided[j] = true;
                    let dir = if dist > 0.0 { d / dist } else { Vec2::new(1.0, 0.0) };
                    let mid = (pi.pos + pj.pos) * 0.5;
                    let half = (min + EPS) * 0.5;
                    sum[i] += mid - dir * half;
                    count[i] += 1;
                    sum[j] += mid + dir * half;
                    count[j] += 1;
                    world.players[i].state |= state::PLAYER_COLLIDE;
                    world.players[j].state |= state::PLAYER_COLLIDE;
                }
            }
        }
        if !overlap {
            break;
        }
        for i in 0..n {
            if count[i] > 0 && holder != Some(i) {
                world.players[i].pos = sum[i] / count[i] as f64;
            }
        }
        if count[22] > 0 {
            world.ball.pos = sum[22] / count[22] as f64;
        }
    }
    for (i, p) in world.players.iter_mut().enumerate() {
        if collided[i] && holder != Some(i) {
            p.vel *= -0.1;
        }
    }
    if collided[22] && play_on {
        world.ball.vel *= -0.1;
    }
    any
}
