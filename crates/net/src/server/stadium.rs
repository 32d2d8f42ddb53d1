//! The server's state between cycles and everything that arrives: the
//! well-known ports (inits, reconnects, monitors, coaches) and each player's
//! own socket (commands), executed the moment they are read.
//!
//! Over ~500 lines because it is rcssserver's one receive loop: each kind of
//! client message is dispatched here, next to the state it changes.

use super::init::{self, InitError, PlayerPortHello};
use super::params::{self, ObservationLengths, ProtocolParams};
use super::player::{self, Context, Replies, Slot, ViewWidth};
use super::socket::{message_text, pollfd, wait_readable, ClientSocket, Listener, Outbox, MAX_MESSAGE};
use super::{ServeConfig, ServeError, ServeReport, ServerPorts};
use goalmine_core::{PlayMode, PlayerId, Rng, Side};
use super::see::{self, Landmark};
use super::audio::{CoachAudio, Said};
use super::coach::CoachConn;
use super::monitor::MonitorConn;
use goalmine_engine::{RefereeCall, World};
use goalmine_log::rcl::Sender;
use goalmine_log::{Header, LogRecorder, RecordOptions, WriteVersion};
use crate::udp::RecvBatch;
use std::io::Write;
use std::net::SocketAddr;

/// Messages every client gets at connection, built once.
pub(crate) struct InitMessages {
    pub server_param: Vec<u8>,
    /// For players of version < 19 (no noise rates).
    pub server_param_before_v19: Vec<u8>,
    pub server_param_monitor: Vec<u8>,
    pub player_param: Vec<u8>,
    /// `player_type` lines for v19 (v18 and v14-17 are built on demand).
    pub player_types_v19: Vec<Vec<u8>>,
}

pub(crate) struct Stadium {
    pub config: ServeConfig,
    pub proto: ProtocolParams,
    pub obs: ObservationLengths,
    pub world: World,
    pub slots: Vec<Slot>,
    pub ports: ServerPorts,
    pub(super) player_port: Listener,
    pub(super) trainer_port: Listener,
    pub(super) olcoach_port: Listener,
    pub init_msgs: InitMessages,
    pub recorder: Option<LogRecorder>,
    log_error: Option<std::io::Error>,
    /// Referee calls of the step (or trainer action) being run.
    pub calls: Vec<(u32, u32, RefereeCall)>,
    /// Scratch buffers: a message being built, the NUL-terminated copy, a received datagram.
    pub msg: Vec<u8>,
    pub scratch: Vec<u8>,
    pub(super) recv_buf: Vec<u8>,
    /// The poll(2) set, reused.
    pollfds: Vec<libc::pollfd>,
    /// While a player's sensors are being sent ([`Stadium::batch_for`]):
    /// that player and its messages so far.
    outbox: Outbox,
    outbox_for: Option<usize>,
    /// While the sensors are sent ([`Stadium::defer_batches`]): the
    /// players' finished batches, not sent yet; emptied outboxes for reuse;
    /// the second thread that sends one team's.
    deferring: bool,
    deferred: Vec<super::sender::Batch>,
    spare: Vec<Outbox>,
    sender: Option<super::sender::SenderThread>,
    /// Synch mode: the player whose `(done)` completed the last cycle.
    pub last_done: Option<usize>,
    /// recvmmsg's buffers for the players' sockets.
    recv_batch: Option<RecvBatch>,
    replies: Replies,
    text_replies: Vec<Vec<u8>>,
    pub missed_cycles: u64,
    pub datagrams: u64,
    rcl_pending: Vec<(u8, u32, u32, Sender, String)>,
    /// Reused buffers of fullstate's players part (before v18, v18+).
    pub fullstate_players: [Vec<u8>; 2],
    /// Where the server's time went.
    pub timing: super::CycleTiming,
    pub trainer: Option<CoachConn>,
    pub monitors: Vec<MonitorConn>,
    pub olcoaches: [Option<CoachConn>; 2],
    /// Says of this cycle, and those heard at the coming sense tick.
    pub said: Vec<Said>,
    pub to_hear: Vec<Said>,
    pub coach_audio: CoachAudio,
    pub coach_to_hear: CoachAudio,
    /// The 55 flags and goals.
    pub landmarks: Vec<Landmark>,
    /// The sensors' own generator (what see drops, point noise, audio order),
    /// apart from the world's so that the match does not depend on who looks.
    pub sensor_rng: Rng,
    /// Logical time of the asynchronous visual timer, in half milliseconds.
    pub visual_clock: u64,
    /// Auto mode: the step count when the players were in.
    pub all_in_at: Option<u64>,
    /// Players whose type a coach or the trainer chose (rcssserver's
    /// "substituted"): the first kick-off's automatic types keep them.
    pub coach_typed: [bool; 22],
    /// The first kick-off's automatic player types were given.
    pub types_assigned: bool,
    /// Auto mode kicks off with fewer than the expected players after this.
    pub connect_deadline: std::time::Instant,
}

impl Stadium {
    pub fn new(mut config: ServeConfig) -> Result<Self, ServeError> {
        let sp = &mut config.profile.server;
        if let Some(h) = config.half_time {
            sp.half_time = h;
        }
        sp.synch_mode = config.synch;
        sp.fullstate_l = config.fullstate[0];
        sp.fullstate_r = config.fullstate[1];
        sp.auto_mode = config.auto;
        if let Some(w) = config.kick_off_wait {
            sp.kick_off_wait = i64::from(w);
        }
        let world = World::new(config.profile.clone(), config.seed)?;
        let bind = |port: u16, what: &'static str| {
            let addr = SocketAddr::new(config.host, port);
            Listener::bind(addr).map_err(|source| ServeError::Bind { addr, what, source })
        };
        let player_port = bind(config.port, "player port")?;
        let trainer_port = bind(config.coach_port, "trainer port")?;
        let olcoach_port = bind(config.olcoach_port, "online coach port")?;
        let local = |l: &Listener, what| l.local_addr().map_err(|source| ServeError::Io { what, source });
        let ports = ServerPorts {
            player: local(&player_port, "player port")?,
            trainer: local(&trainer_port, "trainer port")?,
            olcoach: local(&olcoach_port, "online coach port")?,
        };
        let proto = ProtocolParams {
            port: i64::from(ports.player.port()),
            coach_port: i64::from(ports.trainer.port()),
            olcoach_port: i64::from(ports.olcoach.port()),
            coach: config.coach_mode,
            ..ProtocolParams::default()
        };
        let obs = ObservationLengths::v19();
        let proto_connect_wait = proto.connect_wait.clamp(0, 1 << 20) as u32;
        let mut player = world.profile.player.clone();
        player.random_seed = config.seed as i64;
        let init_msgs = InitMessages {
            server_param: params::server_param_message(&world.profile.server, &proto, false),
            server_param_before_v19: params::server_param_message_before_v19(&world.profile.server, &proto),
            server_param_monitor: params::server_param_message(&world.profile.server, &proto, true),
            player_param: params::player_param_message(&player),
            player_types_v19: world.player_types.iter().map(|t| params::player_type_message(t, 19, &obs, &proto)).collect(),
        };
        let recorder = match &config.log_dir {
            Some(dir) => {
                let header = Header {
                    server: world.profile.server.clone(),
                    player,
                    player_types: world.player_types.clone(),
                    ..Default::default()
                };
                let mut opts = RecordOptions::new(dir.clone());
                opts.start_unix_secs = config.log_start_unix_secs;
                // ULG6, as rcssserver 19 writes it: focus points and the change_focus counter.
                opts.version = WriteVersion::V6;
                let rec = LogRecorder::create(opts, &header).map_err(|source| ServeError::Log { dir: dir.clone(), source })?;
                Some(rec)
            }
            None => None,
        };
        let landmarks = see::landmarks(&world.profile.server);
        let sensor_rng = Rng::new(config.seed).fork(0x7365_6e73_6f72);
        Ok(Stadium {
            slots: (0..22).map(|i| Slot::new(PlayerId::from_index(i))).collect(),
            config,
            proto,
            obs,
            world,
            ports,
            player_port,
            trainer_port,
            olcoach_port,
            init_msgs,
            recorder,
            log_error: None,
            calls: Vec::new(),
            msg: Vec::with_capacity(MAX_MESSAGE),
            scratch: Vec::with_capacity(MAX_MESSAGE),
            recv_buf: vec![0; MAX_MESSAGE],
            pollfds: Vec::new(),
            outbox: Outbox::default(),
            outbox_for: None,
            deferring: false,
            deferred: Vec::new(),
            spare: Vec::new(),
            sender: None,
            recv_batch: None,
            last_done: None,
            replies: Vec::new(),
            text_replies: Vec::new(),
            missed_cycles: 0,
            datagrams: 0,
            rcl_pending: Vec::new(),
            fullstate_players: [Vec::with_capacity(4096), Vec::with_capacity(4096)],
            timing: super::CycleTiming::default(),
            landmarks,
            trainer: None,
            monitors: Vec::new(),
            olcoaches: [None, None],
            said: Vec::new(),
            to_hear: Vec::new(),
            coach_audio: CoachAudio::default(),
            coach_to_hear: CoachAudio::default(),
            sensor_rng,
            visual_clock: 0,
            all_in_at: None,
            coach_typed: [false; 22],
            types_assigned: false,
            connect_deadline: std::time::Instant::now() + std::time::Duration::from_millis(50) * proto_connect_wait,
        })
    }

    /// Runs a log write, keeping the first error for the end of the run.
    pub fn log(&mut self, write: impl FnOnce(&mut LogRecorder) -> std::io::Result<()>) {
        if self.log_error.is_none() {
            if let Some(r) = self.recorder.as_mut() {
                if let Err(e) = write(r) {
                    self.log_error = Some(e);
                }
            }
        }
    }

    /// Notes a client's message for the rcl. Messages wait until the next
    /// step or referee call and are then written client by client (l1..r11,
    /// trainer, coaches) rather than in arrival order, so that the same
    /// inputs give the same log bytes however the datagrams interleaved.
    pub(super) fn log_text(&mut self, sender: Sender, text: &[u8]) {
        if self.recorder.is_none() {
            return;
        }
        let key = match &sender {
            Sender::Player { team, unum } => {
                let side = usize::from(self.world.team_names[1] == *team && self.world.team_names[0] != *team);
                (side * 11 + usize::from(*unum).saturating_sub(1)) as u8
            }
            Sender::Trainer => 22,
            Sender::Coach { team } => 23 + u8::from(self.world.team_names[1] == *team),
        };
        let (t, s) = (self.world.time, self.world.stoppage);
        self.rcl_pending.push((key, t, s, sender, String::from_utf8_lossy(text).into_owned()));
    }

    /// Writes the noted messages (see [`Stadium::log_text`]).
    pub fn flush_rcl(&mut self) {
        if self.rcl_pending.is_empty() {
            return;
        }
        let mut pending = std::mem::take(&mut self.rcl_pending);
        pending.sort_by_key(|e| e.0);
        for (_, t, s, sender, text) in pending.drain(..) {
            self.log(|r| r.on_command_text(t, s, &sender, &text));
        }
        self.rcl_pending = pending;
    }

    /// Auto mode: the players are in, or waited for long enough.
    pub fn players_in(&self) -> bool {
        self.connected() >= self.config.players_expected || std::time::Instant::now() >= self.connect_deadline
    }

    pub fn coach_conns(&self) -> impl Iterator<Item = &CoachConn> {
        self.trainer.iter().chain(self.olcoaches.iter().flatten())
    }

    pub fn coach_conns_mut(&mut self) -> impl Iterator<Item = &mut CoachConn> {
        self.trainer.iter_mut().chain(self.olcoaches.iter_mut().flatten())
    }

    /// Players connected now.
    pub fn connected(&self) -> usize {
        self.slots.iter().filter(|s| s.socket.is_some() && self.world.players[s.id.index()].enabled).count()
    }

    /// Sends `msg` to player `i`; a failed send (the client is gone) drops it.
    pub fn send_to_player(&mut self, i: usize, msg: &[u8]) {
        let Some(sock) = self.slots[i].socket.as_ref() else { return };
        if self.outbox_for == Some(i) {
            self.outbox.push(msg);
            return;
        }
        if sock.send(msg, &mut self.scratch).is_err() {
            self.drop_player(i);
        }
    }

    /// From now on the messages to player `i` wait in the outbox until
    /// [`Stadium::flush_batch`] sends them with one system call (a cycle's
    /// sense_body, fullstate, see, hear and think).
    pub fn batch_for(&mut self, i: usize) {
        self.flush_batch();
        self.outbox_for = Some(i);
    }

    /// Sends the batched messages; a failure (the client is gone) drops the
    /// player. While deferring, the batch waits for [`Stadium::hand_over_deferred`]
    /// or [`Stadium::send_deferred`].
    pub fn flush_batch(&mut self) {
        let Some(i) = self.outbox_for.take() else { return };
        if self.deferring {
            if let Some(fd) = self.slots[i].socket.as_ref().map(ClientSocket::fd).filter(|_| !self.outbox.is_empty()) {
                let outbox = std::mem::replace(&mut self.outbox, self.spare.pop().unwrap_or_default());
                self.deferred.push((i, fd, outbox));
            }
            self.outbox.clear();
            return;
        }
        if !self.outbox.is_empty() {
            if let Some(sock) = self.slots[i].socket.as_ref() {
                if sock.send_all(&self.outbox).is_err() {
                    self.drop_player(i);
                }
            }
        }
        self.outbox.clear();
    }

    /// From now on finished batches wait ([`Stadium::flush_batch`]) until
    /// handed to the second thread or sent by [`Stadium::send_deferred`],
    /// which ends the deferring.
    pub fn defer_batches(&mut self) {
        self.flush_batch();
        self.deferring = true;
    }

    /// The batches deferred so far go out on the second thread (started
    /// here the first time) while this one goes on, sending the next ones
    /// as they are built; with no thread (it could not start) they wait
    /// for [`Stadium::send_deferred`].
    pub fn hand_over_deferred(&mut self) {
        self.flush_batch();
        if self.deferred.is_empty() || self.sender.as_ref().is_some_and(|s| s.busy()) {
            return;
        }
        if self.sender.is_none() {
            self.sender = super::sender::SenderThread::start().ok();
        }
        let Some(sender) = self.sender.as_mut() else { return };
        match sender.hand_over(std::mem::take(&mut self.deferred)) {
            // The rest goes out as it is built, alongside the thread's.
            Ok(()) => self.deferring = false,
            Err(back) => {
                self.deferred = back;
                self.sender = None;
            }
        }
    }

    /// Sends the batches still deferred on this thread, waits for the
    /// second thread's, drops the players whose send failed, and ends the
    /// deferring. Nothing else is sent (and no socket closed) before this.
    pub fn send_deferred(&mut self) {
        self.flush_batch();
        self.deferring = false;
        let mut failed = Vec::new();
        for (i, fd, outbox) in self.deferred.drain(..) {
            if super::socket::send_outbox(fd, &outbox).is_err() {
                failed.push(i);
            }
            self.spare.push(outbox);
        }
        if let Some((batches, more)) = self.sender.as_mut().and_then(|s| s.wait()) {
            failed.extend(more);
            let mut batches = batches;
            self.spare.extend(batches.drain(..).map(|(_, _, o)| o));
            // The emptied list is the next handover's.
            self.deferred = batches;
        }
        for o in &mut self.spare {
            o.clear();
        }
        for i in failed {
            self.drop_player(i);
        }
    }

    /// Sends the message in `self.msg` to player `i`.
    pub fn send_msg_to_player(&mut self, i: usize) {
        let msg = std::mem::take(&mut self.msg);
        self.send_to_player(i, &msg);
        self.msg = msg;
    }

    /// Takes a player off the pitch (it keeps its slot), as after `(bye)`.
    pub fn drop_player(&mut self, i: usize) {
        self.slots[i].socket = None;
        self.world.players[i].enabled = false;
    }

    /// Waits up to `timeout` until any socket has a datagram, then reads the
    /// sockets that have one; returns the datagrams read (0: timed out).
    pub fn wait_and_receive(&mut self, timeout: std::time::Duration) -> Result<usize, ServeError> {
        let mut fds = std::mem::take(&mut self.pollfds);
        fds.clear();
        // Players first, at their index; then every other socket.
        fds.extend(self.slots.iter().map(|s| pollfd(s.socket.as_ref().map_or(-1, ClientSocket::fd))));
        fds.extend(self.coach_conns().map(|c| pollfd(c.socket.fd())));
        fds.extend(self.monitors.iter().map(|m| pollfd(m.socket.fd())));
        fds.extend([&self.player_port, &self.trainer_port, &self.olcoach_port].map(|l| pollfd(l.fd())));
        let ready = wait_readable(&mut fds, timeout);
        let players: [bool; 22] = std::array::from_fn(|i| fds[i].revents != 0);
        let others = fds[22..].iter().any(|f| f.revents != 0);
        self.pollfds = fds;
        ready.map_err(|source| ServeError::Io { what: "sockets (poll)", source })?;
        if !others && !players.contains(&true) {
            return Ok(0);
        }
        let start = std::time::Instant::now();
        let n = self.receive_untimed(&players, others)?;
        self.timing.receive += start.elapsed();
        Ok(n)
    }

    /// Waits up to `timeout` until player `i`'s socket has a datagram
    /// (false: it timed out, or the player has no socket); reads nothing.
    pub fn wait_for_player(&mut self, i: usize, timeout: std::time::Duration) -> Result<bool, ServeError> {
        let Some(sock) = self.slots[i].socket.as_ref() else { return Ok(false) };
        let mut fd = [pollfd(sock.fd())];
        let ready = wait_readable(&mut fd, timeout).map_err(|source| ServeError::Io { what: "sockets (poll)", source })?;
        Ok(ready > 0)
    }

    /// Reads the players' sockets marked in `players` dry, and, with
    /// `others`, the coaches', monitors' and the well-known ports.
    fn receive_untimed(&mut self, players: &[bool; 22], others: bool) -> Result<usize, ServeError> {
        let mut n = 0;
        let mut batch = self.recv_batch.take().unwrap_or_else(|| RecvBatch::new(MAX_MESSAGE));
        for i in (0..22).filter(|&i| players[i]) {
            // A socket's whole queue per call; a full batch may have more behind it.
            while let Some(sock) = self.slots[i].socket.as_ref() {
                match batch.recv(sock.fd()) {
                    Ok(got) => {
                        for k in 0..got {
                            self.player_datagram(i, batch.get(k));
                        }
                        n += got;
                        if got < RecvBatch::CAPACITY {
                            break;
                        }
                    }
                    Err(_) => self.drop_player(i),
                }
            }
        }
        self.recv_batch = Some(batch);
        if !others {
            self.datagrams += n as u64;
            return Ok(n);
        }
        n += self.receive_coaches();
        n += self.receive_monitors();
        loop {
            let mut buf = std::mem::take(&mut self.recv_buf);
            let got = self.player_port.recv(&mut buf).map_err(|source| ServeError::Io { what: "player port", source })?;
            let Some((d, from)) = got else {
                self.recv_buf = buf;
                break;
            };
            let len = d.len();
            self.player_port_datagram(&buf[..len], from);
            self.recv_buf = buf;
            n += 1;
        }
        for port in [PortKind::Trainer, PortKind::OnlineCoach] {
            loop {
                let listener = if port == PortKind::Trainer { &self.trainer_port } else { &self.olcoach_port };
                let mut buf = std::mem::take(&mut self.recv_buf);
                let got = listener.recv(&mut buf).map_err(|source| ServeError::Io { what: port.name(), source })?;
                let Some((d, from)) = got else {
                    self.recv_buf = buf;
                    break;
                };
                let len = d.len();
                self.coach_port_datagram(port, &buf[..len], from);
                self.recv_buf = buf;
                n += 1;
            }
        }
        self.datagrams += n as u64;
        Ok(n)
    }

    fn player_datagram(&mut self, i: usize, datagram: &[u8]) {
        let (text, terminated) = message_text(datagram);
        let version = self.slots[i].version;
        if !terminated && version >= 8 {
            self.send_to_player(i, b"(warning message_not_null_terminated)");
        }
        let team = self.world.team_names[self.slots[i].id.side.index()].clone();
        self.log_text(Sender::Player { team, unum: self.slots[i].id.unum }, text);
        let mut replies = std::mem::take(&mut self.replies);
        let mut text_replies = std::mem::take(&mut self.text_replies);
        replies.clear();
        text_replies.clear();
        let mut ctx = Context { world: &mut self.world, proto: &self.proto, text_replies: &mut text_replies };
        let req = player::execute(&mut self.slots[i], text, &mut ctx, &mut replies);
        for r in replies.iter() {
            self.send_to_player(i, r.as_bytes());
        }
        for r in text_replies.iter() {
            self.send_to_player(i, r);
        }
        self.replies = replies;
        self.text_replies = text_replies;
        if let Some(text) = self.slots[i].said.take() {
            let speaker = self.slots[i].id;
            let at = self.world.players[i].pos;
            self.coach_hears_player(speaker, &text);
            self.said.push(Said { speaker, at, text });
        }
        if req.sense_body {
            super::body::sense_body(&mut self.msg, &self.world, &self.slots[i]);
            self.send_msg_to_player(i);
        }
        if req.bye {
            self.drop_player(i);
        }
    }

    fn player_port_datagram(&mut self, datagram: &[u8], from: SocketAddr) {
        let (text, _) = message_text(datagram);
        // A connected client that keeps writing to the well-known port.
        if let Some(i) = self.slots.iter().position(|s| s.socket.as_ref().is_some_and(|k| k.peer() == from)) {
            if self.slots[i].version >= 8 {
                self.send_to_player(i, b"(error only_init_allowed_on_init_port)");
                return;
            }
            self.player_datagram(i, datagram);
            return;
        }
        let result = match init::parse_player_port(text) {
            Ok(PlayerPortHello::Init { team, version, goalie }) => self.init_player(&team, version, goalie, from, text),
            Ok(PlayerPortHello::Reconnect { team, unum }) => self.reconnect_player(&team, unum, from, text),
            Ok(PlayerPortHello::Monitor { version }) => self.init_monitor(version, from, text),
            Err(e) => Err(e),
        };
        if let Err(e) = result {
            self.player_port.send_to(e.reply().as_bytes(), from, &mut self.scratch);
        }
    }

    /// The side of `team`, claiming a free side for a new name.
    fn claim_team(&mut self, team: &str) -> Result<Side, InitError> {
        for side in [Side::Left, Side::Right] {
            if self.world.team_names[side.index()] == team {
                return Ok(side);
            }
        }
        for side in [Side::Left, Side::Right] {
            if self.world.team_names[side.index()].is_empty() {
                self.world.team_names[side.index()] = team.to_string();
                let names = self.world.team_names.clone().map(|n| (!n.is_empty()).then_some(n));
                self.log(|r| {
                    r.set_team_names(names);
                    Ok(())
                });
                return Ok(side);
            }
        }
        Err(InitError::NoMoreTeam)
    }

    fn init_player(&mut self, team: &str, version: f64, goalie: bool, from: SocketAddr, text: &[u8]) -> Result<(), InitError> {
        let side = self.claim_team(team)?;
        if !init::player_version_supported(version) {
            return Err(InitError::NoMorePlayerOrGoalieOrIllegalVersion);
        }
        let base = side.index() * 11;
        let team_slots = &self.slots[base..base + 11];
        let has_goalie = team_slots.iter().any(|s| s.used && self.world.players[s.id.index()].goalie);
        let Some(k) = team_slots.iter().position(|s| !s.used) else {
            return Err(InitError::NoMorePlayerOrGoalieOrIllegalVersion);
        };
        if goalie && has_goalie {
            return Err(InitError::NoMorePlayerOrGoalieOrIllegalVersion);
        }
        let i = base + k;
        let socket = ClientSocket::open(self.ports.player, from).map_err(|_| InitError::ConnectionFailed)?;
        let version = version as u32;
        let visible_angle = self.world.profile.server.visible_angle;
        let slot = &mut self.slots[i];
        *slot = Slot::new(slot.id);
        slot.socket = Some(socket);
        slot.used = true;
        slot.version = version;
        slot.synch_see = version >= 18;
        slot.view = ViewWidth::Normal;
        self.world.connect(slot.id, goalie);
        self.world.players[i].view_width = slot.cone(visible_angle);
        let id = slot.id;
        self.log_text(Sender::Player { team: team.to_string(), unum: id.unum }, text);
        self.msg.clear();
        let _ = write!(self.msg, "(init {} {} {})", side.letter(), id.unum, self.world.play_mode.name());
        self.send_msg_to_player(i);
        self.send_parameters(i);
        if version >= 18 {
            self.send_to_player(i, b"(ok synch_see)");
        }
        Ok(())
    }

    fn reconnect_player(&mut self, team: &str, unum: u8, from: SocketAddr, text: &[u8]) -> Result<(), InitError> {
        if self.world.play_mode == PlayMode::PlayOn {
            return Err(InitError::CannotReconnectWhilePlayOn);
        }
        let side = [Side::Left, Side::Right]
            .into_iter()
            .find(|s| self.world.team_names[s.index()] == team)
            .ok_or(InitError::NoSuchTeamOrPlayer)?;
        let id = PlayerId::new(side, unum);
        let i = id.index();
        if self.world.players[i].red_card {
            return Err(InitError::RedCardedPlayer);
        }
        let socket = ClientSocket::open(self.ports.player, from).map_err(|_| InitError::ConnectionFailed)?;
        let slot = &mut self.slots[i];
        slot.socket = Some(socket);
        if !slot.used {
            slot.used = true;
            self.world.connect(id, false);
        }
        self.world.players[i].enabled = true;
        self.log_text(Sender::Player { team: team.to_string(), unum }, text);
        self.msg.clear();
        let _ = write!(self.msg, "(reconnect {} {})", side.letter(), self.world.play_mode.name());
        self.send_msg_to_player(i);
        self.send_parameters(i);
        Ok(())
    }

    /// server_param, player_param, every player_type and the changed types.
    fn send_parameters(&mut self, i: usize) {
        let msgs = std::mem::replace(&mut self.init_msgs, InitMessages::empty());
        let version = self.slots[i].version;
        self.send_to_player(i, if version >= 19 { &msgs.server_param } else { &msgs.server_param_before_v19 });
        self.send_to_player(i, &msgs.player_param);
        for (k, t) in self.world.player_types.clone().iter().enumerate() {
            if version >= 19 {
                self.send_to_player(i, &msgs.player_types_v19[k]);
            } else {
                let m = params::player_type_message(t, version, &self.obs, &self.proto);
                self.send_to_player(i, &m);
            }
        }
        self.init_msgs = msgs;
        let me = self.slots[i].id;
        for j in 0..22 {
            let p = &self.world.players[j];
            if p.enabled && p.player_type != 0 {
                self.msg.clear();
                if p.id.side == me.side {
                    let _ = write!(self.msg, "(change_player_type {} {})", p.id.unum, p.player_type);
                } else {
                    let _ = write!(self.msg, "(change_player_type {})", p.id.unum);
                }
                self.send_msg_to_player(i);
            }
        }
    }

    /// Closes the logs and reports.
    pub fn finish(mut self) -> Result<ServeReport, ServeError> {
        self.flush_rcl();
        let dir = self.config.log_dir.clone().unwrap_or_default();
        if let Some(e) = self.log_error.take() {
            return Err(ServeError::Log { dir, source: e });
        }
        let log = match self.recorder.take() {
            Some(r) => Some(r.finish().map_err(|source| ServeError::Log { dir, source })?),
            None => None,
        };
        Ok(ServeReport {
            team_names: self.world.team_names.clone(),
            score: self.world.score,
            cycles: self.world.time,
            steps: self.world.stats.steps,
            finished: self.world.play_mode == PlayMode::TimeOver,
            missed_cycles: self.missed_cycles,
            datagrams: self.datagrams,
            timing: self.timing,
            log,
        })
    }
}

impl InitMessages {
    pub(super) fn empty() -> Self {
        InitMessages { server_param: Vec::new(), server_param_before_v19: Vec::new(), server_param_monitor: Vec::new(), player_param: Vec::new(), player_types_v19: Vec::new() }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum PortKind {
    Trainer,
    OnlineCoach,
}

impl PortKind {
    fn name(self) -> &'static str {
        match self {
            PortKind::Trainer => "trainer port",
            PortKind::OnlineCoach => "online coach port",
        }
    }
}
