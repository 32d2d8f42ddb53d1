//! Movement of the ball and the players in one step (rcss-physics.md section 3):
//! caps, noise, posts, position, decay.

use goalmine_core::{geom::segment_circle_hit, pitch, NoiseModel, Rng, Vec2};

/// The constants that move one kind of object.
#[derive(Debug, Clone, Copy)]
pub struct MotionParams {
    pub size: f64,
    pub decay: f64,
    /// Noise factor: noise length up to rand * |v|.
    pub rand: f64,
    pub max_speed: f64,
    pub max_accel: f64,
}

/// Movement noise scaled by the speed `speed` (section 3, step 3).
#[inline]
pub fn movement_noise(rng: &mut Rng, model: NoiseModel, rand: f64, speed: f64) -> Vec2 {
    let max = rand * speed;
    if max <= 0.0 {
        return Vec2::ZERO;
    }
    match model {
        NoiseModel::Polar => {
            let r = rng.uniform(0.0, max);
            let a = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
            Vec2::polar(r, a)
        }
        NoiseModel::Square => Vec2::new(rng.uniform(-max, max), rng.uniform(-max, max)),
    }
}

/// The four post centres for a goal width.
pub fn post_centres(goal_width: f64) -> [Vec2; 4] {
    [
        pitch::post_centre(1.0, 1.0, goal_width),
        pitch::post_centre(1.0, -1.0, goal_width),
        pitch::post_centre(-1.0, 1.0, goal_width),
        pitch::post_centre(-1.0, -1.0, goal_width),
    ]
}

/// Moves one object by one step. Returns whether it touched a post.
pub fn move_object(
    pos: &mut Vec2,
    vel: &mut Vec2,
    accel: &mut Vec2,
    m: &MotionParams,
    noise_model: NoiseModel,
    posts: &[Vec2; 4],
    rng: &mut Rng,
) -> bool {
    // 1. Caps, only in cycles with an acceleration.
    if accel.x != 0.0 || accel.y != 0.0 {
        *accel = accel.clamp_norm(m.max_accel);
        *vel += *accel;
        *vel = vel.clamp_norm(m.max_speed);
    }
    // 3. Noise scaled by the current speed.
    let speed = vel.norm();
    *vel += movement_noise(rng, noise_model, m.rand, speed);
    // 5. Posts.
    let hit = collide_with_posts(pos, vel, m.size, posts);
    // 6. Position; 7. decay.
    *pos += *vel;
    *vel *= m.decay;
    *accel = Vec2::ZERO;
    hit
}

/// Post collisions during the move: push out of an overlapped post, then
/// reflect the remaining motion off the first post hit (twice at most).
/// Leaves `vel` as the displacement still to apply from `pos`.
fn collide_with_posts(pos: &mut Vec2, vel: &mut Vec2, size: f64, posts: &[Vec2; 4]) -> bool {
    let reach = pitch::POST_RADIUS + size;
    // Quick reject: posts are at |x| = 52.44; nothing near them, nothing to do.
    let far = pos.x.abs() < pitch::HALF_LENGTH - 8.0 && (pos.x + vel.x).abs() < pitch::HALF_LENGTH - 8.0;
    if far {
        return false;
    }
    let mut hit = false;
    for c in posts {
        let d = *pos - *c;
        let dist = d.norm();
        if dist < reach {
            let n = if dist > 0.0 { d / dist } else { Vec2::new(1.0, 0.0) };
            *pos = *c + n * reach;
            let vn = vel.dot(n);
            if vn < 0.0 {
                *vel -= n * (2.0 * vn);
            }
            hit = true;
        }
    }
    let mut start = *pos;
    let mut end = *pos + *vel;
    for _ in 0..2 {
        let mut first: Option<(f64, Vec2)> = None;
        for c in posts {
            if let Some(t) = segment_circle_hit(start, end, *c, reach) {
                if first.is_none_or(|(ft, _)| t < ft) {
                    first = Some((t, *c));
                }
            }
        }
        let Some((t, c)) = first else { break };
        hit = true;
        let contact = start + (end - start) * t;
        let n = {
            let d = contact - c;
            let l = d.norm();
            if l > 0.0 { d / l } else { Vec2::new(1.0, 0.0) }
        };
        let full = end - start;
        let rest = full * (1.0 - t);
        let rest_reflected = rest - n * (2.0 * rest.dot(n));
        let v_reflected = *vel - n * (2.0 * vel.dot(n));
        *vel = v_reflected;
        start = contact + n * 1e-9;
        end = start + rest_reflected;
    }
    if hit {
        // Apply the traced path: pos moves to `end - vel` so that pos += vel lands on `end`.
        *pos = end - *vel;
    }
    hit
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ball() -> MotionParams {
        MotionParams { size: 0.085, decay: 0.94, rand: 0.0, max_speed: 3.0, max_accel: 2.7 }
    }

    #[test]
    fn kick_from_rest_is_capped_at_accel_max() {
        let mut rng = Rng::new(1);
        let (mut p, mut v, mut a) = (Vec2::ZERO, Vec2::ZERO, Vec2::new(3.5, 0.0));
        move_object(&mut p, &mut v, &mut a, &ball(), NoiseModel::Polar, &post_centres(14.02), &mut rng);
        assert!((p.x - 2.7).abs() < 1e-12);
        assert!((v.x - 2.7 * 0.94).abs() < 1e-12);
        assert_eq!(a, Vec2::ZERO);
    }

    #[test]
    fn caps_apply_only_with_acceleration() {
        let mut rng = Rng::new(1);
        let (mut p, mut v, mut a) = (Vec2::ZERO, Vec2::new(4.0, 0.0), Vec2::ZERO);
        move_object(&mut p, &mut v, &mut a, &ball(), NoiseModel::Polar, &post_centres(14.02), &mut rng);
        assert!((p.x - 4.0).abs() < 1e-12, "a trainer-set speed above the cap is kept");
    }

    #[test]
    fn moving_ball_can_reach_speed_max() {
        let mut rng = Rng::new(1);
        let (mut p, mut v, mut a) = (Vec2::ZERO, Vec2::new(1.0, 0.0), Vec2::new(2.7, 0.0));
        move_object(&mut p, &mut v, &mut a, &ball(), NoiseModel::Polar, &post_centres(14.02), &mut rng);
        assert!((p.x - 3.0).abs() < 1e-12);
    }

    #[test]
    fn spec_12_13_post_centre_hit_reflects() {
        let mut rng = Rng::new(1);
        let posts = post_centres(14.02);
        // Ball heading straight at the post centre (52.44, 7.07) along +x.
        let mut p = Vec2::new(51.0, 7.07);
        let mut v = Vec2::new(2.0, 0.0);
        let mut a = Vec2::ZERO;
        let hit = move_object(&mut p, &mut v, &mut a, &ball(), NoiseModel::Polar, &posts, &mut rng);
        assert!(hit);
        assert!(v.x < 0.0, "reflected back: {v:?}");
        assert!((v.norm() - 2.0 * 0.94).abs() < 1e-9, "speed kept");
        // Contact at x = 52.44 - 0.145 = 52.295; rest 0.705 m reflected.
        assert!((p.x - (52.295 - 0.705)).abs() < 1e-6, "{p:?}");
    }

    #[test]
    fn ball_inside_inner_edge_never_touches_post() {
        let mut rng = Rng::new(1);
        let posts = post_centres(14.02);
        let mut p = Vec2::new(51.0, 6.92);
        let mut v = Vec2::new(2.5, 0.0);
        let mut a = Vec2::ZERO;
        assert!(!move_object(&mut p, &mut v, &mut a, &ball(), NoiseModel::Polar, &posts, &mut rng));
        assert!((p.x - 53.5).abs() < 1e-12);
    }

    #[test]
    fn noise_is_bounded_by_rand_times_speed() {
        let mut rng = Rng::new(9);
        for _ in 0..10_000 {
            let n = movement_noise(&mut rng, NoiseModel::Polar, 0.05, 2.0);
            assert!(n.norm() <= 0.1 + 1e-12);
            let s = movement_noise(&mut rng, NoiseModel::Square, 0.05, 2.0);
            assert!(s.x.abs() <= 0.1 && s.y.abs() <= 0.1);
        }
    }
}
