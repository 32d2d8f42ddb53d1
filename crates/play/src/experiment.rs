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
use crate::runner::{play_match, MatchObserver};
use goalmine_core::{Frame, PlayMode, Profile, Side};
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
    /// A's shots caught by B's goalie: shots whose next touch by anyone
    /// was a successful catch of the opposing goalie (`caught_b` likewise).
    pub caught_a: u32,
    pub caught_b: u32,
    /// Game time at the end (6000 for a full v19 match).
    pub cycles: u32,
    /// Penalty shoot-out goals (A, B), when the profile has one and it was played.
    pub penalties: Option<(u32, u32)>,
    /// The referee called time over (false only if the runner's safety limit stopped the match).
    pub finished: bool,
}

/// Counts the shots each side's goalie-opponent caught: after a shot intent,
/// the first frame in which a player touches the ball (kick, tackle, catch,
/// collision) or play stops settles it; a catch by the opposing goalie
/// counts as caught. Each side has at most one shot in flight: a new intent
/// of the same side means its previous shot is over (the ball came back to
/// that side's foot), not caught; the two sides' shots settle independently.
#[derive(Debug, Default)]
struct CatchCounter {
    /// The unsettled shot of each side (left, right).
    open: [Option<ShotIntent>; 2],
    caught: [u32; 2],
}

/// What a frame does to a shot in flight.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Settled {
    Open,
    Caught,
    NotCaught,
}

impl CatchCounter {
    fn settle(shot: &ShotIntent, frame: &Frame) -> Settled {
        // The frame of `shot.time + 1` shows the shot's own kick.
        if frame.time <= shot.time {
            return Settled::Open;
        }
        let keeper = shot.shooter.side.opponent();
        let mut settled = frame.play_mode != PlayMode::PlayOn;
        for p in &frame.players {
            if !p.is_enabled() {
                continue;
            }
            if p.side == keeper && p.is_goalie() && p.caught() {
                return Settled::Caught;
            }
            let own_kick = p.id() == shot.shooter && frame.time == shot.time + 1 && frame.stoppage == 0;
            let touched =
                p.kicked() || p.caught() || p.has(goalmine_core::state::TACKLE) || p.has(goalmine_core::state::BALL_COLLIDE);
            if touched && !own_kick {
                settled = true;
            }
        }
        if settled {
            Settled::NotCaught
        } else {
            Settled::Open
        }
    }
}

impl MatchObserver for CatchCounter {
    fn intent(&mut self, intent: &ShotIntent) {
        // Replacing the side's open shot settles it as not caught.
        self.open[intent.shooter.side.index()] = Some(*intent);
    }

    fn frame(&mut self, frame: &Frame) {
        for side in 0..2 {
            let Some(shot) = self.open[side] else { continue };
            match CatchCounter::settle(&shot, frame) {
                Settled::Open => {}
                Settled::Caught => {
                    self.caught[side] += 1;
                    self.open[side] = None;
                }
                Settled::NotCaught => self.open[side] = None,
            }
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
    let mut counter = CatchCounter::default();
    let r = play_match(&mc, left, right, &mut counter)?;
    let (a, b) = (m.a_side.index(), m.a_side.opponent().index());
    Ok(ExperimentRow {
        pair: m.pair,
        seed: m.seed,
        a_side: m.a_side,
        goals_a: r.score[a],
        goals_b: r.score[b],
        kicks_a: r.stats[a].shots,
        kicks_b: r.stats[b].shots,
        caught_a: counter.caught[a],
        caught_b: counter.caught[b],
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
    use goalmine_core::{state, PlayerId, Vec2};

    fn intent(time: u32, side: Side, unum: u8) -> ShotIntent {
        ShotIntent { time, shooter: PlayerId::new(side, unum), target: Vec2::new(side.sign() * 52.5, 0.0), speed: 2.7 }
    }

    /// A play-on frame at `time`: both goalies (unum 1) and two field players
    /// per side connected, `touches` having the given state bits.
    fn frame(time: u32, touches: &[(Side, u8, u32)]) -> Frame {
        let mut f = Frame::empty();
        f.time = time;
        f.play_mode = PlayMode::PlayOn;
        for side in [Side::Left, Side::Right] {
            for unum in [1, 9, 10] {
                let p = &mut f.players[PlayerId::new(side, unum).index()];
                p.state = state::STAND | if unum == 1 { state::GOALIE } else { 0 };
            }
        }
        for &(side, unum, bits) in touches {
            f.players[PlayerId::new(side, unum).index()].state |= bits;
        }
        f
    }

    /// Feeds (intents reported before the frame, frame) steps to a counter.
    fn count(steps: &[(Vec<ShotIntent>, Frame)]) -> [u32; 2] {
        let mut c = CatchCounter::default();
        for (intents, f) in steps {
            for i in intents {
                c.intent(i);
            }
            c.frame(f);
        }
        c.caught
    }

    #[test]
    fn each_shot_is_settled_by_the_first_touch_after_it() {
        use Side::{Left as L, Right as R};
        let caught = count(&[
            // l9 shoots at 10 (its kick shows at 11), r1 catches at 14: caught.
            (vec![intent(10, L, 9)], frame(11, &[(L, 9, state::KICK)])),
            (vec![], frame(12, &[])),
            (vec![], frame(14, &[(R, 1, state::CATCH)])),
            // l9 shoots at 20, r9 blocks it at 22, then r1 catches at 23: not caught.
            (vec![intent(20, L, 9)], frame(21, &[(L, 9, state::KICK)])),
            (vec![], frame(22, &[(R, 9, state::BALL_COLLIDE)])),
            (vec![], frame(23, &[(R, 1, state::CATCH)])),
            // l9 shoots at 30 and, before anything touches the ball, l10 shoots
            // at 31 (a second intent of the side: the first is over, not
            // caught); r1 then catches the second: one catch, not two.
            (vec![intent(30, L, 9)], frame(31, &[(L, 9, state::KICK)])),
            (vec![intent(31, L, 10)], frame(32, &[(L, 10, state::KICK)])),
            (vec![], frame(33, &[(R, 1, state::CATCH)])),
            // r10 shoots at 40 while l9's shot of 39 is in flight: the l shot
            // is settled by r10's kick (not caught), the r shot stays open,
            // and l1's catch at 42 counts for the right side.
            (vec![intent(39, L, 9)], frame(40, &[(L, 9, state::KICK)])),
            (vec![intent(40, R, 10)], frame(41, &[(R, 10, state::KICK)])),
            (vec![], frame(42, &[(L, 1, state::CATCH)])),
            // A failed catch settles nothing as caught; play stopping does settle.
            (vec![intent(50, R, 9)], frame(51, &[(R, 9, state::KICK)])),
            (vec![], frame(52, &[(L, 1, state::CATCH | state::CATCH_FAULT)])),
            (vec![], Frame { play_mode: PlayMode::GoalKickL, ..frame(53, &[]) }),
            (vec![], frame(60, &[(L, 1, state::CATCH)])),
            // l9 shoots at 70; r9 tries a shot of its own at 72 (its kick
            // fails) in the step r1 catches l9's shot: caught, for the left
            // (a right intent does not drop the left shot in flight).
            (vec![intent(70, L, 9)], frame(71, &[(L, 9, state::KICK)])),
            (vec![intent(72, R, 9)], frame(73, &[(R, 9, state::KICK | state::KICK_FAULT), (R, 1, state::CATCH)])),
            (vec![], frame(74, &[(L, 1, state::CATCH)])),
        ]);
        assert_eq!(caught, [3, 1], "left's shots caught by r1, right's by l1");
    }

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
