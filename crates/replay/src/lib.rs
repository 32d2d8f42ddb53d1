//! goalmine-replay: one-step fidelity of the engine against rcssserver.
//!
//! Every cycle t of a recorded match (rcg v4-v6 frames with velocities,
//! stamina and angles, plus the rcl's commands of cycle t) is set up in the
//! engine ([`goalmine_engine::replay`]) and stepped `draws` times with
//! different noise: the engine's predictive distribution of frame t+1. Each
//! recorded coordinate of t+1 is placed in it (randomized PIT on the log's
//! printed grid, z score) and the results are pooled by what happened in
//! the cycle ([`Group`]): if the engine is the server, every group's PITs are
//! uniform (KS distance ~ 0, 1 % outside the central 99 %). Quantities the
//! server computes without noise are compared exactly ([`Check`]).
//!
//! * [`load_match`]: reads and pairs an rcg and its rcl (refuses an rcl of
//!   another match or with shifted cycles);
//! * [`replay`] / [`replay_matches`]: the replay, on worker threads;
//! * [`ReplayReport`]: per group and per coordinate, the deterministic checks
//!   and the worst cases.

#![allow(clippy::result_large_err)]

mod error;
pub mod groups;
pub mod input;
pub mod pit;
mod run;
pub mod stats;

pub use error::ReplayError;
pub use groups::Group;
pub use input::{load_match, MatchInput};
pub use run::ReplayOptions;
pub use stats::{Case, Check, CheckReport, GroupReport, Quantity, Summary};

use serde::Serialize;
use std::path::PathBuf;

/// Bins of the PIT histograms.
pub const HISTOGRAM_BINS: usize = 20;

/// One replayed match.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MatchSummary {
    pub name: String,
    /// Cycles replayed.
    pub cycles: usize,
    /// Share of player-cycles where the rcl's body command matches the rcg's counters.
    pub command_agreement: f64,
}

/// The result of a replay.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReplayReport {
    pub matches: Vec<MatchSummary>,
    pub draws: usize,
    pub seed: u64,
    /// Cycles replayed over all matches.
    pub cycles: usize,
    /// Parameters changed against the logs' (name, value).
    pub overrides: Vec<(String, String)>,
    /// Per group (the order of [`Group::ALL`]; empty groups left out).
    pub groups: Vec<GroupReport>,
    /// The deterministic checks.
    pub checks: Vec<CheckReport>,
    /// The most surprising cases over all groups.
    pub worst: Vec<Case>,
    /// Truncation notices and the like, one line each.
    pub warnings: Vec<String>,
}

impl ReplayReport {
    /// The report of one group, by name.
    pub fn group(&self, name: &str) -> Option<&GroupReport> {
        self.groups.iter().find(|g| g.summary.name == name)
    }

    /// The report of one check, by name.
    pub fn check(&self, name: &str) -> Option<&CheckReport> {
        self.checks.iter().find(|c| c.check == name)
    }
}

/// Replays loaded matches.
pub fn replay_matches(
    matches: &[MatchInput],
    opts: &ReplayOptions,
    progress: &(dyn Fn(usize, usize) -> bool + Sync),
) -> Result<ReplayReport, ReplayError> {
    let tally = run::replay_all(matches, opts, progress)?;
    let (groups, checks, worst) = tally.summarize(HISTOGRAM_BINS);
    Ok(ReplayReport {
        matches: matches
            .iter()
            .map(|m| MatchSummary { name: m.name.clone(), cycles: m.cycles.len(), command_agreement: m.command_agreement })
            .collect(),
        draws: opts.draws,
        seed: opts.seed,
        cycles: matches.iter().map(|m| m.cycles.len()).sum(),
        overrides: opts.overrides.clone(),
        groups,
        checks,
        worst,
        warnings: matches.iter().flat_map(|m| m.warnings.iter().cloned()).collect(),
    })
}

/// Reads each (rcg, rcl) pair and replays them together.
pub fn replay(
    pairs: &[(PathBuf, PathBuf)],
    opts: &ReplayOptions,
    progress: &(dyn Fn(usize, usize) -> bool + Sync),
) -> Result<ReplayReport, ReplayError> {
    let matches = pairs.iter().map(|(g, l)| load_match(g, l, opts.all_modes)).collect::<Result<Vec<_>, _>>()?;
    replay_matches(&matches, opts, progress)
}
