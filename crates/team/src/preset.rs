//! Team presets: skill parameters plus a shoot policy, weakest to strongest.

use crate::policy::PolicySpec;
use serde::{Deserialize, Serialize};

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
    /// A middle-of-the-road team (the `mid` preset's).
    pub const MID: Skill = Skill {
        decision_noise_deg: 3.0,
        reaction_cycles: 1,
        hesitation: 0.03,
        pass_margin: 1.5,
        goalie_skill: 0.65,
        stamina_threshold: 0.4,
    };

    /// [`Skill::MID`].
    pub fn mid() -> Self {
        Skill::MID
    }
}

impl Default for Skill {
    fn default() -> Self {
        Skill::mid()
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

/// One row of the preset table.
#[derive(Debug, Clone, PartialEq)]
pub struct PresetParams {
    pub name: &'static str,
    pub description: &'static str,
    pub skill: Skill,
    pub shoot: PolicySpec,
}

impl PresetParams {
    pub fn to_preset(&self) -> Preset {
        Preset { name: self.name.into(), description: self.description.into(), skill: self.skill.clone(), shoot: self.shoot.clone() }
    }
}

/// Every preset, weakest first.
pub const PRESETS: &[PresetParams] = &[
    PresetParams {
        name: "novice",
        description: "hesitant, wild kicks, risky passes, a timid goalie; shoots on sight from 24 m",
        skill: Skill {
            decision_noise_deg: 12.0,
            reaction_cycles: 1,
            hesitation: 0.15,
            pass_margin: -0.5,
            goalie_skill: 0.3,
            stamina_threshold: 0.1,
        },
        shoot: PolicySpec::Naive { max_distance: 24.0 },
    },
    PresetParams {
        name: "weak",
        description: "loose kicks, some hesitation, careless stamina; naive shots from 22 m",
        skill: Skill {
            decision_noise_deg: 7.0,
            reaction_cycles: 1,
            hesitation: 0.07,
            pass_margin: 0.5,
            goalie_skill: 0.45,
            stamina_threshold: 0.2,
        },
        shoot: PolicySpec::Naive { max_distance: 22.0 },
    },
    PresetParams {
        name: "club",
        description: "a tidy amateur side: some kick noise, fair passing; naive shots from 20 m",
        skill: Skill {
            decision_noise_deg: 5.0,
            reaction_cycles: 1,
            hesitation: 0.06,
            pass_margin: 1.0,
            goalie_skill: 0.55,
            stamina_threshold: 0.3,
        },
        shoot: PolicySpec::Naive { max_distance: 20.0 },
    },
    PresetParams {
        name: "mid",
        description: "the reference team: small kick noise, safe passes, a good goalie; naive shots from 16 m",
        skill: Skill::MID,
        shoot: PolicySpec::NAIVE,
    },
    PresetParams {
        name: "mid_reach",
        description: "the mid team's skills with the reach shoot policy (HELIOS-style, 9 targets, 24 m)",
        skill: Skill::MID,
        shoot: PolicySpec::REACH,
    },
    PresetParams {
        name: "strong",
        description: "quick and precise, patient passing, a sharp goalie; reach shots from 25 m",
        skill: Skill {
            decision_noise_deg: 2.0,
            reaction_cycles: 0,
            hesitation: 0.01,
            pass_margin: 2.0,
            goalie_skill: 0.8,
            stamina_threshold: 0.45,
        },
        shoot: PolicySpec::Reach { targets: 11, max_distance: 25.0, safety: -0.5 },
    },
    PresetParams {
        name: "elite",
        description: "no hesitation, near-exact kicks, the best goalie, saves stamina; reach shots from 25 m",
        skill: Skill {
            decision_noise_deg: 1.0,
            reaction_cycles: 0,
            hesitation: 0.0,
            pass_margin: 1.5,
            goalie_skill: 0.95,
            stamina_threshold: 0.5,
        },
        shoot: PolicySpec::Reach { targets: 15, max_distance: 25.0, safety: 0.0 },
    },
];

/// Every preset, weakest first.
pub fn presets() -> Vec<Preset> {
    PRESETS.iter().map(PresetParams::to_preset).collect()
}

/// The preset of that name.
pub fn preset(name: &str) -> Option<Preset> {
    PRESETS.iter().find(|p| p.name == name).map(PresetParams::to_preset)
}

/// The names of every preset, weakest first (for error messages).
pub fn preset_names() -> Vec<String> {
    PRESETS.iter().map(|p| p.name.to_string()).collect()
}
