//! What can stop a replay.

use goalmine_engine::EngineError;
use goalmine_log::LogError;

#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    #[error(transparent)]
    Log(#[from] LogError),
    #[error(transparent)]
    Engine(#[from] EngineError),
    /// The rcl is of another match: no player line from either team of the
    /// rcg, or commands that match the rcg's counters at no shift of cycles.
    #[error("{rcl}: this command log is not of the match of {rcg}: {reason}")]
    NotThisMatch { rcg: String, rcl: String, reason: String },
    /// The rcl's commands line up with the rcg's command counters only when
    /// shifted by `best_shift` cycles.
    #[error(
        "{rcl}: the cycles do not line up with {rcg}: the body command of only {:.1} % of {compared} player-cycles matches the counter that went up in the game log (expected >= {:.0} %); shifted by {:+} cycles {:.1} % would match",
        agreement * 100.0,
        crate::input::MIN_COMMAND_AGREEMENT * 100.0,
        best_shift.0,
        best_shift.1 * 100.0
    )]
    Misaligned { rcg: String, rcl: String, agreement: f64, compared: usize, best_shift: (i64, f64) },
    /// The rcg has no pair of consecutive frames to replay.
    #[error("{rcg}: no cycle to replay (no two consecutive shows in the replayed play modes)")]
    NothingToReplay { rcg: String },
    /// An override names no server or player-type parameter.
    #[error("no server or player-type parameter is called {name:?}")]
    UnknownParameter { name: String },
    /// A bad parameter value in an override.
    #[error(transparent)]
    Param(#[from] goalmine_core::ParamError),
    /// The progress callback asked to stop.
    #[error("replay cancelled")]
    Cancelled,
}

impl ReplayError {
    /// A stable slug.
    pub fn kind(&self) -> &'static str {
        match self {
            ReplayError::Log(e) => e.kind(),
            ReplayError::Engine(e) => e.kind(),
            ReplayError::NotThisMatch { .. } => "rcl_not_this_match",
            ReplayError::Misaligned { .. } => "rcl_misaligned",
            ReplayError::NothingToReplay { .. } => "nothing_to_replay",
            ReplayError::UnknownParameter { .. } => "unknown_parameter",
            ReplayError::Param(e) => e.kind(),
            ReplayError::Cancelled => "cancelled",
        }
    }
}
