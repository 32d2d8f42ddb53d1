//! Kok et al.'s scoring policy (Kok, de Boer and Vlassis, "Towards an optimal
//! scoring policy for simulated soccer agents", 2002), the paper's baseline:
//! for each target point, P(score) = P(the ball ends between the posts) x
//! P(the ball passes the goalie); shoot at the best point when that product
//! exceeds a threshold.
//!
//! P(inside posts) is mining's `p_inside_posts` (their eqs., the paper's 6-8),
//! P(passes the goalie) the score of a Kok LDA model file (kind `lda`, trained
//! by `goalmine train --model kok-lda` on their two variables
//! `angle_ball_goalie_target` and `dist_ball_goalie`). The same scan of the
//! goal mouth as the paper's policy ([`crate::PaperPolicy`]) gives the
//! targets, the kicks and the variables.
//!
//! The model: Kok et al.'s discriminant learned whether the goalie
//! intercepts a ball, and so does `goalmine train --model kok-lda`: its label
//! is "the ball passed the goalie" (a goal, or a shot wide of the posts), not
//! "goal", so the product does not count the chance of missing wide twice.

use super::{best_target, PolicyError, ShootPolicy, ShotPlan};
use super::paper::{check_probability, check_scan_options, check_width, load_bound_model, ShotDecision, SigmaChoice, SigmaResolver, TargetScan};
use goalmine_mining::SigmaModel;
use goalmine_core::{PlayerId, Vec2};
use goalmine_engine::Observation;
use goalmine_model::{BoundModel, Kind};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// The default shooting threshold on P(inside posts) x P(passes the goalie).
///
/// NOT taken from Kok et al.'s paper: we could not find their exact number
/// in the material available to us. 0.5 (shoot when a goal is more likely
/// than not) is our documented default, the same cut the paper's policy puts
/// on its model score; change it with `kok:PATH?threshold=...`.
pub const KOK_DEFAULT_THRESHOLD: f64 = 0.5;

/// Options of Kok's policy.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KokOptions {
    /// Target points across the goal mouth (the same 15 as the paper's policy).
    pub points: usize,
    /// Shoot when the best P(inside posts) x P(passes the goalie) exceeds this.
    pub threshold: f64,
    pub sigma: SigmaChoice,
    /// No evaluation beyond this distance of the ball from the goal centre (m).
    pub max_distance: f64,
}

impl Default for KokOptions {
    fn default() -> Self {
        KokOptions { points: 15, threshold: KOK_DEFAULT_THRESHOLD, sigma: SigmaChoice::Kok, max_distance: 35.0 }
    }
}

impl KokOptions {
    pub fn validate(&self) -> Result<(), PolicyError> {
        check_scan_options("kok policy", self.points, self.max_distance)?;
        check_probability("kok policy", "threshold", self.threshold)
    }
}

/// Kok et al.'s policy around a Kok LDA model.
#[derive(Debug, Clone)]
pub struct KokPolicy {
    model: Arc<BoundModel>,
    options: KokOptions,
    sigma: SigmaResolver,
    scan: TargetScan,
}

/// Refuses a model that is not Kok's LDA.
pub fn check_kok_model(model: &BoundModel, origin: &str) -> Result<(), PolicyError> {
    let m = model.model();
    if m.kind() != Kind::Lda {
        return Err(PolicyError(format!(
            "kok policy needs a Kok LDA model (kind lda, from `goalmine train --model kok-lda`); {origin} is a {} model",
            m.kind().name()
        )));
    }
    Ok(())
}

impl KokPolicy {
    /// A policy around an already loaded LDA model (load once, share between matches).
    pub fn new(model: Arc<BoundModel>, options: KokOptions) -> Result<Self, PolicyError> {
        options.validate()?;
        check_width(&model)?;
        check_kok_model(&model, &format!("model {}", model.model().name()))?;
        Ok(KokPolicy { model, sigma: SigmaResolver::new(options.sigma), scan: TargetScan::new(options.points)?, options })
    }

    /// Loads the LDA model file at `path`.
    pub fn from_file(path: &Path, options: KokOptions) -> Result<Self, PolicyError> {
        let model = load_bound_model(path)?;
        check_kok_model(&model, &format!("model file {}", path.display()))?;
        KokPolicy::new(model, options)
    }

    pub fn options(&self) -> &KokOptions {
        &self.options
    }

    /// Every target with (P(inside posts), P(passes the goalie), product), for tests and reports.
    pub fn evaluate(&mut self, obs: &Observation<'_>, shooter: PlayerId) -> Vec<(Vec2, f64, f64, f64)> {
        let sigma = self.sigma.get(obs.profile);
        if !self.scan.scan(obs, shooter, sigma, self.options.points, self.options.max_distance) {
            return Vec::new();
        }
        (0..self.scan.targets.len())
            .map(|i| {
                let p = self.scan.p_inside(i);
                let g = self.model.score(&self.scan.features[i]);
                (self.scan.targets[i], p, g, p * g)
            })
            .collect()
    }
}

impl ShootPolicy for KokPolicy {
    fn name(&self) -> &str {
        "kok"
    }

    fn decide(&mut self, obs: &Observation<'_>, shooter: PlayerId) -> Option<ShotPlan> {
        let sigma = self.sigma.get(obs.profile);
        kok_decision(&self.model, &self.options, sigma, &mut self.scan, obs, shooter)?.plan()
    }
}

/// Kok et al.'s decision for `shooter`: scan the goal mouth, take the target
/// with the largest P(inside posts) x P(passes the goalie) (`model`, a Kok
/// LDA: see [`check_kok_model`]); it shoots if that product exceeds
/// `threshold`. None when no target is left (the ball beyond `max_distance`,
/// the shooter's type unknown, no kick reaches the goal line).
pub fn kok_decision(
    model: &BoundModel,
    o: &KokOptions,
    sigma: SigmaModel,
    scan: &mut TargetScan,
    obs: &Observation<'_>,
    shooter: PlayerId,
) -> Option<ShotDecision> {
    if !scan.scan(obs, shooter, sigma, o.points, o.max_distance) {
        return None;
    }
    let filled: &TargetScan = scan;
    let (i, product) = best_target(filled, |p| p > 0.0, |i| filled.p_inside(i) * model.score(&filled.features[i]))?;
    let score = model.score(&filled.features[i]);
    Some(filled.decision(i, score, product, product > o.threshold))
}
