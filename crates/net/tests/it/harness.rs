//! A server on free loopback ports in a thread, and raw UDP clients.

use goalmine_net::server::{ServeConfig, ServeReport, Server, ServerPorts};
use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

pub struct Running {
    pub ports: ServerPorts,
    stop: Arc<AtomicBool>,
    handle: Option<JoinHandle<ServeReport>>,
}

impl Running {
    pub fn start(config: ServeConfig) -> Running {
        let server = Server::bind(config).expect("bind");
        let ports = server.ports();
        let stop = Arc::new(AtomicBool::new(false));
        let flag = stop.clone();
        let handle = std::thread::spawn(move || server.run_until(&|| flag.load(Ordering::Relaxed)).expect("run"));
        Running { ports, stop, handle: Some(handle) }
    }

    /// Stops the server and returns its report.
    pub fn stop(mut self) -> ServeReport {
        self.stop.store(true, Ordering::Relaxed);
        self.handle.take().unwrap().join().expect("server thread")
    }

    /// Waits for a server that ends by itself (auto mode).
    pub fn join(mut self) -> ServeReport {
        self.handle.take().unwrap().join().expect("server thread")
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

/// A raw client: one UDP socket, like any rcssserver client.
pub struct Client {
    pub socket: UdpSocket,
    /// Where commands go: the well-known port until the first reply, then
    /// the client's own server socket.
    pub server: SocketAddr,
}

impl Client {
    pub fn new(server: SocketAddr) -> Client {
        let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
        socket.set_read_timeout(Some(Duration::from_secs(3))).unwrap();
        Client { socket, server }
    }

    /// Sends `text` with the terminating NUL.
    pub fn send(&self, text: &str) {
        let mut b = text.as_bytes().to_vec();
        b.push(0);
        self.socket.send_to(&b, self.server).unwrap();
    }

    pub fn send_raw(&self, bytes: &[u8]) {
        self.socket.send_to(bytes, self.server).unwrap();
    }

    /// The next message (NUL stripped) and where it came from.
    pub fn recv_from(&self) -> Option<(String, SocketAddr)> {
        let mut buf = vec![0u8; 16384];
        let (n, from) = self.socket.recv_from(&mut buf).ok()?;
        assert_eq!(buf[n - 1], 0, "every server message ends with a NUL: {:?}", String::from_utf8_lossy(&buf[..n]));
        Some((String::from_utf8(buf[..n - 1].to_vec()).unwrap(), from))
    }

    pub fn recv(&self) -> String {
        self.recv_from().expect("a message from the server").0
    }

    /// Sends an init and follows the reply to the client's own port; returns
    /// the init reply.
    pub fn init(&mut self, text: &str) -> String {
        self.send(text);
        let (reply, from) = self.recv_from().expect("an init reply");
        if !reply.starts_with("(error") {
            self.server = from;
        }
        reply
    }

    /// Reads until a message starting with `prefix` (others skipped), within `limit`.
    pub fn recv_until(&self, prefix: &str, limit: Duration) -> Option<String> {
        let end = Instant::now() + limit;
        while Instant::now() < end {
            match self.recv_from() {
                Some((m, _)) if m.starts_with(prefix) => return Some(m),
                Some(_) => {}
                None => return None,
            }
        }
        None
    }

    /// Every message that arrives within `window`.
    pub fn drain(&self, window: Duration) -> Vec<String> {
        let end = Instant::now() + window;
        let mut out = Vec::new();
        loop {
            let left = end.saturating_duration_since(Instant::now());
            if left.is_zero() {
                break;
            }
            self.socket.set_read_timeout(Some(left)).unwrap();
            match self.recv_from() {
                Some((m, _)) => out.push(m),
                None => break,
            }
        }
        self.socket.set_read_timeout(Some(Duration::from_secs(3))).unwrap();
        out
    }
}

/// A synch-mode config on loopback.
pub fn synch_config() -> ServeConfig {
    ServeConfig { synch: true, ..ServeConfig::loopback() }
}

/// Synch auto mode logging to a fresh temporary directory `goalmine-net-NAME-PID`
/// (returned, to remove after reading the logs); over after normal time
/// (no extra halves or penalties, whatever the score).
pub fn logged_auto_config(name: &str, players: usize, half_time: i64, kick_off_wait: u32) -> (ServeConfig, std::path::PathBuf) {
    let dir = std::env::temp_dir().join(format!("goalmine-net-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let config = ServeConfig {
        auto: true,
        kick_off_wait: Some(kick_off_wait),
        players_expected: players,
        half_time: Some(half_time),
        log_dir: Some(dir.clone()),
        log_start_unix_secs: Some(1_797_190_595),
        profile: goalmine_core::Profile::v19(),
        ..synch_config()
    };
    (config, dir)
}
