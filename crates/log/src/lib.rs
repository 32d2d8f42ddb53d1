//! goalmine-log: rcssserver game logs (`.rcg`) and command logs (`.rcl`).
//!
//! * [`rcg`]: streaming readers for binary v3, text v4/v5/v6 and JSON
//!   (rcssserver 17-19), all yielding goalmine's [`goalmine_core::Frame`];
//!   [`read_rcg`] for a whole file; [`RcgWriter`] writes text v4/v5/v6.
//! * [`rcl`]: the command log, parsed into player commands and referee calls;
//!   [`RclWriter`].
//! * [`align_kicks`]: which rcl kick command made each rcg kick.
//! * [`log_file_name`]: rcssserver's file naming.
//! * [`LogRecorder`]: records a running match as rcg + rcl, as the server does.
//! * [`LogInfo`]: a summary of a game log (teams, score, goals, kicks...).
//!
//! Gzip is detected by content. Errors are [`LogError`] with a [`Location`];
//! lenient reads turn malformed records into [`Warning`]s.

// `LogError` carries its whole location (path, line, column, offset) and what
// was expected and found: large, but only on the cold error path; the line
// parsers use a small internal error and build a `LogError` once.
#![allow(clippy::result_large_err)]

pub mod align;
pub mod error;
pub mod info;
mod input;
pub mod name;
mod num;
pub mod rcg;
pub mod rcl;
pub mod record;

pub use align::{align_kicks, kick_command_window, BallCommands, KickMatch};
pub use error::{Location, LogError, Warning};
pub use info::{GoalInfo, LogInfo};
pub use input::Source;
pub use name::log_file_name;
pub use record::{LogRecorder, RecordOptions, RecordedFiles};
pub use rcg::{read_param_line, read_rcg, read_rcg_with, Format, Header, Message, Rcg, RcgReader, RcgWriter, ReadOptions, Record, TeamRecord, WriteVersion};
pub use rcl::{read_rcl, read_rcl_with, Rcl, RclEntry, RclEvent, RclReader, RclWriter, Sender, Command};
