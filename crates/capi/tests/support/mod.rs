//! Fixture scenes for the parity tests and the C programs: kick situations
//! from a real rcssserver-19 log (read by goalmine-log) and from an engine
//! match (goalmine-play), kickers of both sides (so both attacking
//! directions), with a goalie removed, at the edges of the pitch; and the
//! one conversion a C team makes, a world to a `gm_scene` from plain values.

#![allow(dead_code)]

use goalmine::{gm_player, gm_player_type, gm_scene, gm_vec2, GM_SIDE_OPPONENT, GM_SIDE_OWN};
use goalmine_core::{pitch, Frame, PlayMode, PlayerId, PlayerType, Profile, Side, Vec2};
use goalmine_play::{play_preset_match, MatchConfig, MatchObserver, MatchStart};
use std::path::PathBuf;

/// One kick situation and the world it belongs to.
#[derive(Debug, Clone)]
pub struct Case {
    pub name: String,
    pub frame: Frame,
    pub kicker: PlayerId,
    /// Index into [`Fixtures::worlds`].
    pub world: usize,
}

/// The parameters and player types a group of cases shares.
#[derive(Debug, Clone)]
pub struct WorldParams {
    pub name: String,
    pub profile: Profile,
    pub types: Vec<PlayerType>,
    /// How a C caller gets these parameters: `profile v19` or `server_param (server_param ...)`.
    pub source: String,
}

pub struct Fixtures {
    pub worlds: Vec<WorldParams>,
    pub cases: Vec<Case>,
}

pub fn model_fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../model/tests/fixtures")
        .join(name)
}

/// The smallest real rcssserver-19 log, if the shared data is there: in
/// `shared/` beside the checkout, or in `$GOALMINE_SHARED`.
pub fn real_log() -> Option<PathBuf> {
    let shared = std::env::var_os("GOALMINE_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared"));
    let p = shared
        .join("data/real-logs/rcssserver-19/20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4.rcg.gz");
    p.exists().then_some(p)
}

/// The player nearest the ball, if it is within `reach` m of it.
fn nearest_to_ball(f: &Frame, reach: f64) -> Option<PlayerId> {
    f.players
        .iter()
        .filter(|p| p.is_enabled())
        .map(|p| (p.pos.dist(f.ball.pos), p.id()))
        .filter(|(d, _)| *d <= reach)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, id)| id)
}

/// Keeps every `stride`-th frame in play with a player near the ball in the
/// attacking 45 m of the goal its side attacks.
fn pick(
    frames: &[Frame],
    stride: usize,
    limit: usize,
    world: usize,
    tag: &str,
    out: &mut Vec<Case>,
) {
    let mut taken = 0;
    for (i, f) in frames.iter().enumerate().step_by(stride) {
        if taken >= limit {
            break;
        }
        if f.play_mode != PlayMode::PlayOn {
            continue;
        }
        let Some(kicker) = nearest_to_ball(f, 2.0) else {
            continue;
        };
        let goal = Vec2::new(kicker.side.sign() * pitch::HALF_LENGTH, 0.0);
        if f.ball.pos.dist(goal) > 45.0 {
            continue;
        }
        out.push(Case {
            name: format!("{tag} frame {i} {}{}", kicker.side.letter(), kicker.unum),
            frame: f.clone(),
            kicker,
            world,
        });
        taken += 1;
    }
}

/// A frame with the kicker's opposing goalie gone (not seen).
fn without_goalie(c: &Case) -> Option<Case> {
    let mut f = c.frame.clone();
    let g = f
        .team(c.kicker.side.opponent())
        .iter()
        .position(|p| p.is_goalie() && p.is_enabled())?;
    let idx = c.kicker.side.opponent().index() * 11 + g;
    f.players[idx].state = 0;
    Some(Case {
        name: format!("{} without goalie", c.name),
        frame: f,
        ..c.clone()
    })
}

/// Edge positions: the ball (and the kicker behind it) on the goal line, at
/// a corner, at the far touch line, past the goal line.
fn edges(c: &Case) -> Vec<Case> {
    let s = c.kicker.side.sign();
    let spots = [
        ("on the goal line", Vec2::new(s * pitch::HALF_LENGTH, 2.0)),
        (
            "at a corner",
            Vec2::new(s * pitch::HALF_LENGTH, pitch::HALF_WIDTH),
        ),
        ("at the centre spot", Vec2::new(0.0, 0.0)),
        (
            "past the goal line",
            Vec2::new(s * (pitch::HALF_LENGTH + 1.0), -3.0),
        ),
        (
            "right before the goal",
            Vec2::new(s * (pitch::HALF_LENGTH - 1.0), 0.0),
        ),
    ];
    spots
        .iter()
        .map(|(what, at)| {
            let mut f = c.frame.clone();
            let from = f.ball.pos;
            f.ball.pos = *at;
            let k = &mut f.players[c.kicker.index()];
            k.pos = *at + (k.pos - from);
            Case {
                name: format!("{} {what}", c.name),
                frame: f,
                ..c.clone()
            }
        })
        .collect()
}

/// Frames of an engine match, watched as the game log would record them.
struct Frames {
    frames: Vec<Frame>,
    types: Vec<PlayerType>,
}

impl MatchObserver for Frames {
    fn start(&mut self, start: &MatchStart<'_>) {
        self.types = start.player_types.to_vec();
    }
    fn frame(&mut self, frame: &Frame) {
        self.frames.push(frame.clone());
    }
}

/// A `(server_param ...)` line with every pair a log's header held.
fn server_param_line(raw: &[(String, String)]) -> String {
    let pairs: String = raw.iter().map(|(k, v)| format!("({k} {v})")).collect();
    format!("(server_param {pairs})")
}

/// Every fixture: up to `per_source` cases from each source, plus the
/// variants (no goalie, edges) of some of them.
pub fn fixtures(per_source: usize) -> Fixtures {
    let mut worlds = Vec::new();
    let mut cases = Vec::new();
    if let Some(path) = real_log() {
        let rcg = goalmine_log::read_rcg(&path).expect("the real log reads");
        let h = &rcg.header;
        let profile = Profile {
            name: "log".into(),
            server: h.server.clone(),
            player: Profile::v19().player,
            rules: Profile::rules_for(&h.server),
        };
        worlds.push(WorldParams {
            name: "real-log".into(),
            profile,
            types: h.player_types.clone(),
            source: format!("server_param {}", server_param_line(&h.server_raw)),
        });
        pick(
            &rcg.frames,
            7,
            per_source,
            worlds.len() - 1,
            "real log",
            &mut cases,
        );
    } else {
        eprintln!("SKIPPED: the real rcssserver-19 log is not in shared/data; engine scenes only");
    }
    // A short engine match of the v11 era (the paper's physics), 2 x 600 cycles:
    // long enough for `per_source` scenes near a goal on its own, so the
    // fixtures are several hundred also on a machine without the real log.
    let mut profile = Profile::v11();
    profile.server.half_time = 60;
    let config = MatchConfig::new(profile.clone(), 11);
    let strong = goalmine_team::preset("strong").expect("preset strong");
    let weak = goalmine_team::preset("weak").expect("preset weak");
    let mut watched = Frames {
        frames: Vec::new(),
        types: Vec::new(),
    };
    play_preset_match(&config, &strong, &weak, &mut watched).expect("the engine match plays");
    worlds.push(WorldParams {
        name: "engine-v11".into(),
        profile: Profile::v11(),
        types: watched.types.clone(),
        source: "profile v11".into(),
    });
    pick(
        &watched.frames,
        1,
        per_source,
        worlds.len() - 1,
        "engine match",
        &mut cases,
    );
    let base = cases.clone();
    for c in base.iter().step_by(4) {
        cases.extend(without_goalie(c));
    }
    for c in base.iter().step_by(25) {
        cases.extend(edges(c));
    }
    Fixtures { worlds, cases }
}

/// The scene a C caller fills for `kicker` from a world: every player as
/// plain values, in the kicker's own terms (own side / opponent; the goal it
/// attacks as a flag); discarded players are listed as not seen, and so are
/// disconnected ones (a goalie taken out), with NaN values the library must
/// not read.
pub fn scene_of(frame: &Frame, kicker: PlayerId, types: &[PlayerType]) -> gm_scene {
    let mut s = gm_scene {
        ball_pos: gm_vec2 {
            x: frame.ball.pos.x,
            y: frame.ball.pos.y,
        },
        ball_vel: gm_vec2 {
            x: frame.ball.vel.x,
            y: frame.ball.vel.y,
        },
        kicker_unum: i32::from(kicker.unum),
        cycle: frame.time,
        play_mode: frame.play_mode as i32,
        attacks_positive_x: i32::from(kicker.side == Side::Left),
        ..gm_scene::default()
    };
    for p in frame.players.iter() {
        if p.state == 0 {
            let nan = gm_vec2 {
                x: f64::NAN,
                y: f64::NAN,
            };
            let side = if p.side == kicker.side {
                GM_SIDE_OWN
            } else {
                GM_SIDE_OPPONENT
            };
            s.players[s.n_players as usize] = gm_player {
                side,
                unum: i32::from(p.unum),
                pos: nan,
                vel: nan,
                body: f64::NAN,
                neck: f64::NAN,
                type_id: -1,
                goalie: 1,
                seen: 0,
            };
            s.n_players += 1;
            continue;
        }
        s.players[s.n_players as usize] = gm_player {
            side: if p.side == kicker.side {
                GM_SIDE_OWN
            } else {
                GM_SIDE_OPPONENT
            },
            unum: i32::from(p.unum),
            pos: gm_vec2 {
                x: p.pos.x,
                y: p.pos.y,
            },
            vel: gm_vec2 {
                x: p.vel.x,
                y: p.vel.y,
            },
            body: p.body,
            neck: p.neck,
            type_id: i32::from(p.player_type),
            goalie: i32::from(p.is_goalie()),
            seen: i32::from(p.is_enabled()),
        };
        s.n_players += 1;
    }
    for (i, t) in types.iter().enumerate() {
        s.player_types[i] = gm_player_type::from_core(t);
    }
    s.n_player_types = types.len() as u32;
    s
}
