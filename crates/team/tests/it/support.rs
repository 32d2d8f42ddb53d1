//! A tiny local loop over the engine for the team's tests (the real match
//! runner is `goalmine-play`).

use goalmine_core::{ClientCommand, Frame, PlayMode, PlayerId, Profile, Side, Vec2};
use goalmine_engine::{step, trainer, Event, EventSink, Observation, RefereeCall, World};
use goalmine_team::Team;

pub fn pid(side: Side, unum: u8) -> PlayerId {
    PlayerId::new(side, unum)
}

/// A profile without any noise: deterministic physics.
pub fn quiet(mut p: Profile) -> Profile {
    p.server.ball_rand = 0.0;
    p.server.player_rand = 0.0;
    p.server.kick_rand = 0.0;
    p
}

/// A world in play_on with only the given players (unum 1 = goalie), facing `body`.
pub fn world_with(profile: Profile, players: &[(PlayerId, Vec2, f64)]) -> World {
    let mut w = World::new(profile, 7).unwrap();
    for &(id, pos, body) in players {
        w.connect(id, id.unum == 1);
        trainer::place_player(&mut w, id, pos, Vec2::ZERO, body);
    }
    trainer::place_ball(&mut w, Vec2::new(0.0, -33.0), Vec2::ZERO);
    trainer::change_mode(&mut w, PlayMode::PlayOn, &mut ());
    w
}

/// The frame a client sees now.
pub fn frame_of(w: &World) -> Frame {
    w.to_frame()
}

/// What a match (or a test loop) recorded.
#[derive(Debug, Default, Clone)]
pub struct Tally {
    pub goals: [u32; 2],
    pub catches: [u32; 2],
    pub kicks: [u32; 2],
    /// Tackle commands that won the ball, per side.
    pub tackles: [u32; 2],
    /// Tackle commands sent as intentional fouls (`(tackle DIR on)`), per side.
    pub foul_tackles: [u32; 2],
    /// Every tackle command, per side.
    pub tackle_attempts: [u32; 2],
    pub modes: Vec<PlayMode>,
}

impl Tally {
    pub fn count(&self, pred: impl Fn(PlayMode) -> bool) -> usize {
        self.modes.iter().filter(|&&m| pred(m)).count()
    }
}

impl EventSink for Tally {
    fn event(&mut self, _t: u32, _s: u32, e: &Event) {
        match *e {
            Event::Goal { side } => self.goals[side.index()] += 1,
            Event::Catch { player, success: true, .. } => self.catches[player.side.index()] += 1,
            Event::Kick { player, .. } => self.kicks[player.side.index()] += 1,
            Event::Tackle { player, success, foul } => {
                self.tackles[player.side.index()] += success as u32;
                self.foul_tackles[player.side.index()] += foul as u32;
                self.tackle_attempts[player.side.index()] += 1;
            }
            Event::Referee(RefereeCall::PlayMode(m, _)) => self.modes.push(m),
            _ => {}
        }
    }
}

/// One cycle: every connected player of the given teams acts on the frame.
pub fn cycle(w: &mut World, frame: &mut Frame, teams: &mut [&mut Team], tally: &mut Tally) {
    w.write_frame(frame);
    let mut commands = [ClientCommand::NONE; 22];
    for (i, c) in commands.iter_mut().enumerate() {
        if !w.players[i].enabled {
            continue;
        }
        let me = PlayerId::from_index(i);
        if let Some(team) = teams.iter_mut().find(|t| t.side() == me.side) {
            let obs = Observation { frame, me, profile: &w.profile, player_types: &w.player_types };
            *c = team.act(&obs);
        }
    }
    step(w, &commands, tally);
}

/// A full match: 22 players, the trainer starts each half after a few
/// cycles of line-up. Also returns, per player, the longest run of cycles
/// in play_on during which it did not move at all.
pub fn play_match(left: &mut Team, right: &mut Team, profile: Profile, seed: u64) -> (World, Tally, u32) {
    let mut w = World::new(profile, seed).unwrap();
    w.connect_all();
    let mut frame = Frame::empty();
    let mut tally = Tally::default();
    let mut waited = 0;
    let mut still = [0u32; 22];
    let mut longest_still = 0;
    let mut last_pos = [Vec2::ZERO; 22];
    let mut steps = 0;
    while w.play_mode != PlayMode::TimeOver && steps < 20_000 {
        if w.play_mode == PlayMode::BeforeKickOff {
            waited += 1;
            if waited > 5 {
                trainer::start(&mut w, &mut tally);
                waited = 0;
            }
        }
        cycle(&mut w, &mut frame, &mut [&mut *left, &mut *right], &mut tally);
        steps += 1;
        for i in 0..22 {
            let p = w.players[i].pos;
            if w.play_mode == PlayMode::PlayOn && p.dist(last_pos[i]) < 1e-9 {
                still[i] += 1;
                longest_still = longest_still.max(still[i]);
            } else {
                still[i] = 0;
            }
            last_pos[i] = p;
        }
    }
    (w, tally, longest_still)
}
