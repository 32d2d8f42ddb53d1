//! goalmine's team as eleven rcssserver clients in one process: each player
//! has its own UDP socket, makes its own `init`, learns its own server port
//! from the reply, and from then on talks only to that port. One thread
//! polls the eleven sockets and decides every
//! player's command for a cycle from the same fullstate frame, as the
//! in-process match does (`goalmine_play`'s runner).
//!
//! * synch mode (`synch_mode` on): the loop waits for every player's
//!   `(think)`, then answers each with its commands and `(done)`;
//! * real time: it answers once every player has the cycle's fullstate, or
//!   [`ConnectOptions::realtime_wait`] after the first one did.

use super::command::{command_count, command_text};
use super::error::ClientError;
use super::fullstate::FullstateHead;
use super::message::{parse_message, RefereeCall, SenseBody, ServerMessage};
use super::view::TeamView;
use goalmine_core::{PlayMode, PlayerId, PlayerType, Profile, Side};
use goalmine_engine::Observation;
use goalmine_log::Header;
use goalmine_team::{ShotIntent, Team, TeamStats};
use std::net::{SocketAddr, ToSocketAddrs, UdpSocket};
use std::time::{Duration, Instant};

/// The largest datagram rcssserver sends or reads.
pub const MAX_DATAGRAM: usize = 8192;

/// Sense_body messages a player may get without a fullstate before the
/// team concludes the server sends none.
const FULLSTATE_GRACE: u32 = 3;

/// How to join a server.
#[derive(Debug, Clone)]
pub struct ConnectOptions {
    pub host: String,
    /// The server's player port (rcssserver's `port`, 6000).
    pub port: u16,
    pub team_name: String,
    /// The uniform numbers to connect, in order; 1 connects as the goalie.
    /// The server numbers players in connection order, so connect the
    /// goalie first.
    pub players: Vec<u8>,
    /// How long to wait for each player's init reply.
    pub init_timeout: Duration,
    /// How long the server may stay silent before the team gives up.
    pub silence_timeout: Duration,
    /// Real-time mode: how long after a cycle's first fullstate to wait for
    /// the other players' before answering.
    pub realtime_wait: Duration,
}

impl ConnectOptions {
    pub fn new(host: &str, port: u16, team_name: &str) -> Self {
        ConnectOptions {
            host: host.to_string(),
            port,
            team_name: team_name.to_string(),
            players: (1..=11).collect(),
            init_timeout: Duration::from_secs(5),
            silence_timeout: Duration::from_secs(30),
            realtime_wait: Duration::from_millis(30),
        }
    }

    fn validate(&self) -> Result<(), ClientError> {
        let name_ok = (1..=15).contains(&self.team_name.len())
            && self.team_name.bytes().all(|b| (0x2B..=0x5F).contains(&b) || b.is_ascii_lowercase());
        if !name_ok {
            return Err(ClientError::Options(format!(
                "team name {:?}: 1-15 characters of letters, digits, `+-_./:` (what rcssserver accepts)",
                self.team_name
            )));
        }
        if self.players.is_empty() || self.players.iter().any(|u| !(1..=11).contains(u)) {
            return Err(ClientError::Options(format!("players {:?}: uniform numbers 1-11", self.players)));
        }
        Ok(())
    }
}

/// How the team's connection went.
#[derive(Debug, Clone, PartialEq)]
pub struct ConnectReport {
    pub side: Side,
    pub team_name: String,
    /// The uniform numbers the server gave, in connection order.
    pub unums: Vec<u8>,
    /// Whether the server ran in synch mode (its `synch_mode`).
    pub synch: bool,
    /// The last cycle seen.
    pub time: u32,
    /// Cycles the team answered.
    pub cycles_answered: u64,
    /// Commands sent (body commands and turn_necks), all players.
    pub commands_sent: u64,
    /// Score [left, right] as last seen.
    pub score: [u32; 2],
    /// The referee called time_over.
    pub finished: bool,
    /// The server's `(error ...)` / `(warning ...)` replies after init, with counts.
    pub server_replies: Vec<(String, u32)>,
    pub intents: Vec<ShotIntent>,
    pub stats: TeamStats,
}

/// One connected player.
struct Slot {
    id: PlayerId,
    socket: UdpSocket,
    /// The last fullstate as it came, and its head (read at once; the rest
    /// is read for one player per cycle: the others' differ only in the head).
    fullstate: Vec<u8>,
    head: Option<FullstateHead>,
    /// The fullstate arrived since this player last answered.
    fresh: bool,
    sense: SenseBody,
    senses_without_fullstate: u32,
    think: bool,
}

fn socket_err(unum: u8) -> impl Fn(std::io::Error) -> ClientError {
    move |source| ClientError::Socket { unum, source }
}

fn send(socket: &UdpSocket, text: &str, unum: u8) -> Result<(), ClientError> {
    let mut bytes = Vec::with_capacity(text.len() + 1);
    bytes.extend_from_slice(text.as_bytes());
    bytes.push(0);
    socket.send(&bytes).map(|_| ()).map_err(socket_err(unum))
}

/// Initialises one player: `(init TEAM (version 19)[(goalie)])` to the
/// well-known port, then the socket is connected to the port the reply
/// came from (rcssserver's dedicated socket for this client).
fn init_player(server: SocketAddr, opts: &ConnectOptions, unum: u8) -> Result<(UdpSocket, Side, u8), ClientError> {
    let local: SocketAddr = if server.is_ipv4() { "0.0.0.0:0" } else { "[::]:0" }.parse().expect("a literal address");
    let socket = UdpSocket::bind(local).map_err(socket_err(unum))?;
    let goalie = if unum == 1 { " (goalie)" } else { "" };
    let init = format!("(init {} (version 19){goalie})\0", opts.team_name);
    socket.set_read_timeout(Some(Duration::from_millis(100))).map_err(socket_err(unum))?;
    let started = Instant::now();
    let mut buf = vec![0u8; MAX_DATAGRAM];
    let mut last_send: Option<Instant> = None;
    while started.elapsed() < opts.init_timeout {
        // Resent each second: a lost datagram on a busy host, or a server
        // that is still starting.
        if last_send.is_none_or(|t| t.elapsed() >= Duration::from_secs(1)) {
            // A refused send (nothing listening yet) is retried like a lost one.
            let _ = socket.send_to(init.as_bytes(), server);
            last_send = Some(Instant::now());
        }
        let (n, from) = match socket.recv_from(&mut buf) {
            Ok(r) => r,
            Err(e) if matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut | std::io::ErrorKind::ConnectionRefused) => continue,
            Err(e) => return Err(ClientError::Socket { unum, source: e }),
        };
        match parse_message(&buf[..n]) {
            Ok(ServerMessage::Init { side, unum: given, .. }) => {
                socket.connect(from).map_err(socket_err(unum))?;
                socket.set_read_timeout(Some(Duration::from_millis(200))).map_err(socket_err(unum))?;
                return Ok((socket, side, given));
            }
            Ok(ServerMessage::Error(reply)) => return Err(ClientError::Refused { unum, reply }),
            _ => continue,
        }
    }
    Err(ClientError::NoReply { addr: server, unum, secs: opts.init_timeout.as_secs_f64() })
}

/// Connects the players of `opts.players` and plays until the referee calls
/// time over (then every player says `(bye)`), the server goes away, or it
/// stays silent for `opts.silence_timeout`. `make_team` builds the team
/// once the server has told the side.
pub fn connect_team(opts: &ConnectOptions, make_team: impl FnOnce(Side) -> Team) -> Result<ConnectReport, ClientError> {
    opts.validate()?;
    let server = (opts.host.as_str(), opts.port)
        .to_socket_addrs()
        .map_err(|source| ClientError::Resolve { host: opts.host.clone(), port: opts.port, source })?
        .next()
        .ok_or_else(|| ClientError::Resolve {
            host: opts.host.clone(),
            port: opts.port,
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "no address"),
        })?;
    let mut slots: Vec<Slot> = Vec::with_capacity(opts.players.len());
    let mut side = None;
    for &unum in &opts.players {
        let (socket, s, given) = init_player(server, opts, unum)?;
        side.get_or_insert(s);
        slots.push(Slot {
            id: PlayerId::new(s, given),
            socket,
            fullstate: Vec::with_capacity(MAX_DATAGRAM),
            head: None,
            fresh: false,
            sense: SenseBody::default(),
            senses_without_fullstate: 0,
            think: false,
        });
    }
    let side = side.expect("at least one player");
    for slot in &slots {
        slot.socket.set_nonblocking(true).map_err(socket_err(slot.id.unum))?;
    }
    let mut game = Game::new(side, opts, make_team(side));
    let outcome = game.run(&mut slots);
    for s in &slots {
        let _ = send(&s.socket, "(bye)", s.id.unum);
    }
    outcome?;
    Ok(game.report(&slots))
}

/// The team's side of the match: parameters, the shared frame, the team.
struct Game<'a> {
    side: Side,
    opts: &'a ConnectOptions,
    team: Team,
    header: Header,
    params_from: Option<usize>,
    profile: Option<Profile>,
    player_types: Vec<PlayerType>,
    view: TeamView,
    time: u32,
    score: [u32; 2],
    finished: bool,
    cycles_answered: u64,
    commands_sent: u64,
    intents: Vec<ShotIntent>,
    replies: Vec<(String, u32)>,
    first_fresh: Option<Instant>,
}

impl<'a> Game<'a> {
    fn new(side: Side, opts: &'a ConnectOptions, team: Team) -> Self {
        Game {
            side,
            opts,
            team,
            header: Header::default(),
            params_from: None,
            profile: None,
            player_types: Vec::new(),
            view: TeamView::new(side),
            time: 0,
            score: [0, 0],
            finished: false,
            cycles_answered: 0,
            commands_sent: 0,
            intents: Vec::new(),
            replies: Vec::new(),
            first_fresh: None,
        }
    }

    fn synch(&self) -> bool {
        self.header.server.synch_mode
    }

    /// One thread for the eleven sockets: epoll until any has datagrams,
    /// read each ready socket's queue in one call, answer when the cycle is
    /// complete.
    ///
    /// In synch mode a server sends a cycle's messages in the same order
    /// every cycle, so the player whose `(think)` came last is known from
    /// the cycle before: the thread then sleeps on that socket alone and
    /// reads the others once its think is in, rather than waking for each
    /// of the team's some 40 datagrams. When that guess fails (the first
    /// cycle, another server's order, a timeout) it waits on all sockets.
    fn run(&mut self, slots: &mut [Slot]) -> Result<(), ClientError> {
        use std::os::fd::AsRawFd;
        let err = |unum: u8| move |source| ClientError::Socket { unum, source };
        let mut epoll = crate::udp::Epoll::new().map_err(err(slots[0].id.unum))?;
        for (i, s) in slots.iter().enumerate() {
            epoll.add(s.socket.as_raw_fd(), i as u64).map_err(err(s.id.unum))?;
        }
        let mut batch = crate::udp::RecvBatch::new(MAX_DATAGRAM);
        let mut ready = Vec::with_capacity(slots.len());
        let mut last_heard = Instant::now();
        let mut last_think: Option<usize> = None;
        loop {
            let wait = match self.first_fresh {
                Some(t) if !self.synch() => self.opts.realtime_wait.saturating_sub(t.elapsed()),
                _ => Duration::from_millis(100),
            };
            let ms = i32::try_from(wait.as_micros().div_ceil(1000)).unwrap_or(i32::MAX);
            let mut got = 0;
            match last_think.filter(|&k| self.synch() && !slots[k].think) {
                Some(k) => {
                    let mut fd = [libc::pollfd { fd: slots[k].socket.as_raw_fd(), events: libc::POLLIN, revents: 0 }];
                    // SAFETY: `fd` is a live array of one pollfd.
                    let r = unsafe { libc::poll(fd.as_mut_ptr(), 1, ms) };
                    if r < 0 && std::io::Error::last_os_error().kind() != std::io::ErrorKind::Interrupted {
                        return Err(ClientError::Socket { unum: slots[k].id.unum, source: std::io::Error::last_os_error() });
                    }
                    if r > 0 {
                        let Some(n) = self.drain(slots, &mut batch, k)? else { return Ok(()) };
                        got += n;
                    }
                    if r == 0 || slots[k].think {
                        // The cycle's other datagrams are in (or something is amiss): read them all.
                        for i in (0..slots.len()).filter(|&i| i != k) {
                            let Some(n) = self.drain(slots, &mut batch, i)? else { return Ok(()) };
                            got += n;
                        }
                        if !slots.iter().all(|s| s.think) {
                            last_think = None;
                        }
                    }
                }
                None => {
                    let missing: Vec<bool> = slots.iter().map(|s| !s.think).collect();
                    ready.clear();
                    ready.extend(epoll.wait(ms).map_err(err(slots[0].id.unum))?.map(|t| t as usize));
                    for &i in &ready {
                        let Some(n) = self.drain(slots, &mut batch, i)? else { return Ok(()) };
                        got += n;
                    }
                    if slots.iter().all(|s| s.think) {
                        // The last of those whose think came in this round, in the server's order.
                        last_think = (0..slots.len()).rev().find(|&i| missing[i]);
                    }
                }
            }
            if got > 0 {
                last_heard = Instant::now();
            }
            if self.finished {
                return Ok(());
            }
            if self.synch() {
                if slots.iter().all(|s| s.think) {
                    self.answer(slots)?;
                }
            } else if slots.iter().all(|s| s.fresh) || self.first_fresh.is_some_and(|t| t.elapsed() >= self.opts.realtime_wait) {
                self.answer(slots)?;
            }
            if last_heard.elapsed() >= self.opts.silence_timeout {
                return Err(ClientError::Silent { secs: self.opts.silence_timeout.as_secs_f64(), time: self.time });
            }
        }
    }

    /// Reads and handles what is queued on player `i`'s socket; None: the
    /// server is gone after time over (the end of a match).
    fn drain(&mut self, slots: &mut [Slot], batch: &mut crate::udp::RecvBatch, i: usize) -> Result<Option<usize>, ClientError> {
        use std::os::fd::AsRawFd;
        match batch.recv(slots[i].socket.as_raw_fd()) {
            Ok(n) => {
                for k in 0..n {
                    self.on_datagram(slots, i, batch.get(k))?;
                }
                Ok(Some(n))
            }
            // The server is gone (ECONNREFUSED on a connected socket).
            Err(_) if self.finished => Ok(None),
            Err(e) => Err(ClientError::Socket { unum: slots[i].id.unum, source: e }),
        }
    }

    fn on_datagram(&mut self, slots: &mut [Slot], i: usize, bytes: &[u8]) -> Result<(), ClientError> {
        let slot = &mut slots[i];
        let bad = |e: super::message::MessageError| ClientError::BadMessage {
            unum: slot.id.unum,
            detail: e.to_string(),
            message: String::from_utf8_lossy(&bytes[..bytes.len().min(200)]).into_owned(),
        };
        if bytes.starts_with(b"(fullstate ") {
            let head = FullstateHead::read(bytes).map_err(bad)?;
            self.time = head.time;
            slot.senses_without_fullstate = 0;
            slot.head = Some(head);
            slot.fullstate.clear();
            slot.fullstate.extend_from_slice(bytes);
            slot.fresh = true;
            self.first_fresh.get_or_insert_with(Instant::now);
            return Ok(());
        }
        let msg = parse_message(bytes).map_err(bad)?;
        match msg {
            // Every player gets the same lines; the first player's are read.
            ServerMessage::ParamLine(line) if *self.params_from.get_or_insert(i) == i => {
                goalmine_log::read_param_line(&line, &mut self.header).map_err(|e| ClientError::Params(e.to_string()))?;
                self.profile = None;
            }
            ServerMessage::SenseBody(sb) => {
                self.time = sb.time;
                slot.sense = sb;
                slot.senses_without_fullstate += 1;
                if slot.senses_without_fullstate > FULLSTATE_GRACE {
                    return Err(ClientError::NoFullstate { side: self.side });
                }
            }
            ServerMessage::Referee { call, .. } => match call {
                RefereeCall::Mode(PlayMode::TimeOver) => self.finished = true,
                RefereeCall::Goal { side, score } => self.score[side.index()] = score,
                _ => {}
            },
            ServerMessage::Think => slot.think = true,
            ServerMessage::Error(r) | ServerMessage::Warning(r) => match self.replies.iter_mut().find(|(t, _)| *t == r) {
                Some((_, n)) => *n += 1,
                None => self.replies.push((r, 1)),
            },
            _ => {}
        }
        Ok(())
    }

    /// The profile and player types once the server has sent them all.
    fn ready(&mut self) -> bool {
        if self.profile.is_none() {
            let types = usize::try_from(self.header.player.player_types.max(1)).unwrap_or(1);
            if self.header.server_raw.is_empty() || self.header.player_raw.is_empty() || self.header.player_types.len() < types {
                return false;
            }
            self.profile = Some(self.header.profile());
            self.player_types = self.header.player_types.clone();
        }
        true
    }

    /// One cycle's answer: the frame from the players' fullstate, each
    /// player's command, `(done)` in synch mode.
    fn answer(&mut self, slots: &mut [Slot]) -> Result<(), ClientError> {
        self.first_fresh = None;
        let ready = self.ready();
        let newest = slots.iter().filter(|s| s.fresh).filter_map(|s| s.head.map(|h| (h.time, s))).max_by_key(|(t, _)| *t).map(|(_, s)| s);
        let have_frame = match (ready, newest) {
            (true, Some(s)) => {
                let detail = match parse_message(&s.fullstate) {
                    Ok(ServerMessage::Fullstate(fs)) => Ok(fs),
                    Ok(_) => Err("a fullstate".to_string()),
                    Err(e) => Err(e.to_string()),
                };
                let fs = detail.map_err(|detail| ClientError::BadMessage {
                    unum: s.id.unum,
                    detail,
                    message: String::from_utf8_lossy(&s.fullstate[..s.fullstate.len().min(200)]).into_owned(),
                })?;
                self.view.step(&fs);
                true
            }
            _ => false,
        };
        if have_frame {
            self.score = self.view.frame().score;
            for s in slots.iter() {
                if let Some(h) = s.head.filter(|_| s.fresh) {
                    self.view.own_counters(s.id, h.count, s.sense.tackle_count);
                }
            }
            self.cycles_answered += 1;
        }
        let profile = self.profile.clone();
        let mut text = String::new();
        for s in slots.iter_mut() {
            text.clear();
            if have_frame && s.fresh {
                if let Some(profile) = &profile {
                    let obs = Observation { frame: self.view.frame(), me: s.id, profile, player_types: &self.player_types };
                    let cmd = self.team.act(&obs);
                    text.push_str(&command_text(&cmd));
                    self.commands_sent += u64::from(command_count(&cmd));
                }
            }
            // One datagram for the cycle: the commands, then `(done)`
            // (rcssserver parses a datagram's commands in order).
            if self.synch() && s.think {
                text.push_str("(done)");
            }
            if !text.is_empty() {
                // NUL-terminated in place: no copy per datagram.
                text.push('\0');
                s.socket.send(text.as_bytes()).map_err(socket_err(s.id.unum))?;
            }
            s.fresh = false;
            s.think = false;
        }
        self.intents.extend(self.team.take_intents());
        Ok(())
    }

    fn report(&self, slots: &[Slot]) -> ConnectReport {
        ConnectReport {
            side: self.side,
            team_name: self.opts.team_name.clone(),
            unums: slots.iter().map(|s| s.id.unum).collect(),
            synch: self.synch(),
            time: self.time,
            cycles_answered: self.cycles_answered,
            commands_sent: self.commands_sent,
            score: self.score,
            finished: self.finished,
            server_replies: self.replies.clone(),
            intents: self.intents.clone(),
            stats: self.team.stats(),
        }
    }
}
