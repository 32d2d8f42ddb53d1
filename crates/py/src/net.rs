//! Bindings of goalmine-net's client: goalmine's team joining an rcssserver
//! (or `goalmine serve`) as eleven UDP clients, played without the GIL.

use crate::detach;
use crate::error::Error;
use goalmine_net::client::{connect_team as run_connect, ConnectOptions, ConnectReport};
use goalmine_play::MatchConfig;
use goalmine_play::external::{play_server_matches as run_server_matches, ServerMatch, ServerMatchRow};
use goalmine_team::{PolicySource, Team};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::time::Duration;

fn report_dict<'py>(py: Python<'py>, r: &ConnectReport) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("side", r.side.letter().to_string())?;
    d.set_item("team_name", &r.team_name)?;
    // As a list of ints (a Vec<u8> would become bytes).
    d.set_item("unums", r.unums.iter().map(|&u| u32::from(u)).collect::<Vec<u32>>())?;
    d.set_item("synch", r.synch)?;
    d.set_item("time", r.time)?;
    d.set_item("cycles_answered", r.cycles_answered)?;
    d.set_item("commands_sent", r.commands_sent)?;
    d.set_item("score", r.score.to_vec())?;
    d.set_item("finished", r.finished)?;
    d.set_item("server_replies", r.server_replies.clone())?;
    d.set_item("shots", r.intents.len())?;
    d.set_item("passes", r.stats.passes)?;
    Ok(d)
}

/// Connects preset `preset`'s team (its shoot policy, or `policy` when
/// given) to the server at `host:port` as players `players` (unum 1 is the
/// goalie), plays until the referee calls time over, and returns what
/// happened. `seed` drives the team's own decision noise.
#[pyfunction]
#[pyo3(signature = (preset, team_name, host = "127.0.0.1", port = 6000, players = None, policy = None, seed = 1, init_timeout = 5.0, silence_timeout = 30.0))]
#[allow(clippy::too_many_arguments)]
pub fn connect_team<'py>(
    py: Python<'py>,
    preset: &str,
    team_name: &str,
    host: &str,
    port: u16,
    players: Option<Vec<u8>>,
    policy: Option<&str>,
    seed: u64,
    init_timeout: f64,
    silence_timeout: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let preset = goalmine_team::preset(preset).ok_or_else(|| {
        PyErr::from(Error::UnknownName { arg: "preset", what: "preset", found: preset.to_string(), expected: goalmine_team::preset_names() })
    })?;
    let source = match policy {
        Some(p) => Some(py.detach(|| PolicySource::parse(p)).map_err(|e| crate::experiment::policy_error(py, "policy", &e))?),
        None => None,
    };
    let mut opts = ConnectOptions::new(host, port, team_name);
    if let Some(p) = players {
        opts.players = p;
    }
    let secs = |v: f64| Duration::from_secs_f64(if v.is_finite() { v.clamp(0.001, 86_400.0) } else { 30.0 });
    opts.init_timeout = secs(init_timeout);
    opts.silence_timeout = secs(silence_timeout);
    let report = detach::run(py, move || {
        run_connect(&opts, |side| match &source {
            Some(src) => Team::with_policy(side, preset.skill.clone(), src.build(), seed),
            None => Team::new(side, &preset, seed),
        })
        .map_err(Error::from)
    })?;
    report_dict(py, &report)
}

/// One match for [`play_server_matches`]: (server command, left command, right command,
/// left name, right name, fullstate left, fullstate right, seed, profile, cycles of normal time,
/// directory, timeout seconds).
type MatchSpec = (String, String, String, String, String, bool, bool, u64, String, Option<u32>, String, f64);

fn server_row_dict<'py>(py: Python<'py>, r: &ServerMatchRow) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("index", r.index)?;
    d.set_item("seed", r.seed)?;
    d.set_item("status", r.status.name())?;
    d.set_item("detail", &r.detail)?;
    d.set_item("teams", r.team_names.to_vec())?;
    d.set_item("ports", r.ports.to_vec())?;
    let logs = r.logs.as_ref();
    d.set_item("rcg", logs.map(|l| l.rcg.to_string_lossy().into_owned()))?;
    d.set_item("rcl", logs.and_then(|l| l.rcl.as_ref()).map(|p| p.to_string_lossy().into_owned()))?;
    d.set_item("score", logs.map(|l| vec![l.sides[0].goals, l.sides[1].goals]))?;
    d.set_item("log_teams", logs.map(|l| vec![l.sides[0].name.clone(), l.sides[1].name.clone()]))?;
    d.set_item("players", logs.map(|l| vec![l.sides[0].players, l.sides[1].players]))?;
    d.set_item("cycles", logs.map(|l| l.last_cycle))?;
    d.set_item("server_output", &r.output_tails[0])?;
    d.set_item("left_output", &r.output_tails[1])?;
    d.set_item("right_output", &r.output_tails[2])?;
    d.set_item("seconds", r.seconds)?;
    Ok(d)
}

/// Plays matches through server and team processes (goalmine-play's
/// external runner), `workers` at once; one row dict per match, in order,
/// whatever happened to it. `progress(done, total)` is called after each match.
#[pyfunction]
#[pyo3(signature = (matches, workers = 1, progress = None))]
pub fn play_server_matches<'py>(
    py: Python<'py>,
    matches: Vec<MatchSpec>,
    workers: usize,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyList>> {
    let mut specs: Vec<ServerMatch> = Vec::with_capacity(matches.len());
    for (server, left, right, ln, rn, fl, fr, seed, profile, cycles, dir, timeout) in matches {
        let mut m = ServerMatch::new(&server, [&left, &right], [&ln, &rn], seed, dir);
        m.fullstate = [fl, fr];
        // The server's half_time (seconds) for that normal time, by the profile's cycle length.
        if let Some(c) = cycles {
            let p = MatchConfig::new(crate::conversion::profile(&profile)?, seed).with_cycles(c).map_err(|e| PyErr::from(Error::from(e)))?;
            m.half_time_secs = u32::try_from(p.profile.server.half_time).ok();
        }
        m.timeout = Duration::from_secs_f64(if timeout.is_finite() { timeout.clamp(1.0, 86_400.0) } else { 600.0 });
        specs.push(m);
    }
    let rows = detach::run_with_progress(py, progress.as_ref(), |report| Ok::<_, Error>(run_server_matches(&specs, workers, report)))?;
    let list = PyList::empty(py);
    for r in &rows {
        list.append(server_row_dict(py, r)?)?;
    }
    Ok(list)
}

/// The round robin `goalmine tournament` plays in-process: (index, round,
/// left team index, right team index, match seed) per match, so that the
/// same tournament through a server plays the same matches.
#[pyfunction]
pub fn tournament_schedule(teams: usize, rounds: u32, seed: u64) -> Vec<(usize, u32, usize, usize, u64)> {
    goalmine_play::schedule(teams, rounds, seed).into_iter().map(|m| (m.index, m.round, m.left, m.right, m.seed)).collect()
}
