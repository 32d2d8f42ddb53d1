//! The paper's shoot policy (Oliveira et al., section IV) and the scan of the
//! goal mouth it shares with Kok et al.'s baseline ([`crate::KokPolicy`]).
//!
//! One decision: the goal mouth is cut into `points` target points; for each,
//! the kick is the strongest one-kick shot the shooter can give towards it;
//! the shot variables of every kick come from mining's
//! [`shot_features_for_kicks`] (the very function that computed the training
//! data: training-serving parity), and Kok's probability that the ball ends
//! between the posts is read from its `p_inside_posts` column (one truth per
//! fact: the policy does not re-implement eqs. 6-8).

use crate::kick::{self, KickState};
use super::{best_target, PolicyError, ShootPolicy, ShotPlan};
use goalmine_core::{pitch, PlayerId, Profile, ServerParams, Vec2};
use goalmine_engine::Observation;
use goalmine_mining::{shot_features_for_kicks, Features, ShotContext, SigmaModel, FEATURE_NAMES, N_FEATURES};
use goalmine_model::{BoundModel, Model};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// How sigma(d), the lateral spread of a kicked ball in Kok's P(inside posts), is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SigmaChoice {
    /// Kok et al.'s fit sigma(d) = -1.88 ln(1 - d/45) (the paper's eq. 6).
    #[default]
    Kok,
    /// The same law refitted to the match's physics profile: `A` by least
    /// squares on the engine's own kick-noise measurement
    /// (`goalmine_engine::lab::kick_noise_fit`, the one refit shot mining
    /// uses too: [`REFIT_TRIALS`] full kicks from rest, seed [`REFIT_SEED`],
    /// spread at 5, 10, ..., 40 m) with D_max = farthest kick travel;
    /// measured once per profile per process.
    Refit,
}

impl SigmaChoice {
    pub fn name(self) -> &'static str {
        match self {
            SigmaChoice::Kok => "kok",
            SigmaChoice::Refit => "refit",
        }
    }
}

pub use goalmine_engine::lab::{REFIT_SEED, REFIT_TRIALS};

/// Options of the paper's policy (defaults as in the paper, section IV).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PaperOptions {
    /// Target points across the goal mouth (the paper: 15).
    pub points: usize,
    /// Points whose P(inside posts) is below this are dropped (the paper: 0.7).
    pub p_min: f64,
    /// Shoot at the best remaining point if its model score exceeds this (the paper: 0.5).
    pub score_min: f64,
    pub sigma: SigmaChoice,
    /// No point is even evaluated when the ball is farther than this from the
    /// goal centre (m). Not in the paper: 35 m keeps the decision cheap where
    /// no shot is plausible (a full kick travels at most ~45 m, where Kok's
    /// sigma diverges; at 35 m sigma(d) is already 2.8 m).
    pub max_distance: f64,
}

impl Default for PaperOptions {
    fn default() -> Self {
        PaperOptions { points: 15, p_min: 0.7, score_min: 0.5, sigma: SigmaChoice::Kok, max_distance: 35.0 }
    }
}

/// Refuses options that cannot make a decision.
pub(crate) fn check_scan_options(what: &str, points: usize, max_distance: f64) -> Result<(), PolicyError> {
    if points == 0 || points > MAX_POINTS {
        return Err(PolicyError(format!("{what}: points must be in 1..={MAX_POINTS}, got {points}")));
    }
    if !(max_distance.is_finite() && max_distance > 0.0) {
        return Err(PolicyError(format!("{what}: max_distance must be a positive number of metres, got {max_distance}")));
    }
    Ok(())
}

pub(crate) fn check_probability(what: &str, name: &str, v: f64) -> Result<(), PolicyError> {
    if !(0.0..=1.0).contains(&v) {
        return Err(PolicyError(format!("{what}: {name} must be in [0, 1], got {v}")));
    }
    Ok(())
}

impl PaperOptions {
    pub fn validate(&self) -> Result<(), PolicyError> {
        check_scan_options("paper policy", self.points, self.max_distance)?;
        check_probability("paper policy", "p_min", self.p_min)?;
        check_probability("paper policy", "score_min", self.score_min)
    }
}

/// The most target points a scan may have (the buffers are sized once).
pub const MAX_POINTS: usize = 101;

/// The target points across the goal mouth at `goal_x`: `n` points spread
/// uniformly from y = -(goal_width/2 - ball_size) to +(goal_width/2 - ball_size),
/// i.e. the first and last are inset by the ball's radius from the posts'
/// inner edges (rcssserver's posts stand just outside +-goal_width/2, and a
/// goal needs the ball's centre inside +-goal_width/2); one point = the centre.
pub fn goal_targets(sp: &ServerParams, goal_x: f64, n: usize, out: &mut Vec<Vec2>) {
    out.clear();
    let y_max = (sp.goal_half_width() - sp.ball_size).max(0.0);
    for i in 0..n {
        let y = if n == 1 { 0.0 } else { -y_max + 2.0 * y_max * i as f64 / (n - 1) as f64 };
        out.push(Vec2::new(goal_x, y));
    }
}

/// Loads a model file and binds it to mining's feature names; the error names the file.
pub fn load_bound_model(path: &Path) -> Result<Arc<BoundModel>, PolicyError> {
    let model = Model::load(path).map_err(|e| PolicyError(format!("model file {}: {e}", path.display())))?;
    let bound = model.bind(FEATURE_NAMES).map_err(|e| {
        PolicyError(format!("model file {}: its features are not all shot variables of goalmine-mining: {e}", path.display()))
    })?;
    Ok(Arc::new(bound))
}

/// Position of a shot variable in [`FEATURE_NAMES`].
fn feature_index(name: &str) -> Result<usize, PolicyError> {
    FEATURE_NAMES.iter().position(|n| *n == name).ok_or_else(|| PolicyError(format!("goalmine-mining has no {name} variable")))
}

/// Kok's law refitted to `profile` (see [`SigmaChoice::Refit`]): the engine's
/// one refit ([`goalmine_engine::lab::kick_noise_fit`], shared with shot
/// mining), as mining's [`SigmaModel`].
pub fn refit_sigma(profile: &Profile) -> SigmaModel {
    let (a, d_max) = goalmine_engine::lab::kick_noise_fit(profile);
    SigmaModel { a, d_max }
}

/// Resolves a [`SigmaChoice`] for the profile of the observation, caching it
/// (the profile of a match does not change).
#[derive(Debug, Clone)]
pub(crate) struct SigmaResolver {
    choice: SigmaChoice,
    /// The last profile resolved and its sigma (a match keeps one profile).
    cached: Option<(Profile, SigmaModel)>,
}

impl SigmaResolver {
    pub fn new(choice: SigmaChoice) -> Self {
        SigmaResolver { choice, cached: None }
    }

    pub fn get(&mut self, profile: &Profile) -> SigmaModel {
        match self.choice {
            SigmaChoice::Kok => SigmaModel::KOK,
            SigmaChoice::Refit => {
                match &self.cached {
                    Some((p, s)) if p == profile => *s,
                    _ => {
                        let s = refit_sigma(profile);
                        self.cached = Some((profile.clone(), s));
                        s
                    }
                }
            }
        }
    }
}

/// One scan of the goal mouth from the shooter's situation: the targets, the
/// planned kicks and their shot variables. Buffers are allocated once, for
/// up to the `points` given to [`TargetScan::new`]: a scan of no more points
/// allocates nothing.
#[derive(Debug, Clone)]
pub struct TargetScan {
    pub(crate) targets: Vec<Vec2>,
    pub(crate) velocities: Vec<Vec2>,
    pub(crate) features: Vec<Features>,
    pub(crate) p_index: usize,
    pub(crate) reach_index: usize,
}

/// What the paper's or Kok's rule made of one scan: the best target and the
/// numbers behind it, also when the rule does not shoot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShotDecision {
    /// The rule shoots: `value` is above its threshold.
    pub shoot: bool,
    /// Position of the target among the scan's points (0 = most negative y).
    pub index: usize,
    /// The target point on the goal line (server coordinates).
    pub target: Vec2,
    /// The kick: the fastest one-kick ball velocity towards the target (m/cycle).
    pub velocity: Vec2,
    /// Kok's P(inside posts) of that kick (mining's `p_inside_posts`).
    pub p_inside_posts: f64,
    /// The model's score of that kick.
    pub score: f64,
    /// What the rule compares with its threshold: the score (paper) or
    /// P(inside posts) x score (Kok).
    pub value: f64,
}

impl ShotDecision {
    /// The plan a player executes when the rule shoots.
    pub fn plan(&self) -> Option<ShotPlan> {
        self.shoot.then(|| ShotPlan { target: self.target, speed: self.velocity.norm() })
    }
}

impl TargetScan {
    /// Buffers for scans of up to `points` targets (more grow them).
    pub fn new(points: usize) -> Result<Self, PolicyError> {
        Ok(TargetScan {
            targets: Vec::with_capacity(points),
            velocities: Vec::with_capacity(points),
            features: vec![[f64::NAN; N_FEATURES]; points],
            p_index: feature_index("p_inside_posts")?,
            reach_index: feature_index("ball_cycles_to_goal_line")?,
        })
    }

    /// Fills the scan for `shooter` (its opponents' goal), kicking towards each
    /// of `points` targets at the fastest speed one kick gives in that
    /// direction ([`kick::max_speed_toward`]). The team executes a plan of
    /// that speed in one kick (`kick::kick_to` takes its single-kick branch
    /// for any speed one kick can reach), so the variables are those of the
    /// kick that will be made, before the team's decision noise and the
    /// server's kick noise. False when the ball is beyond `max_distance` of
    /// the goal centre, or the shooter's type is unknown.
    pub(crate) fn scan(&mut self, obs: &Observation<'_>, shooter: PlayerId, sigma: SigmaModel, points: usize, max_distance: f64) -> bool {
        let frame = obs.frame;
        let sp = &obs.profile.server;
        let goal_x = shooter.side.sign() * pitch::HALF_LENGTH;
        let ball = frame.ball.pos;
        if ball.dist(Vec2::new(goal_x, 0.0)) > max_distance {
            return false;
        }
        let me = frame.player(shooter);
        let Some(pt) = goalmine_core::player_type_of(obs.player_types, me.player_type) else { return false };
        let state = KickState { me_pos: me.pos, me_vel: me.vel, me_body: me.body.to_radians(), ball_pos: ball, ball_vel: frame.ball.vel };
        goal_targets(sp, goal_x, points, &mut self.targets);
        self.velocities.clear();
        for t in &self.targets {
            let to = *t - ball;
            let dir = to.angle();
            let speed = kick::max_speed_toward(sp, pt, &state, dir);
            self.velocities.push(Vec2::polar(speed, dir));
        }
        if self.features.len() < points {
            self.features.resize(points, [f64::NAN; N_FEATURES]);
        }
        let mut ctx = ShotContext::new(frame, shooter, ball, frame.ball.vel, obs.profile);
        ctx.player_types = obs.player_types;
        ctx.sigma = sigma;
        shot_features_for_kicks(&ctx, &self.velocities, &mut self.features[..points]);
        true
    }

    /// P(inside posts) of target `i`, or NaN when that kick is no shot: one
    /// kick cannot send the ball that way, or the noise-free ball stops
    /// before the goal line (mining's `ball_cycles_to_goal_line` is NaN).
    pub(crate) fn p_inside(&self, i: usize) -> f64 {
        let f = &self.features[i];
        if f[self.reach_index].is_nan() {
            return f64::NAN;
        }
        f[self.p_index]
    }

    /// The shot variables of target `i` of the last scan.
    pub fn features(&self, i: usize) -> &Features {
        &self.features[i]
    }

    pub(crate) fn decision(&self, i: usize, score: f64, value: f64, shoot: bool) -> ShotDecision {
        ShotDecision {
            shoot,
            index: i,
            target: self.targets[i],
            velocity: self.velocities[i],
            p_inside_posts: self.p_inside(i),
            score,
            value,
        }
    }
}

/// The paper's policy: drop the targets with P(inside posts) < `p_min`, score
/// the others with the model, shoot at the best if its score > `score_min`.
#[derive(Debug, Clone)]
pub struct PaperPolicy {
    model: Arc<BoundModel>,
    options: PaperOptions,
    sigma: SigmaResolver,
    scan: TargetScan,
}

impl PaperPolicy {
    /// A policy around an already loaded model (load once, share between matches).
    pub fn new(model: Arc<BoundModel>, options: PaperOptions) -> Result<Self, PolicyError> {
        options.validate()?;
        check_width(&model)?;
        Ok(PaperPolicy { model, sigma: SigmaResolver::new(options.sigma), scan: TargetScan::new(options.points)?, options })
    }

    /// Loads the model file at `path` (bound to mining's feature names).
    pub fn from_file(path: &Path, options: PaperOptions) -> Result<Self, PolicyError> {
        PaperPolicy::new(load_bound_model(path)?, options)
    }

    pub fn options(&self) -> &PaperOptions {
        &self.options
    }

    /// The decision with every target's P(inside posts) and score (score NaN
    /// for a dropped target), for tests and reports.
    pub fn evaluate(&mut self, obs: &Observation<'_>, shooter: PlayerId) -> Vec<(Vec2, f64, f64)> {
        let sigma = self.sigma.get(obs.profile);
        if !self.scan.scan(obs, shooter, sigma, self.options.points, self.options.max_distance) {
            return Vec::new();
        }
        (0..self.scan.targets.len())
            .map(|i| {
                let p = self.scan.p_inside(i);
                let s = if !p.is_nan() && p >= self.options.p_min { self.model.score(&self.scan.features[i]) } else { f64::NAN };
                (self.scan.targets[i], p, s)
            })
            .collect()
    }
}

/// A bound model reads positions of the mining feature vector only.
pub fn check_width(model: &BoundModel) -> Result<(), PolicyError> {
    if model.width() > N_FEATURES {
        return Err(PolicyError(format!("model {} reads beyond the {N_FEATURES} shot variables", model.model().name())));
    }
    Ok(())
}

impl ShootPolicy for PaperPolicy {
    fn name(&self) -> &str {
        "paper"
    }

    fn decide(&mut self, obs: &Observation<'_>, shooter: PlayerId) -> Option<ShotPlan> {
        let sigma = self.sigma.get(obs.profile);
        paper_decision(&self.model, &self.options, sigma, &mut self.scan, obs, shooter)?.plan()
    }
}

/// The paper's rule over a filled scan: among the targets whose P(inside posts)
/// is at least `p_min`, the one of best `score`. Its index and score; the
/// caller compares the score with `score_min`.
fn best_kept_target(scan: &TargetScan, p_min: f64, score: impl FnMut(usize) -> f64) -> Option<(usize, f64)> {
    best_target(scan, |p| p >= p_min, score)
}

/// The paper's decision for `shooter`: scan the goal mouth, drop the targets
/// whose P(inside posts) is below `p_min` (or that no kick reaches), score the
/// others with `model`, take the best; it shoots if that score exceeds
/// `score_min`. None when no target is left to score (the ball beyond
/// `max_distance`, the shooter's type unknown, every target dropped).
/// [`PaperPolicy`] is this with a sigma resolved from the match's profile; a
/// client library calls it with its own scan buffers and sigma.
pub fn paper_decision(
    model: &BoundModel,
    o: &PaperOptions,
    sigma: SigmaModel,
    scan: &mut TargetScan,
    obs: &Observation<'_>,
    shooter: PlayerId,
) -> Option<ShotDecision> {
    if !scan.scan(obs, shooter, sigma, o.points, o.max_distance) {
        return None;
    }
    let filled: &TargetScan = scan;
    let (i, score) = best_kept_target(filled, o.p_min, |i| model.score(&filled.features[i]))?;
    Some(filled.decision(i, score, score, score > o.score_min))
}

/// One target of [`paper_view`].
#[derive(Debug, Clone, PartialEq)]
pub struct TargetView {
    /// The point on the goal line.
    pub point: Vec2,
    /// The planned kick towards it (the ball's velocity just after it, m/cycle).
    pub velocity: Vec2,
    /// Kok's P(inside posts) of that kick; NaN when it is no shot.
    pub p_inside_posts: f64,
    /// The model's score of that kick (NaN without a model or when it is no shot).
    pub score: f64,
    /// Whether the policy keeps the target (P(inside posts) >= `p_min`).
    pub kept: bool,
    /// The shot variables of the kick, in [`FEATURE_NAMES`] order.
    pub features: Features,
}

/// What the paper's policy sees and decides for one shooter: every target
/// (also beyond `max_distance`, where the policy itself does not look) and
/// the one it shoots at.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperView {
    pub targets: Vec<TargetView>,
    /// Within `max_distance` of the goal centre: the policy evaluates at all.
    pub in_range: bool,
    /// The index of the target the policy shoots at; None: it does not shoot
    /// (out of range, no model, or no kept target scores above `score_min`).
    pub chosen: Option<usize>,
}

/// The paper's policy explained for a report or a replay: the same scan and
/// the same rule as [`PaperPolicy::decide`], with every target's variables,
/// P(inside posts) and score. Without a model the targets and their P are
/// given and nothing is chosen. Empty (no targets) when the shooter's player
/// type is unknown.
pub fn paper_view(obs: &Observation<'_>, shooter: PlayerId, options: &PaperOptions, model: Option<&BoundModel>) -> Result<PaperView, PolicyError> {
    options.validate()?;
    if let Some(m) = model {
        check_width(m)?;
    }
    let sigma = SigmaResolver::new(options.sigma).get(obs.profile);
    let mut scan = TargetScan::new(options.points)?;
    let goal = Vec2::new(shooter.side.sign() * pitch::HALF_LENGTH, 0.0);
    let in_range = obs.frame.ball.pos.dist(goal) <= options.max_distance;
    if !scan.scan(obs, shooter, sigma, options.points, f64::INFINITY) {
        return Ok(PaperView { targets: Vec::new(), in_range, chosen: None });
    }
    let scores: Vec<f64> = (0..scan.targets.len())
        .map(|i| match model {
            Some(m) if !scan.p_inside(i).is_nan() => m.score(&scan.features[i]),
            _ => f64::NAN,
        })
        .collect();
    let chosen = if in_range && model.is_some() {
        best_kept_target(&scan, options.p_min, |i| scores[i]).filter(|&(_, s)| s > options.score_min).map(|(i, _)| i)
    } else {
        None
    };
    let targets = (0..scan.targets.len())
        .map(|i| {
            let p = scan.p_inside(i);
            TargetView {
                point: scan.targets[i],
                velocity: scan.velocities[i],
                p_inside_posts: p,
                score: scores[i],
                kept: !p.is_nan() && p >= options.p_min,
                features: scan.features[i],
            }
        })
        .collect();
    Ok(PaperView { targets, in_range, chosen })
}
