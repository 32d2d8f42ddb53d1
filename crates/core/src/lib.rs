//! goalmine-core: the vocabulary every other crate shares.
//!
//! * [`geom`]: `Vec2` and angles in server coordinates;
//! * [`params`]: `ServerParams`, `PlayerParams`, `PlayerType`, `Rules`, `Profile`;
//! * [`pitch`]: the fixed field geometry;
//! * [`PlayMode`], [`Side`], [`PlayerId`];
//! * [`Frame`]: one show record, the one frame type of readers and engine;
//! * [`kinematics`]: noise-free ball and dash motion;
//! * [`math`]: the transcendental functions, the same bits on every machine;
//! * [`Rng`]: the seeded generator that makes matches reproducible.

pub mod command;
pub mod frame;
pub mod geom;
pub mod kinematics;
pub mod math;
pub mod params;
pub mod pitch;
mod playmode;
mod rng;
mod side;

pub use command::{BodyCommand, ClientCommand};
pub use frame::{show_precision, state, BallState, Counters, Frame, PlayerState, ViewQuality};
pub use geom::{normalize_angle, normalize_deg, Vec2};
pub use params::{player_type_of, NoiseModel, OffsideRule, ParamError, PlayerParams, PlayerType, Profile, Rules, ServerParams};
pub use playmode::PlayMode;
pub use rng::Rng;
pub use side::{PlayerId, Side};
