//! goalmine's team as rcssserver clients (protocol version 19): eleven
//! players, each with its own UDP socket, playing from `fullstate`.
//!
//! * [`connect_team`]: connect, play until time over, report;
//! * [`parse_message`]: every message a v19 player receives, read without
//!   panicking on any bytes ([`sexp`] is the reader underneath);
//! * [`Fullstate`]: the exact world, and the [`goalmine_core::Frame`] the
//!   team reads from it;
//! * [`command_text`]: a cycle's commands as the server parses them.
//!
//! A `see`-based world model is not built: `see` and player `hear` messages
//! are read and left; a server that sends no fullstate to the team's side is
//! an error that names the option to switch it on.

mod command;
mod error;
mod fullstate;
mod message;
mod session;
pub mod sexp;
mod view;

pub use command::{command_count, command_text};
pub use error::{fullstate_param, ClientError};
pub use fullstate::{Fullstate, FullstateHead, FullstatePlayer};
pub use message::{parse_message, play_mode_of, MessageError, RefereeCall, SenseBody, ServerMessage};
pub use session::{connect_team, ConnectOptions, ConnectReport, MAX_DATAGRAM};
pub use view::TeamView;
