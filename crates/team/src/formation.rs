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
    let mut y = by * 0.8 + 0.4 * ball_y;
    if role(unum) == Role::Defender {
        let goal = Vec2::new(-pitch::HALF_LENGTH, 0.0);
        let d = Vec2::new(ball_x, ball_y).dist(goal);
        // Winning the ball near our goal the line steps out a little, not
        // the whole way up: the ball is not yet out of danger.
        x = x.min(back_line(d) + if attacking { 8.0 } else { 0.0 });
        // Near our goal the back four narrow to the width of the area and
        // slide to the ball's side, so the runners in it are covered.
        let w = ((40.0 - d) / 10.0).clamp(0.0, 1.0);
        let compact = (by * 0.5 + 0.35 * ball_y).clamp(-18.0, 18.0);
        y += w * (compact - y);
    }
    if role(unum) != Role::Goalie {
        x = x.min(offside_line - 0.8);
    }
    let y = y.clamp(-pitch::HALF_WIDTH + 2.0, pitch::HALF_WIDTH - 2.0);
    Vec2::new(x, y)
}

/// The deepest x the back line holds with the ball `d` metres from our goal:
/// real defences (helios-base, Cyrus2D logs) drop into the penalty area as
/// the ball nears it, their last field player a median 6.5 m from the goal
/// line while the ball is 12-28 m out, so attackers must enter the area to
/// stay onside. Further out the line climbs faster, meeting the ball-shift
/// home spots around 40 m.
pub fn back_line(d: f64) -> f64 {
    let depth = if d <= 30.0 { (0.35 * d).max(4.5) } else { 10.5 + 0.9 * (d - 30.0) };
    -pitch::HALF_LENGTH + depth
}

/// Where the back four and the wide midfielders offer themselves while our
/// goalie restarts play from its area (after a catch, or a goal kick): the
/// full backs wide by the touchline level with the edge of the area, the
/// centre backs just beyond it (the goalie's pass must leave the area's
/// surroundings), the wide midfielders dropping towards the goalie. In
/// their usual shape for that ball the back four stand inside the area,
/// where the goalie may not pass, and the midfield is marked, so the goalie
/// found nobody and cleared into touch (5.4 clearances a match, 27 % of its
/// restarts reaching a mate); real goalies' restarts all reach a mate, a
/// median 19 m away, 25 m from their goal line (35 of 35 in the shared
/// helios-base and Cyrus2D logs).
pub fn build_up(unum: u8) -> Option<Vec2> {
    let (x, y) = match unum {
        2 => (-32.0, -27.0),
        3 => (-33.0, -11.0),
        4 => (-33.0, 11.0),
        5 => (-32.0, 27.0),
        6 => (-24.0, -14.0),
        8 => (-24.0, 14.0),
        _ => return None,
    };
    Some(Vec2::new(x, y))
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

#[cfg(test)]
mod tests {
    use super::*;

    /// With the ball on the wing 25 m from our goal the back four hold a
    /// line inside (or at the edge of) the penalty area and within its
    /// width, also when we are about to win the ball: real defences keep
    /// the area covered until the ball is out of danger.
    #[test]
    fn near_our_goal_the_back_four_stand_in_the_area() {
        let ball = Vec2::new(-32.0, 15.0);
        assert!((ball.dist(Vec2::new(-pitch::HALF_LENGTH, 0.0)) - 25.4).abs() < 0.1);
        let area_x = -pitch::HALF_LENGTH + pitch::PENALTY_AREA_LENGTH;
        for attacking in [false, true] {
            for unum in 2..=5 {
                let h = home(unum, ball, 0.0, attacking);
                assert!(h.x <= area_x + 0.5, "defender {unum} (attacking {attacking}) at x {:.1}", h.x);
                assert!(h.y.abs() < pitch::PENALTY_AREA_WIDTH / 2.0, "defender {unum} (attacking {attacking}) at y {:.1}", h.y);
            }
        }
        // Far from our goal the line is where it was: the ball-shift spots.
        let h = home(3, Vec2::new(10.0, 0.0), 30.0, false);
        assert!((h.x - (-26.0 + 5.5)).abs() < 1e-9);
    }
}
