//! The shot variables: one small pure function each, in one ordered table.
//!
//! Coordinates are normalised so that the shooter attacks the goal at
//! x = +52.5 (+y is then the shooter's right hand, as in server
//! coordinates). Angles are in degrees, distances in metres, speeds in
//! m/cycle, times in cycles. A variable that does not exist in a situation
//! (no goalie, fewer than k defenders, a ball moving away from the goal line)
//! is NaN.
//!
//! The paper's raw variables come first ([`PAPER_FEATURE_NAMES`], 24 of them;
//! with the label `Results` they are the paper's 25), then the derived
//! variables that carry soccer knowledge.
//!
//! Every variable is in this one file (about 500 lines) so that the table and
//! the functions it names are read together; the tests are in `features/tests.rs`.

use crate::context::{normal_cdf, ShotContext, SigmaModel};
use crate::scene::Scene;
use goalmine_core::{math, normalize_deg, Vec2};

/// One shot variable.
#[derive(Clone, Copy)]
pub struct Feature {
    /// Column name (snake_case).
    pub name: &'static str,
    /// Unit: `m`, `deg`, `m/cycle`, `cycle`, `count`, `fraction`, `probability`.
    pub unit: &'static str,
    /// One-line definition.
    pub doc: &'static str,
    /// One of the paper's raw variables (Table 1 and section III.A).
    pub paper: bool,
    /// Depends on the kick (the ball's velocity just after it); the others
    /// are properties of the situation, the same for every kick from it.
    pub kick: bool,
    compute: fn(&Scene) -> f64,
}

impl std::fmt::Debug for Feature {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Feature").field("name", &self.name).field("unit", &self.unit).finish()
    }
}

/// A variable of the situation at the kick (no dependence on the kick itself).
macro_rules! feature {
    ($name:literal, $unit:literal, $paper:literal, $f:expr, $doc:literal) => {
        Feature { name: $name, unit: $unit, doc: $doc, paper: $paper, kick: false, compute: $f }
    };
}

/// A variable of the kick: reads the ball's velocity just after it.
macro_rules! kick_feature {
    ($name:literal, $unit:literal, $paper:literal, $f:expr, $doc:literal) => {
        Feature { name: $name, unit: $unit, doc: $doc, paper: $paper, kick: true, compute: $f }
    };
}

/// Number of shot variables.
pub const N_FEATURES: usize = 36;
/// Number of the paper's raw variables at the head of [`FEATURES`].
pub const N_PAPER_FEATURES: usize = 24;

/// The variables of one shot, in [`FEATURES`] order.
pub type Features = [f64; N_FEATURES];

/// Every shot variable, in column order.
pub const FEATURES: [Feature; N_FEATURES] = [
    feature!("ball_x", "m", true, ball_x, "ball x at the kick (Ball_X-Position)"),
    feature!("ball_y", "m", true, ball_y, "ball y at the kick (Ball_Y-Position)"),
    feature!("goalie_x", "m", true, goalie_x, "opposing goalie's x (Goalkeepers_X-Position); NaN if none"),
    feature!("goalie_y", "m", true, goalie_y, "opposing goalie's y (Goalkeepers_Y-Position); NaN if none"),
    feature!("view_angle", "deg", true, view_angle, "shooter's face direction, body + neck (Angle_of_Players_Vision)"),
    feature!("goal_opening_angle", "deg", true, goal_opening_angle,
        "angle between the lines from the ball to the two posts (Angle_of_Attacker's_Vision)"),
    kick_feature!("kick_speed", "m/cycle", true, kick_speed, "ball speed just after the kick (Strength_of_Kick)"),
    kick_feature!("kick_direction", "deg", true, kick_direction, "direction of the ball's velocity just after the kick"),
    kick_feature!("target_y", "m", true, target_y,
        "y where the ball's straight path crosses the goal line (the inferred desired point); NaN if it moves away"),
    kick_feature!("angle_ball_goalie_target", "deg", true, angle_ball_goalie_target,
        "angle at the ball between the goalie and the target (Angle_Ball_Goalkeeper_Destiny)"),
    feature!("time", "cycle", true, time, "game cycle of the kick (Time)"),
    feature!("defenders_in_zone", "count", true, defenders_in_zone,
        "opponents but the goalie with x between the ball and the goal line and |y| <= 20.16 (the paper's zone)"),
    feature!("defender_1_x", "m", true, defender_x::<0>, "x of the zone's nearest defender to the ball; NaN if none"),
    feature!("defender_1_y", "m", true, defender_y::<0>, "y of the zone's nearest defender to the ball; NaN if none"),
    feature!("defender_2_x", "m", true, defender_x::<1>, "x of the zone's 2nd nearest defender; NaN if fewer"),
    feature!("defender_2_y", "m", true, defender_y::<1>, "y of the zone's 2nd nearest defender; NaN if fewer"),
    feature!("defender_3_x", "m", true, defender_x::<2>, "x of the zone's 3rd nearest defender; NaN if fewer"),
    feature!("defender_3_y", "m", true, defender_y::<2>, "y of the zone's 3rd nearest defender; NaN if fewer"),
    feature!("defender_4_x", "m", true, defender_x::<3>, "x of the zone's 4th nearest defender; NaN if fewer"),
    feature!("defender_4_y", "m", true, defender_y::<3>, "y of the zone's 4th nearest defender; NaN if fewer"),
    feature!("defender_5_x", "m", true, defender_x::<4>, "x of the zone's 5th nearest defender; NaN if fewer"),
    feature!("defender_5_y", "m", true, defender_y::<4>, "y of the zone's 5th nearest defender; NaN if fewer"),
    feature!("defender_6_x", "m", true, defender_x::<5>, "x of the zone's 6th nearest defender; NaN if fewer"),
    feature!("defender_6_y", "m", true, defender_y::<5>, "y of the zone's 6th nearest defender; NaN if fewer"),
    kick_feature!("dist_ball_target", "m", false, dist_ball_target, "distance from the ball to the target point"),
    feature!("dist_ball_goal_centre", "m", false, dist_ball_goal_centre, "distance from the ball to the goal centre (52.5, 0)"),
    feature!("dist_ball_goalie", "m", false, dist_ball_goalie, "distance from the ball to the goalie; NaN if none"),
    kick_feature!("goalie_dist_to_shot_line", "m", false, goalie_dist_to_shot_line,
        "goalie's perpendicular distance to the ball's straight path"),
    kick_feature!("goalie_along_shot_line", "m", false, goalie_along_shot_line,
        "how far along the ball's path the goalie's foot point lies (negative: behind the ball)"),
    kick_feature!("goalie_reach_margin", "cycle", false, goalie_reach_margin,
        "min over the ball's path to the goal line of (cycles the goalie needs to get the ball in catch reach - cycles the ball needs to get there); < 0: the goalie gets there first"),
    kick_feature!("nearest_defender_dist_to_shot_line", "m", false, nearest_defender_dist_to_shot_line,
        "least distance from an opponent but the goalie to the segment ball-target"),
    feature!("defenders_in_shot_triangle", "count", false, defenders_in_shot_triangle,
        "opponents but the goalie inside the triangle ball-post-post"),
    feature!("free_goal_fraction", "fraction", false, free_goal_fraction,
        "fraction of the goal mouth not shadowed, seen from the ball, by the goalie (catch reach) or defenders (kickable reach) in front of the ball"),
    kick_feature!("target_post_margin", "m", false, target_post_margin,
        "distance from the target to the nearer post, positive inside the goal mouth"),
    kick_feature!("p_inside_posts", "probability", false, p_inside_posts,
        "Kok et al.'s probability (eq. 7-8) that the ball passes between the posts: Gaussian lateral deviation with sigma(dist_ball_target)"),
    kick_feature!("ball_cycles_to_goal_line", "cycle", false, ball_cycles_to_goal_line,
        "cycles the noise-free ball needs to cross the goal line; NaN if it stops before"),
];

/// Indices into [`FEATURES`] of the variables of the kick ([`Feature::kick`]).
const KICK_FEATURES: ([usize; N_FEATURES], usize) = {
    let mut out = [0; N_FEATURES];
    let (mut i, mut n) = (0, 0);
    while i < N_FEATURES {
        if FEATURES[i].kick {
            out[n] = i;
            n += 1;
        }
        i += 1;
    }
    (out, n)
};

/// The column names, in order.
pub const FEATURE_NAMES: &[&str] = &names::<N_FEATURES>(&FEATURES);

/// The paper's raw variables, in order (the first [`N_PAPER_FEATURES`] of [`FEATURE_NAMES`]).
pub const PAPER_FEATURE_NAMES: &[&str] = {
    let (head, _) = FEATURE_NAMES.split_at(N_PAPER_FEATURES);
    head
};

const fn names<const N: usize>(table: &[Feature; N]) -> [&'static str; N] {
    let mut out = [""; N];
    let mut i = 0;
    while i < N {
        out[i] = table[i].name;
        i += 1;
    }
    out
}

/// All shot variables of one kick.
pub fn shot_features(ctx: &ShotContext<'_>) -> Features {
    let mut out = [f64::NAN; N_FEATURES];
    shot_features_into(ctx, &mut out);
    out
}

/// All shot variables of one kick, written into `out` (no allocation).
pub fn shot_features_into(ctx: &ShotContext<'_>, out: &mut Features) {
    let scene = Scene::new(ctx);
    for (o, f) in out.iter_mut().zip(FEATURES.iter()) {
        *o = (f.compute)(&scene);
    }
}

/// The variables of several kicks from the same situation (a player weighing
/// targets): `velocities[i]` (global, m/cycle, just after the kick) replaces
/// `ctx.ball_vel` and its variables go to `out[i]`. The world is prepared
/// and the variables of the situation (free goal fraction, defenders...)
/// computed once, so each extra kick costs only the variables of the kick.
/// Extra entries of the longer slice are left alone.
pub fn shot_features_for_kicks(ctx: &ShotContext<'_>, velocities: &[Vec2], out: &mut [Features]) {
    let mut scene = Scene::new(ctx);
    let mut situation = [f64::NAN; N_FEATURES];
    for (x, f) in situation.iter_mut().zip(FEATURES.iter()) {
        if !f.kick {
            *x = (f.compute)(&scene);
        }
    }
    let (kick, n_kick) = KICK_FEATURES;
    for (v, o) in velocities.iter().zip(out.iter_mut()) {
        scene.set_velocity(*v);
        *o = situation;
        for &i in &kick[..n_kick] {
            o[i] = (FEATURES[i].compute)(&scene);
        }
    }
}

// ---- the paper's raw variables ----

fn ball_x(s: &Scene) -> f64 {
    s.ball.x
}

fn ball_y(s: &Scene) -> f64 {
    s.ball.y
}

fn goalie_x(s: &Scene) -> f64 {
    s.goalie.as_ref().map_or(f64::NAN, |g| g.pos.x)
}

fn goalie_y(s: &Scene) -> f64 {
    s.goalie.as_ref().map_or(f64::NAN, |g| g.pos.y)
}

fn view_angle(s: &Scene) -> f64 {
    s.face
}

fn goal_opening_angle(s: &Scene) -> f64 {
    opening_angle_deg(s.ball, s.posts())
}

/// The angle (degrees) between the goal's `posts` as seen from `ball`: the
/// `goal_opening_angle` variable, also for play (the naive shooter's limit).
pub fn opening_angle_deg(ball: Vec2, posts: (Vec2, Vec2)) -> f64 {
    angle_between(posts.0 - ball, posts.1 - ball)
}

fn kick_speed(s: &Scene) -> f64 {
    s.speed
}

fn kick_direction(s: &Scene) -> f64 {
    if s.speed > 0.0 {
        normalize_deg(math::atan2(s.vel.y, s.vel.x).to_degrees())
    } else {
        f64::NAN
    }
}

fn target_y(s: &Scene) -> f64 {
    s.target_y
}

fn angle_ball_goalie_target(s: &Scene) -> f64 {
    match &s.goalie {
        Some(g) if s.has_target() => kok_variables(s.ball, g.pos, s.target()).0,
        _ => f64::NAN,
    }
}

/// Kok et al.'s two variables of a shot from `ball` at `target` past a goalie at `goalie`:
/// `angle_ball_goalie_target` (degrees, 0..180: the angle at the ball between the lines to the
/// goalie and to the target; NaN when the goalie or the target is on the ball) and
/// `dist_ball_goalie` (m). The extractor's and the Kok policy's variables are these.
pub fn kok_variables(ball: Vec2, goalie: Vec2, target: Vec2) -> (f64, f64) {
    (angle_between(goalie - ball, target - ball), goalie.dist(ball))
}

fn time(s: &Scene) -> f64 {
    s.time
}

fn defenders_in_zone(s: &Scene) -> f64 {
    s.n_zone as f64
}

fn defender_x<const K: usize>(s: &Scene) -> f64 {
    s.zone_defender(K).map_or(f64::NAN, |d| d.pos.x)
}

fn defender_y<const K: usize>(s: &Scene) -> f64 {
    s.zone_defender(K).map_or(f64::NAN, |d| d.pos.y)
}

// ---- derived variables ----

fn dist_ball_target(s: &Scene) -> f64 {
    s.ball.dist(s.target())
}

fn dist_ball_goal_centre(s: &Scene) -> f64 {
    s.ball.dist(Vec2::new(s.goal_x, 0.0))
}

fn dist_ball_goalie(s: &Scene) -> f64 {
    s.goalie.as_ref().map_or(f64::NAN, |g| kok_variables(s.ball, g.pos, s.target()).1)
}

fn goalie_dist_to_shot_line(s: &Scene) -> f64 {
    match &s.goalie {
        Some(g) if s.speed > 0.0 => s.dir.cross(g.pos - s.ball).abs(),
        _ => f64::NAN,
    }
}

fn goalie_along_shot_line(s: &Scene) -> f64 {
    match &s.goalie {
        Some(g) if s.speed > 0.0 => s.dir.dot(g.pos - s.ball),
        _ => f64::NAN,
    }
}

/// Cycles a player of acceleration `accel` (per full dash), velocity decay
/// `decay` and top speed `v_max` needs from rest to cover `dist`: the inverse
/// of D(n) = v (n - c (1 - decay^n)), c = decay / (1 - decay), with
/// v = min(v_max, accel / (1 - decay)) (the dash model of rcss-physics.md
/// 5.2), by two Newton steps from the asymptote n = dist / v + c.
#[cfg(test)]
pub(crate) fn dash_cycles(dist: f64, accel: f64, decay: f64, v_max: f64) -> f64 {
    DashModel::new(accel, decay, v_max).cycles(dist)
}

/// [`dash_cycles`] for one player: what does not depend on the distance,
/// worked out once.
struct DashModel {
    /// Top speed v.
    v: f64,
    /// c = decay / (1 - decay).
    c: f64,
    /// ln decay (< 0).
    ln_d: f64,
}

impl DashModel {
    fn new(accel: f64, decay: f64, v_max: f64) -> Self {
        DashModel { v: v_max.min(accel / (1.0 - decay)), c: decay / (1.0 - decay), ln_d: math::ln(decay) }
    }

    fn cycles(&self, dist: f64) -> f64 {
        if dist <= 0.0 {
            return 0.0;
        }
        let DashModel { v, c, ln_d } = *self;
        if v <= 0.0 {
            return f64::INFINITY;
        }
        let mut n = dist / v + c;
        // Past ~12 cycles decay^n is below 1e-4 of a cycle's worth: the asymptote is exact enough.
        let steps = if n * -ln_d > 9.0 { 0 } else { 2 };
        for _ in 0..steps {
            // decay^n for a fractional n, as exp(n ln decay): ln decay is at hand, and exp is a fifth of pow's cost.
            let dn = math::exp(n * ln_d);
            let f = v * (n - c * (1.0 - dn)) - dist;
            let df = v * (1.0 + c * dn * ln_d);
            n -= f / df;
        }
        n.max(0.0)
    }

    /// A lower bound of [`DashModel::cycles`] without exp: D is convex, so
    /// Newton from the asymptote stays at or above the root n*, and
    /// n* = x + c (1 - decay^n*) >= x + c (1 - e^(-a x)) >= x + c a x / (1 + a x)
    /// with x = dist / v, a = -ln decay (e^(a x) >= 1 + a x).
    fn cycles_lower_bound(&self, dist: f64) -> f64 {
        if dist <= 0.0 || self.v <= 0.0 {
            return 0.0;
        }
        let x = dist / self.v;
        let ax = -self.ln_d * x;
        x + self.c * ax / (1.0 + ax)
    }
}

fn goalie_reach_margin(s: &Scene) -> f64 {
    let Some(g) = &s.goalie else { return f64::NAN };
    if !s.has_target() || s.speed <= 0.0 {
        return f64::NAN;
    }
    let t = &g.ptype;
    let accel = s.max_dash_power * t.dash_power_rate * t.effort_max;
    let dash = DashModel::new(accel, t.player_decay, t.player_speed_max);
    let reach = s.catch_reach();
    let body = Vec2::polar(1.0, g.body.to_radians());
    let cos_no_turn = std::f64::consts::FRAC_1_SQRT_2; // within 45 degrees of the body: no turn first
    let to_line = s.to_line;
    let last = s.cycles_to_line.unwrap_or(60.0).min(60.0);
    // The ball's points along its path, a cycle apart, up to the goal line
    // (at most 60 cycles).
    let mut path = [(0.0f64, 0.0f64); 61];
    let mut points = 0;
    let (mut n, mut travelled, mut v) = (0.0f64, 0.0, s.speed);
    loop {
        let (cycles, dist) = if n + 1.0 <= last { (n + 1.0, travelled + v) } else { (last, to_line.min(travelled + v)) };
        path[points] = (cycles, dist);
        points += 1;
        if cycles >= last || points == path.len() {
            break;
        }
        n = cycles;
        travelled += v;
        v *= s.ball_decay;
    }
    // From the goal line back: the goalie usually stands nearest the path's
    // end, so the minimum comes first and the lower bound skips the rest.
    let mut margin = f64::INFINITY;
    for &(cycles, dist) in path[..points].iter().rev() {
        let p = s.ball + s.dir * dist;
        let rel = p - g.pos;
        let gap = rel.norm() - reach;
        if gap <= 0.0 {
            margin = margin.min(-cycles);
        } else {
            let turn = if body.dot(rel) < cos_no_turn * (gap + reach) { 1.0 } else { 0.0 };
            // A point whose lower bound cannot lower the minimum is skipped.
            if turn + dash.cycles_lower_bound(gap) - cycles < margin {
                margin = margin.min(turn + dash.cycles(gap) - cycles);
            }
        }
    }
    margin
}

fn point_segment_dist(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_sq();
    let t = if len2 > 0.0 { ((p - a).dot(ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
    p.dist(a + ab * t)
}

fn nearest_defender_dist_to_shot_line(s: &Scene) -> f64 {
    if !s.has_target() {
        return f64::NAN;
    }
    let t = s.target();
    s.defenders().iter().map(|d| point_segment_dist(d.pos, s.ball, t)).fold(f64::NAN, f64::min)
}

fn defenders_in_shot_triangle(s: &Scene) -> f64 {
    let (a, b) = s.posts();
    let c = s.ball;
    let inside = |p: Vec2| {
        let d1 = (a - c).cross(p - c);
        let d2 = (b - a).cross(p - a);
        let d3 = (c - b).cross(p - b);
        (d1 > 0.0 && d2 > 0.0 && d3 > 0.0) || (d1 < 0.0 && d2 < 0.0 && d3 < 0.0)
    };
    s.defenders().iter().filter(|d| inside(d.pos)).count() as f64
}

fn free_goal_fraction(s: &Scene) -> f64 {
    let dx = s.goal_x - s.ball.x;
    if dx <= 0.0 {
        return f64::NAN;
    }
    let hw = s.half_width;
    // Each blocker in front of the ball shadows the angular interval of its
    // reach circle; projected onto the goal line and clipped to the mouth.
    let mut iv = [(0.0f64, 0.0f64); 12];
    let mut n = 0;
    let mut add = |pos: Vec2, reach: f64| {
        let rel = pos - s.ball;
        if rel.x <= 0.0 || pos.x - reach > s.goal_x {
            return;
        }
        let d = rel.norm();
        let half = if d <= reach { std::f64::consts::FRAC_PI_2 } else { math::asin(reach / d) };
        let centre = rel.angle();
        let lim = 89.0f64.to_radians();
        let lo = s.ball.y + dx * math::tan((centre - half).clamp(-lim, lim));
        let hi = s.ball.y + dx * math::tan((centre + half).clamp(-lim, lim));
        let (lo, hi) = (lo.max(-hw), hi.min(hw));
        if hi > lo {
            iv[n] = (lo, hi);
            n += 1;
        }
    };
    if let Some(g) = &s.goalie {
        add(g.pos, s.catch_reach());
    }
    for d in s.defenders() {
        add(d.pos, d.reach);
    }
    let iv = &mut iv[..n];
    iv.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let (mut covered, mut end) = (0.0, -hw);
    for &(lo, hi) in iv.iter() {
        let lo = lo.max(end);
        if hi > lo {
            covered += hi - lo;
            end = hi;
        }
    }
    1.0 - covered / (2.0 * hw)
}

fn target_post_margin(s: &Scene) -> f64 {
    s.half_width - s.target_y.abs()
}

fn p_inside_posts(s: &Scene) -> f64 {
    if !s.has_target() {
        return f64::NAN;
    }
    p_between_posts(s.ball, s.dir, s.target(), s.posts(), &s.sigma)
}

/// Kok et al.'s chance that a kick from `ball` along the unit direction
/// `dir`, aimed at `target` on the goal line, passes between the `posts`:
/// the ball's lateral deviation from its straight path is Gaussian with the
/// spread `sigma` gives at the distance to the target. NaN past the
/// distance where the spread diverges. Any frame works: only offsets from
/// the path enter. The shot variable `p_inside_posts` and the reach shoot
/// policy's choice of target both call this one function.
pub fn p_between_posts(ball: Vec2, dir: Vec2, target: Vec2, posts: (Vec2, Vec2), sigma: &SigmaModel) -> f64 {
    let Some(sigma) = sigma.sigma(ball.dist(target)) else { return f64::NAN };
    let (a, b) = posts;
    // Signed offsets of the posts from the ball's straight path, measured
    // perpendicular to it, as Kok et al. measure the deviation.
    let oa = dir.cross(a - ball);
    let ob = dir.cross(b - ball);
    let (lo, hi) = if oa < ob { (oa, ob) } else { (ob, oa) };
    if sigma <= 0.0 {
        return if lo < 0.0 && 0.0 < hi { 1.0 } else { 0.0 };
    }
    normal_cdf(hi / sigma) - normal_cdf(lo / sigma)
}

fn ball_cycles_to_goal_line(s: &Scene) -> f64 {
    if !s.has_target() {
        return f64::NAN;
    }
    s.cycles_to_line.unwrap_or(f64::NAN)
}

fn angle_between(a: Vec2, b: Vec2) -> f64 {
    let (na, nb) = (a.norm(), b.norm());
    if na == 0.0 || nb == 0.0 {
        return f64::NAN;
    }
    math::acos((a.dot(b) / (na * nb)).clamp(-1.0, 1.0)).to_degrees()
}

#[cfg(test)]
mod tests;
