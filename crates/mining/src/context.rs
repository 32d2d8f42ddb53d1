//! The input of the shot variables: the world at the kick and the ball's
//! velocity just after it. There is no outcome field, so nothing known only
//! after the kick can enter a variable.

use goalmine_core::kinematics::{kok_sigma, KOK_A, KOK_D_MAX};
use goalmine_core::{math, Frame, PlayerId, PlayerType, Profile, Side, Vec2};

/// Kok et al.'s lateral spread of a kicked ball, sigma(d) = -a ln(1 - d/d_max)
/// (m at distance d m); their fit is a = 1.88, d_max = 45 (the paper's eq. 6).
/// A refit to another physics profile (`goalmine physics kick-noise`) gives
/// other constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SigmaModel {
    /// Scale (m).
    pub a: f64,
    /// Distance at which the spread diverges (m): about the farthest a kick travels.
    pub d_max: f64,
}

impl SigmaModel {
    /// Kok et al.'s constants (A = 1.88, D_max = 45).
    pub const KOK: SigmaModel = SigmaModel { a: KOK_A, d_max: KOK_D_MAX };

    /// The spread after `d` metres; None at or past `d_max`.
    #[inline]
    pub fn sigma(&self, d: f64) -> Option<f64> {
        kok_sigma(d, self.a, self.d_max)
    }
}

impl Default for SigmaModel {
    fn default() -> Self {
        SigmaModel::KOK
    }
}

/// The world as the shooter saw it when kicking, and the kick.
///
/// Positions and velocities are in global server coordinates, like the
/// frame; the variables normalise them so that the attacked goal is at
/// x = +52.5 (the world of a shooter attacking x = -52.5 is turned by 180
/// degrees, as rcssserver turns the right team's own view).
#[derive(Debug, Clone, Copy)]
pub struct ShotContext<'a> {
    /// The world at the kick: in a log, the show before the one with the
    /// KICK flag (the frame the kicker saw when it sent the kick).
    pub frame: &'a Frame,
    /// The kicker. Its opponents are the goalie and the defenders.
    pub shooter: PlayerId,
    /// The side whose goal is attacked (the left goal is at x = -52.5): in
    /// open play `shooter.side.opponent()`; in a penalty shoot-out both
    /// teams shoot at the same goal.
    pub goal_side: Side,
    /// The ball's position at the kick (m), normally `frame.ball.pos`.
    pub ball_pos: Vec2,
    /// The ball's velocity just after the kick (m/cycle): in a log the next
    /// show's ball velocity divided by `ball_decay`; in a match the planned
    /// velocity.
    pub ball_vel: Vec2,
    /// The physics of the match (pitch constants, ball decay, catch area, dash).
    pub profile: &'a Profile,
    /// Heterogeneous player types by id (a log's `player_type` lines); a type
    /// id not in the list, or an empty list, means the profile's default type.
    pub player_types: &'a [PlayerType],
    /// The kick-noise spread model used by `p_inside_posts`.
    pub sigma: SigmaModel,
}

impl<'a> ShotContext<'a> {
    /// An open-play kick: the shooter attacks its opponents' goal, players of
    /// the default type, Kok's sigma model.
    pub fn new(frame: &'a Frame, shooter: PlayerId, ball_pos: Vec2, ball_vel: Vec2, profile: &'a Profile) -> Self {
        ShotContext {
            frame,
            shooter,
            goal_side: shooter.side.opponent(),
            ball_pos,
            ball_vel,
            profile,
            player_types: &[],
            sigma: SigmaModel::KOK,
        }
    }

    /// +1 when the attacked goal is at x = +52.5, else -1.
    pub fn goal_sign(&self) -> f64 {
        match self.goal_side {
            Side::Right => 1.0,
            Side::Left => -1.0,
        }
    }

    /// Kickable distance of a player type (m), without building the type.
    pub(crate) fn kickable_area(&self, type_id: u16) -> f64 {
        let sp = &self.profile.server;
        match goalmine_core::player_type_of(self.player_types, type_id) {
            Some(t) => t.kickable_area(sp),
            None => sp.kickable_area(),
        }
    }

    /// The player type of a player of the frame.
    pub(crate) fn player_type(&self, type_id: u16) -> PlayerType {
        goalmine_core::player_type_of(self.player_types, type_id)
            .cloned()
            .unwrap_or_else(|| PlayerType::default_of(&self.profile.server))
    }
}

/// The standard normal distribution function Phi(z), from erfc with the
/// Chebyshev fit of Numerical Recipes (3rd ed., 6.2.2; relative error < 1.2e-7).
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * erfc(-z / std::f64::consts::SQRT_2)
}

fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 2.0 / (2.0 + z);
    let ty = 4.0 * t - 2.0;
    // The coefficients as published; some carry more digits than an f64 holds.
    #[allow(clippy::excessive_precision)]
    const COF: [f64; 28] = [
        -1.302_653_719_781_709_4, 6.419_697_923_564_902e-1, 1.947_647_320_418_583e-2, -9.561_514_786_808_631e-3,
        -9.46595344482036e-4, 3.66839497852761e-4, 4.2523324806907e-5, -2.0278578112534e-5,
        -1.624290004647e-6, 1.303655835580e-6, 1.5626441722e-8, -8.5238095915e-8, 6.529054439e-9,
        5.059343495e-9, -9.91364156e-10, -2.27365122e-10, 9.6467911e-11, 2.394038e-12, -6.886027e-12,
        8.94487e-13, 3.13092e-13, -1.12708e-13, 3.81e-16, 7.106e-15, -1.523e-15, -9.4e-17, 1.21e-16,
        -2.8e-17,
    ];
    let (mut d, mut dd) = (0.0, 0.0);
    for &c in COF[1..].iter().rev() {
        let tmp = d;
        d = ty * d - dd + c;
        dd = tmp;
    }
    let r = t * math::exp(-z * z + 0.5 * (COF[0] + ty * d) - dd);
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_cdf_matches_tables() {
        // Values from any standard normal table.
        for (z, want) in [(0.0, 0.5), (1.0, 0.841_344_746), (-1.0, 0.158_655_254), (1.96, 0.975_002_105), (-3.0, 0.001_349_898)] {
            assert!((normal_cdf(z) - want).abs() < 1e-8, "z={z}: {}", normal_cdf(z));
        }
    }

    #[test]
    fn kok_sigma_constants() {
        assert!((SigmaModel::KOK.sigma(20.0).unwrap() - 1.105).abs() < 1e-3);
        assert!(SigmaModel::KOK.sigma(45.0).is_none());
    }
}
