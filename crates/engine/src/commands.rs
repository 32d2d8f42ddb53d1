//! The client boundary: the commands an rcssserver client may send, applied
//! the moment the server parses them (rcss-physics.md sections 5-7).

use crate::events::{Event, EventSink};
use crate::referee::{self, Touch};
use crate::world::{LegCommand, World};
use goalmine_core::{math, normalize_angle, pitch, state, BodyCommand, ClientCommand, NoiseModel, PlayMode, Side, Vec2};
use std::f64::consts::PI;

/// Applies every player's command for this cycle, in a random order drawn from
/// the world's generator (arrival order at a real server is arbitrary).
pub fn apply_commands(world: &mut World, commands: &[ClientCommand], sink: &mut impl EventSink) {
    let mut order: [u8; 22] = std::array::from_fn(|i| i as u8);
    world.rng.shuffle(&mut order);
    for &i in &order {
        let i = i as usize;
        if let Some(cmd) = commands.get(i) {
            if cmd.body.is_some() || cmd.turn_neck.is_some() {
                apply_one(world, i, cmd, sink);
            }
        }
    }
}

fn ignore(world: &mut World, i: usize, malformed: bool, sink: &mut impl EventSink) {
    if malformed {
        world.stats.malformed_commands += 1;
    } else {
        world.stats.ignored_commands += 1;
    }
    sink.event(world.time, world.stoppage, &Event::CommandIgnored { player: world.players[i].id });
}

fn apply_one(world: &mut World, i: usize, cmd: &ClientCommand, sink: &mut impl EventSink) {
    if !world.players[i].enabled {
        ignore(world, i, false, sink);
        return;
    }
    if let Some(body) = cmd.body {
        if !body.is_finite() {
            ignore(world, i, true, sink);
        } else if world.players[i].is_frozen() || world.play_mode == PlayMode::TimeOver {
            ignore(world, i, false, sink);
        } else {
            match body {
                BodyCommand::Dash { power, dir } => dash(world, i, power, dir),
                BodyCommand::DashBipedal { left, right } => dash_bipedal(world, i, left, right),
                BodyCommand::Turn { moment } => turn(world, i, moment),
                BodyCommand::Kick { power, dir } => kick(world, i, power, dir, sink),
                BodyCommand::Catch { dir } => catch(world, i, dir, sink),
                BodyCommand::Move { x, y } => move_to(world, i, x, y, sink),
                BodyCommand::Tackle { power_or_dir, foul } => tackle(world, i, power_or_dir, foul, sink),
            }
        }
    }
    if let Some(angle) = cmd.turn_neck {
        if angle.is_finite() {
            turn_neck(world, i, angle);
        } else {
            ignore(world, i, true, sink);
        }
    }
}

fn clamp(v: f64, lo: f64, hi: f64) -> f64 {
    v.max(lo).min(hi)
}

/// Dash effectiveness for a direction relative to the body (deg), section 5.2.
pub fn dash_dir_rate(dir_deg: f64, side_rate: f64, back_rate: f64) -> f64 {
    let a = dir_deg.abs();
    if a <= 90.0 {
        side_rate + (1.0 - side_rate) * (1.0 - a / 90.0)
    } else {
        back_rate - (back_rate - side_rate) * (1.0 - (a - 90.0) / 90.0)
    }
}

/// The acceleration of one dash (or one leg) and its stamina cost; consumes
/// stamina. `cost_scale` is 1 for a plain dash, 1/2 for each bipedal leg.
fn dash_accel(world: &mut World, i: usize, power: f64, dir: f64, cost_scale: f64) -> Vec2 {
    let sp = &world.profile.server;
    let rules = world.profile.rules;
    let pt = &world.player_types[world.players[i].player_type];
    let (mut power, dir) = if rules.dash_with_direction {
        let p = clamp(power, sp.min_dash_power, sp.max_dash_power);
        let step = sp.dash_angle_step.max(1e-9);
        let d = (clamp(dir, sp.min_dash_angle, sp.max_dash_angle) / step).round() * step;
        (p, d)
    } else {
        (clamp(power, -sp.max_dash_power, sp.max_dash_power), 0.0)
    };
    let p = &mut world.players[i];
    let available = p.stamina + pt.extra_stamina;
    let unit_cost = if power >= 0.0 { 1.0 } else { 2.0 } * cost_scale;
    let mut cost = power.abs() * unit_cost;
    if cost > available {
        cost = available.max(0.0);
        power = power.signum() * cost / unit_cost;
    }
    p.stamina = (p.stamina - cost).max(0.0);
    let rate = if rules.dash_with_direction { dash_dir_rate(dir, sp.side_dash_rate, sp.back_dash_rate) } else { 1.0 };
    let mut magnitude = p.effort * power.abs() * rate * pt.dash_power_rate;
    if p.pos.y < 0.0 {
        let slow = match p.id.side {
            Side::Left => sp.slowness_on_top_for_left_team,
            Side::Right => sp.slowness_on_top_for_right_team,
        };
        if slow > 0.0 {
            magnitude /= slow;
        }
    }
    let angle = p.body + dir.to_radians() + if power < 0.0 { PI } else { 0.0 };
    Vec2::polar(magnitude, angle)
}

fn dash(world: &mut World, i: usize, power: f64, dir: f64) {
    let accel = dash_accel(world, i, power, dir, 1.0);
    let p = &mut world.players[i];
    p.leg = Some(LegCommand { accel });
    p.counters.dash += 1;
    p.dashed = true;
}

/// rcssserver 19's bipedal dash: each leg accelerates by half; both legs
/// together also turn the body by the difference of their pushes.
fn dash_bipedal(world: &mut World, i: usize, left: (f64, f64), right: (f64, f64)) {
    let al = dash_accel(world, i, left.0, left.1, 0.5);
    let ar = dash_accel(world, i, right.0, right.1, 0.5);
    let size = world.player_types[world.players[i].player_type].player_size;
    let rand = world.profile.server.player_rand * world.profile.server.prand_factor(world.players[i].id.side);
    let noise = 1.0 + world.rng.uniform(-rand, rand);
    let p = &mut world.players[i];
    let b = Vec2::polar(1.0, p.body);
    let vl = p.vel + al;
    let vr = p.vel + ar;
    let omega = (vl.dot(b) - vr.dot(b)) / (2.0 * size) * noise;
    p.body = normalize_angle(p.body + omega);
    p.leg = Some(LegCommand { accel: (al + ar) * 0.5 });
    p.counters.dash += 1;
    p.dashed = true;
}

fn turn(world: &mut World, i: usize, moment: f64) {
    let sp = &world.profile.server;
    let rand = sp.player_rand * sp.prand_factor(world.players[i].id.side);
    let moment = clamp(moment, sp.minmoment, sp.maxmoment).to_radians();
    let inertia = world.player_types[world.players[i].player_type].inertia_moment;
    let noise = 1.0 + world.rng.uniform(-rand, rand);
    let p = &mut world.players[i];
    let actual = noise * moment / (1.0 + inertia * p.vel.norm());
    p.body = normalize_angle(p.body + actual);
    p.counters.turn += 1;
}

fn turn_neck(world: &mut World, i: usize, angle: f64) {
    let sp = &world.profile.server;
    let moment = clamp(angle, sp.minneckmoment, sp.maxneckmoment);
    let (lo, hi) = (sp.minneckang.to_radians(), sp.maxneckang.to_radians());
    let p = &mut world.players[i];
    p.neck = clamp(p.neck + moment.to_radians(), lo, hi);
    p.counters.turn_neck += 1;
}

/// Direction from the body to the ball, |angle| in [0, pi], and the gap
/// between the bodies (m).
fn ball_relation(world: &World, i: usize) -> (f64, f64) {
    let p = &world.players[i];
    let pt = &world.player_types[p.player_type];
    let to_ball = world.ball.pos - p.pos;
    let dir_diff = normalize_angle(to_ball.angle() - p.body).abs();
    let gap = (to_ball.norm() - pt.player_size - world.profile.server.ball_size).max(0.0);
    (dir_diff, gap)
}

fn ball_kickable(world: &World, i: usize) -> bool {
    let p = &world.players[i];
    let pt = &world.player_types[p.player_type];
    world.ball.pos.dist(p.pos) <= pt.kickable_area(&world.profile.server)
}

/// Kick noise (section 6.1): polar since v12, square before.
fn kick_noise(world: &mut World, i: usize, power: f64, dir_diff: f64, gap: f64, rand_scale: f64) -> Vec2 {
    let sp = &world.profile.server;
    let p = &world.players[i];
    let pt = &world.player_types[p.player_type];
    let kick_rand = pt.kick_rand * sp.kick_rand_factor(p.id.side) * rand_scale;
    if kick_rand <= 0.0 {
        return Vec2::ZERO;
    }
    let power_share = power.abs() / sp.maxpower;
    match world.profile.rules.noise_model {
        NoiseModel::Polar => {
            let pos_rate = 0.5 + 0.25 * (dir_diff / PI + gap / pt.kickable_margin);
            let speed_rate = 0.5 + 0.5 * world.ball.vel.norm() / (sp.ball_speed_max * sp.ball_decay);
            let max = kick_rand * power_share * (pos_rate + speed_rate);
            let r = world.rng.uniform(0.0, max);
            let a = world.rng.uniform(-PI, PI);
            Vec2::polar(r, a)
        }
        NoiseModel::Square => {
            let m = kick_rand * power_share;
            Vec2::new(world.rng.uniform(-m, m), world.rng.uniform(-m, m))
        }
    }
}

fn kick(world: &mut World, i: usize, power: f64, dir: f64, sink: &mut impl EventSink) {
    world.players[i].state |= state::KICK;
    let held_by_other = world.referee.holder.is_some_and(|h| h != i);
    if world.play_mode.forbids_kick() || !ball_kickable(world, i) || held_by_other {
        world.players[i].state |= state::KICK_FAULT;
        let id = world.players[i].id;
        sink.event(world.time, world.stoppage, &Event::KickFault { player: id });
        referee::on_failed_attempt(world, i, sink);
        return;
    }
    let sp = &world.profile.server;
    let power = clamp(power, sp.minpower, sp.maxpower);
    let dir = clamp(dir, -180.0, 180.0).to_radians();
    let (dir_diff, gap) = ball_relation(world, i);
    let pt = &world.player_types[world.players[i].player_type];
    let effective = power * pt.kick_power_rate * (1.0 - 0.25 * dir_diff / PI - 0.25 * gap / pt.kickable_margin);
    let mut accel = Vec2::polar(effective, world.players[i].body + dir);
    accel += kick_noise(world, i, power, dir_diff, gap, 1.0);
    world.ball.accel += accel;
    let p = &mut world.players[i];
    p.counters.kick += 1;
    let id = p.id;
    sink.event(world.time, world.stoppage, &Event::Kick { player: id, power, dir: dir.to_degrees(), accel });
    referee::on_touch(world, i, Touch::Kick { accel: accel.norm() }, sink);
}

fn catch(world: &mut World, i: usize, dir: f64, sink: &mut impl EventSink) {
    let sp = world.profile.server.clone();
    let rules = world.profile.rules;
    world.players[i].state |= state::CATCH;
    let id = world.players[i].id;
    let legal_mode = world.play_mode == PlayMode::PlayOn || world.play_mode.is_penalty();
    if !world.players[i].goalie || !legal_mode || world.players[i].catch_ban > 0 || world.referee.holder.is_some() {
        world.players[i].state |= state::CATCH_FAULT;
        sink.event(world.time, world.stoppage, &Event::Catch { player: id, success: false, punched: false });
        return;
    }
    if rules.catch_ban_on_attempt {
        world.players[i].catch_ban = sp.catch_ban_cycle.max(0) as u32;
    }
    let dir = clamp(dir, sp.min_catch_angle, sp.max_catch_angle).to_radians();
    let catch_dir = world.players[i].body + dir;
    let rel = (world.ball.pos - world.players[i].pos).rotate(-catch_dir);
    let stretch = if rules.catch_stretch {
        world.player_types[world.players[i].player_type].catchable_area_l_stretch
    } else {
        1.0
    };
    let l_max = sp.catchable_area_l * stretch;
    let l_min = sp.catchable_area_l * (2.0 - stretch);
    if rel.x < 0.0 || rel.x > l_max || rel.y.abs() > sp.catchable_area_w / 2.0 {
        world.players[i].state |= state::CATCH_FAULT;
        sink.event(world.time, world.stoppage, &Event::Catch { player: id, success: false, punched: false });
        return;
    }
    world.players[i].counters.catch += 1;
    let prob = if rel.x <= l_min || l_max <= l_min {
        sp.catch_probability
    } else {
        sp.catch_probability * (l_max - rel.x) / (l_max - l_min)
    };
    if world.rng.unit() >= prob {
        world.players[i].state |= state::CATCH_FAULT;
        let punched = rules.punch_on_failed_catch;
        if punched {
            let u = Vec2::polar(1.0, catch_dir);
            let along = world.ball.vel.dot(u);
            world.ball.accel += u * (-2.0 * along);
        }
        sink.event(world.time, world.stoppage, &Event::Catch { player: id, success: false, punched });
        if punched {
            referee::on_touch(world, i, Touch::Punch, sink);
        }
        return;
    }
    if !rules.catch_ban_on_attempt {
        world.players[i].catch_ban = sp.catch_ban_cycle.max(0) as u32;
    }
    let size = world.player_types[world.players[i].player_type].player_size;
    let p = &mut world.players[i];
    let to_ball = world.ball.pos - p.pos;
    let dist = to_ball.norm();
    let u = if dist > 0.0 { to_ball / dist } else { Vec2::polar(1.0, p.body) };
    p.pos = world.ball.pos - u * (sp.ball_size + size);
    p.body = u.angle();
    p.vel = Vec2::ZERO;
    p.accel = Vec2::ZERO;
    p.leg = None;
    world.ball.vel = Vec2::ZERO;
    world.ball.accel = Vec2::ZERO;
    sink.event(world.time, world.stoppage, &Event::Catch { player: id, success: true, punched: false });
    referee::on_catch(world, i, sink);
}

fn move_to(world: &mut World, i: usize, x: f64, y: f64, sink: &mut impl EventSink) {
    let side = world.players[i].id.side;
    let allowed = match world.play_mode {
        PlayMode::BeforeKickOff | PlayMode::GoalL | PlayMode::GoalR => true,
        m if m == PlayMode::free_kick(side) && world.referee.holder == Some(i) => {
            world.referee.goalie_moves < world.profile.server.goalie_max_moves.max(0) as u32
        }
        _ => false,
    };
    if !allowed {
        ignore(world, i, false, sink);
        return;
    }
    let target = Vec2::new(x * side.sign(), y * side.sign());
    let target = Vec2::new(
        clamp(target.x, -pitch::HALF_LENGTH - pitch::MARGIN, pitch::HALF_LENGTH + pitch::MARGIN),
        clamp(target.y, -pitch::HALF_WIDTH - pitch::MARGIN, pitch::HALF_WIDTH + pitch::MARGIN),
    );
    if world.referee.holder == Some(i) {
        world.referee.goalie_moves += 1;
    }
    let p = &mut world.players[i];
    p.pos = target;
    p.vel = Vec2::ZERO;
    p.accel = Vec2::ZERO;
    p.counters.moves += 1;
    if world.referee.holder == Some(i) {
        referee::place_held_ball(world);
    }
}

fn tackle(world: &mut World, i: usize, power_or_dir: f64, foul: bool, sink: &mut impl EventSink) {
    let sp = world.profile.server.clone();
    let rules = world.profile.rules;
    let id = world.players[i].id;
    world.players[i].counters.tackle += 1;
    if world.play_mode.forbids_kick() || world.referee.holder.is_some_and(|h| h != i) {
        world.players[i].state |= state::TACKLE_FAULT;
        world.players[i].tackle_cycles = sp.tackle_cycles.max(0) as u32;
        sink.event(world.time, world.stoppage, &Event::Tackle { player: id, success: false, foul });
        return;
    }
    let p = &world.players[i];
    let rel = (world.ball.pos - p.pos).rotate(-p.body);
    let reach = if rel.x > 0.0 { sp.tackle_dist } else { sp.tackle_back_dist };
    let victims = referee::foul::opponents_controlling_ball(world, i);
    let intentional = foul && rules.fouls && !victims.is_empty();
    let exponent = if intentional { sp.foul_exponent } else { sp.tackle_exponent };
    let fail_prob = if reach <= 0.0 || sp.tackle_width <= 0.0 {
        1.0
    } else {
        math::powf(rel.x.abs() / reach, exponent) + math::powf(rel.y.abs() / sp.tackle_width, exponent)
    };
    let success = fail_prob < 1.0 && world.rng.unit() >= fail_prob;
    if !(success && intentional) {
        world.players[i].tackle_cycles = sp.tackle_cycles.max(0) as u32;
    }
    world.players[i].state |= if success { state::TACKLE } else { state::TACKLE_FAULT };
    sink.event(world.time, world.stoppage, &Event::Tackle { player: id, success, foul: intentional });
    if !success {
        referee::on_failed_attempt(world, i, sink);
        return;
    }
    let (dir_diff, _) = ball_relation(world, i);
    let body = world.players[i].body;
    let accel = if rules.tackle_by_direction {
        let dir = clamp(power_or_dir, -180.0, 180.0).to_radians();
        let power = sp.max_back_tackle_power
            + (sp.max_tackle_power - sp.max_back_tackle_power) * (1.0 - dir.abs() / PI);
        let effective = power * sp.tackle_power_rate * (1.0 - 0.5 * dir_diff / PI);
        let mut a = Vec2::polar(effective, body + dir);
        let kick_rand = world.player_types[world.players[i].player_type].kick_rand
            * sp.kick_rand_factor(id.side)
            * sp.tackle_rand_factor;
        if kick_rand > 0.0 {
            let pos_rate = 0.5 + 0.5 * (1.0 - fail_prob);
            let speed_rate = 0.5 + 0.5 * world.ball.vel.norm() / (sp.ball_speed_max * sp.ball_decay);
            let max = kick_rand * (pos_rate + speed_rate);
            let r = world.rng.uniform(0.0, max);
            let ang = world.rng.uniform(-PI, PI);
            a += Vec2::polar(r, ang);
        }
        a
    } else {
        let power = clamp(power_or_dir, -sp.maxpower, sp.maxpower);
        Vec2::polar(power * sp.tackle_power_rate * (1.0 - 0.5 * dir_diff / PI), body)
    };
    world.ball.accel += accel;
    if world.referee.holder.is_some() {
        world.referee.holder = None;
    }
    referee::on_touch(world, i, Touch::Tackle { accel: accel.norm() }, sink);
    if rules.fouls {
        referee::foul::judge_tackle(world, i, intentional, &victims, sink);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dash_rates_match_spec() {
        assert!((dash_dir_rate(0.0, 0.4, 0.7) - 1.0).abs() < 1e-12);
        assert!((dash_dir_rate(90.0, 0.4, 0.7) - 0.4).abs() < 1e-12);
        assert!((dash_dir_rate(-90.0, 0.4, 0.7) - 0.4).abs() < 1e-12);
        assert!((dash_dir_rate(180.0, 0.4, 0.7) - 0.7).abs() < 1e-12);
        assert!((dash_dir_rate(45.0, 0.4, 0.7) - 0.7).abs() < 1e-12);
    }
}
