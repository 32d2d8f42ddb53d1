//! Shoot policies: the interface, the policies themselves and how they are
//! named and built.
//!
//! * [`ShootPolicy`] and [`ShotPlan`]: what a player asks whenever it can kick.
//! * Model-free policies: [`NaivePolicy`] (`naive`) and [`ReachPolicy`] (`reach`).
//! * Model policies: [`PaperPolicy`] (the paper's section IV, `paper`) and
//!   [`KokPolicy`] (Kok et al.'s baseline, `kok`), built from a model file.
//! * [`PolicySpec`]: a policy as plain data (what presets and experiments
//!   store); [`policy_from_str`] parses one from a command line and
//!   [`PolicySource`] loads its model file once for many matches.

mod kok;
mod naive;
mod paper;
mod parse;
mod reach;
mod source;

pub use kok::{check_kok_model, kok_decision, KokOptions, KokPolicy, KOK_DEFAULT_THRESHOLD};
pub use naive::{NaivePolicy, MIN_OPENING_DEG as NAIVE_MIN_OPENING_DEG};
pub use paper::{
    check_width, goal_targets, load_bound_model, paper_decision, paper_view, refit_sigma, PaperOptions, PaperPolicy, PaperView, ShotDecision, SigmaChoice,
    TargetScan, TargetView, MAX_POINTS, REFIT_SEED, REFIT_TRIALS,
};
pub use parse::{policy_from_str, POLICY_NAMES};
pub use reach::ReachPolicy;
pub use source::PolicySource;

use goalmine_core::{pitch, PlayerId, Vec2};
use goalmine_engine::Observation;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Where to send the ball and how fast (speed of the ball just after the kick, m/cycle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShotPlan {
    /// A point on (or behind) the goal line, in server coordinates.
    pub target: Vec2,
    pub speed: f64,
}

/// Decides whether and where to shoot. Called by a player whenever the
/// ball is kickable for it (`obs.me` is the shooter, `shooter` repeats it
/// for clarity). Policies must not keep match-dependent hidden state that a
/// client could not have; they may keep caches.
pub trait ShootPolicy: Send {
    /// Short name used in reports (`naive`, `reach`, `paper`, `kok`).
    fn name(&self) -> &str;
    fn decide(&mut self, obs: &Observation<'_>, shooter: PlayerId) -> Option<ShotPlan>;
}

/// A policy that cannot be built (bad parameters, a model file that does not fit).
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyError(pub String);

impl std::fmt::Display for PolicyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for PolicyError {}

/// How far inside a post a shot aims (m): the ball's radius plus room for
/// the kick noise, which grows with the distance.
fn post_inset(goal_half_width: f64, distance: f64) -> f64 {
    (0.5 + 0.02 * distance).min(goal_half_width * 0.5)
}

/// The centre of the goal `shooter` attacks.
fn attacked_goal(shooter: PlayerId) -> Vec2 {
    Vec2::new(shooter.side.sign() * pitch::HALF_LENGTH, 0.0)
}

/// The centre of the goal `shooter` attacks, the ball and its distance to
/// that centre; None when the ball is farther than `max_distance` (the range
/// test of the model-free policies).
fn goal_in_range(obs: &Observation<'_>, shooter: PlayerId, max_distance: f64) -> Option<(Vec2, Vec2, f64)> {
    let goal = attacked_goal(shooter);
    let ball = obs.frame.ball.pos;
    let distance = ball.dist(goal);
    if distance > max_distance {
        return None;
    }
    Some((goal, ball, distance))
}

/// The target of a filled scan with the largest `score(i)` among those whose
/// P(inside posts) is known (a kick reaches the goal line that way) and passes
/// `keep`; NaN scores are dropped and the first of equal scores wins. Its
/// index and score. The paper's policy keeps P >= `p_min`, Kok's P > 0.
fn best_target(scan: &TargetScan, keep: impl Fn(f64) -> bool, mut score: impl FnMut(usize) -> f64) -> Option<(usize, f64)> {
    let mut best: Option<(usize, f64)> = None;
    for i in 0..scan.targets.len() {
        let p = scan.p_inside(i);
        if p.is_nan() || !keep(p) {
            continue;
        }
        let s = score(i);
        if !s.is_nan() && best.is_none_or(|b| s > b.1) {
            best = Some((i, s));
        }
    }
    best
}

/// Which shoot policy a team uses, with its parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PolicySpec {
    /// Shoot when within `max_distance` (m) of the goal centre, at the far corner.
    Naive { max_distance: f64 },
    /// HELIOS-style reach test over `targets` points across the mouth; a target
    /// counts as open when every opponent needs more than `safety` cycles
    /// beyond the ball to reach its path.
    Reach {
        targets: usize,
        max_distance: f64,
        #[serde(default = "default_safety")]
        safety: f64,
    },
    /// The paper's policy (section IV) with a model file (any kind) over the
    /// shot variables; see [`PaperPolicy`].
    Paper {
        model: PathBuf,
        #[serde(default)]
        options: PaperOptions,
    },
    /// Kok et al.'s policy with a Kok LDA model file; see [`KokPolicy`].
    Kok {
        model: PathBuf,
        #[serde(default)]
        options: KokOptions,
    },
}

fn default_safety() -> f64 {
    0.0
}

impl PolicySpec {
    /// `naive` with no options on a command line (the `mid` preset's policy).
    pub const NAIVE: PolicySpec = PolicySpec::Naive { max_distance: 16.0 };
    /// `reach` with no options on a command line (the `mid_reach` preset's policy).
    pub const REACH: PolicySpec = PolicySpec::Reach { targets: 9, max_distance: 24.0, safety: 0.0 };

    /// The policy. A model spec (`Paper`, `Kok`) reads its model file here and
    /// panics, naming the file, if it cannot: use [`PolicySpec::try_build`]
    /// (or a [`PolicySource`], which loads the file once for many matches).
    pub fn build(&self) -> Box<dyn ShootPolicy> {
        match *self {
            PolicySpec::Naive { max_distance } => Box::new(NaivePolicy { max_distance }),
            PolicySpec::Reach { targets, max_distance, safety } => {
                Box::new(ReachPolicy::new(targets, max_distance, safety))
            }
            PolicySpec::Paper { .. } | PolicySpec::Kok { .. } => match self.try_build() {
                Ok(p) => p,
                Err(e) => panic!("cannot build the shoot policy: {e}"),
            },
        }
    }

    /// The policy, or why it cannot be built (the error names the model file
    /// and the problem: unreadable, not a model, features that are not shot
    /// variables, a kok policy without an LDA, options out of range).
    pub fn try_build(&self) -> Result<Box<dyn ShootPolicy>, PolicyError> {
        Ok(PolicySource::new(self.clone())?.build())
    }
}
