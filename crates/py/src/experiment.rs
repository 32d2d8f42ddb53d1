//! Bindings of the paper's experiment (goalmine-play's `play_experiment`):
//! the matches run without the GIL on Rust threads; the progress callable is
//! called back from the worker threads with the GIL taken for the call only.

use crate::error::Error;
use goalmine_core::Side;
use goalmine_play::{
    paired_schedule as schedule_pairs, play_experiment as run_experiment, ExperimentConfig, ExperimentRow, LogOptions, MatchConfig,
    ScheduledMatch,
};
use goalmine_team::{PolicyError, PolicySource};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// `goalmine.errors.ParamError(kind="invalid_policy", loc=(arg,))`.
pub(crate) fn policy_error(py: Python<'_>, arg: &str, e: &PolicyError) -> PyErr {
    let build = || -> PyResult<PyErr> {
        let kwargs = PyDict::new(py);
        kwargs.set_item("kind", "invalid_policy")?;
        kwargs.set_item("loc", (arg,))?;
        let class = py.import("goalmine.errors")?.getattr("ParamError")?;
        Ok(PyErr::from_value(class.call((format!("{arg}: {e}"),), Some(&kwargs))?))
    };
    build().unwrap_or_else(|err| err)
}

fn side(arg: &str) -> Result<Side, Error> {
    match arg {
        "l" => Ok(Side::Left),
        "r" => Ok(Side::Right),
        other => Err(Error::Choice { arg: "schedule a_side", found: other.to_string(), expected: &["l", "r"] }),
    }
}

fn row_dict<'py>(py: Python<'py>, r: &ExperimentRow) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("pair", r.pair)?;
    d.set_item("seed", r.seed)?;
    d.set_item("a_side", r.a_side.letter().to_string())?;
    d.set_item("goals_a", r.goals_a)?;
    d.set_item("goals_b", r.goals_b)?;
    d.set_item("kicks_a", r.kicks_a)?;
    d.set_item("kicks_b", r.kicks_b)?;
    d.set_item("caught_a", r.caught_a)?;
    d.set_item("caught_b", r.caught_b)?;
    d.set_item("cycles", r.cycles)?;
    d.set_item("penalties_a", r.penalties.map(|p| p.0))?;
    d.set_item("penalties_b", r.penalties.map(|p| p.1))?;
    d.set_item("finished", r.finished)?;
    Ok(d)
}

/// Plays the experiment `a` vs `b` (policy strings: `naive`, `reach`,
/// `paper:MODEL[?options]`, `kok:MODEL[?options]`; each model file is loaded
/// once) with both teams of preset `team`, over `schedule` = [(pair, seed,
/// a_side "l"|"r")], on `workers` threads; returns one dict per match in
/// schedule order. `progress(done, total)` is called after each match; an
/// exception it raises (or Ctrl-C) stops the matches not yet started. `log_dir`: write each
/// match's rcg and rcl there (gzipped).
#[pyfunction]
#[pyo3(signature = (a, b, schedule, team = "mid", profile = "v19", workers = 1, progress = None, cycles = None, log_dir = None))]
#[allow(clippy::too_many_arguments)]
pub fn play_experiment<'py>(
    py: Python<'py>,
    a: &str,
    b: &str,
    schedule: Vec<(u32, u64, String)>,
    team: &str,
    profile: &str,
    workers: usize,
    progress: Option<Py<PyAny>>,
    cycles: Option<u32>,
    log_dir: Option<String>,
) -> PyResult<Bound<'py, PyList>> {
    let preset = goalmine_team::preset(team).ok_or_else(|| {
        PyErr::from(Error::UnknownName { arg: "team", what: "preset", found: team.to_string(), expected: goalmine_team::preset_names() })
    })?;
    let mut p = crate::conversion::profile(profile)?;
    if let Some(c) = cycles {
        p = MatchConfig::new(p, 0).with_cycles(c).map_err(|e| PyErr::from(Error::from(e)))?.profile;
    }
    let (a_src, b_src) = py.detach(|| (PolicySource::parse(a), PolicySource::parse(b)));
    let a_src = a_src.map_err(|e| policy_error(py, "a", &e))?;
    let b_src = b_src.map_err(|e| policy_error(py, "b", &e))?;
    let schedule = schedule
        .into_iter()
        .map(|(pair, seed, s)| Ok(ScheduledMatch { pair, seed, a_side: side(&s)? }))
        .collect::<Result<Vec<_>, Error>>()?;
    let log = log_dir.map(|d| LogOptions::new(d).gzip(true));
    let cfg = ExperimentConfig { profile: p, preset, a: a_src, b: b_src, schedule, workers, log };
    let rows = crate::detach::run_with_progress(py, progress.as_ref(), |report| {
        run_experiment(&cfg, report)
    })?;
    let list = PyList::empty(py);
    for r in &rows {
        list.append(row_dict(py, r)?)?;
    }
    Ok(list)
}

/// goalmine-play's paired schedule: [(pair, seed, a_side "l"|"r")] for `n_matches` matches,
/// each seed pair played twice with the sides swapped; None when `n_matches` is odd or zero
/// or `base_seed` >= 2^31.
#[pyfunction]
pub fn paired_schedule(n_matches: usize, base_seed: u64) -> Option<Vec<(u32, u64, String)>> {
    schedule_pairs(n_matches, base_seed).map(|s| s.into_iter().map(|m| (m.pair, m.seed, m.a_side.letter().to_string())).collect())
}
