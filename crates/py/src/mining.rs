//! Bindings of goalmine-mining: shot extraction from game logs in parallel
//! Rust threads (the GIL released), and the feature table's names.

use crate::detach;
use crate::error::Error;
use goalmine_core::Profile;
use goalmine_log::LogError;
use goalmine_mining::{
    extract_logs, DetectorOptions, ExtractOptions, Fate, KickFate, LogShots, ShotTable, SigmaModel, FEATURES, FEATURE_NAMES, PAPER_FEATURE_NAMES,
};
use goalmine_play::LiveMiner;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The shot variables' names, in column order.
#[pyfunction]
pub fn feature_names() -> Vec<&'static str> {
    FEATURE_NAMES.to_vec()
}

/// The paper's raw variables (the head of `feature_names()`).
#[pyfunction]
pub fn paper_feature_names() -> Vec<&'static str> {
    PAPER_FEATURE_NAMES.to_vec()
}

/// (name, unit, doc, paper) of every shot variable.
#[pyfunction]
pub fn feature_table() -> Vec<(&'static str, &'static str, &'static str, bool)> {
    FEATURES.iter().map(|f| (f.name, f.unit, f.doc, f.paper)).collect()
}

/// A [`ShotTable`] as `{column: list}` in the dataset's names, what
/// `goalmine.data.shots_frame` turns into the Parquet table. Public for the
/// live path (a tournament building a `ShotTable` from `ShotDetector`s).
pub fn shot_table_dict<'py>(py: Python<'py>, t: &ShotTable) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("source", &t.source)?;
    d.set_item("match_id", &t.match_id)?;
    d.set_item("cycle", &t.cycle)?;
    d.set_item("stoppage", &t.stoppage)?;
    d.set_item("left_team", &t.left_team)?;
    d.set_item("right_team", &t.right_team)?;
    d.set_item("side", &t.side)?;
    d.set_item("shooter_unum", &t.shooter_unum)?;
    d.set_item("profile", &t.profile)?;
    for (name, col) in FEATURE_NAMES.iter().zip(&t.features) {
        d.set_item(*name, col)?;
    }
    d.set_item("goal", &t.goal)?;
    d.set_item("outcome", &t.outcome)?;
    d.set_item("outcome_cycle", &t.outcome_cycle)?;
    d.set_item("own_goal", &t.own_goal)?;
    d.set_item("set_play", &t.set_play)?;
    d.set_item("penalty_shootout", &t.penalty_shootout)?;
    d.set_item("touch", &t.touch)?;
    d.set_item("touch_side", &t.touch_side)?;
    d.set_item("touch_unum", &t.touch_unum)?;
    d.set_item("end_mode", &t.end_mode)?;
    d.set_item("then_goal", &t.then_goal)?;
    Ok(d)
}

/// Extracts the shots of game logs (.rcg any version, gzip or not) with
/// `workers` Rust threads, the GIL released. `progress(done, total, path)`
/// is called after each file. A file that fails to read is reported in
/// `files[i]["error"]` and does not stop the others.
///
/// Returns `{"shots": columns, "blocked": columns, "files": [summary...]}`.
// The signature's literals must be the detector's defaults (Python shows them).
const _: () = assert!(goalmine_mining::DEFAULT_MIN_GOAL_LINE_SPEED == 0.5);
const _: () = assert!(goalmine_mining::DEFAULT_MARGIN == 2.0);
#[pyfunction]
#[pyo3(signature = (paths, margin = 2.0, workers = 0, progress = None, lenient = false, sigma = "kok", min_kick_speed = 0.0, min_goal_line_speed = 0.5))]
#[allow(clippy::too_many_arguments)]
pub fn extract_files<'py>(
    py: Python<'py>,
    paths: Vec<String>,
    margin: f64,
    workers: usize,
    progress: Option<Py<PyAny>>,
    lenient: bool,
    sigma: &str,
    min_kick_speed: f64,
    min_goal_line_speed: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let refit = match sigma {
        "kok" => false,
        "refit" => true,
        other => return Err(Error::Choice { arg: "sigma", found: other.to_string(), expected: &["kok", "refit"] }.into()),
    };
    if !(margin.is_finite() && margin >= 0.0) {
        return Err(Error::Choice { arg: "margin", found: margin.to_string(), expected: &["a number >= 0"] }.into());
    }
    if !min_goal_line_speed.is_finite() {
        return Err(Error::Choice { arg: "min_goal_line_speed", found: min_goal_line_speed.to_string(), expected: &["a finite number (0: off)"] }.into());
    }
    let detector = DetectorOptions { margin, min_kick_speed, min_goal_line_speed, ..DetectorOptions::default() };
    let paths_in = paths.clone();
    let workers = if workers == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { workers };
    let results = detach::run(py, move || -> Result<Vec<Result<LogShots, LogError>>, Error> {
        // Kok's fit, or the engine's one kick-noise fit (shared with the teams' `refit` policies).
        let sigma = move |p: &Profile| if refit { goalmine_team::refit_sigma(p) } else { SigmaModel::KOK };
        let opts = ExtractOptions { detector, lenient, sigma: &sigma };
        let mut report = |done: usize, total: usize, path: &str| {
            if let Some(cb) = &progress {
                // Progress is cosmetic: a failing callback must not stop the extraction.
                Python::attach(|py| {
                    let _ = cb.call1(py, (done, total, path));
                });
            }
        };
        Ok(extract_logs(&paths_in, &opts, workers, &mut report))
    })?;
    let mut shots = ShotTable::new();
    let mut blocked = ShotTable::new();
    let files = PyList::empty(py);
    for (path, r) in paths.iter().zip(results) {
        let d = PyDict::new(py);
        d.set_item("path", path)?;
        let empty = ShotTable::new();
        let (found, error) = match &r {
            Ok(found) => (Some(found), None),
            Err(e) => (None, Some(e.to_string())),
        };
        let (shots_of, blocked_of) = found.map_or((&empty, &empty), |f| (&f.shots, &f.blocked));
        let rcl = found.and_then(|f| f.rcl.as_ref());
        d.set_item("shots", shots_of.len())?;
        d.set_item("goals_in_shots", shots_of.goal.iter().filter(|&&g| g == 1).count())?;
        d.set_item("blocked", blocked_of.len())?;
        d.set_item("frames", found.map_or(0, |f| f.frames))?;
        d.set_item("goals", found.map_or(0, |f| f.goals))?;
        d.set_item("profile", found.map_or("", |f| f.profile.as_str()))?;
        d.set_item("warnings", found.map_or(&[][..], |f| f.warnings.as_slice()))?;
        d.set_item("error", error)?;
        d.set_item("rcl", rcl.map(|c| c.path.display().to_string()))?;
        d.set_item("rcl_confirmed", rcl.map_or(0, |c| c.confirmed))?;
        if let Ok(found) = r {
            shots.append(found.shots);
            blocked.append(found.blocked);
        }
        files.append(d)?;
    }
    let d = PyDict::new(py);
    d.set_item("shots", shot_table_dict(py, &shots)?)?;
    d.set_item("blocked", shot_table_dict(py, &blocked)?)?;
    d.set_item("files", files)?;
    Ok(d)
}

/// The live record of one match as Python objects: `intents` (columns, with
/// `seq`, the index of the frame showing the kick), `fates` (one row per
/// intent: the detector's judgement of what became of its kick, see
/// `goalmine_mining::KickFate`), `intent_features` (columns `match`,
/// `cycle`, `side`, `shooter_unum` and every shot variable: the planned
/// kick's, one row per intent, to join to the detected shots by match,
/// cycle, side and shooter), and `frames`.
pub fn live_dict<'py>(py: Python<'py>, m: &LiveMiner, match_index: usize) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let i = PyDict::new(py);
    i.set_item("seq", m.intents.iter().map(|(s, _)| *s).collect::<Vec<_>>())?;
    i.set_item("time", m.intents.iter().map(|(_, x)| x.time).collect::<Vec<_>>())?;
    i.set_item("side", m.intents.iter().map(|(_, x)| x.shooter.side.letter().to_string()).collect::<Vec<_>>())?;
    // u8 vectors would become bytes: shirt numbers go as ints.
    i.set_item("unum", m.intents.iter().map(|(_, x)| u32::from(x.shooter.unum)).collect::<Vec<_>>())?;
    i.set_item("target_x", m.intents.iter().map(|(_, x)| x.target.x).collect::<Vec<_>>())?;
    i.set_item("target_y", m.intents.iter().map(|(_, x)| x.target.y).collect::<Vec<_>>())?;
    i.set_item("speed", m.intents.iter().map(|(_, x)| x.speed).collect::<Vec<_>>())?;
    d.set_item("intents", i)?;
    let fates = &m.found.fates;
    let k = PyDict::new(py);
    k.set_item("fate", fates.iter().map(|k| k.fate.name()).collect::<Vec<_>>())?;
    k.set_item("shot", fates.iter().map(|k| k.fate.is_shot()).collect::<Vec<_>>())?;
    let touch = |k: &KickFate| match k.fate {
        Fate::Ended { touch: Some(t), .. } => t.kind.name(),
        _ => "",
    };
    k.set_item("touch", fates.iter().map(touch).collect::<Vec<_>>())?;
    k.set_item("kick_seq", fates.iter().map(|k| k.kick_frame).collect::<Vec<_>>())?;
    k.set_item("fate_seq", fates.iter().map(|k| k.fate_frame).collect::<Vec<_>>())?;
    k.set_item("path_y", fates.iter().map(|k| k.path_y).collect::<Vec<_>>())?;
    k.set_item("line_speed", fates.iter().map(|k| k.goal_line_speed).collect::<Vec<_>>())?;
    k.set_item("within_margin", fates.iter().map(|k| k.within_margin).collect::<Vec<_>>())?;
    k.set_item("goal_directed", fates.iter().map(|k| k.goal_directed).collect::<Vec<_>>())?;
    d.set_item("fates", k)?;
    let f = PyDict::new(py);
    f.set_item("match", vec![match_index; m.intent_features.len()])?;
    f.set_item("cycle", &m.intent_cycle)?;
    f.set_item("side", m.intents.iter().map(|(_, x)| x.shooter.side.letter().to_string()).collect::<Vec<_>>())?;
    f.set_item("shooter_unum", m.intents.iter().map(|(_, x)| u32::from(x.shooter.unum)).collect::<Vec<_>>())?;
    for (k, name) in FEATURE_NAMES.iter().enumerate() {
        f.set_item(*name, m.intent_features.iter().map(|x| x[k]).collect::<Vec<_>>())?;
    }
    d.set_item("intent_features", f)?;
    d.set_item("frames", m.frames())?;
    Ok(d)
}
