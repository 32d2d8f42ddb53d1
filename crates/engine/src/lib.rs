//! goalmine-engine: a match engine faithful to rcssserver's rules and physics
//! (see `shared/spec/rcss-physics.md`).
//!
//! * [`World`]: plain data (ball, 22 players, referee memory, the seeded RNG);
//! * [`step`]: one cycle in rcssserver's order: commands, leg commands, the
//!   move (noise, posts, collisions), the referee, stamina, the frame;
//! * the client boundary: each player sends one [`goalmine_core::ClientCommand`]
//!   per cycle (at most one body command plus turn_neck), seeing the
//!   [`goalmine_core::Frame`] of the last step (fullstate);
//! * [`trainer`]: place ball and players, change the play mode, start;
//! * [`EventSink`]: kicks, catches, tackles, goals, referee calls, frames;
//! * [`lab`]: physics experiments (kick noise).

pub mod client;
pub mod collisions;
pub mod commands;
mod error;
pub mod events;
pub mod lab;
pub mod movement;
pub mod player_types;
pub mod referee;
pub mod replay;
pub mod scripted;
pub mod stamina;
mod step;
pub mod trainer;
pub mod world;

pub use client::{run_cycle, Client, Observation};
pub use error::EngineError;
pub use events::{Event, EventSink, Recorder, RefereeCall};
pub use step::step;
pub use world::{Ball, EngineStats, Player, World};
