//! Bindings for the replay page (`goalmine view`): what the paper's policy
//! sees at each shot of a game log (goalmine-team's `paper_view`), the
//! opposing goalie's catch reach (goalmine-mining), model scores by the Rust
//! scorer the players use.

use crate::detach;
use crate::error::Error;
use crate::experiment::policy_error;
use goalmine_core::{PlayerId, Side};
use goalmine_engine::Observation;
use goalmine_log::{read_rcg_with, ReadOptions};
use goalmine_mining::{goalie_catch_reach, ShotContext, N_FEATURES};
use goalmine_team::{load_bound_model, paper_view, PaperOptions, PolicyError, SigmaChoice};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// One shot to explain: (cycle, stoppage, side "l"/"r", shooter unum).
type ShotKey = (u32, u32, String, u8);

fn sigma_choice(name: &str) -> Result<SigmaChoice, Error> {
    match name {
        "kok" => Ok(SigmaChoice::Kok),
        "refit" => Ok(SigmaChoice::Refit),
        other => Err(Error::Choice { arg: "sigma", found: other.to_string(), expected: &["kok", "refit"] }),
    }
}

fn shooter_id(side: &str, unum: u8) -> Result<PlayerId, Error> {
    let s = match side {
        "l" => Side::Left,
        "r" => Side::Right,
        other => return Err(Error::Choice { arg: "shots side", found: other.to_string(), expected: &["l", "r"] }),
    };
    if !(1..=11).contains(&unum) {
        return Err(Error::Choice { arg: "shots unum", found: unum.to_string(), expected: &["1..11"] });
    }
    Ok(PlayerId::new(s, unum))
}

/// For each shot of the game log at `path`: the paper's policy at the show
/// the kicker saw (15 targets by default, each with its point, planned kick,
/// P(inside posts), model score and shot variables; the target it shoots at)
/// and the opposing goalie's position and catch reach. None for a shot whose
/// show is not in the log. Scores and the decision need `model` (a model file).
#[pyfunction]
#[pyo3(signature = (path, shots, model = None, lenient = false, sigma = "kok"))]
pub fn shot_views<'py>(
    py: Python<'py>,
    path: String,
    shots: Vec<ShotKey>,
    model: Option<String>,
    lenient: bool,
    sigma: &str,
) -> PyResult<Bound<'py, PyList>> {
    let options = PaperOptions { sigma: sigma_choice(sigma)?, ..PaperOptions::default() };
    let model = match &model {
        Some(m) => Some(load_bound_model(m.as_ref()).map_err(|e| policy_error(py, "model", &e))?),
        None => None,
    };
    let keys: Vec<(u32, u32, PlayerId)> =
        shots.iter().map(|(c, s, side, unum)| shooter_id(side, *unum).map(|id| (*c, *s, id))).collect::<Result<_, _>>()?;
    let views = detach::run(py, move || {
        let rcg = read_rcg_with(&path, ReadOptions { lenient, ..ReadOptions::default() })?;
        let profile = rcg.header.profile();
        let types = &rcg.header.player_types;
        let out: Vec<_> = keys
            .iter()
            .map(|&(cycle, stoppage, shooter)| {
                let frame = rcg.frames.iter().find(|f| f.time == cycle && f.stoppage == stoppage)?;
                let obs = Observation { frame, me: shooter, profile: &profile, player_types: types };
                let view = paper_view(&obs, shooter, &options, model.as_deref());
                let mut ctx = ShotContext::new(frame, shooter, frame.ball.pos, frame.ball.vel, &profile);
                ctx.player_types = types;
                Some((view, goalie_catch_reach(&ctx)))
            })
            .collect();
        Ok::<_, Error>(out)
    })?;
    let list = PyList::empty(py);
    for v in views {
        let Some((view, goalie)) = v else {
            list.append(py.None())?;
            continue;
        };
        let view = view.map_err(|e| policy_error(py, "model", &e))?;
        let d = PyDict::new(py);
        let targets = PyList::empty(py);
        for t in &view.targets {
            let td = PyDict::new(py);
            td.set_item("x", t.point.x)?;
            td.set_item("y", t.point.y)?;
            td.set_item("vx", t.velocity.x)?;
            td.set_item("vy", t.velocity.y)?;
            td.set_item("p_inside_posts", t.p_inside_posts)?;
            td.set_item("score", t.score)?;
            td.set_item("kept", t.kept)?;
            td.set_item("features", t.features.to_vec())?;
            targets.append(td)?;
        }
        d.set_item("targets", targets)?;
        d.set_item("in_range", view.in_range)?;
        d.set_item("chosen", view.chosen)?;
        d.set_item("p_min", options.p_min)?;
        d.set_item("score_min", options.score_min)?;
        d.set_item("max_distance", options.max_distance)?;
        d.set_item("goalie", goalie.map(|(pos, reach)| (pos.x, pos.y, reach)))?;
        list.append(d)?;
    }
    Ok(list)
}

/// Scores rows of shot variables (each in `feature_names()` order) with the
/// model file at `model`, by the Rust scorer the players use.
#[pyfunction]
pub fn score_features(py: Python<'_>, model: String, rows: Vec<Vec<f64>>) -> PyResult<Vec<f64>> {
    let bound = load_bound_model(model.as_ref()).map_err(|e| policy_error(py, "model", &e))?;
    if let Some((i, r)) = rows.iter().enumerate().find(|(_, r)| r.len() != N_FEATURES) {
        let e = PolicyError(format!("row {i} has {} values, expected the {N_FEATURES} shot variables", r.len()));
        return Err(policy_error(py, "rows", &e));
    }
    Ok(py.detach(|| rows.iter().map(|r| bound.score(r)).collect()))
}
