//! The client boundary as an API: each cycle every connected player sees a
//! fullstate observation (the frame of the last step, plus the parameters a
//! client receives at connection) and answers with what an rcssserver client
//! may send: at most one body command plus turn_neck. Nothing else can move
//! the ball or a player (except the [`crate::trainer`]).

use crate::events::EventSink;
use crate::world::World;
use goalmine_core::{ClientCommand, Frame, PlayerId, PlayerType, Profile};

/// What one player knows in a cycle (fullstate: exact positions, no noise).
#[derive(Debug, Clone, Copy)]
pub struct Observation<'a> {
    /// The world as the last step left it (what the game log records).
    pub frame: &'a Frame,
    /// The player receiving it.
    pub me: PlayerId,
    /// `server_param` / `player_param`, sent to every client at connection.
    pub profile: &'a Profile,
    /// `player_type` lines, also sent at connection.
    pub player_types: &'a [PlayerType],
}

/// A player program.
pub trait Client {
    /// Decides this cycle's command from the observation alone.
    fn act(&mut self, obs: &Observation<'_>) -> ClientCommand;
}

/// One cycle: builds the observation frame into `frame` (reused, no
/// allocation), asks each client (indexed l1..l11, r1..r11; `None` = not
/// connected) for its command, and steps the world.
pub fn run_cycle(
    world: &mut World,
    frame: &mut Frame,
    clients: &mut [Option<&mut dyn Client>; 22],
    sink: &mut impl EventSink,
) {
    world.write_frame(frame);
    let mut commands = [ClientCommand::NONE; 22];
    for (i, client) in clients.iter_mut().enumerate() {
        if let Some(c) = client {
            if world.players[i].enabled {
                let obs = Observation { frame, me: PlayerId::from_index(i), profile: &world.profile, player_types: &world.player_types };
                commands[i] = c.act(&obs);
            }
        }
    }
    crate::step(world, &commands, sink);
}

#[cfg(test)]
mod tests {
    use super::*;
    use goalmine_core::{BodyCommand, PlayMode, Vec2};

    /// Dashes towards the ball it sees in the frame.
    struct Chaser;
    impl Client for Chaser {
        fn act(&mut self, obs: &Observation<'_>) -> ClientCommand {
            let me = obs.frame.player(obs.me);
            let to_ball = obs.frame.ball.pos - me.pos;
            let turn = goalmine_core::normalize_deg(to_ball.angle().to_degrees() - me.body);
            ClientCommand::body(if turn.abs() > 5.0 { BodyCommand::Turn { moment: turn } } else { BodyCommand::Dash { power: 100.0, dir: 0.0 } })
        }
    }

    #[test]
    fn clients_act_only_through_commands() {
        let mut w = World::new(Profile::v19(), 1).unwrap();
        let me = PlayerId::new(goalmine_core::Side::Left, 9);
        w.connect(me, false);
        crate::trainer::place_player(&mut w, me, Vec2::new(-10.0, 0.0), Vec2::ZERO, 90.0);
        crate::trainer::place_ball(&mut w, Vec2::new(10.0, 0.0), Vec2::ZERO);
        crate::trainer::change_mode(&mut w, PlayMode::PlayOn, &mut ());
        let mut chaser = Chaser;
        let mut frame = Frame::empty();
        let mut clients: [Option<&mut dyn Client>; 22] = std::array::from_fn(|_| None);
        clients[me.index()] = Some(&mut chaser);
        for _ in 0..30 {
            run_cycle(&mut w, &mut frame, &mut clients, &mut ());
        }
        assert!(w.player(me).pos.dist(w.ball.pos) < 2.0, "the chaser reached the ball: {:?}", w.player(me).pos);
        assert!(w.player(me).counters.turn >= 1 && w.player(me).counters.dash > 10);
    }
}
