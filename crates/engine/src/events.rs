//! What the engine tells the outside world: events as they happen and one
//! frame per step. The engine knows nothing of shots or features.

use crate::world::World;
use goalmine_core::{PlayMode, PlayerId, Side, Vec2};

/// A referee call, as the rcl records it (`(referee goal_l_1)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RefereeCall {
    /// A play mode change; goals carry the scorer's new total.
    PlayMode(PlayMode, Option<u32>),
    GoalieCatch(Side),
    YellowCard(PlayerId),
    RedCard(PlayerId),
    HalfTime,
    TimeUp,
    /// Normal time is over and extra time would follow, but a team is missing.
    TimeUpWithoutATeam,
    TimeExtended,
    /// The goal a penalty shoot-out uses (the goal of this side).
    PenaltyOnField(Side),
    PenaltyWinner(Side),
    PenaltyDraw,
}

impl std::fmt::Display for RefereeCall {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RefereeCall::PlayMode(m, Some(n)) => write!(f, "{}_{}", m.name(), n),
            RefereeCall::PlayMode(m, None) => f.write_str(m.name()),
            RefereeCall::GoalieCatch(s) => write!(f, "goalie_catch_ball_{}", s.letter()),
            RefereeCall::YellowCard(p) => write!(f, "yellow_card_{}_{}", p.side.letter(), p.unum),
            RefereeCall::RedCard(p) => write!(f, "red_card_{}_{}", p.side.letter(), p.unum),
            RefereeCall::HalfTime => f.write_str("half_time"),
            RefereeCall::TimeUp => f.write_str("time_up"),
            RefereeCall::TimeUpWithoutATeam => f.write_str("time_up_without_a_team"),
            RefereeCall::TimeExtended => f.write_str("time_extended"),
            RefereeCall::PenaltyOnField(s) => write!(f, "penalty_onfield_{}", s.letter()),
            RefereeCall::PenaltyWinner(s) => write!(f, "penalty_winner_{}", s.letter()),
            RefereeCall::PenaltyDraw => f.write_str("penalty_draw"),
        }
    }
}

/// Something that happened in a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Event {
    /// A successful kick and the acceleration it gave the ball (noise included).
    Kick { player: PlayerId, power: f64, dir: f64, accel: Vec2 },
    /// A kick that failed (ball not kickable, or a mode that forbids kicks).
    KickFault { player: PlayerId },
    Tackle { player: PlayerId, success: bool, foul: bool },
    /// A catch attempt; `success` false with `punched` true is a v15+ punch.
    Catch { player: PlayerId, success: bool, punched: bool },
    /// A player's body touched the ball (a collision, not a kick).
    BallCollision { player: PlayerId },
    Goal { side: Side },
    Referee(RefereeCall),
    /// A command the server ignores (NaN argument, frozen player, move out of turn).
    CommandIgnored { player: PlayerId },
}

/// Receives events and frames. `()` ignores everything.
pub trait EventSink {
    fn event(&mut self, _time: u32, _stoppage: u32, _event: &Event) {}
    /// Called once at the end of every step, with the world as the log records it.
    fn frame(&mut self, _world: &World) {}
}

impl EventSink for () {}

/// Keeps every event with its time, and every frame.
#[derive(Debug, Default, Clone)]
pub struct Recorder {
    pub events: Vec<(u32, u32, Event)>,
    pub frames: Vec<goalmine_core::Frame>,
    pub keep_frames: bool,
}

impl Recorder {
    pub fn with_frames() -> Self {
        Recorder { keep_frames: true, ..Default::default() }
    }
}

impl EventSink for Recorder {
    fn event(&mut self, time: u32, stoppage: u32, event: &Event) {
        self.events.push((time, stoppage, *event));
    }
    fn frame(&mut self, world: &World) {
        if self.keep_frames {
            self.frames.push(world.to_frame());
        }
    }
}
