//! Engine errors.

/// What the engine refuses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EngineError {
    #[error(transparent)]
    Param(#[from] goalmine_core::ParamError),
    #[error("player type {type_id} does not exist: the server has {available} types")]
    NoSuchPlayerType { type_id: usize, available: usize },
    #[error("player type {type_id} is already used by pt_max = {pt_max} players of this team")]
    PlayerTypeTaken { type_id: usize, pt_max: usize },
}

impl EngineError {
    /// A stable slug naming the kind of error.
    pub fn kind(&self) -> &'static str {
        match self {
            EngineError::Param(e) => e.kind(),
            EngineError::NoSuchPlayerType { .. } => "no_such_player_type",
            EngineError::PlayerTypeTaken { .. } => "player_type_taken",
        }
    }
}
