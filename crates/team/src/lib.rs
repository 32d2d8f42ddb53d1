//! goalmine-team: the base team and its shoot policies.
//!
//! A [`Team`] drives the eleven players of one side. Each player decides from
//! its fullstate [`Observation`] only and answers with one
//! [`ClientCommand`], exactly as an rcssserver client would.
//!
//! * [`ShootPolicy`]: the only thing two otherwise identical teams of the
//!   paper's experiment differ in. A player asks it whenever it can kick;
//!   a [`ShotPlan`] it returns is executed by the player's kick skill.
//! * [`Preset`]: skill parameters plus a shoot policy, weakest to strongest;
//!   the presets are one table of plain data, [`PRESETS`].
//! * [`ShotIntent`]: the ground truth of intent, noted each time a player
//!   kicks to shoot, so shot detection in logs can be measured against it.
//! * Building blocks other policies may use: [`kick`] (the kick power rate
//!   model, one- and two-kick plans) and [`reach`] (reach cycles by the
//!   dash/turn model, interception of a rolling ball).
//! * [`policy`]: the shoot policies, model-free ([`NaivePolicy`],
//!   [`ReachPolicy`]) and model ([`PaperPolicy`], the paper's section IV;
//!   [`KokPolicy`], Kok et al.'s baseline), and [`PolicySpec`], a policy as
//!   data: [`policy_from_str`] parses `paper:PATH?p_min=0.7`,
//!   [`PolicySource`] loads a model once for many matches.

mod field;
mod formation;
mod goalie;
pub mod kick;
mod motion;
pub mod policy;
mod preset;
pub mod reach;
mod setplay;
mod situation;
mod tackle;
mod team;

pub use policy::{
    check_kok_model, check_width, goal_targets, kok_decision, load_bound_model, paper_decision, paper_view, policy_from_str, refit_sigma, KokOptions,
    KokPolicy, NaivePolicy, PaperOptions, PaperPolicy, PaperView, PolicyError, PolicySource, PolicySpec, ReachPolicy, ShootPolicy, ShotDecision, ShotPlan,
    SigmaChoice, TargetScan, TargetView, KOK_DEFAULT_THRESHOLD, MAX_POINTS, POLICY_NAMES, REFIT_SEED, REFIT_TRIALS,
};
pub use preset::{preset, preset_names, presets, Preset, PresetParams, Skill, PRESETS};
pub use team::{ShotIntent, Team, TeamStats};

pub use goalmine_core::ClientCommand;
pub use goalmine_engine::Observation;
