//! Fixed pitch geometry (rcss-physics.md section 1). The goal width is the only
//! configurable size; it lives in `ServerParams::goal_width`.

/// Pitch length (m).
pub const LENGTH: f64 = 105.0;
/// Pitch width (m).
pub const WIDTH: f64 = 68.0;
/// Half of the pitch length: the goal lines are at x = +-52.5.
pub const HALF_LENGTH: f64 = LENGTH / 2.0;
/// Half of the pitch width: the touch lines are at y = +-34.
pub const HALF_WIDTH: f64 = WIDTH / 2.0;
/// Margin outside the lines that confines players (m).
pub const MARGIN: f64 = 5.0;
/// Goal depth (m), display and in-goal tests only.
pub const GOAL_DEPTH: f64 = 2.44;
/// Goal post radius (m).
pub const POST_RADIUS: f64 = 0.06;
/// Penalty area depth (m).
pub const PENALTY_AREA_LENGTH: f64 = 16.5;
/// Penalty area width (m).
pub const PENALTY_AREA_WIDTH: f64 = 40.32;
/// Goal area depth (m).
pub const GOAL_AREA_LENGTH: f64 = 5.5;
/// Goal area width (m).
pub const GOAL_AREA_WIDTH: f64 = 18.32;
/// Penalty spot distance from the goal line (m).
pub const PENALTY_SPOT_DIST: f64 = 11.0;
/// Centre circle radius, also the kick-off and free-kick clearing distance (m).
pub const CENTER_CIRCLE_R: f64 = 9.15;
/// Corner arc radius (m).
pub const CORNER_ARC_R: f64 = 1.0;

/// Centre of a goal post: x = +-(52.5 - 0.06), y = +-(goal_width/2 + 0.06).
pub fn post_centre(goal_x_sign: f64, y_sign: f64, goal_width: f64) -> crate::Vec2 {
    crate::Vec2::new(goal_x_sign * (HALF_LENGTH - POST_RADIUS), y_sign * (goal_width / 2.0 + POST_RADIUS))
}

/// Whether `p` lies in the penalty area of the goal at x = sign * 52.5,
/// grown by `margin` on every side.
pub fn in_penalty_area(p: crate::Vec2, goal_x_sign: f64, margin: f64) -> bool {
    let x = p.x * goal_x_sign;
    x >= HALF_LENGTH - PENALTY_AREA_LENGTH - margin
        && x <= HALF_LENGTH + margin
        && p.y.abs() <= PENALTY_AREA_WIDTH / 2.0 + margin
}
