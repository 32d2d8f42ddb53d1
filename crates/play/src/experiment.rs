//! The paper's experiment (Oliveira et al., section V): two teams built from
//! the same preset, identical except for their shoot policy, play a fixed
//! schedule of matches on worker threads.
//!
//! The schedule (normally `goalmine.experiment.paired_seeds`) pairs every seed
//! with both sides: team A plays once on the left and once on the right with
//! the same match seed, so the world's luck (player types, noise) and the
//! side cancel. Each match's seeds follow from its schedule entry alone
//! ([`MatchSeeds::derive`]), so the rows do not depend on the number of
//! workers or on the order in which matches finish.

use crate::config::{LogOptions, MatchConfig, MatchSeeds};
use crate::error::MatchError;
use crate::runner::{play_match, MatchObserver, MatchStart};
use goalmine_core::{Frame, Profile, Side};
use goalmine_mining::{DetectorOptions, Fate, Outcome, ShotDetector};
use goalmine_team::{PolicySource, Preset, ShotIntent, Team};

/// One match of the schedule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ScheduledMatch {
    /// The seed pair index (both matches of a pair share `seed`).
    pub pair: u32,
    pub seed: u64,
    /// The side team A plays on.
    pub a_side: Side,
}

/// An experiment: the preset both teams play, the two shoot policies, the schedule.
#[derive(Debug, Clone)]
pub struct ExperimentConfig {
    pub profile: Profile,
    /// Both teams' skills (its own shoot policy is not used).
    pub preset: Preset,
    pub a: PolicySource,
    pub b: PolicySource,
    pub schedule: Vec<ScheduledMatch>,
    /// Threads playing matches at once.
    pub workers: usize,
    /// Writes every match's logs (rcg and rcl) there, e.g. to replay one.
    pub log: Option<LogOptions>,
}

/// What one match gave, from A's and B's points of view.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExperimentRow {
    pub pair: u32,
    pub seed: u64,
    pub a_side: Side,
    pub goals_a: u32,
    pub goals_b: u32,
    /// Kicks to goal: the shot intents of each side's players.
    pub kicks_a: u32,
    pub kicks_b: u32,
    /// A's shots caught by B's goalie: shot intents whose fate, judged by
    /// mining's detector, is a catch (`caught_b` likewise).
    pub caught_a: u32,
    pub caught_b: u32,
    /// Game time at the end (6000 for a full v19 match).
    pub cycles: u32,
    /// Penalty shoot-out goals (A, B), when the profile has one and it was played.
    pub penalties: Option<(u32, u32)>,
    /// The referee called time over (false only if the runner's safety limit stopped the match).
    pub finished: bool,
}

/// Counts the shots each side's goalie-opponent caught: mining's detector
/// follows every shot intent, and those whose fate is a catch count (the
/// first touch after the kick was the opposing goalie's catch; its
/// collisions and fumbles are part of the save).
#[derive(Debug, Default)]
struct CaughtShots {
    detector: Option<ShotDetector>,
}

impl CaughtShots {
    /// Caught shots of the left and the right side.
    fn finish(self) -> [u32; 2] {
        let mut caught = [0; 2];
        for k in self.detector.map(ShotDetector::finish).unwrap_or_default().fates {
            if matches!(k.fate, Fate::Ended { outcome: Outcome::Caught, .. }) {
                caught[k.shooter.side.index()] += 1;
            }
        }
        caught
    }
}

impl MatchObserver for CaughtShots {
    fn start(&mut self, start: &MatchStart<'_>) {
        self.detector = Some(ShotDetector::new(start.profile, DetectorOptions::default()).with_player_types(start.player_types.to_vec()));
    }

    fn intent(&mut self, intent: &ShotIntent) {
        if let Some(d) = self.detector.as_mut() {
            d.follow(intent.shooter);
        }
    }

    fn frame(&mut self, frame: &Frame) {
        if let Some(d) = self.detector.as_mut() {
            d.push(frame);
        }
    }
}

/// Plays one scheduled match.
fn play_scheduled(config: &ExperimentConfig, m: &ScheduledMatch) -> Result<ExperimentRow, MatchError> {
    let seeds = MatchSeeds::derive(m.seed);
    let (left_src, right_src) = match m.a_side {
        Side::Left => (&config.a, &config.b),
        Side::Right => (&config.b, &config.a),
    };
    let mc = MatchConfig::new(config.profile.clone(), m.seed).with_team_names(
        &format!("{}_{}", config.preset.name, left_src.name()),
        &format!("{}_{}", config.preset.name, right_src.name()),
    );
    let mc = match &config.log {
        Some(log) => mc.with_log(log.clone()),
        None => mc,
    };
    let skill = &config.preset.skill;
    let left = Team::with_policy(Side::Left, skill.clone(), left_src.build(), seeds.left);
    let right = Team::with_policy(Side::Right, skill.clone(), right_src.build(), seeds.right);
    let mut counter = CaughtShots::default();
    let r = play_match(&mc, left, right, &mut counter)?;
    let caught = counter.finish();
    let (a, b) = (m.a_side.index(), m.a_side.opponent().index());
    Ok(ExperimentRow {
        pair: m.pair,
        seed: m.seed,
        a_side: m.a_side,
        goals_a: r.score[a],
        goals_b: r.score[b],
        kicks_a: r.stats[a].shots,
        kicks_b: r.stats[b].shots,
        caught_a: caught[a],
        caught_b: caught[b],
        cycles: r.cycles,
        penalties: r.penalty_score.map(|p| (p[a], p[b])),
        finished: r.finished,
    })
}


/// Plays the schedule on `config.workers` threads; rows in schedule order.
/// `progress(done, total)` is called from the worker threads after each
/// match and may return `false` to cancel the matches not yet started
/// ([`MatchError::Cancelled`]). A match that panics gives
/// [`MatchError::Panicked`] with its schedule index and seed.
pub fn play_experiment(
    config: &ExperimentConfig,
    progress: &(dyn Fn(usize, usize) -> bool + Sync),
) -> Result<Vec<ExperimentRow>, MatchError> {
    if config.workers == 0 {
        return Err(MatchError::Zero { what: "workers" });
    }
    if config.schedule.is_empty() {
        return Err(MatchError::Zero { what: "scheduled matches" });
    }
    config.profile.validate()?;
    crate::batch::run_batch(config.schedule.len(), config.workers, progress, |k| {
        let m = &config.schedule[k];
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| play_scheduled(config, m))).unwrap_or_else(|p| {
            let message =
                p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_default();
            Err(MatchError::Panicked { index: k, seed: m.seed, message })
        })
    })
}

/// The paired schedule in Rust, the same as Python's
/// `goalmine.experiment.paired_seeds(n_matches, base_seed)`: pair `i` has
/// seed `splitmix64((base_seed << 32) + i) & (2^63 - 1)`, A on the left first.
/// None when `n_matches` is odd or zero or `base_seed >= 2^31`.
pub fn paired_schedule(n_matches: usize, base_seed: u64) -> Option<Vec<ScheduledMatch>> {
    if n_matches == 0 || !n_matches.is_multiple_of(2) || base_seed >= 1 << 31 {
        return None;
    }
    let mut out = Vec::with_capacity(n_matches);
    for pair in 0..(n_matches / 2) as u32 {
        let seed = splitmix64((base_seed << 32).wrapping_add(u64::from(pair))) & ((1 << 63) - 1);
        out.push(ScheduledMatch { pair, seed, a_side: Side::Left });
        out.push(ScheduledMatch { pair, seed, a_side: Side::Right });
    }
    Some(out)
}

fn splitmix64(state: u64) -> u64 {
    let mut z = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paired_schedule_matches_pythons() {
        // goalmine.experiment.paired_seeds(4, 7): the values printed by Python.
        let s = paired_schedule(4, 7).unwrap();
        assert_eq!((s[0].seed, s[2].seed), (4_384_894_703_901_497_681, 1_891_136_068_850_524_992));
        assert_eq!(s.iter().map(|m| (m.pair, m.a_side)).collect::<Vec<_>>(), [(0, Side::Left), (0, Side::Right), (1, Side::Left), (1, Side::Right)]);
        assert_eq!(s[0].seed, s[1].seed);
        assert_ne!(s[0].seed, s[2].seed);
        assert!(paired_schedule(3, 0).is_none() && paired_schedule(0, 0).is_none() && paired_schedule(2, 1 << 31).is_none());
    }
}
