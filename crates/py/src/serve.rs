//! `goalmine serve`: the engine as an rcssserver, run without the GIL; Ctrl-C
//! (checked every 100 ms) stops it cleanly and closes its logs.

use crate::error::Error;
use goalmine_net::server::{ServeConfig, ServeReport, Server};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::cell::Cell;
use std::sync::Mutex;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// Binds the ports, calls `on_ready(player_port, trainer_port, olcoach_port)`
/// and serves until full time (auto mode) or Ctrl-C.
#[pyfunction]
#[pyo3(signature = (
    host = "0.0.0.0", port = 6000, coach_port = 6001, olcoach_port = 6002, synch = false, profile = "v19",
    fullstate_l = false, fullstate_r = false, seed = 1, log_dir = None, auto = false, half_time = None,
    kick_off_wait = None, coach_mode = false, players = 22, extra_halves = 2, penalty_shoot_outs = true, on_ready = None
))]
#[allow(clippy::too_many_arguments)]
pub fn serve<'py>(
    py: Python<'py>,
    host: &str,
    port: u16,
    coach_port: u16,
    olcoach_port: u16,
    synch: bool,
    profile: &str,
    fullstate_l: bool,
    fullstate_r: bool,
    seed: u64,
    log_dir: Option<PathBuf>,
    auto: bool,
    half_time: Option<i64>,
    kick_off_wait: Option<u32>,
    coach_mode: bool,
    players: usize,
    extra_halves: u32,
    penalty_shoot_outs: bool,
    on_ready: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let host = host.parse().map_err(|_| Error::Choice { arg: "host", found: host.to_string(), expected: &["an IP address"] })?;
    let config = ServeConfig {
        host,
        port,
        coach_port,
        olcoach_port,
        synch,
        // rcssserver's nr_extra_halfs / penalty_shoot_outs (2 and on by default, as there).
        profile: crate::conversion::profile(profile)?.with_extra_time(i64::from(extra_halves), penalty_shoot_outs),
        fullstate: [fullstate_l, fullstate_r],
        seed,
        log_dir,
        auto,
        half_time,
        kick_off_wait,
        coach_mode,
        players_expected: players,
        ..ServeConfig::default()
    };
    let server = crate::detach::run(py, move || Server::bind(config).map_err(Error::from))?;
    let ports = server.ports();
    if let Some(cb) = on_ready {
        cb.call1(py, (ports.player.port(), ports.trainer.port(), ports.olcoach.port()))?;
    }
    let interrupted: Mutex<Option<PyErr>> = Mutex::new(None);
    let report = py.detach(|| {
        let last = Cell::new(Instant::now());
        let stop = || {
            if last.get().elapsed() < Duration::from_millis(100) {
                return false;
            }
            last.set(Instant::now());
            match Python::attach(|py| py.check_signals()) {
                Ok(()) => false,
                Err(e) => {
                    interrupted.lock().unwrap_or_else(|p| p.into_inner()).get_or_insert(e);
                    true
                }
            }
        };
        server.run_until(&stop)
    });
    let report = report.map_err(Error::from)?;
    if let Some(e) = interrupted.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    report_dict(py, &report)
}

fn report_dict<'py>(py: Python<'py>, r: &ServeReport) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("teams", (r.team_names[0].clone(), r.team_names[1].clone()))?;
    d.set_item("score", (r.score[0], r.score[1]))?;
    d.set_item("cycles", r.cycles)?;
    d.set_item("steps", r.steps)?;
    d.set_item("finished", r.finished)?;
    d.set_item("missed_cycles", r.missed_cycles)?;
    d.set_item("datagrams", r.datagrams)?;
    match &r.log {
        Some(files) => {
            let log = PyDict::new(py);
            log.set_item("rcg", files.rcg.to_string_lossy().into_owned())?;
            log.set_item("rcl", files.rcl.as_ref().map(|p| p.to_string_lossy().into_owned()))?;
            d.set_item("log", log)?;
        }
        None => d.set_item("log", py.None())?,
    }
    Ok(d)
}
