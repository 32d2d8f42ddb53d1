//! The client against a scripted server over loopback UDP, speaking the
//! protocol as rcss-protocol.md writes it down: init from the well-known
//! port, everything after from a dedicated socket per player, server_param,
//! player_param and the player types, then sense_body, fullstate and think
//! each cycle, `(done)` awaited from every player.

use goalmine_core::params::format_float as n;
use goalmine_core::{Frame, PlayMode, PlayerId, PlayerParams, PlayerType, ServerParams, Side, Vec2};
use goalmine_net::client::{connect_team, ClientError, ConnectOptions, ConnectReport};
use goalmine_team::{preset, Team};
use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

struct Player {
    socket: UdpSocket,
    init: String,
    side: Side,
    unum: u8,
}

struct FakeServer {
    well_known: UdpSocket,
    players: Vec<Player>,
    fullstate: bool,
    /// How long to wait for a player's next datagram.
    reply_timeout: Duration,
    synch: bool,
}

fn text(buf: &[u8]) -> String {
    String::from_utf8_lossy(buf).trim_end_matches('\0').to_string()
}

fn send(s: &UdpSocket, msg: &str) {
    let mut b = msg.as_bytes().to_vec();
    b.push(0);
    s.send(&b).unwrap();
}

fn param_line(head: &str, entries: Vec<(&'static str, goalmine_core::params::ParamValue)>) -> String {
    let items: String = entries.iter().map(|(k, v)| format!("({k} {v})")).collect();
    format!("({head} {items})")
}

impl FakeServer {
    fn new(fullstate: bool) -> Self {
        let well_known = UdpSocket::bind("127.0.0.1:0").unwrap();
        well_known.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
        FakeServer { well_known, players: Vec::new(), fullstate, reply_timeout: Duration::from_secs(5), synch: true }
    }

    fn port(&self) -> u16 {
        self.well_known.local_addr().unwrap().port()
    }

    fn accept(&mut self, count: usize) {
        let sp = ServerParams { synch_mode: self.synch, fullstate_l: self.fullstate, ..ServerParams::default() };
        let pp = PlayerParams::default();
        for k in 0..count {
            let mut buf = [0u8; 8192];
            let (len, from): (usize, SocketAddr) = self.well_known.recv_from(&mut buf).unwrap();
            let init = text(&buf[..len]);
            let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
            socket.connect(from).unwrap();
            socket.set_read_timeout(Some(self.reply_timeout)).unwrap();
            let unum = k as u8 + 1;
            send(&socket, &format!("(init l {unum} before_kick_off)"));
            send(&socket, &param_line("server_param", sp.entries()));
            send(&socket, &param_line("player_param", pp.entries()));
            for id in 0..pp.player_types {
                let t = PlayerType { id, ..PlayerType::default_of(&sp) };
                send(&socket, &param_line("player_type", t.entries()));
            }
            send(&socket, "(ok synch_see)");
            self.players.push(Player { socket, init, side: Side::Left, unum });
        }
    }

    /// One cycle to every player; returns each player's datagrams up to its `(done)`.
    fn cycle(&self, frame: &Frame) -> Vec<Vec<String>> {
        for p in &self.players {
            send(&p.socket, &format!("(sense_body {} (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))", frame.time));
            if self.fullstate {
                send(&p.socket, &fullstate_text(frame, p.side));
            }
            if self.synch {
                send(&p.socket, "(think)");
            }
        }
        if !self.synch {
            // Real time: whatever each player sends within the next 100 ms.
            std::thread::sleep(Duration::from_millis(100));
            return self
                .players
                .iter()
                .map(|p| {
                    p.socket.set_nonblocking(true).unwrap();
                    let mut got = Vec::new();
                    let mut buf = [0u8; 8192];
                    while let Ok(len) = p.socket.recv(&mut buf) {
                        got.push(text(&buf[..len]));
                    }
                    p.socket.set_nonblocking(false).unwrap();
                    got
                })
                .collect();
        }
        self.players
            .iter()
            .map(|p| {
                let mut got = Vec::new();
                let mut buf = [0u8; 8192];
                while let Ok(len) = p.socket.recv(&mut buf) {
                    let t = text(&buf[..len]);
                    // The team sends a cycle's commands and `(done)` in one datagram.
                    if let Some(commands) = t.strip_suffix("(done)") {
                        if !commands.is_empty() {
                            got.push(commands.to_string());
                        }
                        break;
                    }
                    got.push(t);
                }
                got
            })
            .collect()
    }
}

/// A v19 fullstate of `frame` for a player of `side` (section 6's format).
fn fullstate_text(f: &Frame, side: Side) -> String {
    let score = if side == Side::Left { f.score } else { [f.score[1], f.score[0]] };
    let mut s = format!(
        "(fullstate {} (pmode {}) (vmode high normal) (count 0 0 0 0 0 0 0 0 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (score {} {}) ((b) {} {} {} {})",
        f.time,
        f.play_mode.name(),
        score[0],
        score[1],
        n(f.ball.pos.x),
        n(f.ball.pos.y),
        n(f.ball.vel.x),
        n(f.ball.vel.y)
    );
    for p in f.players.iter().filter(|p| p.is_enabled()) {
        let g = if p.is_goalie() { " g" } else { "" };
        s += &format!(
            " ((p {} {}{} {}) {} {} {} {} {} {} (focus_point 0 0) (stamina {} {} {} 130600))",
            p.side.letter(),
            p.unum,
            g,
            p.player_type,
            n(p.pos.x),
            n(p.pos.y),
            n(p.vel.x),
            n(p.vel.y),
            n(p.body),
            n(p.neck),
            n(p.stamina),
            n(p.effort),
            n(p.recovery)
        );
    }
    s + ")"
}

/// Everyone connected, standing where rcssserver parks new players.
fn before_kick_off_frame() -> Frame {
    let mut f = Frame::empty();
    f.play_mode = PlayMode::BeforeKickOff;
    for (i, p) in f.players.iter_mut().enumerate() {
        let id = PlayerId::from_index(i);
        p.state = goalmine_core::state::STAND | if id.unum == 1 { goalmine_core::state::GOALIE } else { 0 };
        let sign = if id.side == Side::Left { -1.0 } else { 1.0 };
        p.pos = Vec2::new(sign * 3.0 * f64::from(id.unum), -37.0);
        (p.stamina, p.effort, p.recovery) = (8000.0, 1.0, 1.0);
    }
    f
}

fn run_client(port: u16, name: &str) -> std::thread::JoinHandle<Result<ConnectReport, ClientError>> {
    let mut opts = ConnectOptions::new("127.0.0.1", port, name);
    opts.silence_timeout = Duration::from_secs(5);
    let mid = preset("mid").unwrap();
    std::thread::spawn(move || connect_team(&opts, |side| Team::new(side, &mid, 1)))
}

#[test]
fn eleven_players_join_on_their_own_sockets_and_answer_every_think() {
    let mut server = FakeServer::new(true);
    let client = run_client(server.port(), "Goalmine");
    server.accept(11);
    assert_eq!(server.players[0].init, "(init Goalmine (version 19) (goalie))");
    assert!(server.players[1..].iter().all(|p| p.init == "(init Goalmine (version 19))"), "only unum 1 is the goalie");
    let local_ports: std::collections::HashSet<u16> =
        server.players.iter().map(|p| p.socket.peer_addr().unwrap().port()).collect();
    assert_eq!(local_ports.len(), 11, "each player has its own socket");

    let mut frame = before_kick_off_frame();
    let mut received = 0usize;
    for t in 0..3 {
        let answers = server.cycle(&frame);
        for (p, got) in server.players.iter().zip(&answers) {
            for d in got {
                received += d.matches('(').count();
                if t == 0 {
                    // Far from their kick-off places, every player moves there, in its own half.
                    let args: Vec<f64> = d.trim_start_matches("(move ").trim_end_matches(')').split(' ').map(|x| x.parse().unwrap()).collect();
                    assert!(d.starts_with("(move ") && args[0] < 0.0, "unum {}: {d}", p.unum);
                    frame.players[p.unum as usize - 1].pos = Vec2::new(args[0], args[1]);
                }
            }
            if t == 0 {
                assert_eq!(got.len(), 1, "unum {} sent one datagram: {got:?}", p.unum);
            }
        }
    }
    // Nothing after init went to the well-known port.
    server.well_known.set_nonblocking(true).unwrap();
    assert!(server.well_known.recv_from(&mut [0u8; 64]).is_err());

    for p in &server.players {
        send(&p.socket, "(hear 0 referee time_over)");
    }
    let report = client.join().unwrap().unwrap();
    assert!(report.finished && report.synch);
    assert_eq!(report.unums, (1..=11).collect::<Vec<u8>>());
    assert_eq!(report.cycles_answered, 3);
    assert_eq!(report.commands_sent as usize, received, "every command sent arrived");
    for p in &server.players {
        let mut buf = [0u8; 64];
        // A time_over that reached a socket the team had closed comes back as
        // a refused datagram, reported once by the next receive.
        let len = loop {
            match p.socket.recv(&mut buf) {
                Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => continue,
                r => break r.unwrap(),
            }
        };
        assert_eq!(text(&buf[..len]), "(bye)");
    }
}

#[test]
fn no_fullstate_is_an_error_naming_the_server_option() {
    let mut server = FakeServer::new(false);
    server.reply_timeout = Duration::from_millis(200);
    let client = run_client(server.port(), "NoFS");
    server.accept(11);
    let frame = before_kick_off_frame();
    let deadline = Instant::now() + Duration::from_secs(10);
    while !client.is_finished() && Instant::now() < deadline {
        server.cycle(&frame);
    }
    let err = client.join().unwrap().unwrap_err();
    assert_eq!(err.kind(), "no_fullstate");
    let msg = err.to_string();
    assert!(msg.contains("server::fullstate_l=true") && msg.contains("goalmine serve --fullstate-l"), "{msg}");
}

#[test]
fn a_refused_init_is_an_error_with_the_servers_reply() {
    let server = FakeServer::new(true);
    let client = run_client(server.port(), "Third");
    let mut buf = [0u8; 256];
    let (_, from) = server.well_known.recv_from(&mut buf).unwrap();
    server.well_known.send_to(b"(error no_more_team)\0", from).unwrap();
    let err = client.join().unwrap().unwrap_err();
    assert_eq!(err.kind(), "refused");
    assert!(err.to_string().contains("(error no_more_team)"), "{err}");
}

#[test]
fn no_server_is_a_timeout_naming_the_address() {
    let free = UdpSocket::bind("127.0.0.1:0").unwrap();
    let port = free.local_addr().unwrap().port();
    drop(free);
    let mut opts = ConnectOptions::new("127.0.0.1", port, "Alone");
    opts.init_timeout = Duration::from_millis(300);
    let err = connect_team(&opts, |side| Team::new(side, &preset("mid").unwrap(), 1)).unwrap_err();
    assert_eq!(err.kind(), "no_reply");
    assert!(err.to_string().contains(&format!("127.0.0.1:{port}")), "{err}");
}

#[test]
fn in_real_time_every_player_answers_within_the_cycle_without_done() {
    let mut server = FakeServer::new(true);
    server.synch = false;
    let client = run_client(server.port(), "RealTime");
    server.accept(11);
    let frame = before_kick_off_frame();
    for t in 0..3 {
        let answers = server.cycle(&frame);
        for (p, got) in server.players.iter().zip(&answers) {
            assert!(!got.iter().any(|d| d.contains("(done)")), "no (done) in real time: {got:?}");
            if t == 0 {
                assert!(got.len() == 1 && got[0].starts_with("(move "), "unum {}: {got:?}", p.unum);
            }
        }
    }
    for p in &server.players {
        send(&p.socket, "(hear 0 referee time_over)");
    }
    let report = client.join().unwrap().unwrap();
    assert!(report.finished && !report.synch);
    assert_eq!(report.cycles_answered, 3);
}
