//! Team presets: skill parameters plus a shoot policy, weakest to strongest.

use crate::policy::{NaivePolicy, PolicyError, ReachPolicy, ShootPolicy};
use crate::policy_kok::KokOptions;
use crate::policy_paper::PaperOptions;
use crate::policy_source::PolicySource;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// How well a team plays, apart from how it shoots.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Skill {
    /// Std (deg) of the noise added to the direction of every kick a player
    /// chooses (passes, dribbles, clearances, shots).
    pub decision_noise_deg: f64,
    /// Cycles the players go on believing the ball's old trajectory after it
    /// changes (a kick, a deflection): how late they react.
    pub reaction_cycles: u32,
    /// Probability that a player sends no body command in a cycle of play
    /// (a slow decision).
    pub hesitation: f64,
    /// Cycles by which a pass's receiver must beat every opponent to the
    /// ball; lower is a bigger appetite for risk.
    pub pass_margin: f64,
    /// 0..1: how far (as a share of the sure catch length) the goalie dares
    /// to catch and how hard it dashes to intercept.
    pub goalie_skill: f64,
    /// Share of stamina_max below which players dash only at the power their
    /// recovery sustains, unless the ball is at stake.
    pub stamina_threshold: f64,
}

impl Skill {
    /// A middle-of-the-road team.
    pub fn mid() -> Self {
        Skill {
            decision_noise_deg: 3.0,
            reaction_cycles: 1,
            hesitation: 0.03,
            pass_margin: 1.5,
            goalie_skill: 0.65,
            stamina_threshold: 0.4,
        }
    }
}

impl Default for Skill {
    fn default() -> Self {
        Skill::mid()
    }
}

/// Which shoot policy a preset uses, with its parameters.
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
    /// shot variables; see [`crate::PaperPolicy`].
    Paper {
        model: PathBuf,
        #[serde(default)]
        options: PaperOptions,
    },
    /// Kok et al.'s policy with a Kok LDA model file; see [`crate::KokPolicy`].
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

/// A named team level.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Preset {
    pub name: String,
    pub description: String,
    pub skill: Skill,
    pub shoot: PolicySpec,
}

fn p(name: &str, description: &str, skill: Skill, shoot: PolicySpec) -> Preset {
    Preset { name: name.into(), description: description.into(), skill, shoot }
}

/// Every preset, weakest first.
pub fn presets() -> Vec<Preset> {
    vec![
        p(
            "novice",
            "hesitant, wild kicks, risky passes, a timid goalie; shoots on sight from 24 m",
            Skill {
                decision_noise_deg: 12.0,
                reaction_cycles: 1,
                hesitation: 0.15,
                pass_margin: -0.5,
                goalie_skill: 0.3,
                stamina_threshold: 0.1,
            },
            PolicySpec::Naive { max_distance: 24.0 },
        ),
        p(
            "weak",
            "loose kicks, some hesitation, careless stamina; naive shots from 22 m",
            Skill {
                decision_noise_deg: 7.0,
                reaction_cycles: 1,
                hesitation: 0.07,
                pass_margin: 0.5,
                goalie_skill: 0.45,
                stamina_threshold: 0.2,
            },
            PolicySpec::Naive { max_distance: 22.0 },
        ),
        p(
            "club",
            "a tidy amateur side: some kick noise, fair passing; naive shots from 20 m",
            Skill {
                decision_noise_deg: 5.0,
                reaction_cycles: 1,
                hesitation: 0.06,
                pass_margin: 1.0,
                goalie_skill: 0.55,
                stamina_threshold: 0.3,
            },
            PolicySpec::Naive { max_distance: 20.0 },
        ),
        p(
            "mid",
            "the reference team: small kick noise, safe passes, a good goalie; naive shots from 18 m",
            Skill::mid(),
            PolicySpec::Naive { max_distance: 18.0 },
        ),
        p(
            "mid_reach",
            "the mid team's skills with the reach shoot policy (HELIOS-style, 9 targets, 24 m)",
            Skill::mid(),
            PolicySpec::Reach { targets: 9, max_distance: 24.0, safety: -2.0 },
        ),
        p(
            "strong",
            "quick and precise, patient passing, a sharp goalie; reach shots from 25 m",
            Skill {
                decision_noise_deg: 2.0,
                reaction_cycles: 0,
                hesitation: 0.01,
                pass_margin: 2.0,
                goalie_skill: 0.8,
                stamina_threshold: 0.45,
            },
            PolicySpec::Reach { targets: 11, max_distance: 25.0, safety: -1.5 },
        ),
        p(
            "elite",
            "no hesitation, near-exact kicks, the best goalie, saves stamina; reach shots from 25 m",
            Skill {
                decision_noise_deg: 1.0,
                reaction_cycles: 0,
                hesitation: 0.0,
                pass_margin: 1.5,
                goalie_skill: 0.95,
                stamina_threshold: 0.5,
            },
            PolicySpec::Reach { targets: 15, max_distance: 25.0, safety: -1.0 },
        ),
    ]
}

/// The preset of that name.
pub fn preset(name: &str) -> Option<Preset> {
    presets().into_iter().find(|p| p.name == name)
}

/// The names of every preset, weakest first (for error messages).
pub fn preset_names() -> Vec<String> {
    presets().into_iter().map(|p| p.name).collect()
}
