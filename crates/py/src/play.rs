//! Bindings of goalmine-play: presets, matches and tournaments. Matches run
//! without the GIL; a tournament's progress callable is called back from the
//! worker threads with the GIL taken for the call only.

use crate::detach;
use crate::error::Error;
use goalmine_core::Profile;
use goalmine_play::{
    bench_goalie as bench_goalie_run, play_preset_match, play_tournament as run_tournament, GoalieBenchConfig, LogOptions, MatchConfig, MatchError, MatchRecord, MatchResult, Preset,
    TeamStats, TournamentConfig,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The preset of that name, or an error listing every preset.
fn preset(arg: &'static str, name: &str) -> Result<Preset, Error> {
    goalmine_team::preset(name).ok_or_else(|| Error::UnknownName {
        arg,
        what: "preset",
        found: name.to_string(),
        expected: goalmine_team::presets().into_iter().map(|p| p.name).collect(),
    })
}

/// A named profile, shortened to `cycles` of normal time when given.
fn profile(name: &str, cycles: Option<u32>) -> Result<Profile, Error> {
    let p = crate::conversion::profile(name)?;
    Ok(match cycles {
        Some(c) => MatchConfig::new(p, 0).with_cycles(c)?.profile,
        None => p,
    })
}

fn log_options(log_dir: Option<String>, gzip: bool) -> Option<LogOptions> {
    log_dir.map(|d| LogOptions::new(d).gzip(gzip))
}

/// A serde_json value as a Python object (dicts, lists, numbers, strings).
fn json_value<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match n.as_i64() {
            Some(i) => i.into_pyobject(py)?.into_any(),
            None => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(a) => {
            let list = PyList::empty(py);
            for x in a {
                list.append(json_value(py, x)?)?;
            }
            list.into_any()
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, json_value(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// Every team preset, weakest first: name, description, skill and shoot policy.
#[pyfunction]
pub fn presets<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for p in goalmine_team::presets() {
        let d = PyDict::new(py);
        d.set_item("name", &p.name)?;
        d.set_item("description", &p.description)?;
        let skill = serde_json::to_value(&p.skill).unwrap_or_default();
        let shoot = serde_json::to_value(&p.shoot).unwrap_or_default();
        d.set_item("skill", json_value(py, &skill)?)?;
        d.set_item("shoot", json_value(py, &shoot)?)?;
        list.append(d)?;
    }
    Ok(list)
}

fn stats_dict<'py>(py: Python<'py>, s: &TeamStats) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let counts = [
        ("goals", s.goals),
        ("shots", s.shots),
        ("kicks", s.kicks),
        ("passes", s.passes),
        ("tackles", s.tackles),
        ("tackle_attempts", s.tackle_attempts),
        ("goalie_catches", s.goalie_catches),
        ("goalie_punches", s.goalie_punches),
        ("kick_offs", s.kick_offs),
        ("kick_ins", s.kick_ins),
        ("corner_kicks", s.corner_kicks),
        ("goal_kicks", s.goal_kicks),
        ("free_kicks", s.free_kicks),
        ("offsides", s.offsides),
        ("fouls", s.fouls),
        ("back_passes", s.back_passes),
        ("free_kick_faults", s.free_kick_faults),
        ("catch_faults", s.catch_faults),
        ("yellow_cards", s.yellow_cards),
        ("red_cards", s.red_cards),
    ];
    for (k, v) in counts {
        d.set_item(k, v)?;
    }
    d.set_item("possession", s.possession)?;
    Ok(d)
}

fn result_dict<'py>(py: Python<'py>, r: &MatchResult) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("seed", r.seed)?;
    d.set_item("teams", (r.team_names[0].as_str(), r.team_names[1].as_str()))?;
    d.set_item("cycles", r.cycles)?;
    d.set_item("steps", r.steps)?;
    d.set_item("halves", r.halves)?;
    d.set_item("finished", r.finished)?;
    d.set_item("score", (r.score[0], r.score[1]))?;
    d.set_item("penalty_score", r.penalty_score.map(|p| (p[0], p[1])))?;
    d.set_item("stats", (stats_dict(py, &r.stats[0])?, stats_dict(py, &r.stats[1])?))?;
    let intents = PyList::empty(py);
    for i in &r.intents {
        let x = PyDict::new(py);
        x.set_item("time", i.time)?;
        x.set_item("side", i.shooter.side.letter().to_string())?;
        x.set_item("unum", i.shooter.unum)?;
        x.set_item("target_x", i.target.x)?;
        x.set_item("target_y", i.target.y)?;
        x.set_item("speed", i.speed)?;
        intents.append(x)?;
    }
    d.set_item("intents", intents)?;
    match &r.log {
        Some(f) => {
            let l = PyDict::new(py);
            l.set_item("rcg", f.rcg.to_string_lossy())?;
            l.set_item("rcl", f.rcl.as_ref().map(|p| p.to_string_lossy().into_owned()))?;
            d.set_item("log", l)?;
        }
        None => d.set_item("log", py.None())?,
    }
    Ok(d)
}

fn record_dict<'py>(py: Python<'py>, m: &MatchRecord) -> PyResult<Bound<'py, PyDict>> {
    let d = result_dict(py, &m.result)?;
    d.set_item("index", m.spec.index)?;
    d.set_item("round", m.spec.round)?;
    d.set_item("left", &m.left)?;
    d.set_item("left_index", m.spec.left)?;
    d.set_item("right_index", m.spec.right)?;
    d.set_item("right", &m.right)?;
    Ok(d)
}

/// Plays a full match between two presets (6000 cycles in two halves, or
/// `cycles` of normal time when given) and returns its result.
#[pyfunction]
#[pyo3(signature = (left, right, seed, profile = "v19", log_dir = None, gzip = false, cycles = None))]
#[allow(clippy::too_many_arguments)]
pub fn play_match<'py>(
    py: Python<'py>,
    left: &str,
    right: &str,
    seed: u64,
    profile: &str,
    log_dir: Option<String>,
    gzip: bool,
    cycles: Option<u32>,
) -> PyResult<Bound<'py, PyDict>> {
    let (l, r) = (preset("left", left)?, preset("right", right)?);
    let mut cfg = MatchConfig::new(self::profile(profile, cycles)?, seed);
    cfg.log = log_options(log_dir, gzip);
    let result = detach::run(py, move || {
        // A team that panics is a bug to report, not a crash of the interpreter.
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| play_preset_match(&cfg, &l, &r, &mut ()))).unwrap_or_else(|p| {
            let message = p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned());
            Err(MatchError::Panicked { index: 0, seed, message: message.unwrap_or_else(|| "unknown panic".into()) })
        })
    })?;
    result_dict(py, &result)
}

/// Plays a round robin of `teams` (each pair `rounds` times on each side) on
/// `workers` threads; `progress(done, total)` is called after each match
/// (from the worker threads, with the GIL). An exception it raises (or
/// Ctrl-C) stops the matches not yet started and is raised here.
#[pyfunction]
#[pyo3(signature = (teams, rounds, seed, workers, profile = "v19", log_dir = None, gzip = true, progress = None, cycles = None))]
#[allow(clippy::too_many_arguments)]
pub fn play_tournament<'py>(
    py: Python<'py>,
    teams: Vec<String>,
    rounds: u32,
    seed: u64,
    workers: usize,
    profile: &str,
    log_dir: Option<String>,
    gzip: bool,
    progress: Option<Py<PyAny>>,
    cycles: Option<u32>,
) -> PyResult<Bound<'py, PyList>> {
    let presets = teams.iter().map(|t| preset("teams", t)).collect::<Result<Vec<_>, _>>()?;
    let mut cfg = TournamentConfig::new(self::profile(profile, cycles)?, rounds, seed, workers);
    cfg.log = log_options(log_dir, gzip);
    let records = crate::detach::run_with_progress(py, progress.as_ref(), |report| {
        run_tournament(&cfg, &presets, report)
    })?;
    let list = PyList::empty(py);
    for m in &records {
        list.append(record_dict(py, m)?)?;
    }
    Ok(list)
}

/// [`play_tournament`] with the shots mined live: each match's observer is a
/// shot detector fed with its frames (no log needed). Returns `{"matches":
/// [record...], "shots": columns, "blocked": columns, "live": [per match:
/// intents, touches, modes, frames]}`; the shot tables of all matches are
/// concatenated in match order, each row's provenance `source = "match:<index>"`,
/// `match_id = "<index:04>-<left>-vs-<right>"`, the preset names and the profile.
#[pyfunction]
#[pyo3(signature = (teams, rounds, seed, workers, profile = "v19", progress = None, cycles = None, log_dir = None, gzip = true))]
#[allow(clippy::too_many_arguments)]
pub fn play_tournament_shots<'py>(
    py: Python<'py>,
    teams: Vec<String>,
    rounds: u32,
    seed: u64,
    workers: usize,
    profile: &str,
    progress: Option<Py<PyAny>>,
    cycles: Option<u32>,
    log_dir: Option<String>,
    gzip: bool,
) -> PyResult<Bound<'py, PyDict>> {
    use crate::mining::{live_dict, shot_table_dict};
    use goalmine_play::LiveMiner;
    use goalmine_mining::{Provenance, ShotTable};

    let presets = teams.iter().map(|t| preset("teams", t)).collect::<Result<Vec<_>, _>>()?;
    let prof = self::profile(profile, cycles)?;
    let profile_name = prof.name.clone();
    let mut cfg = TournamentConfig::new(prof, rounds, seed, workers);
    cfg.log = log_options(log_dir, gzip);
    let played = crate::detach::run_with_progress(py, progress.as_ref(), |report| {
        goalmine_play::play_tournament_with(&cfg, &presets, |_| LiveMiner::default(), report).map(|played| {
            // The detectors' last kicks are resolved off the GIL too.
            played
                .into_iter()
                .map(|(record, mut miner)| {
                    miner.finish();
                    (record, miner)
                })
                .collect::<Vec<_>>()
        })
    })?;
    let mut shots = ShotTable::new();
    let mut blocked = ShotTable::new();
    let matches = PyList::empty(py);
    let live = PyList::empty(py);
    for (record, miner) in &played {
        let from = Provenance {
            source: format!("match:{}", record.spec.index),
            match_id: format!("{:04}-{}-vs-{}", record.spec.index, record.left, record.right),
            left_team: record.left.clone(),
            right_team: record.right.clone(),
            profile: profile_name.clone(),
        };
        miner.add_to(&from, &mut shots, &mut blocked);
        matches.append(record_dict(py, record)?)?;
        let l = live_dict(py, miner, record.spec.index)?;
        l.set_item("index", record.spec.index)?;
        l.set_item("source", &from.source)?;
        l.set_item("match_id", &from.match_id)?;
        live.append(l)?;
    }
    let d = PyDict::new(py);
    d.set_item("matches", matches)?;
    d.set_item("shots", shot_table_dict(py, &shots)?)?;
    d.set_item("blocked", shot_table_dict(py, &blocked)?)?;
    d.set_item("live", live)?;
    Ok(d)
}

/// The goalie benchmark of `preset` (see `goalmine_play::bench_goalie`):
/// `{"preset", "profile", "rows": [per distance], "shots": {column: list}}`.
/// `progress(done, total)` is called after each shot.
#[pyfunction]
#[pyo3(signature = (preset, distances, shots, seed, workers, profile = "v19", max_angle_deg = 50.0, settle_cycles = 30, goalie_side = "left", progress = None))]
#[allow(clippy::too_many_arguments)]
pub fn bench_goalie<'py>(
    py: Python<'py>,
    preset: &str,
    distances: Vec<f64>,
    shots: usize,
    seed: u64,
    workers: usize,
    profile: &str,
    max_angle_deg: f64,
    settle_cycles: u32,
    goalie_side: &str,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let team = self::preset("preset", preset)?;
    let side = match goalie_side {
        "left" => goalmine_core::Side::Left,
        "right" => goalmine_core::Side::Right,
        other => {
            return Err(Error::UnknownName { arg: "goalie_side", what: "side", found: other.to_string(), expected: vec!["left".into(), "right".into()] }.into())
        }
    };
    let mut cfg = GoalieBenchConfig::new(self::profile(profile, None)?, distances, shots, seed, workers);
    cfg.max_angle_deg = max_angle_deg;
    cfg.settle_cycles = settle_cycles;
    cfg.goalie_side = side;
    let report = crate::detach::run_with_progress(py, progress.as_ref(), |report| bench_goalie_run(&team, &cfg, report))?;
    let d = PyDict::new(py);
    d.set_item("preset", &report.preset)?;
    d.set_item("profile", &report.profile)?;
    let rows = PyList::empty(py);
    for r in &report.rows {
        let row = PyDict::new(py);
        row.set_item("distance", r.distance)?;
        row.set_item("shots", r.shots)?;
        row.set_item("on_target", r.on_target)?;
        row.set_item("saveable", r.saveable)?;
        row.set_item("saved", r.saved)?;
        row.set_item("saved_saveable", r.saved_saveable)?;
        row.set_item("saveable_wide", r.saveable_wide)?;
        row.set_item("goals", r.goals)?;
        row.set_item("caught", r.caught)?;
        row.set_item("cleared", r.cleared)?;
        row.set_item("out", r.out)?;
        row.set_item("efficiency", r.efficiency)?;
        rows.append(row)?;
    }
    d.set_item("rows", rows)?;
    let s = &report.shots;
    let cols = PyDict::new(py);
    cols.set_item("distance", s.iter().map(|x| x.distance).collect::<Vec<_>>())?;
    cols.set_item("angle_deg", s.iter().map(|x| x.angle_deg).collect::<Vec<_>>())?;
    cols.set_item("ball_x", s.iter().map(|x| x.ball.x).collect::<Vec<_>>())?;
    cols.set_item("ball_y", s.iter().map(|x| x.ball.y).collect::<Vec<_>>())?;
    cols.set_item("target_y", s.iter().map(|x| x.target_y).collect::<Vec<_>>())?;
    cols.set_item("goalie_x", s.iter().map(|x| x.goalie.x).collect::<Vec<_>>())?;
    cols.set_item("goalie_y", s.iter().map(|x| x.goalie.y).collect::<Vec<_>>())?;
    cols.set_item("goalie_depth", s.iter().map(|x| x.goalie.x + goalmine_core::pitch::HALF_LENGTH).collect::<Vec<_>>())?;
    cols.set_item("cross_y", s.iter().map(|x| x.cross_y).collect::<Vec<_>>())?;
    cols.set_item("ball_cycles", s.iter().map(|x| x.ball_cycles).collect::<Vec<_>>())?;
    cols.set_item("on_target", s.iter().map(|x| x.on_target).collect::<Vec<_>>())?;
    cols.set_item("catch_cycle", s.iter().map(|x| x.catch_cycle).collect::<Vec<_>>())?;
    cols.set_item("saveable", s.iter().map(|x| x.saveable()).collect::<Vec<_>>())?;
    cols.set_item("outcome", s.iter().map(|x| x.outcome.name()).collect::<Vec<_>>())?;
    d.set_item("shots", cols)?;
    Ok(d)
}
