//! goalmine-team: the base team and its shoot policies.
//!
//! A [`Team`] drives the eleven players of one side. Each player decides from
//! its fullstate [`Observation`] only and answers with one
//! [`ClientCommand`], exactly as an rcssserver client would.
//!
//! * [`ShootPolicy`]: the only thing two otherwise identical teams of the
//!   paper's experiment differ in. A player asks it whenever it can kick;
//!   a [`ShotPlan`] it returns is executed by the player's kick skill.
//! * [`Preset`]: skill parameters plus a shoot policy, weakest to strongest.
//! * [`ShotIntent`]: the ground truth of intent, noted each time a player
//!   kicks to shoot, so shot detection in logs can be measured against it.
//! * Building blocks other policies may use: [`kick`] (the kick power rate
//!   model, one- and two-kick plans) and [`reach`] (reach cycles by the
//!   dash/turn model, interception of a rolling ball).
//! * Model policies: [`PaperPolicy`] (the paper's section IV) and
//!   [`KokPolicy`] (Kok et al.'s baseline), built from a model file;
//!   [`policy_from_str`] parses `paper:PATH?p_min=0.7`, [`PolicySource`]
//!   loads a model once for many matches.

mod field;
mod formation;
mod goalie;
pub mod kick;
mod motion;
mod policy;
mod policy_kok;
mod policy_paper;
mod policy_source;
mod preset;
pub mod reach;
mod setplay;
mod situation;
mod tackle;
mod team;

pub use policy::{NaivePolicy, PolicyError, ReachPolicy, ShootPolicy, ShotPlan};
pub use policy_kok::{check_kok_model, kok_decision, KokOptions, KokPolicy, KOK_DEFAULT_THRESHOLD};
pub use policy_paper::{
    check_width, goal_targets, load_bound_model, paper_decision, paper_view, refit_sigma, PaperOptions, PaperPolicy, PaperView, ShotDecision, SigmaChoice,
    TargetScan, TargetView, MAX_POINTS, REFIT_SEED, REFIT_TRIALS,
};
pub use policy_source::{policy_from_str, PolicySource, POLICY_NAMES};
pub use preset::{preset, preset_names, presets, PolicySpec, Preset, Skill};
pub use team::{ShotIntent, Team, TeamStats};

pub use goalmine_core::ClientCommand;
pub use goalmine_engine::Observation;
