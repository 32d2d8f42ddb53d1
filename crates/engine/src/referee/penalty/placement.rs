//! Where the players must stand in a shoot-out (PenaltyRef's
//! penalty_check_players), and the referee putting them there when
//! `pen_coach_moves_players` is on (penalty_place_all_players).

use super::{is_over, is_setup, is_taken, goal_sign, setup, taker};
use crate::world::World;
use goalmine_core::{pitch, Side, Vec2};

/// penalty_check_players: are the players of `side` where they must be?
pub(super) fn check_players(world: &World, side: Side) -> bool {
    let mode = world.play_mode;
    if is_over(mode) {
        return true;
    }
    let ball = world.ball.pos;
    let mut outside = 0;
    let mut outside_player: Option<usize> = None;
    let mut goalie: Option<usize> = None;
    for (i, p) in world.players.iter().enumerate() {
        if !p.enabled || p.id.side != side {
            continue;
        }
        if p.goalie {
            goalie = Some(i);
            continue;
        }
        let r = pitch::CENTER_CIRCLE_R - world.player_types[p.player_type].player_size;
        if !in_circle(p.pos, Vec2::ZERO, r) {
            outside += 1;
            outside_player = Some(i);
        }
    }
    let Some(g) = goalie else { return false };
    let gp = world.players[g].pos;
    let mut ok = true;
    if side == taker(world) {
        if outside == 0 {
            if is_setup(mode) && gp.dist(ball) <= 2.0 {
                outside_player = Some(g);
            }
        } else {
            // Its goalie off the pitch beside the goal, only the kicker out
            // of the circle, and in setup the kicker next to the ball.
            let goalie_off = gp.x.abs() < pitch::HALF_LENGTH - 1.5 || gp.y.abs() < pitch::PENALTY_AREA_WIDTH / 2.0 - 1.5;
            let kicker_away =
                is_setup(mode) && outside == 1 && outside_player.is_some_and(|o| world.players[o].pos.dist(ball) > 2.0);
            if goalie_off || outside > 1 || kicker_away {
                ok = false;
            }
        }
    } else {
        let sp = &world.profile.server;
        if !is_taken(mode) && (gp.x.abs() < pitch::HALF_LENGTH - sp.pen_max_goalie_dist_x || gp.y.abs() > sp.goal_width * 0.5) {
            ok = false;
        }
        if outside != 0 {
            ok = false;
        }
    }
    if ok {
        if let Some(o) = outside_player {
            let unum = world.players[o].id.unum;
            if mode == setup(side) && world.referee.penalty.taken_by[side.index()].contains(&unum) {
                ok = false;
            }
        }
    }
    ok
}

/// pen_coach_moves_players: the referee puts each side's misplaced players
/// back; both sides are then in place.
pub(super) fn put_back(world: &mut World, ok_l: bool, ok_r: bool) -> (bool, bool) {
    if !ok_l {
        place_all(world, Side::Left);
    }
    if !ok_r {
        place_all(world, Side::Right);
    }
    (true, true)
}

fn in_circle(p: Vec2, c: Vec2, r: f64) -> bool {
    p.dist(c) <= r
}

fn nearest_edge(p: Vec2, c: Vec2, r: f64) -> Vec2 {
    let d = p - c;
    let n = d.norm();
    if n < 1e-12 {
        c + Vec2::new(r, 0.0)
    } else {
        c + d * (r / n)
    }
}

fn move_to(world: &mut World, i: usize, pos: Vec2) {
    let p = &mut world.players[i];
    p.pos = pos;
    p.vel = Vec2::ZERO;
    p.accel = Vec2::ZERO;
}

/// penalty_place_all_players (pen_coach_moves_players).
fn place_all(world: &mut World, side: Side) {
    if side == taker(world) {
        place_taker_team(world);
    } else {
        place_other_team(world);
    }
}

fn place_taker_team(world: &mut World) {
    let t = taker(world);
    let after_kick = is_taken(world.play_mode);
    let kicker = world.referee.penalty.last_taker.or_else(|| candidate_taker(world));
    let gs = goal_sign(world);
    let wait_b = Vec2::new(gs * (pitch::HALF_LENGTH + 2.0), 25.0);
    let wait_t = Vec2::new(gs * (pitch::HALF_LENGTH + 2.0), -25.0);
    let ball = world.ball.pos;
    for i in 0..world.players.len() {
        let p = &world.players[i];
        if !p.enabled || p.id.side != t {
            continue;
        }
        let pos = p.pos;
        if Some(i) == kicker {
            if !after_kick && pos.dist(ball) > 2.0 {
                move_to(world, i, nearest_edge(pos, ball, 2.0));
            }
        } else if p.goalie {
            let c = if pos.y > 0.0 { wait_b } else { wait_t };
            if !in_circle(pos, c, 2.0) {
                move_to(world, i, nearest_edge(pos, c, 2.0));
            }
        } else {
            let r = pitch::CENTER_CIRCLE_R - world.player_types[p.player_type].player_size;
            if !in_circle(pos, Vec2::ZERO, r) {
                move_to(world, i, nearest_edge(pos, Vec2::ZERO, r));
            }
        }
    }
}

fn place_other_team(world: &mut World) {
    let t = taker(world);
    let after_kick = is_taken(world.play_mode);
    let gs = goal_sign(world);
    let line = gs * (pitch::HALF_LENGTH - world.profile.server.pen_max_goalie_dist_x);
    for i in 0..world.players.len() {
        let p = &world.players[i];
        if !p.enabled || p.id.side == t {
            continue;
        }
        let pos = p.pos;
        if p.goalie {
            // The goalie may not stand further out than the line.
            if !after_kick && gs * (pos.x - line) < 0.0 {
                move_to(world, i, Vec2::new(line + gs * 1.5, 0.0));
            }
        } else {
            let r = pitch::CENTER_CIRCLE_R - world.player_types[p.player_type].player_size;
            if !in_circle(pos, Vec2::ZERO, r) {
                move_to(world, i, nearest_edge(pos, Vec2::ZERO, r));
            }
        }
    }
}

/// The closest player of the taker's team to the ball who has not kicked yet
/// (the goalie only if nobody else is left).
fn candidate_taker(world: &World) -> Option<usize> {
    let t = taker(world);
    let done = &world.referee.penalty.taken_by[t.index()];
    let ball = world.ball.pos;
    let mut best: Option<(f64, usize)> = None;
    let mut goalie = None;
    for (i, p) in world.players.iter().enumerate() {
        if !p.enabled || p.id.side != t || done.contains(&p.id.unum) {
            continue;
        }
        if p.goalie {
            goalie = Some(i);
            continue;
        }
        let d = p.pos.dist(ball);
        if best.is_none_or(|(b, _)| d < b) {
            best = Some((d, i));
        }
    }
    best.map(|(_, i)| i).or(goalie)
}
