//! The clients that are not players: the trainer, the online coaches and
//! monitors (their inits, datagrams and broadcasts), as more of [`Stadium`].

use super::coach::{self, CoachConn, CoachEffects};
use super::init::{self, InitError};
use super::monitor::{self, MonitorCommand, MonitorConn};
use super::socket::{message_text, ClientSocket};
use super::stadium::{InitMessages, PortKind, Stadium};
use goalmine_core::{PlayerId, Side};
use goalmine_log::rcl::Sender;
use std::net::SocketAddr;

impl Stadium {
    pub(super) fn coach_port_datagram(&mut self, port: PortKind, datagram: &[u8], from: SocketAddr) {
        let (text, _) = message_text(datagram);
        let result = match port {
            PortKind::Trainer => self.init_trainer(text, from),
            PortKind::OnlineCoach => self.init_online_coach(text, from),
        };
        if let Err(e) = result {
            let listener = if port == PortKind::Trainer { &self.trainer_port } else { &self.olcoach_port };
            listener.send_to(e.reply().as_bytes(), from, &mut self.scratch);
        }
    }

    pub(super) fn init_monitor(&mut self, version: i64, from: SocketAddr, _text: &[u8]) -> Result<(), InitError> {
        if !monitor::SUPPORTED_VERSIONS.contains(&version) {
            return Err(InitError::IllegalClientVersion);
        }
        let socket = ClientSocket::open(self.ports.player, from).map_err(|_| InitError::ConnectionFailed)?;
        let mut scratch = std::mem::take(&mut self.scratch);
        let msgs = &self.init_msgs;
        let mut ok = socket.send(&msgs.server_param_monitor, &mut scratch).is_ok();
        ok &= socket.send(&msgs.player_param, &mut scratch).is_ok();
        for t in &msgs.player_types_v19 {
            ok &= socket.send(t, &mut scratch).is_ok();
        }
        self.scratch = scratch;
        if ok {
            self.monitors.push(MonitorConn { socket, version });
        }
        Ok(())
    }

    /// Sends one message to every monitor; those that are gone are dropped.
    pub fn send_to_monitors(&mut self, msg: &[u8]) {
        let mut scratch = std::mem::take(&mut self.scratch);
        self.monitors.retain(|m| m.socket.send(msg, &mut scratch).is_ok());
        self.scratch = scratch;
    }

    pub(super) fn receive_monitors(&mut self) -> usize {
        let mut n = 0;
        let mut k = 0;
        while k < self.monitors.len() {
            let mut buf = std::mem::take(&mut self.recv_buf);
            let got = self.monitors[k].socket.recv(&mut buf).map(|d| d.map(<[u8]>::len));
            match got {
                Ok(Some(len)) => {
                    n += 1;
                    let (text, _) = message_text(&buf[..len]);
                    match monitor::parse_command(text) {
                        MonitorCommand::Start => {
                            let mut sink = super::cycle::CallSink { calls: &mut self.calls };
                            goalmine_engine::trainer::start(&mut self.world, &mut sink);
                            super::cycle::announce_calls(self);
                        }
                        MonitorCommand::Bye => {
                            self.monitors.remove(k);
                            self.recv_buf = buf;
                            continue;
                        }
                        MonitorCommand::Unsupported => {
                            let m = format!("(msg {} 1 \"(error illegal_command_form)\")", self.world.time);
                            let mut scratch = std::mem::take(&mut self.scratch);
                            let _ = self.monitors[k].socket.send(m.as_bytes(), &mut scratch);
                            self.scratch = scratch;
                        }
                    }
                }
                Ok(None) => k += 1,
                Err(_) => {
                    self.monitors.remove(k);
                }
            }
            self.recv_buf = buf;
        }
        n
    }

    fn init_trainer(&mut self, text: &[u8], from: SocketAddr) -> Result<(), InitError> {
        if !self.config.coach_mode {
            return Err(InitError::OfflineCoachWithoutCoachMode);
        }
        let version = match init::parse_trainer_init(text) {
            Some(v) => v?,
            None => return Err(InitError::UnknownCommand),
        };
        if self.trainer.is_some() {
            return Err(InitError::AlreadyHaveOfflineCoach);
        }
        let socket = ClientSocket::open(self.ports.trainer, from).map_err(|_| InitError::ConnectionFailed)?;
        self.log_text(Sender::Trainer, text);
        self.trainer = Some(CoachConn::new(socket, version as u32, None));
        self.send_to_coach(None, b"(init ok)");
        self.send_coach_parameters(None);
        Ok(())
    }

    fn init_online_coach(&mut self, text: &[u8], from: SocketAddr) -> Result<(), InitError> {
        let hello = init::parse_online_coach_init(text)?;
        let side = [Side::Left, Side::Right]
            .into_iter()
            .find(|s| self.world.team_names[s.index()] == hello.team)
            .ok_or(InitError::NoSuchTeam)?;
        if self.olcoaches[side.index()].is_some() {
            return Err(InitError::AlreadyHaveCoach);
        }
        let socket = ClientSocket::open(self.ports.olcoach, from).map_err(|_| InitError::ConnectionFailed)?;
        self.log_text(Sender::Coach { team: hello.team.clone() }, text);
        self.olcoaches[side.index()] = Some(CoachConn::new(socket, hello.version as u32, Some(side)));
        let reply = format!("(init {} ok)", side.letter());
        self.send_to_coach(Some(side), reply.as_bytes());
        self.send_coach_parameters(Some(side));
        for j in 0..22 {
            let p = &self.world.players[j];
            if p.enabled && p.player_type != 0 {
                let m = if p.id.side == side {
                    format!("(change_player_type {} {})", p.id.unum, p.player_type)
                } else {
                    format!("(change_player_type {})", p.id.unum)
                };
                self.send_to_coach(Some(side), m.as_bytes());
            }
        }
        Ok(())
    }

    fn send_coach_parameters(&mut self, who: Option<Side>) {
        let msgs = std::mem::replace(&mut self.init_msgs, InitMessages::empty());
        self.send_to_coach(who, &msgs.server_param);
        self.send_to_coach(who, &msgs.player_param);
        for t in &msgs.player_types_v19 {
            self.send_to_coach(who, t);
        }
        self.init_msgs = msgs;
    }

    fn coach_slot(&mut self, who: Option<Side>) -> &mut Option<CoachConn> {
        match who {
            None => &mut self.trainer,
            Some(s) => &mut self.olcoaches[s.index()],
        }
    }

    /// Sends to the trainer (`None`) or a side's online coach; a failed send drops it.
    pub fn send_to_coach(&mut self, who: Option<Side>, msg: &[u8]) {
        let mut scratch = std::mem::take(&mut self.scratch);
        let slot = self.coach_slot(who);
        if let Some(c) = slot.as_ref() {
            if c.socket.send(msg, &mut scratch).is_err() {
                *slot = None;
            }
        }
        self.scratch = scratch;
    }

    /// Every pending datagram of the trainer and the online coaches.
    pub(super) fn receive_coaches(&mut self) -> usize {
        let mut n = 0;
        for who in [None, Some(Side::Left), Some(Side::Right)] {
            loop {
                let mut buf = std::mem::take(&mut self.recv_buf);
                let got = match self.coach_slot(who).as_ref() {
                    Some(c) => c.socket.recv(&mut buf).map(|d| d.map(<[u8]>::len)),
                    None => Ok(None),
                };
                match got {
                    Ok(Some(len)) => {
                        self.coach_datagram(who, &buf[..len]);
                        n += 1;
                        self.recv_buf = buf;
                    }
                    Ok(None) => {
                        self.recv_buf = buf;
                        break;
                    }
                    Err(_) => {
                        *self.coach_slot(who) = None;
                        self.recv_buf = buf;
                        break;
                    }
                }
            }
        }
        n
    }

    fn coach_datagram(&mut self, who: Option<Side>, datagram: &[u8]) {
        let (text, _) = message_text(datagram);
        let text = String::from_utf8_lossy(text).into_owned();
        let sender = match who {
            None => Sender::Trainer,
            Some(s) => Sender::Coach { team: self.world.team_names[s.index()].clone() },
        };
        self.log_text(sender, text.as_bytes());
        let Some(mut conn) = self.coach_slot(who).take() else { return };
        let mut reply = std::mem::take(&mut self.msg);
        let fx: CoachEffects = match who {
            None => {
                let mut sink = super::cycle::CallSink { calls: &mut self.calls };
                coach::trainer_command(&text, &mut conn, &mut self.world, &mut self.coach_audio, &mut sink, &mut reply)
            }
            Some(_) => coach::online_coach_command(&text, &mut conn, &mut self.world, &mut self.coach_audio, &mut reply),
        };
        *self.coach_slot(who) = Some(conn);
        if !reply.is_empty() {
            self.send_to_coach(who, &reply);
        }
        self.msg = reply;
        super::cycle::announce_calls(self);
        if let Some((id, t)) = fx.type_change {
            self.coach_typed[id.index()] = true;
            self.announce_type_change(id, t);
        }
        if fx.bye {
            *self.coach_slot(who) = None;
        }
    }

    /// rcssserver's automatic player types at the first kick-off (unless
    /// `allow_mult_default_type`): per team, the goalie first, then the
    /// others by uniform number, each player the coach did not type (or
    /// whose type is over `pt_max`) gets the lowest type still under
    /// `pt_max`; each change is announced like a substitution.
    pub(super) fn assign_first_kick_off_types(&mut self) {
        if self.types_assigned || !self.config.auto_player_types || self.world.profile.player.allow_mult_default_type {
            return;
        }
        self.types_assigned = true;
        let pt_max = self.world.profile.player.pt_max.max(0) as usize;
        let n_types = self.world.player_types.len();
        for side in [Side::Left, Side::Right] {
            let team: Vec<usize> = (0..11).map(|k| side.index() * 11 + k).filter(|&i| self.world.players[i].enabled).collect();
            let mut used = vec![0usize; n_types];
            for &i in &team {
                if self.coach_typed[i] {
                    used[self.world.players[i].player_type] += 1;
                }
            }
            let order = team.iter().filter(|&&i| self.world.players[i].goalie).chain(team.iter().filter(|&&i| !self.world.players[i].goalie));
            let order: Vec<usize> = order.copied().collect();
            for i in order {
                let old = self.coach_typed[i].then_some(self.world.players[i].player_type);
                if old.is_some_and(|t| used[t] <= pt_max) {
                    continue;
                }
                let Some(t) = (0..n_types).find(|&t| used[t] < pt_max) else { break };
                used[t] += 1;
                if let Some(o) = old {
                    used[o] -= 1;
                }
                let id = self.world.players[i].id;
                if self.world.players[i].player_type != t && self.world.set_player_type(id, t).is_ok() {
                    self.announce_type_change(id, t);
                }
            }
        }
    }

    /// A player's new type: its teammates and their coach learn the type,
    /// the opponents and their coach only that it changed.
    fn announce_type_change(&mut self, id: PlayerId, t: usize) {
        let own = format!("(change_player_type {} {t})", id.unum);
        let other = format!("(change_player_type {})", id.unum);
        for i in 0..22 {
            if self.slots[i].socket.is_some() {
                let m = if self.slots[i].id.side == id.side { &own } else { &other };
                self.send_to_player(i, m.as_bytes());
            }
        }
        self.send_to_coach(Some(id.side), own.as_bytes());
        self.send_to_coach(Some(id.side.opponent()), other.as_bytes());
    }

    /// Online coaches hear players at once.
    pub(super) fn coach_hears_player(&mut self, speaker: PlayerId, text: &str) {
        let team = &self.world.team_names[speaker.side.index()];
        let m = format!("(hear {} (p \"{team}\" {}) \"{text}\")", self.world.time, speaker.unum);
        for side in [Side::Left, Side::Right] {
            self.send_to_coach(Some(side), m.as_bytes());
        }
        if self.trainer.as_ref().is_some_and(|t| t.ear) {
            self.send_to_coach(None, m.as_bytes());
        }
    }

}
