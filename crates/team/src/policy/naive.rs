//! The policy every team can use without a model or a reach test: shoot on
//! sight within a distance, where the goal mouth is open enough to aim at,
//! at the corner farther from the goalie.

use super::{goal_in_range, post_inset, ShootPolicy, ShotPlan};
use goalmine_core::{PlayerId, Vec2};
use goalmine_mining::opening_angle_deg;
use goalmine_engine::Observation;

/// The narrowest goal mouth (degrees between the posts, seen from the ball)
/// the naive shooter shoots at. From the byline beside the goal the mouth is
/// 5-10 degrees and the goalie on its near post covers it: the goalie bench
/// conceded none of 25 near-post shots from 75-85 deg at 12 m (`mid` and
/// `elite`), and a naive shooter let run to the byline had a third of its
/// shots caught there (mid vs mid, 20 matches: 4.5 of 13.4 a match). The
/// limit also keeps the longer-range presets from shooting far out on a
/// wing (more than 65 deg off the goal axis at 24 m, 70 deg at 20 m) and
/// lets through the byline shots nearer the posts (81 deg at 12 m). The
/// reach and model policies weigh such shots themselves.
pub const MIN_OPENING_DEG: f64 = 15.0;

/// Shoots when within `max_distance` of the goal centre and the goal mouth
/// is at least [`MIN_OPENING_DEG`] wide from the ball, at the corner farther
/// from the goalie, at full speed.
#[derive(Debug, Clone, PartialEq)]
pub struct NaivePolicy {
    pub max_distance: f64,
}

impl ShootPolicy for NaivePolicy {
    fn name(&self) -> &str {
        "naive"
    }

    fn decide(&mut self, obs: &Observation<'_>, shooter: PlayerId) -> Option<ShotPlan> {
        let (goal, ball, distance) = goal_in_range(obs, shooter, self.max_distance)?;
        let frame = obs.frame;
        let sp = &obs.profile.server;
        let hw = sp.goal_half_width();
        if opening_angle_deg(ball, (Vec2::new(goal.x, -hw), Vec2::new(goal.x, hw))) < MIN_OPENING_DEG {
            return None;
        }
        let y = hw - post_inset(hw, distance);
        let (left, right) = (Vec2::new(goal.x, -y), Vec2::new(goal.x, y));
        // The corner farther from the goalie; without a goalie, the far post.
        let reference = frame.goalie(shooter.side.opponent()).map_or(Vec2::new(goal.x, ball.y), |g| g.pos);
        let target = if reference.dist(left) >= reference.dist(right) { left } else { right };
        Some(ShotPlan { target, speed: sp.ball_speed_max })
    }
}
