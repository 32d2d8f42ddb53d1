//! Bindings of goalmine-net's client: goalmine's team joining an rcssserver
//! (or `goalmine serve`) as eleven UDP clients, played without the GIL.

use crate::detach;
use crate::error::Error;
use goalmine_net::client::{connect_team as run_connect, ConnectOptions, ConnectReport};
use goalmine_team::{PolicySource, Team};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::time::Duration;

fn report_dict<'py>(py: Python<'py>, r: &ConnectReport) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("side", r.side.letter().to_string())?;
    d.set_item("team_name", &r.team_name)?;
    d.set_item("unums", r.unums.clone())?;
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
