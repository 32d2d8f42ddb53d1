//! What a replay accumulates per group and quantity (PITs, errors, the worst
//! cases) and per deterministic check, and the report made from it.

use crate::groups::Group;
use crate::pit::{histogram, ks_uniform};
use serde::Serialize;

/// A recorded coordinate of an object.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    X,
    Y,
    Vx,
    Vy,
    /// Body direction (deg; players only).
    Body,
}

impl Quantity {
    pub const COUNT: usize = 5;
    pub const ALL: [Quantity; 5] = [Quantity::X, Quantity::Y, Quantity::Vx, Quantity::Vy, Quantity::Body];

    pub fn index(self) -> usize {
        self as usize
    }

    pub fn name(self) -> &'static str {
        match self {
            Quantity::X => "x",
            Quantity::Y => "y",
            Quantity::Vx => "vx",
            Quantity::Vy => "vy",
            Quantity::Body => "body",
        }
    }
}

/// A deterministic quantity compared exactly.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Check {
    /// Free ball: recorded velocity = ball_decay x the recorded displacement.
    BallDecay,
    /// Player not colliding: velocity = player_decay x displacement.
    PlayerDecay,
    /// A player at rest that did not dash stays where it is.
    StillPlayer,
    /// A player that did not turn keeps its body direction.
    BodyWithoutTurn,
    /// The engine's neck after turn_neck.
    Neck,
    /// The engine's stamina, effort, recovery and capacity.
    Stamina,
    Effort,
    Recovery,
    Capacity,
}

impl Check {
    pub const ALL: [Check; 9] = [
        Check::BallDecay,
        Check::PlayerDecay,
        Check::StillPlayer,
        Check::BodyWithoutTurn,
        Check::Neck,
        Check::Stamina,
        Check::Effort,
        Check::Recovery,
        Check::Capacity,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Check::BallDecay => "ball_decay",
            Check::PlayerDecay => "player_decay",
            Check::StillPlayer => "still_player",
            Check::BodyWithoutTurn => "body_without_turn",
            Check::Neck => "neck",
            Check::Stamina => "stamina",
            Check::Effort => "effort",
            Check::Recovery => "recovery",
            Check::Capacity => "capacity",
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// One object-cycle-coordinate for a person to look at.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Case {
    #[serde(rename = "match")]
    pub match_name: String,
    /// Cycle t (the prediction is of t+1).
    pub time: u32,
    /// `ball`, `l7`, `r1`...
    pub object: String,
    /// The group (or the deterministic check) it belongs to.
    pub group: &'static str,
    /// `x`, `y`, `vx`, `vy`, `body`, or the checked quantity.
    pub quantity: &'static str,
    /// The engine's mean (or its value, for checks).
    pub predicted: f64,
    /// The engine's spread (0 for checks).
    pub std: f64,
    pub actual: f64,
    /// NaN for checks.
    pub pit: f64,
}

/// How surprising a case is: its error in units of the engine's spread (or
/// of the printed grid, when the engine has no spread).
fn surprise(err: f64, std: f64, grid: f64) -> f64 {
    err.abs() / std.max(grid)
}

#[derive(Debug, Clone, Default)]
struct SampleAcc {
    pits: Vec<f32>,
    outside: u64,
    sum_err: f64,
    sum_abs_err: f64,
    worst_abs_err: f64,
    sum_abs_z: f64,
    n_z: u64,
}

impl SampleAcc {
    fn merge(&mut self, o: SampleAcc) {
        self.pits.extend(o.pits);
        self.outside += o.outside;
        self.sum_err += o.sum_err;
        self.sum_abs_err += o.sum_abs_err;
        self.worst_abs_err = self.worst_abs_err.max(o.worst_abs_err);
        self.sum_abs_z += o.sum_abs_z;
        self.n_z += o.n_z;
    }
}

#[derive(Debug, Clone, Default)]
struct CheckAcc {
    n: u64,
    exact: u64,
    worst: Option<(f64, Case)>,
}

/// How often the draws reproduced what happened to an object.
#[derive(Debug, Clone, Copy, Default)]
struct ObjectAcc {
    n: u64,
    /// No draw in the object's group.
    unreproduced: u64,
    sum_share: f64,
}

/// Everything a replay accumulates.
#[derive(Debug, Clone)]
pub struct Tally {
    samples: Vec<SampleAcc>,
    objects: Vec<ObjectAcc>,
    worst: Vec<Vec<(f64, Case)>>,
    checks: Vec<CheckAcc>,
    keep: usize,
}

fn insert_worst(list: &mut Vec<(f64, Case)>, keep: usize, score: f64, case: Case) {
    let at = list.partition_point(|(s, c)| *s > score || (*s == score && (&c.match_name, c.time) < (&case.match_name, case.time)));
    if at < keep {
        list.insert(at, (score, case));
        list.truncate(keep);
    }
}

impl Tally {
    pub fn new(keep: usize) -> Self {
        Tally {
            samples: vec![SampleAcc::default(); Group::ALL.len() * Quantity::COUNT],
            objects: vec![ObjectAcc::default(); Group::ALL.len()],
            worst: vec![Vec::new(); Group::ALL.len()],
            checks: vec![CheckAcc::default(); Check::ALL.len()],
            keep,
        }
    }

    /// One coordinate of one object-cycle: its PIT, error (real - mean),
    /// the engine's spread, the printed grid, whether it fell outside the 99 %
    /// region; `case` is built only if it is among the worst.
    #[allow(clippy::too_many_arguments)]
    pub fn add_sample(&mut self, g: Group, q: Quantity, pit: f64, err: f64, std: f64, grid: f64, outside: bool, case: impl FnOnce() -> Case) {
        let a = &mut self.samples[g.index() * Quantity::COUNT + q.index()];
        a.pits.push(pit as f32);
        a.sum_err += err;
        a.sum_abs_err += err.abs();
        a.worst_abs_err = a.worst_abs_err.max(err.abs());
        if std > 0.0 {
            a.sum_abs_z += err.abs() / std;
            a.n_z += 1;
        }
        if outside {
            a.outside += 1;
            let score = surprise(err, std, grid);
            let list = &mut self.worst[g.index()];
            if list.len() < self.keep || list.last().is_some_and(|(s, _)| *s < score) {
                insert_worst(list, self.keep, score, case());
            }
        }
    }

    /// One object-cycle of group `g`: `share` of the draws fell in the same group.
    pub fn add_object(&mut self, g: Group, share: f64) {
        let a = &mut self.objects[g.index()];
        a.n += 1;
        a.sum_share += share;
        if share == 0.0 {
            a.unreproduced += 1;
        }
    }

    /// One deterministic comparison: `diff` within `tol` counts as exact.
    pub fn add_check(&mut self, c: Check, diff: f64, tol: f64, case: impl FnOnce() -> Case) {
        let a = &mut self.checks[c.index()];
        a.n += 1;
        if diff.abs() <= tol {
            a.exact += 1;
        } else if a.worst.as_ref().is_none_or(|(d, _)| diff.abs() > *d) {
            a.worst = Some((diff.abs(), case()));
        }
    }

    pub fn merge(&mut self, o: Tally) {
        for (a, b) in self.samples.iter_mut().zip(o.samples) {
            a.merge(b);
        }
        for (a, b) in self.objects.iter_mut().zip(o.objects) {
            a.n += b.n;
            a.unreproduced += b.unreproduced;
            a.sum_share += b.sum_share;
        }
        for (a, b) in self.worst.iter_mut().zip(o.worst) {
            for (s, c) in b {
                insert_worst(a, self.keep, s, c);
            }
        }
        for (a, b) in self.checks.iter_mut().zip(o.checks) {
            a.n += b.n;
            a.exact += b.exact;
            if let Some((d, c)) = b.worst {
                if a.worst.as_ref().is_none_or(|(x, _)| d > *x) {
                    a.worst = Some((d, c));
                }
            }
        }
    }

    /// The report's tables.
    pub fn summarize(mut self, bins: usize) -> (Vec<GroupReport>, Vec<CheckReport>, Vec<Case>) {
        let mut groups = Vec::new();
        for g in Group::ALL {
            let mut pooled = SampleAcc::default();
            let mut by_quantity = Vec::new();
            for q in Quantity::ALL {
                let acc = std::mem::take(&mut self.samples[g.index() * Quantity::COUNT + q.index()]);
                if acc.pits.is_empty() {
                    continue;
                }
                by_quantity.push(Summary::of(q.name(), acc.clone(), bins));
                pooled.merge(acc);
            }
            if pooled.pits.is_empty() {
                continue;
            }
            let mut summary = Summary::of(g.name(), pooled, bins);
            // The coordinates of one object-cycle share its noise draw (the
            // ball's x and vx PITs are nearly equal), so the pooled PITs are
            // not independent and their KS p-value would overstate the
            // evidence: the group's p is the per-coordinate tests' smallest,
            // Bonferroni-corrected.
            let k = by_quantity.len() as f64;
            summary.ks_p = by_quantity.iter().map(|q| q.ks_p).fold(1.0f64, |a, p| a.min(p * k)).min(1.0);
            let worst = self.worst[g.index()].iter().map(|(_, c)| c.clone()).collect();
            let o = self.objects[g.index()];
            groups.push(GroupReport {
                summary,
                by_quantity,
                worst,
                object_cycles: o.n,
                reproduced_share: if o.n > 0 { o.sum_share / o.n as f64 } else { f64::NAN },
                unreproduced: o.unreproduced,
            });
        }
        let checks = Check::ALL
            .iter()
            .zip(&self.checks)
            .filter(|(_, a)| a.n > 0)
            .map(|(c, a)| CheckReport {
                check: c.name().into(),
                samples: a.n,
                exact: a.exact,
                share_exact: a.exact as f64 / a.n as f64,
                worst_diff: a.worst.as_ref().map_or(0.0, |w| w.0),
                worst: a.worst.as_ref().map(|w| w.1.clone()),
            })
            .collect();
        let mut all: Vec<(f64, Case)> = Vec::new();
        for list in &self.worst {
            for (s, c) in list {
                insert_worst(&mut all, self.keep * 3, *s, c.clone());
            }
        }
        (groups, checks, all.into_iter().map(|(_, c)| c).collect())
    }
}

/// Calibration of a set of PITs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// The group's or the quantity's name.
    pub name: String,
    /// Coordinates compared.
    pub samples: u64,
    /// Kolmogorov-Smirnov distance of the PITs from uniform, and its p-value
    /// (for a group: the smallest of its coordinates' p-values times their
    /// number, as the coordinates of one object-cycle are not independent).
    pub ks_d: f64,
    pub ks_p: f64,
    /// Share of coordinates outside the engine's central 99 % (calibrated: 0.01).
    pub outside_99: f64,
    /// Mean of real - engine mean (m, m/cycle or deg).
    pub mean_error: f64,
    pub mean_abs_error: f64,
    pub worst_abs_error: f64,
    /// Mean |real - mean| / std over coordinates with a spread (calibrated
    /// uniform noise: about 0.87).
    pub mean_abs_z: f64,
    /// PIT counts in equal bins of [0, 1].
    pub histogram: Vec<u64>,
}

impl Summary {
    fn of(name: &str, mut acc: SampleAcc, bins: usize) -> Summary {
        acc.pits.sort_by(|a, b| a.total_cmp(b));
        let (ks_d, ks_p) = ks_uniform(&acc.pits);
        let n = acc.pits.len() as u64;
        Summary {
            name: name.into(),
            samples: n,
            ks_d,
            ks_p,
            outside_99: acc.outside as f64 / n as f64,
            mean_error: acc.sum_err / n as f64,
            mean_abs_error: acc.sum_abs_err / n as f64,
            worst_abs_error: acc.worst_abs_err,
            mean_abs_z: if acc.n_z > 0 { acc.sum_abs_z / acc.n_z as f64 } else { f64::NAN },
            histogram: histogram(&acc.pits, bins),
        }
    }
}

/// One group: pooled over its coordinates, then per coordinate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroupReport {
    #[serde(flatten)]
    pub summary: Summary,
    pub by_quantity: Vec<Summary>,
    /// The group's most surprising cases outside the 99 % region.
    pub worst: Vec<Case>,
    /// Object-cycles in the group.
    pub object_cycles: u64,
    /// Mean share of the draws in which the same happened (the same group):
    /// the PITs compare the real value with those draws only.
    pub reproduced_share: f64,
    /// Object-cycles no draw reproduced (compared with all draws).
    pub unreproduced: u64,
}

/// One deterministic check.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CheckReport {
    pub check: String,
    pub samples: u64,
    /// Within the printed precision.
    pub exact: u64,
    pub share_exact: f64,
    pub worst_diff: f64,
    pub worst: Option<Case>,
}
