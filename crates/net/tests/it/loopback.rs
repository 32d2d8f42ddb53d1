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
    let server = std::thread::spawn(move || server.run().unwrap());
    let team = |name: &str, connected: Option<mpsc::Sender<()>>| {
        let mid = preset("mid").unwrap();
        let mut opts = ConnectOptions::new("127.0.0.1", port, name);
        opts.silence_timeout = Duration::from_secs(30);
        move || {
            connect_team(&opts, |side| {
                // Called once every player is in: the other team may come.
                if let Some(tx) = connected {
                    let _ = tx.send(());
                }
                Team::new(side, &mid, if side.index() == 0 { seeds.left } else { seeds.right })
            })
            .unwrap()
        }
    };
    // The first team to connect plays on the left, so the right waits for it.
    let (tx, rx) = mpsc::channel();
    let left = std::thread::spawn(team("mid", Some(tx)));
    rx.recv_timeout(Duration::from_secs(20)).unwrap();
    let right = std::thread::spawn(team("mid-2", None));
    let teams = [left.join().unwrap(), right.join().unwrap()];
    UdpMatch { server: server.join().unwrap(), teams }
}
