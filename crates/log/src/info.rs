//! A summary of a game log: format, a hint at the server that wrote it,
//! teams, score, goals (with own goals inferred from who touched the ball
//! last), kicks, catches, tackles and the reader's warnings.
//!
//! Serialized with serde as
//! `{"file","version","server_hint","teams":[l,r],"score":[l,r],"frames",
//! "first_cycle","last_cycle","goals":[{"cycle","side","own_goal"}],"kicks",
//! "catches","tackles","warnings":[..]}`.

use crate::rcg::{Format, Rcg};
use goalmine_core::{state, Frame, PlayMode, Side};
use serde::Serialize;

/// One goal.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct GoalInfo {
    /// The cycle of the `goal_l` / `goal_r` play mode.
    pub cycle: u32,
    /// The side credited with the goal: `"l"` or `"r"`.
    pub side: String,
    /// The last player to touch the ball (kick, successful tackle, catch or
    /// collision) before the goal was of the conceding side.
    pub own_goal: bool,
}

/// What [`LogInfo::from_rcg`] finds in a game log.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct LogInfo {
    /// The path as given.
    pub file: String,
    /// The format: `v3`, `v4`, `v5`, `v6` or `json`.
    pub version: String,
    /// Which rcssserver wrote it, as far as the format and the parameters
    /// tell (see [`server_hint`]).
    pub server_hint: String,
    /// Team names [left, right] (`null` for an empty side).
    pub teams: [Option<String>; 2],
    /// The final score: the last team record's, else the last show's.
    pub score: [u32; 2],
    /// Number of shows.
    pub frames: usize,
    /// Cycle of the first and the last show.
    pub first_cycle: Option<u32>,
    pub last_cycle: Option<u32>,
    /// Every goal, in order.
    pub goals: Vec<GoalInfo>,
    /// Successful kicks: KICK without KICK_FAULT.
    pub kicks: usize,
    /// Successful goalie catches: CATCH without CATCH_FAULT.
    pub catches: usize,
    /// Tackles: rising edges of a player's TACKLE bit (the bit stays set
    /// while the tackler is frozen).
    pub tackles: usize,
    /// The reader's warnings, as text.
    pub warnings: Vec<String>,
}

impl LogInfo {
    /// Summarizes a log read from `path`.
    pub fn from_rcg(rcg: &Rcg, path: impl AsRef<std::path::Path>) -> LogInfo {
        let f = &rcg.frames;
        let mut kicks = 0;
        let mut catches = 0;
        let mut tackles = 0;
        let mut prev_tackle = [false; 22];
        for fr in f {
            for (i, p) in fr.players.iter().enumerate() {
                kicks += usize::from(p.kicked());
                catches += usize::from(p.caught() && p.is_goalie());
                let t = p.has(state::TACKLE);
                tackles += usize::from(t && !prev_tackle[i]);
                prev_tackle[i] = t;
            }
        }
        LogInfo {
            file: path.as_ref().display().to_string(),
            version: format_name(rcg.format).to_string(),
            server_hint: server_hint(rcg),
            teams: rcg.teams.clone(),
            score: rcg.final_score().or_else(|| f.last().map(|x| x.score)).unwrap_or([0, 0]),
            frames: f.len(),
            first_cycle: f.first().map(|x| x.time),
            last_cycle: f.last().map(|x| x.time),
            goals: goals(f),
            kicks,
            catches,
            tackles,
            warnings: rcg.warnings.iter().map(|w| w.to_string()).collect(),
        }
    }

    /// The summary as one line of JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("LogInfo serializes")
    }
}

/// `v3`, `v4`, `v5`, `v6`, `json` (`v1`/`v2` are never read).
pub fn format_name(f: Format) -> &'static str {
    match f {
        Format::V1 => "v1",
        Format::V2 => "v2",
        Format::V3 => "v3",
        Format::V4 => "v4",
        Format::V5 => "v5",
        Format::V6 => "v6",
        Format::Json => "json",
    }
}

/// Which rcssserver wrote the log: `rcssserver 19.0.0` from a JSON log's
/// version record; otherwise a range from the format, narrowed by
/// parameters new in a release (`illegal_defense_*` are in 15.2.2's logs,
/// `max_catch_angle` in 17.0.1's but not 15.2.2's, the focus noise rates
/// `dist_noise_rate` etc. in 18): v6 text `rcssserver >= 18`; v5 `13-15`,
/// `15-16`, `16-17` or `>= 18` (a newer server asked for
/// `game_log_version 5`); v4 `rcssserver 12`, or `converted from ...` when
/// its parameters are newer; v3 `rcssserver 8-11 (or converted)`.
pub fn server_hint(rcg: &Rcg) -> String {
    let has = |k: &str| rcg.header.server_raw.iter().any(|(n, _)| n == k);
    let by_params = if has("dist_noise_rate") || has("focus_dist_noise_rate") {
        Some(">= 18")
    } else if has("max_catch_angle") {
        Some("16-17")
    } else if has("illegal_defense_number") {
        Some("15-16")
    } else {
        None
    };
    match rcg.format {
        Format::Json => match &rcg.header.server_version {
            Some(v) => format!("rcssserver {v}"),
            None => "rcssserver 17-19".into(),
        },
        Format::V6 => "rcssserver >= 18".into(),
        Format::V5 => format!("rcssserver {}", by_params.unwrap_or("13-15")),
        Format::V4 => match by_params {
            Some(r) => format!("converted from rcssserver {r}"),
            None => "rcssserver 12".into(),
        },
        Format::V3 => "rcssserver 8-11 (or converted)".into(),
        Format::V1 | Format::V2 => "rcssserver < 8".into(),
    }
}

/// The sides whose players touched the ball in the step that made `f`;
/// `prev` is the frame before (for the rising edge of TACKLE).
fn touches(f: &Frame, prev: Option<&Frame>) -> [bool; 2] {
    let mut t = [false; 2];
    for (i, p) in f.players.iter().enumerate() {
        let tackled = p.has(state::TACKLE) && !p.has(state::TACKLE_FAULT) && !prev.is_some_and(|q| q.players[i].has(state::TACKLE));
        if p.kicked() || tackled || p.caught() || p.has(state::BALL_COLLIDE) {
            t[p.side.index()] = true;
        }
    }
    t
}

/// Goals from the play-mode changes to goal_l / goal_r; own goal when the
/// last touch before it (searching back to the previous goal) was by the
/// conceding side only.
fn goals(frames: &[Frame]) -> Vec<GoalInfo> {
    let mut out = Vec::new();
    let mut since = 0;
    for i in 0..frames.len() {
        let m = frames[i].play_mode;
        let scorer = match m {
            PlayMode::GoalL => Side::Left,
            PlayMode::GoalR => Side::Right,
            _ => continue,
        };
        if i > 0 && frames[i - 1].play_mode == m {
            continue;
        }
        let conceding = scorer.opponent();
        let mut own_goal = false;
        for j in (since..=i).rev() {
            let t = touches(&frames[j], j.checked_sub(1).map(|k| &frames[k]));
            if t[0] || t[1] {
                own_goal = t[conceding.index()] && !t[scorer.index()];
                break;
            }
        }
        since = i + 1;
        out.push(GoalInfo { cycle: frames[i].time, side: scorer.letter().to_string(), own_goal });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rcg::{Header, TeamRecord};
    use goalmine_core::PlayerId;

    fn rcg(frames: Vec<Frame>) -> Rcg {
        let last = frames.last().map(|f| f.score).unwrap_or_default();
        Rcg {
            format: Format::V5,
            header: Header::default(),
            teams: [Some("A".into()), Some("B".into())],
            frames,
            playmodes: Vec::new(),
            team_changes: vec![TeamRecord { time: 0, names: [Some("A".into()), Some("B".into())], score: last, penalty: None }],
            messages: Vec::new(),
            warnings: Vec::new(),
        }
    }

    fn frame(time: u32, mode: PlayMode, score: [u32; 2]) -> Frame {
        let mut f = Frame::empty();
        f.time = time;
        f.play_mode = mode;
        f.score = score;
        for p in f.players.iter_mut() {
            p.state = state::STAND;
        }
        f.players[0].state |= state::GOALIE;
        f.players[11].state |= state::GOALIE;
        f
    }

    fn with(mut f: Frame, id: PlayerId, bits: u32) -> Frame {
        f.players[id.index()].state |= bits;
        f
    }

    #[test]
    fn own_goals_from_the_last_touch() {
        let l9 = PlayerId::new(Side::Left, 9);
        let r4 = PlayerId::new(Side::Right, 4);
        let frames = vec![
            frame(1, PlayMode::KickOffL, [0, 0]),
            with(frame(2, PlayMode::PlayOn, [0, 0]), l9, state::KICK),
            frame(3, PlayMode::PlayOn, [0, 0]),
            // a failed kick by the defender is no touch: l9 scores
            with(frame(4, PlayMode::PlayOn, [0, 0]), r4, state::KICK | state::KICK_FAULT),
            frame(5, PlayMode::GoalL, [1, 0]),
            frame(5, PlayMode::GoalL, [1, 0]),
            frame(6, PlayMode::KickOffR, [1, 0]),
            with(frame(7, PlayMode::PlayOn, [1, 0]), l9, state::KICK),
            // the right defender deflects it (ball collision) into his own goal
            with(frame(8, PlayMode::PlayOn, [1, 0]), r4, state::BALL_COLLIDE),
            frame(9, PlayMode::GoalL, [2, 0]),
            frame(10, PlayMode::KickOffR, [2, 0]),
            // a tackle by l9 (held two frames) then the goal for the right: own goal
            with(frame(11, PlayMode::PlayOn, [2, 0]), l9, state::TACKLE),
            with(frame(12, PlayMode::PlayOn, [2, 0]), l9, state::TACKLE),
            frame(13, PlayMode::GoalR, [2, 1]),
            // no touch at all since the last goal: not an own goal
            frame(14, PlayMode::KickOffL, [2, 1]),
            frame(15, PlayMode::GoalR, [2, 2]),
        ];
        let info = LogInfo::from_rcg(&rcg(frames), "x.rcg");
        let g: Vec<(u32, &str, bool)> = info.goals.iter().map(|g| (g.cycle, g.side.as_str(), g.own_goal)).collect();
        assert_eq!(g, [(5, "l", false), (9, "l", true), (13, "r", true), (15, "r", false)]);
        assert_eq!((info.kicks, info.tackles, info.catches), (2, 1, 0));
        assert_eq!(info.score, [2, 2]);
        assert_eq!((info.first_cycle, info.last_cycle, info.frames), (Some(1), Some(15), 16));
    }

    #[test]
    fn json_has_exactly_the_keys() {
        let g = PlayerId::new(Side::Right, 1);
        let frames = vec![
            with(frame(1, PlayMode::PlayOn, [0, 0]), g, state::CATCH),
            with(frame(2, PlayMode::PlayOn, [0, 0]), g, state::CATCH | state::CATCH_FAULT),
        ];
        let info = LogInfo::from_rcg(&rcg(frames), "dir/x.rcg");
        assert_eq!(info.catches, 1);
        let v: serde_json::Value = serde_json::from_str(&info.to_json()).unwrap();
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        let mut want = ["file", "version", "server_hint", "teams", "score", "frames", "first_cycle", "last_cycle", "goals", "kicks", "catches", "tackles", "warnings"];
        let mut got = keys.clone();
        got.sort_unstable();
        want.sort_unstable();
        assert_eq!(got, want);
        assert_eq!(v["file"], "dir/x.rcg");
        assert_eq!(v["version"], "v5");
        assert_eq!(v["server_hint"], "rcssserver 13-15");
        assert_eq!(v["teams"], serde_json::json!(["A", "B"]));
        assert_eq!(v["score"], serde_json::json!([0, 0]));
        assert_eq!(v["goals"], serde_json::json!([]));
        let empty = LogInfo::from_rcg(&rcg(Vec::new()), "e.rcg");
        let v: serde_json::Value = serde_json::from_str(&empty.to_json()).unwrap();
        assert!(v["first_cycle"].is_null() && v["last_cycle"].is_null());
        let goal = GoalInfo { cycle: 5022, side: "l".into(), own_goal: true };
        assert_eq!(serde_json::to_string(&goal).unwrap(), r#"{"cycle":5022,"side":"l","own_goal":true}"#);
    }
}
