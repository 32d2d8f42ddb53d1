//! What happened to an object in a cycle, from the recorded frames and the
//! command it sent: the groups a replay reports separately.

use goalmine_core::{normalize_deg, state, BodyCommand, ClientCommand, Frame, PlayerState, Vec2};
use serde::Serialize;

/// What happened to one object in one cycle (first match wins, in the
/// order below: a play-mode change first, the ball's own fate before a
/// collision, a collision before what the player sent).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Group {
    /// The play mode of t+1 differs from t's (the referee moved things).
    ModeChange,
    /// The ball: a goalie caught it.
    BallCaught,
    /// The ball: a tackle hit it.
    BallTackled,
    /// The ball: a kick hit it.
    BallKicked,
    /// The ball: it collided with a player.
    BallColliding,
    /// The ball: nobody touched it.
    BallFree,
    /// A goalie's catch command (success or not).
    Catching,
    /// A tackle that got the ball.
    TackleSuccess,
    /// A tackle that missed.
    TackleFail,
    /// A player that collided with a player, the ball or a post.
    Colliding,
    /// A player frozen by an earlier tackle or a foul.
    Frozen,
    /// Dash within 45 deg of the body (power >= 0).
    DashForward,
    /// Dash 45-135 deg off the body.
    DashSide,
    /// Dash backwards (negative power, or more than 135 deg off the body).
    DashBack,
    Turning,
    /// A player that kicked (the kick does not move the kicker).
    Kicking,
    /// No body command (turn_neck, say and the like only).
    Idle,
}

impl Group {
    pub const ALL: [Group; 17] = [
        Group::ModeChange,
        Group::BallCaught,
        Group::BallTackled,
        Group::BallKicked,
        Group::BallColliding,
        Group::BallFree,
        Group::Catching,
        Group::TackleSuccess,
        Group::TackleFail,
        Group::Colliding,
        Group::Frozen,
        Group::DashForward,
        Group::DashSide,
        Group::DashBack,
        Group::Turning,
        Group::Kicking,
        Group::Idle,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Group::ModeChange => "mode_change",
            Group::BallCaught => "ball_caught",
            Group::BallTackled => "ball_tackled",
            Group::BallKicked => "ball_kicked",
            Group::BallColliding => "ball_colliding",
            Group::BallFree => "ball_free",
            Group::Catching => "catching",
            Group::TackleSuccess => "tackle_success",
            Group::TackleFail => "tackle_fail",
            Group::Colliding => "colliding",
            Group::Frozen => "frozen",
            Group::DashForward => "dash_forward",
            Group::DashSide => "dash_side",
            Group::DashBack => "dash_back",
            Group::Turning => "turning",
            Group::Kicking => "kicking",
            Group::Idle => "idle",
        }
    }

    pub fn index(self) -> usize {
        Group::ALL.iter().position(|&g| g == self).unwrap_or(0)
    }
}

pub(crate) const COLLIDED: u32 = state::PLAYER_COLLIDE | state::BALL_COLLIDE | state::POST_COLLIDE;

/// Direction of a dash's push relative to the body (deg, in [-180, 180]).
fn dash_direction(power: f64, dir: f64) -> f64 {
    normalize_deg(dir + if power < 0.0 { 180.0 } else { 0.0 })
}

fn dash_group(power: f64, dir: f64) -> Group {
    let d = dash_direction(power, dir).abs();
    if d <= 45.0 {
        Group::DashForward
    } else if d < 135.0 {
        Group::DashSide
    } else {
        Group::DashBack
    }
}

/// The ball's group in the cycle from `now` to `next` (`mode_change`: the
/// referee changed the play mode in the step).
pub fn ball_group(now: &Frame, next: &Frame, mode_change: bool) -> Group {
    let any = |f: &dyn Fn(&PlayerState) -> bool| next.players.iter().any(|p| p.is_enabled() && f(p));
    if mode_change {
        Group::ModeChange
    } else if any(&|p| p.caught()) {
        Group::BallCaught
    } else if any(&|p| p.has(state::TACKLE) && !p.has(state::TACKLE_FAULT) && p.counters.tackle > now.player(p.id()).counters.tackle) {
        Group::BallTackled
    } else if any(&|p| p.kicked()) {
        Group::BallKicked
    } else if any(&|p| p.has(state::BALL_COLLIDE)) {
        Group::BallColliding
    } else {
        Group::BallFree
    }
}

/// Player `k`'s group in the cycle from `now` to `next`, having sent `cmd`,
/// frozen when `frozen`.
pub fn player_group(now: &Frame, next: &Frame, k: usize, cmd: &ClientCommand, frozen: bool, mode_change: bool) -> Group {
    let (a, b) = (&now.players[k], &next.players[k]);
    if mode_change {
        return Group::ModeChange;
    }
    let tackled = b.counters.tackle > a.counters.tackle;
    if b.counters.catch > a.counters.catch || (!frozen && matches!(cmd.body, Some(BodyCommand::Catch { .. })) && a.is_goalie()) {
        return Group::Catching;
    }
    if tackled {
        return if b.has(state::TACKLE_FAULT) { Group::TackleFail } else { Group::TackleSuccess };
    }
    if b.state & COLLIDED != 0 {
        return Group::Colliding;
    }
    if frozen {
        return Group::Frozen;
    }
    match cmd.body {
        Some(BodyCommand::Dash { power, dir }) => dash_group(power, dir),
        Some(BodyCommand::DashBipedal { left, right }) => {
            let push = Vec2::polar(left.0, left.1.to_radians()) + Vec2::polar(right.0, right.1.to_radians());
            dash_group(push.norm(), push.angle().to_degrees())
        }
        Some(BodyCommand::Turn { .. }) => Group::Turning,
        Some(BodyCommand::Kick { .. }) => Group::Kicking,
        _ => Group::Idle,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dash_directions() {
        assert_eq!(dash_group(100.0, 0.0), Group::DashForward);
        assert_eq!(dash_group(100.0, 40.0), Group::DashForward);
        assert_eq!(dash_group(80.0, -90.0), Group::DashSide);
        assert_eq!(dash_group(-50.0, 0.0), Group::DashBack);
        assert_eq!(dash_group(100.0, 180.0), Group::DashBack);
        assert_eq!(dash_group(-100.0, 180.0), Group::DashForward);
    }

    #[test]
    fn every_group_has_its_index() {
        for (i, g) in Group::ALL.iter().enumerate() {
            assert_eq!(g.index(), i);
        }
    }
}
