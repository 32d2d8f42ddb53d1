//! goalmine-play: matches and tournaments.
//!
//! * [`play_match`]: the engine's world with two `goalmine_team::Team`s as
//!   its 22 clients (unum 1 the goalie), halves and kick-offs, statistics
//!   from the engine's events ([`TeamStats`]), the shot intents, and
//!   optionally the rcssserver logs (rcg + rcl, gzip or not);
//! * [`MatchObserver`]: sees every logged frame and every shot intent as
//!   the match runs (`()` = nothing); [`LiveMiner`] mines the shots live
//!   and has the detector judge every intent's fate;
//! * [`play_tournament`]: a round robin on worker threads, deterministic
//!   whatever the number of workers.
//! * [`play_experiment`]: the paper's experiment, two teams of one preset
//!   differing only in their shoot policy, on a paired schedule of seeds.
//! * [`bench_goalie`]: trainer-driven shots at a preset's goalie, each
//!   judged against the physics bound of a save.
//!
//! Seeds: a match seed gives the world's seed and each team's seed
//! ([`MatchSeeds::derive`]); a tournament's base seed gives each match's
//! seed by its index in the schedule ([`match_seed`]).

mod batch;
mod config;
mod error;
mod experiment;
pub mod external;
mod goalie_bench;
mod intent;
mod live;
mod runner;
mod stats;
mod tournament;

pub use config::{LogOptions, MatchConfig, MatchSeeds};
pub use error::MatchError;
pub use intent::{intent_features, planned_velocity};
pub use live::LiveMiner;
pub use goalie_bench::{bench_goalie, trace_goalie_shot, BenchOutcome, BenchShot, DistanceSummary, GoalieBenchConfig, GoalieBenchReport, TraceStep};
pub use experiment::{paired_schedule, play_experiment, ExperimentConfig, ExperimentRow, ScheduledMatch};
pub use runner::{max_steps, play_match, play_preset_match, MatchObserver, MatchResult, MatchStart, KICK_OFF_DELAY};
pub use stats::TeamStats;
pub use tournament::{match_seed, play_tournament, play_tournament_with, schedule, MatchRecord, MatchSpec, TournamentConfig};

pub use goalmine_log::{RecordedFiles, WriteVersion};
pub use goalmine_team::{Preset, ShotIntent, Team};
