//! The trainer: what rcssserver's offline coach may do for experiments
//! (`move`, `change_mode`, `start`). The only way besides client commands to
//! move the ball or a player.

use crate::events::EventSink;
use crate::referee::{self, clock, Call};
use crate::world::World;
use goalmine_core::{PlayMode, PlayerId, Vec2};

/// Puts the ball at `pos` with velocity `vel` (no caps: a trainer-set speed
/// above ball_speed_max is kept until the next kick).
pub fn place_ball(world: &mut World, pos: Vec2, vel: Vec2) {
    world.referee.holder = None;
    world.ball.pos = pos;
    world.ball.vel = vel;
    world.ball.accel = Vec2::ZERO;
    world.referee.prev_ball = pos;
}

/// Puts a player at `pos` with velocity `vel`, facing `body_deg` (global).
pub fn place_player(world: &mut World, id: PlayerId, pos: Vec2, vel: Vec2, body_deg: f64) {
    let p = world.player_mut(id);
    p.pos = pos;
    p.vel = vel;
    p.accel = Vec2::ZERO;
    p.body = goalmine_core::normalize_angle(body_deg.to_radians());
}

/// Changes the play mode as the trainer's `change_mode` does.
pub fn change_mode(world: &mut World, mode: PlayMode, sink: &mut impl EventSink) {
    // Play started by the trainer is in the first half.
    world.referee.half = world.referee.half.max(1);
    referee::apply_call(world, Call::new(mode), sink);
}

/// The trainer's `start`: kicks off the next half from before_kick_off.
pub fn start(world: &mut World, sink: &mut impl EventSink) {
    if world.play_mode == PlayMode::BeforeKickOff {
        let call = clock::start_half(world);
        referee::apply_call(world, call, sink);
    }
}

/// Sets the stamina of a player (experiments on the stamina model).
pub fn set_stamina(world: &mut World, id: PlayerId, stamina: f64) {
    world.player_mut(id).stamina = stamina;
}
