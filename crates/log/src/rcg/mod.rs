//! Game logs (.rcg): the record model, format detection, streaming readers
//! for binary v3, text v4/v5/v6 and JSON, and the text writer.

mod backend;
mod binary_v3;
mod detect;
mod json;
mod reader;
pub(crate) mod text;
mod write;

pub use detect::{detect_format, Format};
pub use backend::ReadOptions;
pub use reader::{read_param_line, read_rcg, read_rcg_with, RcgReader};
pub use write::{show_line, RcgWriter, WriteVersion};

use crate::error::Warning;
use goalmine_core::{Frame, PlayMode, PlayerParams, PlayerType, Profile, Rules, ServerParams};

/// The parameters a log starts with.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Header {
    /// The `server_param` line (unknown names ignored, kept in `server_raw`).
    pub server: ServerParams,
    /// The `player_param` line.
    pub player: PlayerParams,
    /// The `player_type` lines, in file order (id 0 first).
    pub player_types: Vec<PlayerType>,
    /// Every `(name value)` pair of `server_param` as written (text and JSON
    /// logs; empty for v3, whose binary block is only partly decoded).
    pub server_raw: Vec<(String, String)>,
    /// Every pair of `player_param` as written.
    pub player_raw: Vec<(String, String)>,
    /// The server version of a JSON log's `{"version": "19.0.0"}` record
    /// (text and binary logs do not record it).
    pub server_version: Option<String>,
}

impl Header {
    /// The profile these parameters describe: the `server_param` and
    /// `player_param` values, with the rules of the era they belong to
    /// ([`Profile::rules_for`]), named after that era (`v19` or `v11`);
    /// `v19` when the log has no `server_param` line.
    pub fn profile(&self) -> Profile {
        if self.server_raw.is_empty() {
            return Profile::v19();
        }
        let rules = Profile::rules_for(&self.server);
        let name = if rules == Rules::v11() { "v11" } else { "v19" };
        Profile { name: name.into(), server: self.server.clone(), player: self.player.clone(), rules }
    }
}

/// A `team` record: names, score, and penalty counts once a shoot-out started.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct TeamRecord {
    /// Cycle of the record.
    pub time: u32,
    /// [left, right]; `None` for an empty side (`null`).
    pub names: [Option<String>; 2],
    /// Goals [left, right].
    pub score: [u32; 2],
    /// [left score, left misses, right score, right misses] of the shoot-out.
    pub penalty: Option<[u32; 4]>,
}

/// A `msg` record.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Message {
    /// Cycle of the record.
    pub time: u32,
    /// 1 = MSG_BOARD, 2 = LOG_BOARD.
    pub board: u32,
    /// The text between the quotes (inner quotes kept as written).
    pub text: String,
}

/// One record of a game log, in file order.
#[derive(Debug, Clone, PartialEq)]
pub enum Record {
    /// The `server_param` record.
    ServerParam(Box<ServerParams>),
    /// The `player_param` record.
    PlayerParam(Box<PlayerParams>),
    /// One `player_type` record.
    PlayerType(Box<PlayerType>),
    /// A play-mode change at a cycle.
    PlayMode { time: u32, mode: PlayMode },
    /// A team record (names, score).
    Team(TeamRecord),
    /// One show, with play mode, score and stoppage counter filled from the
    /// records before it.
    Show(Box<Frame>),
    /// A message.
    Msg(Message),
}

/// A whole game log in memory (see [`read_rcg`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Rcg {
    /// The format the file was in.
    pub format: Format,
    /// Parameters.
    pub header: Header,
    /// Team names [left, right] of the last team record.
    pub teams: [Option<String>; 2],
    /// Every show, in order.
    pub frames: Vec<Frame>,
    /// Every play-mode change (cycle, mode).
    pub playmodes: Vec<(u32, PlayMode)>,
    /// Every team record, including the tail.
    pub team_changes: Vec<TeamRecord>,
    /// Every message.
    pub messages: Vec<Message>,
    /// Skipped records and truncation notices.
    pub warnings: Vec<Warning>,
}

impl Rcg {
    /// The side a team name plays on (the rcl names players by team).
    pub fn side_of_team(&self, team: &str) -> Option<goalmine_core::Side> {
        if self.teams[0].as_deref() == Some(team) {
            Some(goalmine_core::Side::Left)
        } else if self.teams[1].as_deref() == Some(team) {
            Some(goalmine_core::Side::Right)
        } else {
            None
        }
    }

    /// The last team record's score (the final score of a finished match).
    pub fn final_score(&self) -> Option<[u32; 2]> {
        self.team_changes.last().map(|t| t.score)
    }

    /// Goals counted from `goal_l` / `goal_r` play modes.
    pub fn goals_from_playmodes(&self) -> [u32; 2] {
        let mut g = [0, 0];
        for (_, m) in &self.playmodes {
            match m {
                PlayMode::GoalL => g[0] += 1,
                PlayMode::GoalR => g[1] += 1,
                _ => {}
            }
        }
        g
    }
}
