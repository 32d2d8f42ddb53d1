//! rcg/rcl alignment of kicks (log-formats.md 2.7): the kicker of show T+1
//! (KICK set, KICK_FAULT clear) sent `(kick ...)` at T in the rcl.

use crate::rcg::Rcg;
use crate::rcl::{Command, Rcl, RclEvent, Sender};
use goalmine_core::{BodyCommand, PlayerId};
use std::collections::{HashMap, HashSet};
use std::ops::RangeInclusive;

/// The times of the commands that can have made a kick shown at `show_time`
/// (the show with the KICK bit): [T-2, T], i.e. T-1 within one cycle.
pub fn kick_command_window(show_time: u32) -> RangeInclusive<u32> {
    show_time.saturating_sub(2)..=show_time
}

/// One successful kick seen in the rcg and the rcl command that made it.
#[derive(Debug, Clone, PartialEq)]
pub struct KickMatch {
    /// Index into `Rcg::frames` of the show with the KICK bit (time T+1).
    pub frame_index: usize,
    /// That show's cycle.
    pub show_time: u32,
    /// The kicker.
    pub player: PlayerId,
    /// Index into `Rcl::entries` of the matching command line, if found.
    pub rcl_index: Option<usize>,
    /// The command's time (normally `show_time - 1`).
    pub command_time: Option<u32>,
    /// Power and direction of the matched `(kick POWER DIR)`.
    pub power_dir: Option<(f64, f64)>,
}

/// Successful kicks of the rcg: (frame index, kicker), in order.
pub fn rcg_kicks(rcg: &Rcg) -> Vec<(usize, PlayerId)> {
    let mut out = Vec::new();
    for (i, f) in rcg.frames.iter().enumerate() {
        for p in &f.players {
            if p.kicked() {
                out.push((i, p.id()));
            }
        }
    }
    out
}

/// Every rcl kick command per player, in order: (entry index, time, power, dir).
/// Players are mapped to sides through the rcg's team names.
pub fn rcl_kicks(rcg: &Rcg, rcl: &Rcl) -> HashMap<PlayerId, Vec<(usize, u32, f64, f64)>> {
    let mut m: HashMap<PlayerId, Vec<(usize, u32, f64, f64)>> = HashMap::new();
    for (i, e) in rcl.entries.iter().enumerate() {
        let RclEvent::Commands { sender: Sender::Player { team, unum }, commands } = &e.event else { continue };
        let Some(side) = rcg.side_of_team(team) else { continue };
        for c in commands {
            if let Command::Body(BodyCommand::Kick { power, dir }) = c {
                m.entry(PlayerId { side, unum: *unum }).or_default().push((i, e.time, *power, *dir));
            }
        }
    }
    m
}

/// For each successful rcg kick, the rcl kick command that made it: the
/// kicker's next unused kick command with time in [T-2, T] for the show at
/// T (i.e. T-1 within one cycle), matched in order per player. Kick commands
/// skipped over are the ones that failed (KICK_FAULT, or not executed).
pub fn align_kicks(rcg: &Rcg, rcl: &Rcl) -> Vec<KickMatch> {
    let cmds = rcl_kicks(rcg, rcl);
    let mut cursor: HashMap<PlayerId, usize> = HashMap::new();
    let mut out = Vec::new();
    for (fi, pid) in rcg_kicks(rcg) {
        let t = rcg.frames[fi].time;
        let mut m = KickMatch { frame_index: fi, show_time: t, player: pid, rcl_index: None, command_time: None, power_dir: None };
        if let Some(list) = cmds.get(&pid) {
            let c = cursor.entry(pid).or_insert(0);
            let window = kick_command_window(t);
            while *c < list.len() && list[*c].1 < *window.start() {
                *c += 1;
            }
            if *c < list.len() && window.contains(&list[*c].1) {
                let (i, ct, p, d) = list[*c];
                m.rcl_index = Some(i);
                m.command_time = Some(ct);
                m.power_dir = Some((p, d));
                *c += 1;
            }
        }
        out.push(m);
    }
    out
}

/// The ball commands of an rcl, `(kick ...)` and `(tackle ...)` (the first
/// body command of each player line), by team name, shirt number and time:
/// what confirms a kick found in a game log streamed without its frames kept.
#[derive(Debug, Clone, Default)]
pub struct BallCommands {
    sent: HashSet<(u32, String, u8)>,
}

impl BallCommands {
    pub fn of(rcl: &Rcl) -> Self {
        let mut sent = HashSet::new();
        for e in &rcl.entries {
            if let Some((team, unum, BodyCommand::Kick { .. } | BodyCommand::Tackle { .. })) = e.body_command() {
                sent.insert((e.time, team.to_string(), unum));
            }
        }
        BallCommands { sent }
    }

    /// Whether player `unum` of `team` sent a kick or tackle that can have
    /// made a kick shown at `show_time` ([`kick_command_window`]).
    pub fn confirm(&self, team: &str, unum: u8, show_time: u32) -> bool {
        kick_command_window(show_time).any(|t| self.sent.contains(&(t, team.to_string(), unum)))
    }
}
