//! Matches through a server process: the match runner that drives an
//! external server (`goalmine serve`, rcssserver, any program that speaks
//! its protocol) and two team processes (goalmine's team as clients,
//! helios-base's `start.sh`, ...).
//!
//! For each match the runner picks free UDP ports, starts the server, waits
//! until its player port is bound, starts the left team, then the right
//! once the server has a socket for a left player (the first team in plays
//! on the left), waits for the server
//! to end (full time; `auto_mode` ends it) within a timeout, ends what it
//! started (process groups, never by name), and finds the rcg/rcl the
//! server wrote. A team that crashes or never connects ends its match with a
//! row that says so, with the tail of its output; the other matches go on.
//!
//! Commands are shell templates. Server: `{port}`, `{coach_port}`,
//! `{olcoach_port}`, `{log_dir}`, `{seed}` (the match seed), `{world_seed}`
//! (the world's seed derived from it, as in-process matches use it),
//! `{half_time}` (seconds), `{kick_off_wait}` (the before_kick_off steps
//! an in-process match waits before its kick-off); a template without `{port}` is taken for
//! rcssserver and gets its options appended (ports, `auto_mode`, log
//! directories, fullstate for the sides that need it, normal time only).
//! Teams: `{host}`, `{port}`, `{coach_port}`, `{olcoach_port}`, `{team}`
//! (its name), `{seed}` (that side's team seed, as in-process matches
//! derive it). The three ports are consecutive, as rcssserver's defaults.

mod logs;
mod process;

use crate::config::MatchSeeds;
pub use logs::{MatchLogs, SideSeen};
pub use process::{free_udp_port_triple, group_sockets, tail, udp_port_bound};
use process::{describe, Launched};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// How much of a process's output a row keeps.
pub const OUTPUT_TAIL_BYTES: u64 = 2000;

/// One match to run through a server.
#[derive(Debug, Clone, PartialEq)]
pub struct ServerMatch {
    /// The server's shell template.
    pub server_cmd: String,
    /// The teams' shell templates [left, right].
    pub team_cmds: [String; 2],
    /// The names the teams connect with [left, right] (`{team}`).
    pub team_names: [String; 2],
    /// Sides whose players need fullstate (goalmine's team): rcssserver gets
    /// `server::fullstate_l/r=true` for them.
    pub fullstate: [bool; 2],
    pub seed: u64,
    /// Normal time of a half in seconds of the server's clock (`half_time`), if not the server's default.
    pub half_time_secs: Option<u32>,
    pub host: String,
    /// This match's directory: logs and the processes' output.
    pub dir: PathBuf,
    /// From the server's start to its end.
    pub timeout: Duration,
    /// How long the server may take to bind its player port.
    pub server_start_timeout: Duration,
    /// How long the teams may take to leave after the server ended.
    pub team_exit_grace: Duration,
    /// How long the right team waits for the left's first player to be in.
    pub team_start_wait: Duration,
}

impl ServerMatch {
    pub fn new(server_cmd: &str, team_cmds: [&str; 2], team_names: [&str; 2], seed: u64, dir: impl Into<PathBuf>) -> Self {
        ServerMatch {
            server_cmd: server_cmd.to_string(),
            team_cmds: team_cmds.map(str::to_string),
            team_names: team_names.map(str::to_string),
            fullstate: [false, false],
            seed,
            half_time_secs: None,
            host: "127.0.0.1".into(),
            dir: dir.into(),
            timeout: Duration::from_secs(600),
            server_start_timeout: Duration::from_secs(20),
            team_exit_grace: Duration::from_secs(5),
            team_start_wait: Duration::from_secs(15),
        }
    }
}

/// How a match through a server ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ServerMatchStatus {
    /// The server ended and wrote a game log with both teams in it.
    Ok,
    /// The server could not start, ended with an error, or wrote no game log.
    ServerFailed,
    /// A team's command ended with an error before the server did.
    LeftCrashed,
    RightCrashed,
    /// The game log shows no player of that side.
    LeftNotConnected,
    RightNotConnected,
    /// The server had not ended when the timeout came.
    Timeout,
    /// Stopped from outside (Ctrl-C, a progress callback).
    Cancelled,
}

impl ServerMatchStatus {
    pub fn name(self) -> &'static str {
        match self {
            ServerMatchStatus::Ok => "ok",
            ServerMatchStatus::ServerFailed => "server_failed",
            ServerMatchStatus::LeftCrashed => "left_crashed",
            ServerMatchStatus::RightCrashed => "right_crashed",
            ServerMatchStatus::LeftNotConnected => "left_not_connected",
            ServerMatchStatus::RightNotConnected => "right_not_connected",
            ServerMatchStatus::Timeout => "timeout",
            ServerMatchStatus::Cancelled => "cancelled",
        }
    }
}

/// One match's row.
#[derive(Debug, Clone, PartialEq)]
pub struct ServerMatchRow {
    pub index: usize,
    pub seed: u64,
    pub status: ServerMatchStatus,
    /// What happened, in words (which process ended how).
    pub detail: String,
    pub team_names: [String; 2],
    /// Ports used: player, coach, online coach.
    pub ports: [u16; 3],
    /// What the logs show (absent when the server wrote none).
    pub logs: Option<MatchLogs>,
    /// The last lines of the server's, the left and the right team's output.
    pub output_tails: [String; 3],
    pub seconds: f64,
}

fn quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', "'\\''"))
}

fn fill(template: &str, values: &[(&str, String)]) -> String {
    let mut s = template.to_string();
    for (k, v) in values {
        s = s.replace(&format!("{{{k}}}"), v);
    }
    s
}

/// The server command of `m` on `ports`.
pub fn server_command(m: &ServerMatch, ports: [u16; 3]) -> String {
    let seeds = MatchSeeds::derive(m.seed);
    let log_dir = quote(&m.dir.to_string_lossy());
    let values = [
        ("port", ports[0].to_string()),
        ("coach_port", ports[1].to_string()),
        ("olcoach_port", ports[2].to_string()),
        ("log_dir", log_dir.clone()),
        ("seed", m.seed.to_string()),
        ("world_seed", seeds.world.to_string()),
        ("half_time", m.half_time_secs.map(|h| h.to_string()).unwrap_or_default()),
        ("kick_off_wait", crate::KICK_OFF_DELAY.to_string()),
    ];
    if m.server_cmd.contains("{port}") {
        return fill(&m.server_cmd, &values);
    }
    let mut s = fill(&m.server_cmd, &values);
    s += &format!(
        " server::port={} server::coach_port={} server::olcoach_port={} server::auto_mode=true server::game_log_dir={log_dir} server::text_log_dir={log_dir} server::nr_extra_halfs=0 server::penalty_shoot_outs=false",
        ports[0], ports[1], ports[2]
    );
    for (on, name) in m.fullstate.iter().zip(["fullstate_l", "fullstate_r"]) {
        if *on {
            s += &format!(" server::{name}=true");
        }
    }
    if let Some(h) = m.half_time_secs {
        s += &format!(" server::half_time={h}");
    }
    s
}

/// Side `side`'s (0 left, 1 right) team command of `m` on `ports`.
pub fn team_command(m: &ServerMatch, side: usize, ports: [u16; 3]) -> String {
    let seeds = MatchSeeds::derive(m.seed);
    let seed = if side == 0 { seeds.left } else { seeds.right };
    fill(
        &m.team_cmds[side],
        &[
            ("host", quote(&m.host)),
            ("port", ports[0].to_string()),
            ("coach_port", ports[1].to_string()),
            ("olcoach_port", ports[2].to_string()),
            ("team", quote(&m.team_names[side])),
            ("seed", seed.to_string()),
        ],
    )
}

/// Plays one match through a server; never fails: every outcome is a row.
pub fn play_server_match(m: &ServerMatch, index: usize, cancel: &AtomicBool) -> ServerMatchRow {
    let started = Instant::now();
    let mut row = ServerMatchRow {
        index,
        seed: m.seed,
        status: ServerMatchStatus::ServerFailed,
        detail: String::new(),
        team_names: m.team_names.clone(),
        ports: [0; 3],
        logs: None,
        output_tails: Default::default(),
        seconds: 0.0,
    };
    let finish = |mut row: ServerMatchRow, procs: &mut Vec<Launched>| {
        for p in procs.iter_mut() {
            p.kill_group(Duration::from_secs(2));
        }
        for p in procs.iter() {
            let slot = match p.role {
                "server" => 0,
                "left" => 1,
                _ => 2,
            };
            row.output_tails[slot] = p.output_tail(OUTPUT_TAIL_BYTES);
        }
        row.seconds = started.elapsed().as_secs_f64();
        row
    };
    let mut procs: Vec<Launched> = Vec::new();
    if let Err(e) = std::fs::create_dir_all(&m.dir) {
        row.detail = format!("cannot create {}: {e}", m.dir.display());
        return finish(row, &mut procs);
    }
    let ports = match free_udp_port_triple() {
        Ok(p) => p,
        Err(e) => {
            row.detail = format!("no free UDP ports: {e}");
            return finish(row, &mut procs);
        }
    };
    row.ports = ports;
    match Launched::start("server", &server_command(m, ports), &m.dir) {
        Ok(p) => procs.push(p),
        Err(e) => {
            row.detail = format!("cannot start the server: {e}");
            return finish(row, &mut procs);
        }
    }
    // The teams start once the server listens.
    let until = Instant::now() + m.server_start_timeout;
    while !udp_port_bound(ports[0]) {
        if let Some(s) = procs[0].poll() {
            row.detail = format!("the server ended ({}) before it listened on port {}", describe(s), ports[0]);
            return finish(row, &mut procs);
        }
        if Instant::now() >= until || cancel.load(Ordering::Relaxed) {
            row.detail = format!("the server did not listen on UDP port {} within {:?}", ports[0], m.server_start_timeout);
            return finish(row, &mut procs);
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let server_sockets = group_sockets(procs[0].pid());
    for (side, role) in [(0, "left"), (1, "right")] {
        match Launched::start(role, &team_command(m, side, ports), &m.dir) {
            Ok(p) => procs.push(p),
            Err(e) => {
                row.status = if side == 0 { ServerMatchStatus::LeftCrashed } else { ServerMatchStatus::RightCrashed };
                row.detail = format!("cannot start the {role} team: {e}");
                return finish(row, &mut procs);
            }
        }
        if side == 0 {
            // The first team in plays on the left: the right starts once the
            // server has opened a socket for a left player, or the left's
            // command has ended (a start script that put its players in the
            // background, or one that failed: a row will say), or the wait is over.
            let until = (Instant::now() + m.team_start_wait).min(started + m.timeout);
            while group_sockets(procs[0].pid()) <= server_sockets
                && Instant::now() < until
                && procs[1].poll().is_none()
                && procs[0].poll().is_none()
                && !cancel.load(Ordering::Relaxed)
            {
                std::thread::sleep(Duration::from_millis(20));
            }
        }
    }
    let deadline = started + m.timeout;
    let server_exit = loop {
        if let Some(s) = procs[0].poll() {
            break s;
        }
        for (k, status) in [(1, ServerMatchStatus::LeftCrashed), (2, ServerMatchStatus::RightCrashed)] {
            if let Some(s) = procs[k].poll().filter(|s| !s.success()) {
                row.status = status;
                row.detail = format!("the {} team's command ended with {} before full time: {}", procs[k].role, describe(s), procs[k].command);
                return finish(row, &mut procs);
            }
        }
        if cancel.load(Ordering::Relaxed) {
            row.status = ServerMatchStatus::Cancelled;
            row.detail = "cancelled".into();
            return finish(row, &mut procs);
        }
        if Instant::now() >= deadline {
            row.status = ServerMatchStatus::Timeout;
            row.logs = MatchLogs::find(&m.dir).ok().flatten();
            let teams: Vec<String> = procs[1..]
                .iter_mut()
                .map(|p| match p.poll() {
                    Some(s) => format!("the {} team's command had ended ({})", p.role, describe(s)),
                    None => format!("the {} team's command was still running", p.role),
                })
                .collect();
            let seen = match &row.logs {
                Some(l) => format!("; the game log shows {} left and {} right players", l.sides[0].players, l.sides[1].players),
                None => "; no game log yet (a server in auto mode waits for all 22 players)".to_string(),
            };
            row.detail = format!("the server had not ended after {:?}: {}{seen}", m.timeout, teams.join(", "));
            return finish(row, &mut procs);
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    // Teams leave at time over or when the server goes; give them a moment.
    let until = Instant::now() + m.team_exit_grace;
    while procs[1..].iter_mut().any(|p| p.poll().is_none()) && Instant::now() < until {
        std::thread::sleep(Duration::from_millis(20));
    }
    let crashed = |p: &Launched| p.exit.is_some_and(|s| !s.success());
    let logs = MatchLogs::find(&m.dir);
    row.logs = logs.as_ref().ok().cloned().flatten();
    let (status, detail) = match (&logs, server_exit.success()) {
        (Err(e), _) => (ServerMatchStatus::ServerFailed, format!("the server ended ({}) but its game log cannot be read: {e}", describe(server_exit))),
        (Ok(None), _) => (ServerMatchStatus::ServerFailed, format!("the server ended ({}) without writing a game log in {}", describe(server_exit), m.dir.display())),
        (Ok(Some(l)), _) if l.sides[0].players == 0 => (ServerMatchStatus::LeftNotConnected, "no left player appears in the game log".to_string()),
        (Ok(Some(l)), _) if l.sides[1].players == 0 => (ServerMatchStatus::RightNotConnected, "no right player appears in the game log".to_string()),
        (Ok(Some(_)), _) if crashed(&procs[1]) => (ServerMatchStatus::LeftCrashed, format!("the left team's command ended with {}", describe(procs[1].exit.unwrap_or(server_exit)))),
        (Ok(Some(_)), _) if crashed(&procs[2]) => (ServerMatchStatus::RightCrashed, format!("the right team's command ended with {}", describe(procs[2].exit.unwrap_or(server_exit)))),
        (Ok(Some(_)), false) => (ServerMatchStatus::ServerFailed, format!("the server ended with {}", describe(server_exit))),
        (Ok(Some(l)), true) => (ServerMatchStatus::Ok, format!("full time at cycle {}", l.last_cycle)),
    };
    row.status = status;
    row.detail = detail;
    finish(row, &mut procs)
}

/// Plays `matches` through their servers, `workers` at once (each match on
/// its own ports); rows in input order. `report(done, total)` is called
/// after each match; when it returns false, the matches not started yet
/// are not played and the running ones are ended (rows `cancelled`).
pub fn play_server_matches(matches: &[ServerMatch], workers: usize, report: &(dyn Fn(usize, usize) -> bool + Sync)) -> Vec<ServerMatchRow> {
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let cancel = AtomicBool::new(false);
    let rows: Mutex<Vec<Option<ServerMatchRow>>> = Mutex::new(vec![None; matches.len()]);
    std::thread::scope(|s| {
        for _ in 0..workers.clamp(1, matches.len().max(1)) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= matches.len() {
                    return;
                }
                let row = if cancel.load(Ordering::Relaxed) {
                    cancelled_row(&matches[i], i)
                } else {
                    play_server_match(&matches[i], i, &cancel)
                };
                rows.lock().unwrap_or_else(|p| p.into_inner())[i] = Some(row);
                let d = done.fetch_add(1, Ordering::Relaxed) + 1;
                if !report(d, matches.len()) {
                    cancel.store(true, Ordering::Relaxed);
                }
            });
        }
    });
    let rows = rows.into_inner().unwrap_or_else(|p| p.into_inner());
    rows.into_iter().enumerate().map(|(i, r)| r.unwrap_or_else(|| cancelled_row(&matches[i], i))).collect()
}

fn cancelled_row(m: &ServerMatch, index: usize) -> ServerMatchRow {
    ServerMatchRow {
        index,
        seed: m.seed,
        status: ServerMatchStatus::Cancelled,
        detail: "not played: cancelled".into(),
        team_names: m.team_names.clone(),
        ports: [0; 3],
        logs: None,
        output_tails: Default::default(),
        seconds: 0.0,
    }
}
