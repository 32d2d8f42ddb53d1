//! A 4-3-3 in own coordinates (attacking +x): home spots that shift with the
//! ball, and the kick-off line-up.

use goalmine_core::{pitch, Vec2};

/// Roles by shirt number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    Goalie,
    Defender,
    Midfielder,
    Forward,
}

pub fn role(unum: u8) -> Role {
    match unum {
        1 => Role::Goalie,
        2..=5 => Role::Defender,
        6..=8 => Role::Midfielder,
        _ => Role::Forward,
    }
}

/// Home spot with the ball at the centre spot (x, y).
const BASE: [(f64, f64); 11] = [
    (-50.0, 0.0),
    (-24.0, -20.0),
    (-26.0, -7.0),
    (-26.0, 7.0),
    (-24.0, 20.0),
    (-9.0, -14.0),
    (-12.0, 0.0),
    (-9.0, 14.0),
    (6.0, -20.0),
    (9.0, 0.0),
    (6.0, 20.0),
];

/// Where player `unum` stands when the ball is at `ball` (own coordinates),
/// staying onside of `offside_line`; `attacking` (we have the ball) pushes
/// the lines up.
pub fn home(unum: u8, ball: Vec2, offside_line: f64, attacking: bool) -> Vec2 {
    let (bx, by) = BASE[(unum as usize - 1).min(10)];
    let ball_x = ball.x.clamp(-pitch::HALF_LENGTH, pitch::HALF_LENGTH);
    let ball_y = ball.y.clamp(-pitch::HALF_WIDTH, pitch::HALF_WIDTH);
    let (shift, lo, hi) = match role(unum) {
        Role::Goalie => (0.0, -51.0, -40.0),
        Role::Defender => (0.55, -46.0, 12.0),
        Role::Midfielder => (0.6, -38.0, 34.0),
        Role::Forward => (0.55, -18.0, 44.0),
    };
    let push = match (attacking, role(unum)) {
        (false, _) | (true, Role::Goalie) => 0.0,
        (true, Role::Defender) => 14.0,
        (true, Role::Midfielder) => 19.0,
        (true, Role::Forward) => 16.0,
    };
    let mut x = (bx + push + shift * ball_x).clamp(lo, hi + push * 0.5);
    // The back line never stands deeper than needed to stay goal-side of the ball.
    if role(unum) == Role::Defender && ball_x < -30.0 {
        x = x.max(-47.0).min(ball_x + 6.0).max(-48.0);
    }
    if role(unum) != Role::Goalie {
        x = x.min(offside_line - 0.8);
    }
    let y = (by * 0.8 + 0.4 * ball_y).clamp(-pitch::HALF_WIDTH + 2.0, pitch::HALF_WIDTH - 2.0);
    Vec2::new(x, y)
}

/// Kick-off line-up in the own half; `kicker` the side that kicks off is ours.
pub fn kick_off(unum: u8, ours: bool) -> Vec2 {
    match unum {
        1 => Vec2::new(-50.0, 0.0),
        2 => Vec2::new(-33.0, -18.0),
        3 => Vec2::new(-35.0, -6.0),
        4 => Vec2::new(-35.0, 6.0),
        5 => Vec2::new(-33.0, 18.0),
        6 => Vec2::new(-16.0, -13.0),
        7 => Vec2::new(-18.0, 0.0),
        8 => Vec2::new(-16.0, 13.0),
        9 => Vec2::new(-1.5, -18.0),
        10 => {
            if ours {
                Vec2::new(-0.5, 0.0)
            } else {
                Vec2::new(-10.5, 0.0)
            }
        }
        _ => Vec2::new(-1.5, 18.0),
    }
}
