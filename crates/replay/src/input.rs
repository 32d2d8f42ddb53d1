//! A match to replay: the rcg's frames and parameters, the rcl's commands of
//! each cycle, what the frames hide (freeze and catch-ban counters), and the
//! checks that the two files belong together.

use crate::error::ReplayError;
use goalmine_core::{state, BodyCommand, ClientCommand, Frame, PlayMode, PlayerId, PlayerType, Profile};
use goalmine_engine::replay::HiddenState;
use goalmine_log::{read_rcg, read_rcl, Command, Rcg, Rcl, RclEvent, Sender};
use std::collections::{HashMap, HashSet};
use std::path::Path;

/// Share of player-cycles at which the rcl's body command must agree with
/// the rcg's command counters for the two files to count as one match.
pub const MIN_COMMAND_AGREEMENT: f64 = 0.9;
/// Fewer compared player-cycles than this and the agreement is not judged.
pub const MIN_AGREEMENT_SAMPLES: usize = 50;

/// One cycle to replay: frame `index` (play_on) and the next one.
#[derive(Debug, Clone)]
pub struct Cycle {
    /// Index into [`MatchInput::frames`] of frame t.
    pub index: usize,
    /// What each player sent in cycle t (l1..l11, r1..r11).
    pub commands: [ClientCommand; 22],
    /// What frame t hides.
    pub hidden: [HiddenState; 22],
    /// The referee changed the play mode in the step (a call in the rcl at
    /// t or t+1, or another mode in frame t+1): a drop ball, say, may go
    /// back to play_on within the step and leave the frames' mode unchanged.
    pub mode_change: bool,
    /// The last player to touch the ball up to frame t.
    pub last_touch: Option<PlayerId>,
}

/// A paired rcg + rcl, ready to replay.
#[derive(Debug, Clone)]
pub struct MatchInput {
    /// The match's name (the rcg's file name without `.rcg[.gz]`).
    pub name: String,
    pub profile: Profile,
    pub player_types: Vec<PlayerType>,
    pub frames: Vec<Frame>,
    /// The cycles to replay, in order.
    pub cycles: Vec<Cycle>,
    /// Share of compared player-cycles where the rcl's body command matches
    /// the rcg's counters (1 = every one).
    pub command_agreement: f64,
    /// Truncation notices and other things the reads noticed.
    pub warnings: Vec<String>,
}

/// The kind of body command a counter records.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Dash,
    Turn,
    Kick,
    Tackle,
    Catch,
}

fn kind_of(b: &BodyCommand) -> Option<Kind> {
    match b {
        BodyCommand::Dash { .. } | BodyCommand::DashBipedal { .. } => Some(Kind::Dash),
        BodyCommand::Turn { .. } => Some(Kind::Turn),
        BodyCommand::Kick { .. } => Some(Kind::Kick),
        BodyCommand::Tackle { .. } => Some(Kind::Tackle),
        BodyCommand::Catch { .. } => Some(Kind::Catch),
        BodyCommand::Move { .. } => None,
    }
}

/// The counter that went up between two shows of a player, if exactly one did.
fn counted(before: &goalmine_core::Counters, after: &goalmine_core::Counters) -> Option<Kind> {
    let up = [
        (after.dash > before.dash, Kind::Dash),
        (after.turn > before.turn, Kind::Turn),
        (after.kick > before.kick, Kind::Kick),
        (after.tackle > before.tackle, Kind::Tackle),
        (after.catch > before.catch, Kind::Catch),
    ];
    let mut it = up.iter().filter(|(u, _)| *u);
    match (it.next(), it.next()) {
        (Some((_, k)), None) => Some(*k),
        _ => None,
    }
}

fn match_name(path: &Path) -> String {
    let name = path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
    let name = name.strip_suffix(".gz").unwrap_or(&name);
    name.strip_suffix(".rcg").unwrap_or(name).to_string()
}

/// The commands of every time, from the last sub-step of that time (the one
/// whose show is frame t; earlier sub-steps are stoppage steps).
fn commands_by_time(rcg: &Rcg, rcl: &Rcl, rcg_path: &Path, rcl_path: &Path) -> Result<HashMap<u32, [ClientCommand; 22]>, ReplayError> {
    let mut last_stoppage: HashMap<u32, u32> = HashMap::new();
    for e in &rcl.entries {
        let s = last_stoppage.entry(e.time).or_insert(0);
        *s = (*s).max(e.stoppage.unwrap_or(0));
    }
    let mut out: HashMap<u32, [ClientCommand; 22]> = HashMap::new();
    let (mut ours, mut foreign) = (0usize, HashMap::<String, usize>::new());
    for e in &rcl.entries {
        let RclEvent::Commands { sender: Sender::Player { team, unum }, commands } = &e.event else { continue };
        let Some(side) = rcg.side_of_team(team) else {
            *foreign.entry(team.clone()).or_insert(0) += 1;
            continue;
        };
        ours += 1;
        if !(1..=11).contains(unum) || e.stoppage.unwrap_or(0) != last_stoppage[&e.time] {
            continue;
        }
        let slot = &mut out.entry(e.time).or_insert([ClientCommand::NONE; 22])[side.index() * 11 + *unum as usize - 1];
        for c in commands {
            match c {
                Command::Body(b) if slot.body.is_none() => slot.body = Some(*b),
                Command::TurnNeck(a) if slot.turn_neck.is_none() => slot.turn_neck = Some(*a),
                _ => {}
            }
        }
    }
    if ours == 0 {
        let mut teams: Vec<_> = foreign.into_keys().collect();
        teams.sort();
        let rcg_teams: Vec<String> = rcg.teams.iter().map(|t| t.clone().unwrap_or_default()).collect();
        return Err(ReplayError::NotThisMatch {
            rcg: rcg_path.display().to_string(),
            rcl: rcl_path.display().to_string(),
            reason: format!("the game log's teams are {rcg_teams:?}, the command log's players are of {teams:?}"),
        });
    }
    Ok(out)
}

/// Pairs of frames (t, t+1) with t in play_on (or any mode when
/// `all_modes`) and t+1 one cycle later.
fn replayable_pairs(frames: &[Frame], all_modes: bool) -> Vec<usize> {
    (0..frames.len().saturating_sub(1))
        .filter(|&i| {
            let (a, b) = (&frames[i], &frames[i + 1]);
            b.time == a.time + 1 && (a.play_mode == PlayMode::PlayOn || (all_modes && a.play_mode != PlayMode::BeforeKickOff))
        })
        .collect()
}

/// Agreement of the rcl's body commands, shifted by `shift` cycles, with the
/// rcg's counters over `pairs`: (agreeing, compared).
fn agreement(frames: &[Frame], pairs: &[usize], commands: &HashMap<u32, [ClientCommand; 22]>, shift: i64) -> (usize, usize) {
    let (mut agree, mut compared) = (0, 0);
    for &i in pairs {
        let t = frames[i].time as i64 + shift;
        let cmds = if t >= 0 { commands.get(&(t as u32)) } else { None };
        for k in 0..22 {
            let (a, b) = (&frames[i].players[k], &frames[i + 1].players[k]);
            if !a.is_enabled() {
                continue;
            }
            let sent = cmds.and_then(|c| c[k].body.as_ref()).and_then(kind_of);
            let seen = counted(&a.counters, &b.counters);
            if sent.is_none() && seen.is_none() {
                continue;
            }
            compared += 1;
            agree += usize::from(sent == seen);
        }
    }
    (agree, compared)
}

/// Freeze and catch-ban counters of every frame. A tackler or a fouled
/// player is frozen in step t when frame t+1 still shows its tackle (or foul)
/// bit without a new tackle (the server keeps the bit only while the player
/// is frozen, and a successful foul tackle does not freeze the tackler, which
/// the counters alone cannot tell); the catch ban follows the catch counter
/// and the engine's rule for it.
fn hidden_states(frames: &[Frame], profile: &Profile) -> Vec<[HiddenState; 22]> {
    let sp = &profile.server;
    let tackle_bits = state::TACKLE | state::TACKLE_FAULT;
    let mut out = Vec::with_capacity(frames.len());
    let mut cur = [HiddenState::default(); 22];
    for (i, f) in frames.iter().enumerate() {
        for (k, p) in f.players.iter().enumerate() {
            let h = &mut cur[k];
            h.catch_ban = h.catch_ban.saturating_sub(1);
            h.tackle_cycles = 0;
            h.foul_cycles = 0;
            if let Some(next) = frames.get(i + 1).map(|n| &n.players[k]) {
                if next.state & tackle_bits != 0 && next.counters.tackle == p.counters.tackle {
                    h.tackle_cycles = 1;
                }
                if p.has(state::FOUL_CHARGED) && next.has(state::FOUL_CHARGED) {
                    h.foul_cycles = 1;
                }
            }
            let Some(prev) = i.checked_sub(1).map(|j| &frames[j].players[k]) else { continue };
            let caught = p.counters.catch > prev.counters.catch && (profile.rules.catch_ban_on_attempt || p.caught());
            if caught {
                h.catch_ban = (sp.catch_ban_cycle.max(1) as u32) - 1;
            }
        }
        out.push(cur);
    }
    out
}

/// The last player to touch the ball up to each frame, from the frames'
/// state bits: a tackle that got the ball first (a kick and a tackle in one
/// cycle: the log's referee calls show the tackler as the last toucher),
/// then a kick, a catch, a collision with the ball.
fn last_touches(frames: &[Frame]) -> Vec<Option<PlayerId>> {
    let mut last = None;
    let mut out = Vec::with_capacity(frames.len());
    for (i, f) in frames.iter().enumerate() {
        let new_tackle = |k: usize| i > 0 && f.players[k].counters.tackle > frames[i - 1].players[k].counters.tackle;
        let touched = |test: &dyn Fn(usize) -> bool| (0..22).find(|&k| f.players[k].is_enabled() && test(k));
        let toucher = touched(&|k| new_tackle(k) && f.players[k].has(state::TACKLE) && !f.players[k].has(state::TACKLE_FAULT))
            .or_else(|| touched(&|k| f.players[k].kicked()))
            .or_else(|| touched(&|k| f.players[k].caught()))
            .or_else(|| touched(&|k| f.players[k].has(state::BALL_COLLIDE)));
        if let Some(k) = toucher {
            last = Some(f.players[k].id());
        }
        out.push(last);
    }
    out
}

/// Reads and pairs an rcg and its rcl. Refuses an rcl of another match (no
/// command from either of the rcg's teams) or one whose cycles do not line
/// up with the rcg's command counters; a truncated file gives what it holds
/// and a warning.
pub fn load_match(rcg_path: &Path, rcl_path: &Path, all_modes: bool) -> Result<MatchInput, ReplayError> {
    let rcg = read_rcg(rcg_path)?;
    let rcl = read_rcl(rcl_path)?;
    let mut warnings: Vec<String> = rcg.warnings.iter().chain(&rcl.warnings).map(|w| w.to_string()).collect();
    let profile = rcg.header.profile();
    let commands = commands_by_time(&rcg, &rcl, rcg_path, rcl_path)?;
    let mut pairs = replayable_pairs(&rcg.frames, all_modes);
    if pairs.is_empty() {
        return Err(ReplayError::NothingToReplay { rcg: rcg_path.display().to_string() });
    }
    if let Some(last) = commands.keys().max().copied() {
        let before = pairs.len();
        pairs.retain(|&i| rcg.frames[i].time <= last);
        if pairs.len() < before {
            warnings.push(format!(
                "{}: the command log ends at cycle {last}; {} later cycles of the game log are not replayed",
                rcl_path.display(),
                before - pairs.len()
            ));
        }
    }
    let (agree, compared) = agreement(&rcg.frames, &pairs, &commands, 0);
    let share = if compared == 0 { 1.0 } else { agree as f64 / compared as f64 };
    if compared >= MIN_AGREEMENT_SAMPLES && share < MIN_COMMAND_AGREEMENT {
        let best = (-3i64..=3)
            .filter(|&s| s != 0)
            .map(|s| {
                let (a, c) = agreement(&rcg.frames, &pairs, &commands, s);
                (s, if c == 0 { 0.0 } else { a as f64 / c as f64 })
            })
            .max_by(|a, b| a.1.total_cmp(&b.1));
        let (rcg, rcl) = (rcg_path.display().to_string(), rcl_path.display().to_string());
        return Err(match best.filter(|b| b.1 >= MIN_COMMAND_AGREEMENT) {
            Some(best_shift) => ReplayError::Misaligned { rcg, rcl, agreement: share, compared, best_shift },
            None => ReplayError::NotThisMatch {
                rcg,
                rcl,
                reason: format!(
                    "its body commands match the counters that went up in the game log at {:.1} % of {compared} player-cycles, and at no more than {:.1} % when shifted by up to 3 cycles (expected >= {:.0} %)",
                    share * 100.0,
                    best.map_or(0.0, |b| b.1) * 100.0,
                    MIN_COMMAND_AGREEMENT * 100.0
                ),
            },
        });
    }
    let hidden = hidden_states(&rcg.frames, &profile);
    let calls: HashSet<u32> = rcl.referee_calls().map(|(t, _, _)| t).collect();
    let touches = last_touches(&rcg.frames);
    let cycles = pairs
        .into_iter()
        .map(|i| {
            let (now, next) = (&rcg.frames[i], &rcg.frames[i + 1]);
            Cycle {
                index: i,
                commands: commands.get(&now.time).copied().unwrap_or([ClientCommand::NONE; 22]),
                hidden: hidden[i],
                mode_change: now.play_mode != next.play_mode || calls.contains(&now.time) || calls.contains(&next.time),
                last_touch: touches[i],
            }
        })
        .collect();
    Ok(MatchInput {
        name: match_name(rcg_path),
        profile,
        player_types: rcg.header.player_types.clone(),
        frames: rcg.frames,
        cycles,
        command_agreement: share,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame_with(bits: &[(usize, u32, u32)]) -> Frame {
        let mut f = Frame::empty();
        for p in f.players.iter_mut() {
            p.state = state::STAND;
        }
        for &(k, s, tackles) in bits {
            f.players[k].state = state::STAND | s;
            f.players[k].counters.tackle = tackles;
        }
        f
    }

    #[test]
    fn the_last_toucher_is_the_tackler_when_a_kick_and_a_tackle_meet() {
        let frames = vec![
            frame_with(&[]),
            frame_with(&[(10, state::KICK, 0)]),
            frame_with(&[]),
            // l11 kicks and r4 tackles the ball in the same cycle (rcssserver gave r4 the ball's touch).
            frame_with(&[(10, state::KICK, 0), (14, state::TACKLE, 1)]),
            // r4 still frozen with its bit: not a new touch; l3 bumps the ball.
            frame_with(&[(14, state::TACKLE, 1), (2, state::BALL_COLLIDE, 0)]),
        ];
        let touches = last_touches(&frames);
        let ids: Vec<Option<String>> = touches.iter().map(|t| t.map(|p| format!("{}{}", p.side.letter(), p.unum))).collect();
        assert_eq!(ids, [None, Some("l11".into()), Some("l11".into()), Some("r4".into()), Some("l3".into())]);
    }

    #[test]
    fn a_tackler_is_frozen_while_the_next_frame_keeps_its_bit() {
        let profile = Profile::v19();
        let frames = vec![
            frame_with(&[]),
            frame_with(&[(4, state::TACKLE_FAULT, 1)]),
            frame_with(&[(4, state::TACKLE_FAULT, 1)]),
            frame_with(&[]),
        ];
        let h = hidden_states(&frames, &profile);
        let frozen: Vec<bool> = h.iter().map(|h| h[4].tackle_cycles > 0).collect();
        // Step 0 makes the tackle; step 1 is frozen (frame 2 keeps the bit without a
        // new tackle); step 2 is not (frame 3 has dropped it).
        assert_eq!(frozen, [false, true, false, false]);
    }
}
