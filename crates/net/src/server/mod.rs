//! `goalmine serve`: the engine behind rcssserver's UDP ports, so that any
//! rcssserver client can join it (rcss-protocol.md, version 19).
//!
//! * [`ServeConfig`], [`Server::bind`], [`Server::run`]: the server;
//! * [`params`]: the `server_param` / `player_param` / `player_type` messages;
//! * [`init`]: `init`, `reconnect`, `dispinit` and their error replies;
//! * [`player`]: a player slot and the execution of its commands;
//! * [`body`]: `sense_body` and `fullstate`;
//! * [`see`]: the visual sensor; [`audio`]: hear of says;
//! * [`coach`]: the trainer's and online coaches' commands, see_global;
//! * [`monitor`]: the monitor protocol v5 (`show` after every step);
//! * the cycle: `stadium` (players, receiving), `staff` (trainer, coaches,
//!   monitors) and `cycle` (timing,
//!   synch mode, the step, the sensors, the logs).

pub mod audio;
pub mod body;
pub mod coach;
mod cycle;
pub mod init;
pub mod monitor;
pub mod params;
pub mod player;
pub mod see;
mod sender;
pub mod socket;
mod staff;
mod stadium;

pub use params::{ObservationLengths, ProtocolParams};

use goalmine_core::{Profile, Side};
use goalmine_log::RecordedFiles;
use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::path::PathBuf;

/// How to run the server. `Default`: rcssserver's ports on all interfaces,
/// real time, the v19 profile with rcssserver's 2 extra halves and penalty
/// shoot-out (`nr_extra_halfs` 2, `penalty_shoot_outs` 1: a level match
/// goes on as on the real server), no fullstate, no logs, no auto mode.
#[derive(Debug, Clone, PartialEq)]
pub struct ServeConfig {
    /// The address the three well-known ports listen on.
    pub host: IpAddr,
    /// Players and monitors; trainer; online coaches (0 = any free port).
    pub port: u16,
    pub coach_port: u16,
    pub olcoach_port: u16,
    /// Synchronous mode: a cycle ends when every player has sent `(done)`.
    pub synch: bool,
    /// Physics and rules; `half_time` and the flags below are written into it.
    pub profile: Profile,
    /// Send `fullstate` to the left / right players.
    pub fullstate: [bool; 2],
    /// Seeds the world exactly as `World::new(profile, seed)` (player types, noise).
    pub seed: u64,
    /// Write the rcg and rcl here, as in-process matches do.
    pub log_dir: Option<PathBuf>,
    /// The match start time stamped on the logs (Unix seconds); None = now.
    pub log_start_unix_secs: Option<i64>,
    /// rcssserver's auto_mode: kick off when 22 players are in (after
    /// `kick_off_wait` cycles), each half; end the server after full time.
    pub auto: bool,
    /// Cycles in before_kick_off before an automatic kick-off (None = the
    /// profile's `kick_off_wait`, 100).
    pub kick_off_wait: Option<u32>,
    /// Half length in seconds of game time (None = the profile's 300).
    pub half_time: Option<i64>,
    /// rcssserver's `coach` mode: the trainer may connect on `coach_port`.
    pub coach_mode: bool,
    /// Auto mode kicks off when this many players are in (rcssserver: 22),
    /// or after `connect_wait` cycles of 50 ms with fewer.
    pub players_expected: usize,
    /// rcssserver's automatic player types at the first kick-off (on, as
    /// rcssserver; off keeps every type the world and the coaches chose, as
    /// in-process matches do).
    pub auto_player_types: bool,
}

impl Default for ServeConfig {
    fn default() -> Self {
        ServeConfig {
            host: IpAddr::V4(Ipv4Addr::UNSPECIFIED),
            port: 6000,
            coach_port: 6001,
            olcoach_port: 6002,
            synch: false,
            // Profile::v19 turns extra time off (goalmine's own matches end
            // after normal time); the server keeps rcssserver's defaults.
            profile: Profile::v19().with_extra_time(2, true),
            fullstate: [false, false],
            seed: 1,
            log_dir: None,
            log_start_unix_secs: None,
            auto: false,
            kick_off_wait: None,
            half_time: None,
            coach_mode: false,
            players_expected: 22,
            auto_player_types: true,
        }
    }
}

impl ServeConfig {
    /// Loopback on free ports: what tests and a match runner use.
    pub fn loopback() -> Self {
        ServeConfig { host: IpAddr::V4(Ipv4Addr::LOCALHOST), port: 0, coach_port: 0, olcoach_port: 0, ..Default::default() }
    }

    pub fn fullstate_for(&self, side: Side) -> bool {
        self.fullstate[side.index()]
    }
}

/// The ports the server actually listens on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ServerPorts {
    pub player: SocketAddr,
    pub trainer: SocketAddr,
    pub olcoach: SocketAddr,
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub struct ServeReport {
    pub team_names: [String; 2],
    pub score: [u32; 2],
    /// Game time at the end.
    pub cycles: u32,
    /// Simulation steps taken.
    pub steps: u64,
    /// The referee called time over.
    pub finished: bool,
    /// Synch-mode cycles that ended by timeout because someone did not send `(done)`.
    pub missed_cycles: u64,
    /// Datagrams received from clients (all ports).
    pub datagrams: u64,
    pub timing: CycleTiming,
    pub log: Option<RecordedFiles>,
}

/// Where the server's time went (wall clock; measured around each part).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CycleTiming {
    /// Engine steps taken.
    pub cycles: u64,
    /// In the engine's step (commands, movement, referee, stamina).
    pub step: std::time::Duration,
    /// Building and sending sense_body, fullstate, hear, see, see_global.
    pub sense: std::time::Duration,
    /// Reading and executing client datagrams (read calls that found something).
    pub receive: std::time::Duration,
    /// The whole run, waiting for clients included.
    pub wall: std::time::Duration,
}

/// What can stop the server.
#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    #[error("cannot listen on {addr} ({what}): {source}")]
    Bind { addr: SocketAddr, what: &'static str, source: std::io::Error },
    #[error("network error on the {what}: {source}")]
    Io { what: &'static str, source: std::io::Error },
    #[error("cannot write the logs in {dir}: {source}")]
    Log { dir: PathBuf, source: std::io::Error },
    #[error(transparent)]
    Param(#[from] goalmine_core::ParamError),
}

impl ServeError {
    /// A stable slug naming the kind of problem.
    pub fn kind(&self) -> &'static str {
        match self {
            ServeError::Bind { .. } => "bind_failed",
            ServeError::Io { .. } => "network_error",
            ServeError::Log { .. } => "log_write_failed",
            ServeError::Param(e) => e.kind(),
        }
    }
}

/// A bound server, ready to run.
pub struct Server {
    stadium: stadium::Stadium,
}

impl Server {
    /// Opens the three well-known ports and creates the world and the logs.
    pub fn bind(config: ServeConfig) -> Result<Server, ServeError> {
        Ok(Server { stadium: stadium::Stadium::new(config)? })
    }

    pub fn ports(&self) -> ServerPorts {
        self.stadium.ports
    }

    /// Runs until full time (auto mode) or forever.
    pub fn run(self) -> Result<ServeReport, ServeError> {
        self.run_until(&|| false)
    }

    /// Runs until full time (auto mode) or until `stop()` says so (checked
    /// at least every 100 ms). The logs are closed either way.
    pub fn run_until(mut self, stop: &dyn Fn() -> bool) -> Result<ServeReport, ServeError> {
        cycle::run(&mut self.stadium, stop)?;
        self.stadium.finish()
    }
}
