//! Bindings of goalmine-log: read game and command logs, summarise them.

use crate::conversion::params_dict;
use crate::detach;
use crate::frames::frame_columns;
use goalmine_log::{read_rcg_with, read_rcl_with, Command, LogInfo, RclEvent, ReadOptions, Sender, Warning};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// (time, left name, right name, left score, right score) of a team record.
type TeamRow = (u32, Option<String>, Option<String>, u32, u32);

fn opts(lenient: bool) -> ReadOptions {
    ReadOptions { lenient, ..ReadOptions::default() }
}

fn warnings<'py>(py: Python<'py>, ws: &[Warning]) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for w in ws {
        let d = PyDict::new(py);
        d.set_item("kind", w.kind)?;
        d.set_item("message", w.to_string())?;
        d.set_item("line", w.loc.line)?;
        d.set_item("offset", w.loc.offset)?;
        list.append(d)?;
    }
    Ok(list)
}

/// Reads a game log (.rcg, any version, gz or not): header, teams, frames as
/// columns, play modes, team records, messages, warnings.
#[pyfunction]
#[pyo3(signature = (path, lenient = false))]
pub fn read_rcg<'py>(py: Python<'py>, path: String, lenient: bool) -> PyResult<Bound<'py, PyDict>> {
    let p = path.clone();
    let rcg = detach::run(py, move || read_rcg_with(&p, opts(lenient)))?;
    let d = PyDict::new(py);
    d.set_item("path", &path)?;
    d.set_item("format", goalmine_log::info::format_name(rcg.format))?;
    d.set_item("server_version", rcg.header.server_version.clone())?;
    d.set_item("server_params", params_dict(py, &rcg.header.server.entries())?)?;
    d.set_item("player_params", params_dict(py, &rcg.header.player.entries())?)?;
    let types = PyList::empty(py);
    for t in &rcg.header.player_types {
        types.append(params_dict(py, &t.entries())?)?;
    }
    d.set_item("player_types", types)?;
    d.set_item("teams", (rcg.teams[0].clone(), rcg.teams[1].clone()))?;
    d.set_item("score", rcg.final_score().map(|s| (s[0], s[1])))?;
    d.set_item("columns", frame_columns(py, &rcg.frames)?)?;
    let modes: Vec<(u32, &str)> = rcg.playmodes.iter().map(|(t, m)| (*t, m.name())).collect();
    d.set_item("playmodes", modes)?;
    let teams: Vec<TeamRow> = rcg
        .team_changes
        .iter()
        .map(|t| (t.time, t.names[0].clone(), t.names[1].clone(), t.score[0], t.score[1]))
        .collect();
    d.set_item("team_records", teams)?;
    let msgs: Vec<(u32, u32, &str)> = rcg.messages.iter().map(|m| (m.time, m.board, m.text.as_str())).collect();
    d.set_item("messages", msgs)?;
    d.set_item("warnings", warnings(py, &rcg.warnings)?)?;
    Ok(d)
}

/// Reads a command log (.rcl): one row per command or referee call.
#[pyfunction]
#[pyo3(signature = (path, lenient = false))]
pub fn read_rcl<'py>(py: Python<'py>, path: String, lenient: bool) -> PyResult<Bound<'py, PyDict>> {
    let p = path.clone();
    let rcl = detach::run(py, move || read_rcl_with(&p, opts(lenient)))?;
    // Columns: time, stoppage, line, kind (command/referee/other), team, unum
    // (0 = coach, -1 = trainer or none), command name, command text.
    let (mut time, mut stoppage, mut line) = (vec![], vec![], vec![]);
    let (mut kind, mut team, mut unum, mut name, mut text) = (vec![], vec![], vec![], vec![], vec![]);
    for e in &rcl.entries {
        let mut push = |k: &str, tm: Option<String>, u: i64, n: String, t: String| {
            time.push(e.time);
            stoppage.push(e.stoppage.map(i64::from).unwrap_or(-1));
            line.push(e.line);
            kind.push(k.to_string());
            team.push(tm);
            unum.push(u);
            name.push(n);
            text.push(t);
        };
        match &e.event {
            RclEvent::Commands { sender, commands } => {
                let (tm, u) = match sender {
                    Sender::Player { team, unum } => (Some(team.clone()), *unum as i64),
                    Sender::Coach { team } => (Some(team.clone()), 0),
                    Sender::Trainer => (None, -1),
                };
                for c in commands {
                    let (n, t) = match c {
                        Command::Body(b) => (b.name().to_string(), b.to_string()),
                        other => (command_name(other), format!("{other:?}")),
                    };
                    push("command", tm.clone(), u, n, t);
                }
            }
            RclEvent::Referee(msg) => push("referee", None, -1, "referee".into(), msg.clone()),
            RclEvent::Other(s) => push("other", None, -1, String::new(), s.clone()),
        }
    }
    let d = PyDict::new(py);
    d.set_item("path", &path)?;
    let cols = PyDict::new(py);
    cols.set_item("time", time)?;
    cols.set_item("stoppage", stoppage)?;
    cols.set_item("line", line)?;
    cols.set_item("kind", kind)?;
    cols.set_item("team", team)?;
    cols.set_item("unum", unum)?;
    cols.set_item("command", name)?;
    cols.set_item("text", text)?;
    d.set_item("columns", cols)?;
    d.set_item("warnings", warnings(py, &rcl.warnings)?)?;
    Ok(d)
}

fn command_name(c: &Command) -> String {
    match c {
        Command::Body(b) => b.name().to_string(),
        Command::TurnNeck(_) => "turn_neck".into(),
        Command::ChangeView { .. } => "change_view".into(),
        Command::Say(_) => "say".into(),
        Command::PointTo(_) => "pointto".into(),
        Command::AttentionTo(_) => "attentionto".into(),
        Command::ChangeFocus(..) => "change_focus".into(),
        Command::Other { name, .. } => name.clone(),
    }
}

/// `goalmine log info`: the summary of one game log as a JSON string.
#[pyfunction]
#[pyo3(signature = (path, lenient = false))]
pub fn log_info(py: Python<'_>, path: String, lenient: bool) -> PyResult<String> {
    detach::run(py, move || read_rcg_with(&path, opts(lenient)).map(|rcg| LogInfo::from_rcg(&rcg, &path).to_json()))
}
