use goalmine_core::{BodyCommand, ClientCommand, PlayMode, PlayerId, Profile, Side, Vec2};
use goalmine_engine::{step, trainer, Recorder, World};

pub const L: Side = Side::Left;
pub const R: Side = Side::Right;

pub fn pid(side: Side, unum: u8) -> PlayerId {
    PlayerId::new(side, unum)
}

/// A profile without any noise: deterministic physics to 1e-9.
pub fn quiet(mut p: Profile) -> Profile {
    p.server.ball_rand = 0.0;
    p.server.player_rand = 0.0;
    p.server.kick_rand = 0.0;
    p
}

/// A world in play_on with only the given players connected (unum 1 = goalie),
/// placed at the given positions, facing `body` degrees.
pub fn world_with(profile: Profile, players: &[(PlayerId, Vec2, f64)]) -> World {
    let mut w = World::new(profile, 7).unwrap();
    for &(id, pos, body) in players {
        w.connect(id, id.unum == 1);
        trainer::place_player(&mut w, id, pos, Vec2::ZERO, body);
    }
    // The ball waits out of everyone's way until a test places it.
    trainer::place_ball(&mut w, Vec2::new(0.0, -33.0), Vec2::ZERO);
    trainer::change_mode(&mut w, PlayMode::PlayOn, &mut ());
    w
}

/// One step in which the listed players send the listed commands.
pub fn step_with(w: &mut World, cmds: &[(PlayerId, BodyCommand)], rec: &mut Recorder) {
    let mut all = [ClientCommand::NONE; 22];
    for &(id, c) in cmds {
        all[id.index()] = ClientCommand::body(c);
    }
    step(w, &all, rec);
}

/// `n` steps without commands.
pub fn idle(w: &mut World, n: usize, rec: &mut Recorder) {
    for _ in 0..n {
        step(w, &[], rec);
    }
}

pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Ball touching the player straight ahead (gap 0) for a player at `pos` facing +x.
pub fn ball_touching(w: &World, pos: Vec2) -> Vec2 {
    pos + Vec2::new(w.player_types[0].player_size + w.profile.server.ball_size, 0.0)
}
