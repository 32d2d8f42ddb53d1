//! Scripted commands for benchmarks and tests: every player chases, turns,
//! dashes and kicks by a fixed rule, so a step sees the same mix of commands
//! a real match sends. Not a team (that is `goalmine-team`): it reads the
//! world directly and has no tactics.

use crate::world::World;
use goalmine_core::{normalize_angle, BodyCommand, ClientCommand, PlayMode, Vec2};

/// Fills `out` with one command per player for the current cycle.
pub fn scripted_commands(world: &World, out: &mut [ClientCommand; 22]) {
    let ball = world.ball.pos;
    let sp = &world.profile.server;
    // The chaser of each side: the player nearest to the ball.
    let mut chaser = [usize::MAX; 2];
    let mut best = [f64::MAX; 2];
    for (i, p) in world.players.iter().enumerate() {
        if p.enabled {
            let d = p.pos.dist(ball);
            let s = p.id.side.index();
            if d < best[s] {
                best[s] = d;
                chaser[s] = i;
            }
        }
    }
    for (i, p) in world.players.iter().enumerate() {
        out[i] = ClientCommand::NONE;
        if !p.enabled {
            continue;
        }
        let pt = &world.player_types[p.player_type];
        let to_ball = ball - p.pos;
        let dist = to_ball.norm();
        let attack = p.id.side.sign();
        let phase = (world.time as usize + i * 7) % 20;
        let body = if world.play_mode == PlayMode::BeforeKickOff {
            let home = Vec2::new(-attack * (10.0 + 3.0 * p.id.unum as f64), (p.id.unum as f64 - 6.0) * 5.0);
            Some(BodyCommand::Move { x: home.x * attack, y: home.y * attack })
        } else if p.goalie && dist < sp.catchable_area_l && world.play_mode == PlayMode::PlayOn && p.catch_ban == 0 {
            Some(BodyCommand::Catch { dir: normalize_angle(to_ball.angle() - p.body).to_degrees() })
        } else if dist <= pt.kickable_area(sp) {
            let goal = Vec2::new(attack * 52.5, ((world.time % 7) as f64 - 3.0) * 2.0);
            let dir = normalize_angle((goal - p.pos).angle() - p.body).to_degrees();
            Some(BodyCommand::Kick { power: 60.0 + (phase as f64) * 2.0, dir })
        } else if chaser[p.id.side.index()] == i || phase < 4 {
            let turn = normalize_angle(to_ball.angle() - p.body).to_degrees();
            if turn.abs() > 15.0 {
                Some(BodyCommand::Turn { moment: turn })
            } else {
                Some(BodyCommand::Dash { power: 100.0, dir: 0.0 })
            }
        } else if phase < 12 {
            Some(BodyCommand::Dash { power: 40.0, dir: if phase.is_multiple_of(2) { 0.0 } else { 90.0 } })
        } else if phase < 14 {
            Some(BodyCommand::Turn { moment: 30.0 })
        } else {
            None
        };
        out[i] = ClientCommand { body, turn_neck: (phase == 5).then_some(20.0) };
    }
}
