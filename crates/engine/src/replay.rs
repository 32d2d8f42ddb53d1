//! One step from a recorded state: the world set to a game log's frame, the
//! commands the clients sent in that cycle, and the engine stepped many
//! times with different noise draws: the engine's predictive distribution
//! of the next frame (the replay harness compares the recorded next frame
//! with it).
//!
//! A frame does not show everything the server keeps: how long a tackler
//! stays frozen, the goalie's catch ban and how many times the goalie moved
//! while holding the ball are given by the caller ([`HiddenState`]), and the
//! printed rounding of positions, velocities and angles is drawn afresh in
//! every draw ([`Rounding`]) so that the distribution covers the unrounded
//! state the log hides.

use crate::referee::clock::half_end;
use crate::world::World;
use crate::EngineError;
use goalmine_core::show_precision::{unit, ANGLE_DECIMALS, POS_DECIMALS, VEL_DECIMALS};
use goalmine_core::{normalize_angle, state, ClientCommand, Frame, PlayerId, PlayerType, Profile, Rng, Vec2};

/// What the server keeps per player that a show record does not print.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct HiddenState {
    /// Cycles the player stays frozen after a tackle.
    pub tackle_cycles: u32,
    /// Cycles the player lies down after being fouled.
    pub foul_cycles: u32,
    /// Cycles before the goalie may catch again.
    pub catch_ban: u32,
}

/// The half-widths of the printed rounding of a show record: each draw moves
/// the recorded value by a uniform amount within them (velocity components
/// printed as 0 excepted, see [`ReplayStart::step_draws`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rounding {
    pub pos: f64,
    pub vel: f64,
    /// Degrees.
    pub angle: f64,
}

impl Rounding {
    /// Half a unit of the last place rcssserver prints.
    pub fn show_record() -> Self {
        Rounding { pos: 0.5 * unit(POS_DECIMALS), vel: 0.5 * unit(VEL_DECIMALS), angle: 0.5 * unit(ANGLE_DECIMALS) }
    }

    /// No rounding: the frame is taken as the exact state.
    pub fn none() -> Self {
        Rounding { pos: 0.0, vel: 0.0, angle: 0.0 }
    }
}

/// A world set to a recorded frame, ready to be stepped from.
#[derive(Debug, Clone)]
pub struct ReplayStart {
    world: World,
}

impl ReplayStart {
    /// The world of `frame` under `profile` with the log's player types.
    /// Players with state 0 (or discarded) stay disconnected; ball and
    /// players take the frame's position, velocity, body, neck, stamina,
    /// effort, recovery and capacity; the referee is in the half the time
    /// belongs to, with no goalie holding the ball.
    pub fn new(profile: &Profile, player_types: &[PlayerType], frame: &Frame, hidden: &[HiddenState; 22]) -> Result<Self, EngineError> {
        let mut world = World::new(profile.clone(), 0)?;
        if !player_types.is_empty() {
            world.player_types = player_types.to_vec();
        }
        world.time = frame.time;
        world.stoppage = frame.stoppage;
        world.play_mode = frame.play_mode;
        world.score = frame.score;
        world.penalty_score = frame.penalty_score;
        world.ball.pos = frame.ball.pos;
        world.ball.vel = frame.ball.vel;
        world.referee.prev_ball = frame.ball.pos;
        world.referee.half = 1;
        while half_end(&world, world.referee.half).is_some_and(|end| end <= frame.time) && world.referee.half < 64 {
            world.referee.half += 1;
        }
        let n_types = world.player_types.len();
        for (p, (s, h)) in world.players.iter_mut().zip(frame.players.iter().zip(hidden)) {
            p.enabled = s.is_enabled();
            if !p.enabled {
                continue;
            }
            p.goalie = s.is_goalie();
            p.player_type = (s.player_type as usize).min(n_types.saturating_sub(1));
            p.state = s.state & state::PERSISTENT;
            if h.tackle_cycles > 0 {
                p.state |= s.state & (state::TACKLE | state::TACKLE_FAULT);
            }
            if h.foul_cycles > 0 {
                p.state |= s.state & state::FOUL_CHARGED;
            }
            p.pos = s.pos;
            p.vel = s.vel;
            p.body = normalize_angle(s.body.to_radians());
            p.neck = s.neck.to_radians();
            p.stamina = s.stamina;
            p.effort = s.effort;
            p.recovery = s.recovery;
            p.capacity = s.capacity.unwrap_or(-1.0);
            p.counters = s.counters;
            p.view_width = s.view_width;
            p.view_quality = s.view_quality;
            p.yellow_card = s.has(state::YELLOW_CARD);
            p.red_card = s.has(state::RED_CARD);
            p.tackle_cycles = h.tackle_cycles;
            p.foul_cycles = h.foul_cycles;
            p.catch_ban = h.catch_ban;
        }
        Ok(ReplayStart { world })
    }

    /// The player who touched the ball last (kick, tackle, catch or
    /// collision) before the frame: the referee's choice between a corner
    /// kick and a goal kick, or whose kick-in it is, depends on it.
    pub fn set_last_touch(&mut self, player: Option<PlayerId>) {
        self.world.referee.last_touch = player;
    }

    /// The world as set from the frame.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// Steps `draws` copies of the start world with `commands` (l1..l11,
    /// r1..r11), each with its own generator (`seed`, then the draw's index)
    /// and its own draw of the printed rounding (a velocity component printed
    /// as 0 stays 0: decayed velocities sit far below half a printed unit),
    /// and hands each stepped world
    /// to `each` with the draw's index. `scratch` is reused between calls.
    pub fn step_draws(
        &self,
        commands: &[ClientCommand; 22],
        draws: usize,
        seed: u64,
        rounding: Rounding,
        scratch: &mut Option<World>,
        mut each: impl FnMut(usize, &World),
    ) {
        let mut seeds = Rng::new(seed);
        for k in 0..draws {
            let world = match scratch {
                Some(w) => {
                    w.clone_from(&self.world);
                    w
                }
                None => scratch.insert(self.world.clone()),
            };
            world.rng = seeds.fork(k as u64);
            jitter(world, rounding);
            crate::step(world, commands, &mut ());
            each(k, world);
        }
    }
}

fn shift(rng: &mut Rng, v: &mut Vec2, half: f64) {
    if half > 0.0 {
        v.x += rng.uniform(-half, half);
        v.y += rng.uniform(-half, half);
    }
}

/// A velocity's rounding, except for components printed as 0: those are
/// kept at 0. Velocities decay geometrically (a player's by 0.4 a cycle), so
/// one printed as 0 is almost always far below half the printed unit, not
/// spread uniformly within it (a uniform draw there makes standing players
/// drift by up to half a unit a cycle, which the real logs do not show).
fn shift_velocity(rng: &mut Rng, v: &mut Vec2, half: f64) {
    if half > 0.0 {
        if v.x != 0.0 {
            v.x += rng.uniform(-half, half);
        }
        if v.y != 0.0 {
            v.y += rng.uniform(-half, half);
        }
    }
}

fn jitter(world: &mut World, r: Rounding) {
    let rng = &mut world.rng;
    shift(rng, &mut world.ball.pos, r.pos);
    shift_velocity(rng, &mut world.ball.vel, r.vel);
    world.referee.prev_ball = world.ball.pos;
    for p in world.players.iter_mut().filter(|p| p.enabled) {
        shift(rng, &mut p.pos, r.pos);
        shift_velocity(rng, &mut p.vel, r.vel);
        if r.angle > 0.0 {
            p.body = normalize_angle(p.body + rng.uniform(-r.angle, r.angle).to_radians());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use goalmine_core::{BodyCommand, PlayMode, Side};

    fn start_frame() -> (Profile, World, Frame) {
        let profile = Profile::v19();
        let mut world = World::new(profile.clone(), 7).unwrap();
        world.connect_all();
        crate::trainer::change_mode(&mut world, PlayMode::PlayOn, &mut ());
        let f = world.to_frame();
        (profile, world, f)
    }

    #[test]
    fn the_world_takes_every_printed_field_of_the_frame() {
        let (profile, world, mut f) = start_frame();
        f.players[3].stamina = 5321.5;
        f.players[3].vel = Vec2::new(0.3, -0.2);
        f.ball.vel = Vec2::new(1.5, 0.5);
        let start = ReplayStart::new(&profile, &world.player_types, &f, &[HiddenState::default(); 22]).unwrap();
        let back = start.world().to_frame();
        assert_eq!(back.ball, f.ball);
        for (a, b) in back.players.iter().zip(&f.players) {
            assert_eq!((a.pos, a.vel, a.stamina, a.effort, a.recovery, a.capacity), (b.pos, b.vel, b.stamina, b.effort, b.recovery, b.capacity));
            assert!((a.body - b.body).abs() < 1e-9 && (a.neck - b.neck).abs() < 1e-9);
        }
    }

    #[test]
    fn draws_differ_by_noise_and_replay_from_the_same_seed() {
        let (profile, world, mut f) = start_frame();
        let id = PlayerId::new(Side::Left, 5);
        f.players[id.index()].vel = Vec2::new(0.5, 0.0);
        let start = ReplayStart::new(&profile, &world.player_types, &f, &[HiddenState::default(); 22]).unwrap();
        let mut commands = [ClientCommand::NONE; 22];
        commands[id.index()] = ClientCommand::body(BodyCommand::Dash { power: 100.0, dir: 0.0 });
        let run = |seed| {
            let mut xs = Vec::new();
            start.step_draws(&commands, 20, seed, Rounding::none(), &mut None, |_, w| xs.push(w.player(id).pos.y));
            xs
        };
        let a = run(1);
        assert_eq!(a, run(1));
        assert!(a.iter().any(|&y| (y - a[0]).abs() > 1e-6), "player noise spreads the draws: {a:?}");
        // The noise of a dash is bounded by player_rand times the speed.
        let bound = profile.server.player_rand * (0.5 + profile.server.player_accel_max);
        let y0 = f.players[id.index()].pos.y;
        assert!(a.iter().all(|&y| (y - y0).abs() <= bound + 1e-9));
    }

    #[test]
    fn a_frozen_tackler_ignores_its_commands() {
        let (profile, world, f) = start_frame();
        let id = PlayerId::new(Side::Right, 7);
        let mut hidden = [HiddenState::default(); 22];
        hidden[id.index()].tackle_cycles = 4;
        let start = ReplayStart::new(&profile, &world.player_types, &f, &hidden).unwrap();
        let mut commands = [ClientCommand::NONE; 22];
        commands[id.index()] = ClientCommand::body(BodyCommand::Dash { power: 100.0, dir: 0.0 });
        start.step_draws(&commands, 3, 5, Rounding::none(), &mut None, |_, w| {
            assert_eq!(w.player(id).pos, f.player(id).pos);
        });
    }
}
