//! One match over loopback UDP, all in this process: `goalmine serve` on a
//! thread, goalmine's two teams as clients on two more (the loopback tests
//! and the UDP benchmark share it).

use goalmine_core::Profile;
use goalmine_net::client::{connect_team, ConnectOptions, ConnectReport};
use goalmine_net::server::{ServeConfig, ServeReport, Server};
use goalmine_play::{MatchConfig, MatchSeeds, KICK_OFF_DELAY};
use goalmine_team::{preset, Team};
use std::path::Path;
use std::sync::mpsc;
use std::time::Duration;

/// Fixed, so that two runs write the same log bytes.
pub const LOG_START: i64 = 1_797_190_595;

pub struct UdpMatch {
    pub server: ServeReport,
    /// [left, right].
    pub teams: [ConnectReport; 2],
    /// CPU seconds (user + system) of the server's thread and the two
    /// teams' threads [server, left, right]. Only the timing example reads
    /// it (the tests and the bench share this file).
    #[allow(dead_code)]
    pub thread_cpu: [f64; 3],
}

/// The calling thread's CPU time so far (user + system, getrusage).
pub fn thread_cpu_seconds() -> f64 {
    // SAFETY: getrusage fills the struct it is given.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_THREAD, &mut u) };
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(u.ru_utime) + t(u.ru_stime)
}

/// One match over UDP: the server on free loopback ports with its world
/// seeded as the in-process match of `seed` seeds it, both teams as
/// clients seeded as that match seeds its teams, kick-off after the same
/// before_kick_off steps.
pub fn udp_match(seed: u64, cycles: u32, log_dir: Option<&Path>) -> UdpMatch {
    let cfg = MatchConfig::new(Profile::v19(), seed).with_cycles(cycles).unwrap();
    let seeds = MatchSeeds::derive(seed);
    let mut serve = ServeConfig::loopback();
    serve.synch = true;
    serve.fullstate = [true, true];
    serve.auto = true;
    serve.seed = seeds.world;
    serve.profile = cfg.profile.clone();
    serve.kick_off_wait = Some(KICK_OFF_DELAY);
    // The in-process match keeps the world's player types.
    serve.auto_player_types = false;
    serve.log_dir = log_dir.map(Path::to_path_buf);
    serve.log_start_unix_secs = Some(LOG_START);
    let server = Server::bind(serve).unwrap();
    let port = server.ports().player.port();
    let server = std::thread::spawn(move || (server.run().unwrap(), thread_cpu_seconds()));
    let team = |name: &str, connected: Option<mpsc::Sender<()>>| {
        let mid = preset("mid").unwrap();
        let mut opts = ConnectOptions::new("127.0.0.1", port, name);
        opts.silence_timeout = Duration::from_secs(30);
        move || {
            let report = connect_team(&opts, |side| {
                // Called once every player is in: the other team may come.
                if let Some(tx) = connected {
                    let _ = tx.send(());
                }
                Team::new(side, &mid, if side.index() == 0 { seeds.left } else { seeds.right })
            })
            .unwrap();
            (report, thread_cpu_seconds())
        }
    };
    // The first team to connect plays on the left, so the right waits for it.
    let (tx, rx) = mpsc::channel();
    let left = std::thread::spawn(team("mid", Some(tx)));
    rx.recv_timeout(Duration::from_secs(20)).unwrap();
    let right = std::thread::spawn(team("mid-2", None));
    let ((left, left_cpu), (right, right_cpu)) = (left.join().unwrap(), right.join().unwrap());
    let (server, server_cpu) = server.join().unwrap();
    UdpMatch { server, teams: [left, right], thread_cpu: [server_cpu, left_cpu, right_cpu] }
}
