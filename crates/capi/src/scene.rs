//! A caller's `gm_scene` checked and turned into goalmine's world (one
//! [`Frame`] and the player types), into buffers reused between calls.
//!
//! No coordinate is transformed here: the kicker is put on the side that
//! attacks the goal the caller attacks (left attacks x = +52.5, as in
//! rcssserver), so the caller's coordinates are server coordinates of that
//! side, and goalmine-mining's scene normalises them as for any shot.

use crate::error::{fail, Failure};
use crate::types::{
    gm_player, gm_player_type, gm_scene, gm_vec2, GM_MAX_PLAYERS, GM_MAX_PLAYER_TYPES,
    GM_SIDE_OPPONENT, GM_SIDE_OWN,
};
use goalmine_core::{state, Frame, PlayMode, PlayerId, PlayerType, Profile, Side, Vec2};

/// The world of one scene, in buffers that live as long as the thread.
pub(crate) struct World {
    pub frame: Frame,
    pub types: [PlayerType; GM_MAX_PLAYER_TYPES],
    pub n_types: usize,
    pub kicker: PlayerId,
    /// The caller's table that `types` was last checked and converted from
    /// (a team sends the same table every cycle: it is checked once).
    checked_types: Option<([gm_player_type; GM_MAX_PLAYER_TYPES], usize)>,
}

impl World {
    pub fn new() -> Self {
        World {
            frame: Frame::empty(),
            types: std::array::from_fn(|_| PlayerType::default()),
            n_types: 0,
            kicker: PlayerId::new(Side::Left, 1),
            checked_types: None,
        }
    }

    pub fn player_types(&self) -> &[PlayerType] {
        &self.types[..self.n_types]
    }

    /// Checks `scene` and fills the world from it; on error the world is
    /// left half-filled (the next call fills it again).
    pub fn fill(&mut self, scene: &gm_scene, profile: &Profile) -> Result<(), Failure> {
        let own = if scene.attacks_positive_x != 0 {
            Side::Left
        } else {
            Side::Right
        };
        if scene.attacks_positive_x != 0 && scene.attacks_positive_x != 1 {
            fail!(
                GM_ERR_INVALID,
                "attacks_positive_x must be 0 or 1, got {}",
                scene.attacks_positive_x
            );
        }
        finite(scene.ball_pos, "ball_pos")?;
        finite(scene.ball_vel, "ball_vel")?;
        self.fill_types(scene, profile)?;
        let Some(play_mode) = u8::try_from(scene.play_mode)
            .ok()
            .and_then(PlayMode::from_id)
        else {
            fail!(
                GM_ERR_INVALID,
                "play_mode {} is not an rcssserver play mode id (3 = play_on)",
                scene.play_mode
            );
        };
        let n = scene.n_players as usize;
        if n > GM_MAX_PLAYERS {
            fail!(
                GM_ERR_TOO_MANY,
                "n_players is {n}, at most {GM_MAX_PLAYERS}"
            );
        }
        let frame = &mut self.frame;
        frame.time = scene.cycle;
        frame.stoppage = 0;
        frame.play_mode = play_mode;
        frame.ball.pos = Vec2::new(scene.ball_pos.x, scene.ball_pos.y);
        frame.ball.vel = Vec2::new(scene.ball_vel.x, scene.ball_vel.y);
        // Only state and type mark a slot: a disconnected player's other
        // fields are never read, and a seen one's are all written below.
        for p in frame.players.iter_mut() {
            p.state = 0;
            p.player_type = 0;
        }
        let mut listed = [0usize; 2];
        let mut goalies = [0usize; 2];
        for (k, p) in scene.players[..n].iter().enumerate() {
            let side = match p.side {
                GM_SIDE_OWN => own,
                GM_SIDE_OPPONENT => own.opponent(),
                other => fail!(GM_ERR_INVALID, "players[{k}].side is {other}: expected GM_SIDE_OWN (0) or GM_SIDE_OPPONENT (1)"),
            };
            listed[side.index()] += 1;
            if listed[side.index()] > 11 {
                let who = if side == own { "own" } else { "opponent" };
                fail!(
                    GM_ERR_TOO_MANY,
                    "more than 11 {who} players (players[{k}] is the 12th)"
                );
            }
            let Some(unum) = u8::try_from(p.unum).ok().filter(|u| (1..=11).contains(u)) else {
                fail!(
                    GM_ERR_INVALID,
                    "players[{k}].unum is {}: expected 1..11",
                    p.unum
                );
            };
            let slot = &mut frame.players[PlayerId::new(side, unum).index()];
            if slot.state != 0 || slot.player_type != 0 {
                fail!(
                    GM_ERR_INVALID,
                    "players[{k}]: unum {unum} appears twice on its side"
                );
            }
            // Marks the unum as taken even for an unseen player.
            slot.player_type = u16::MAX;
            if p.seen == 0 {
                continue;
            }
            let type_id = check_player(&self.types[..self.n_types], k, p)?;
            slot.state = state::STAND | if p.goalie != 0 { state::GOALIE } else { 0 };
            slot.player_type = type_id;
            slot.pos = Vec2::new(p.pos.x, p.pos.y);
            slot.vel = Vec2::new(p.vel.x, p.vel.y);
            slot.body = p.body;
            slot.neck = p.neck;
            if p.goalie != 0 {
                goalies[side.index()] += 1;
                if goalies[side.index()] > 1 {
                    fail!(GM_ERR_INVALID, "players[{k}]: a second goalie on its side");
                }
            }
        }
        for p in frame.players.iter_mut().filter(|p| p.state == 0) {
            p.player_type = 0;
        }
        let kicker = u8::try_from(scene.kicker_unum)
            .ok()
            .filter(|u| (1..=11).contains(u))
            .map(|u| PlayerId::new(own, u));
        match kicker {
            Some(id) if frame.player(id).is_enabled() => self.kicker = id,
            _ => fail!(
                GM_ERR_INVALID,
                "kicker_unum {}: no seen own player has that unum",
                scene.kicker_unum
            ),
        }
        Ok(())
    }
}

/// A seen player's values; its type id as the frame holds it.
fn check_player(types: &[PlayerType], k: usize, p: &gm_player) -> Result<u16, Failure> {
    finite(p.pos, "a player's pos").map_err(|e| at(k, e))?;
    finite(p.vel, "a player's vel").map_err(|e| at(k, e))?;
    if !(p.body.is_finite() && p.neck.is_finite()) {
        fail!(
            GM_ERR_NOT_FINITE,
            "players[{k}]: body {} or neck {} is not finite",
            p.body,
            p.neck
        );
    }
    let known = types.iter().any(|t| t.id == i64::from(p.type_id));
    match u16::try_from(p.type_id) {
        Ok(id) if known => Ok(id),
        _ => fail!(
            GM_ERR_UNKNOWN_PLAYER_TYPE,
            "players[{k}].type_id {} is not in the scene's player types (ids {:?})",
            p.type_id,
            types.iter().map(|t| t.id).collect::<Vec<_>>()
        ),
    }
}

impl World {
    fn fill_types(&mut self, scene: &gm_scene, profile: &Profile) -> Result<(), Failure> {
        let n = scene.n_player_types as usize;
        if n > GM_MAX_PLAYER_TYPES {
            fail!(
                GM_ERR_TOO_MANY,
                "n_player_types is {n}, at most {GM_MAX_PLAYER_TYPES}"
            );
        }
        if n == 0 {
            self.types[0] = PlayerType::default_of(&profile.server);
            self.n_types = 1;
            self.checked_types = None;
            return Ok(());
        }
        // NaN never compares equal, so a table with one is checked (and refused) every time.
        if self
            .checked_types
            .as_ref()
            .is_some_and(|(t, m)| *m == n && t[..n] == scene.player_types[..n])
        {
            return Ok(());
        }
        self.checked_types = None;
        for (k, t) in scene.player_types[..n].iter().enumerate() {
            if t.id < 0 || scene.player_types[..k].iter().any(|u| u.id == t.id) {
                fail!(
                    GM_ERR_INVALID,
                    "player_types[{k}].id {} is negative or given twice",
                    t.id
                );
            }
            if t.values().iter().any(|v| !v.is_finite()) {
                fail!(
                    GM_ERR_NOT_FINITE,
                    "player_types[{k}] (id {}) has a value that is not finite",
                    t.id
                );
            }
            let core = t.to_core();
            if let Err(e) = core.validate() {
                fail!(GM_ERR_INVALID, "player_types[{k}] (id {}): {e}", t.id);
            }
            self.types[k] = core;
        }
        self.n_types = n;
        self.checked_types = Some((scene.player_types, n));
        Ok(())
    }
}

fn finite(v: gm_vec2, what: &str) -> Result<(), Failure> {
    if !(v.x.is_finite() && v.y.is_finite()) {
        fail!(GM_ERR_NOT_FINITE, "{what} ({}, {}) is not finite", v.x, v.y);
    }
    Ok(())
}

fn at(k: usize, e: Failure) -> Failure {
    Failure {
        message: format!("players[{k}]: {}", e.message),
        ..e
    }
}
