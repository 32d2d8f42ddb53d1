//! Plane geometry in server coordinates: metres, +x towards the right goal,
//! +y towards the bottom touch line, angles from +x turning towards +y.

use crate::math;
use serde::{Deserialize, Serialize};
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A point or a vector in the pitch plane.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Vec2 {
    pub x: f64,
    pub y: f64,
}

impl Vec2 {
    pub const ZERO: Vec2 = Vec2 { x: 0.0, y: 0.0 };

    #[inline]
    pub const fn new(x: f64, y: f64) -> Self {
        Vec2 { x, y }
    }

    /// The vector of length `r` pointing at `angle` radians.
    #[inline]
    pub fn polar(r: f64, angle: f64) -> Self {
        let (s, c) = math::sin_cos(angle);
        Vec2 { x: r * c, y: r * s }
    }

    /// The length: `sqrt(x^2 + y^2)`, exact IEEE operations (no overflow can occur at pitch scale,
    /// and it is three times as fast as `hypot`, on the hottest path of the engine and the teams).
    #[inline]
    pub fn norm(self) -> f64 {
        self.norm_sq().sqrt()
    }

    #[inline]
    pub fn norm_sq(self) -> f64 {
        self.x * self.x + self.y * self.y
    }

    /// Direction in radians in (-pi, pi]; 0 for the zero vector.
    #[inline]
    pub fn angle(self) -> f64 {
        if self.x == 0.0 && self.y == 0.0 {
            0.0
        } else {
            math::atan2(self.y, self.x)
        }
    }

    #[inline]
    pub fn dist(self, other: Vec2) -> f64 {
        (self - other).norm()
    }

    #[inline]
    pub fn dot(self, other: Vec2) -> f64 {
        self.x * other.x + self.y * other.y
    }

    #[inline]
    pub fn cross(self, other: Vec2) -> f64 {
        self.x * other.y - self.y * other.x
    }

    /// This vector turned by `angle` radians.
    #[inline]
    pub fn rotate(self, angle: f64) -> Vec2 {
        let (s, c) = math::sin_cos(angle);
        Vec2::new(self.x * c - self.y * s, self.x * s + self.y * c)
    }

    /// Scaled down to length `max` if longer; unchanged otherwise.
    #[inline]
    pub fn clamp_norm(self, max: f64) -> Vec2 {
        let n = self.norm();
        if n > max && n > 0.0 {
            self * (max / n)
        } else {
            self
        }
    }

    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
}

impl Add for Vec2 {
    type Output = Vec2;
    #[inline]
    fn add(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x + o.x, self.y + o.y)
    }
}
impl AddAssign for Vec2 {
    #[inline]
    fn add_assign(&mut self, o: Vec2) {
        self.x += o.x;
        self.y += o.y;
    }
}
impl Sub for Vec2 {
    type Output = Vec2;
    #[inline]
    fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}
impl SubAssign for Vec2 {
    #[inline]
    fn sub_assign(&mut self, o: Vec2) {
        self.x -= o.x;
        self.y -= o.y;
    }
}
impl Mul<f64> for Vec2 {
    type Output = Vec2;
    #[inline]
    fn mul(self, k: f64) -> Vec2 {
        Vec2::new(self.x * k, self.y * k)
    }
}
impl MulAssign<f64> for Vec2 {
    #[inline]
    fn mul_assign(&mut self, k: f64) {
        self.x *= k;
        self.y *= k;
    }
}
impl Div<f64> for Vec2 {
    type Output = Vec2;
    #[inline]
    fn div(self, k: f64) -> Vec2 {
        Vec2::new(self.x / k, self.y / k)
    }
}
impl Neg for Vec2 {
    type Output = Vec2;
    #[inline]
    fn neg(self) -> Vec2 {
        Vec2::new(-self.x, -self.y)
    }
}

/// Wraps an angle in radians to (-pi, pi].
#[inline]
pub fn normalize_angle(mut a: f64) -> f64 {
    use std::f64::consts::PI;
    if !a.is_finite() {
        return 0.0;
    }
    if a > PI || a <= -PI {
        a = a.rem_euclid(2.0 * PI);
        if a > PI {
            a -= 2.0 * PI;
        }
    }
    a
}

/// Wraps an angle in degrees to (-180, 180].
#[inline]
pub fn normalize_deg(a: f64) -> f64 {
    normalize_angle(a.to_radians()).to_degrees()
}

/// Where the segment `p0 -> p1` first meets the circle (`centre`, `radius`),
/// as the fraction t in [0, 1] of the segment; None if it does not.
pub fn segment_circle_hit(p0: Vec2, p1: Vec2, centre: Vec2, radius: f64) -> Option<f64> {
    let d = p1 - p0;
    let f = p0 - centre;
    let a = d.norm_sq();
    if a == 0.0 {
        return None;
    }
    let b = 2.0 * f.dot(d);
    let c = f.norm_sq() - radius * radius;
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let sq = disc.sqrt();
    let t = (-b - sq) / (2.0 * a);
    if (0.0..=1.0).contains(&t) {
        Some(t)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn polar_and_angle_agree() {
        let v = Vec2::polar(2.0, 0.5);
        assert!((v.norm() - 2.0).abs() < 1e-12);
        assert!((v.angle() - 0.5).abs() < 1e-12);
    }

    #[test]
    fn segment_hits_circle_on_near_side() {
        let t = segment_circle_hit(Vec2::new(-2.0, 0.0), Vec2::new(2.0, 0.0), Vec2::ZERO, 1.0).unwrap();
        assert!((t - 0.25).abs() < 1e-12);
        assert!(segment_circle_hit(Vec2::new(-2.0, 2.0), Vec2::new(2.0, 2.0), Vec2::ZERO, 1.0).is_none());
    }

    proptest! {
        #[test]
        fn normalize_stays_in_range(a in -1e6f64..1e6) {
            let n = normalize_angle(a);
            prop_assert!(n > -std::f64::consts::PI - 1e-12 && n <= std::f64::consts::PI + 1e-12);
            prop_assert!(((n - a).rem_euclid(2.0 * std::f64::consts::PI)).min(2.0 * std::f64::consts::PI - (n - a).rem_euclid(2.0 * std::f64::consts::PI)) < 1e-6);
        }

        #[test]
        fn rotation_keeps_length(x in -100f64..100., y in -100f64..100., a in -10f64..10.) {
            let v = Vec2::new(x, y);
            prop_assert!((v.rotate(a).norm() - v.norm()).abs() < 1e-9);
        }
    }
}
