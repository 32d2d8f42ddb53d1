//! The policy every team can use without a model or a reach test: shoot on
//! sight within a distance, at the corner farther from the goalie.

use super::{goal_in_range, post_inset, ShootPolicy, ShotPlan};
use goalmine_core::{PlayerId, Vec2};
use goalmine_engine::Observation;

/// Shoots when within `max_distance` of the goal centre, at the corner farther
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
        let y = hw - post_inset(hw, distance);
        let (left, right) = (Vec2::new(goal.x, -y), Vec2::new(goal.x, y));
        // The corner farther from the goalie; without a goalie, the far post.
        let reference = frame.goalie(shooter.side.opponent()).map_or(Vec2::new(goal.x, ball.y), |g| g.pos);
        let target = if reference.dist(left) >= reference.dist(right) { left } else { right };
        Some(ShotPlan { target, speed: sp.ball_speed_max })
    }
}

