//! Reach cycles: how many cycles a player needs to bring the ball within a
//! radius (its kickable area, or a goalie's catch reach), by the noise-free
//! dash/turn model of rcss-physics.md sections 5.2-5.3, and where the
//! fastest player meets a rolling ball.
//!
//! The model is cheap on purpose: a table of the distance `n` full dashes
//! cover from rest (per player type, at the type's best effort, speed cap
//! included), the turns the body needs at the player's current speed, and
//! the drift of the player's current velocity. Everything here is a client's
//! view: it uses only what a fullstate observation and the parameters sent at
//! connection hold.
//!
//! About 540 lines of model and 180 of tests in one file: the reach table, the
//! run and catch plans and the interception search all read the one per-type
//! motion table and are kept with it.

use goalmine_core::{math, normalize_angle, PlayerState, PlayerType, Profile, Vec2};
use std::f64::consts::PI;

/// Longest horizon of the tables and ball paths (cycles).
pub const MAX_CYCLES: usize = 60;
/// Most turns a run plan considers before its dashes.
const MAX_TURNS: usize = 4;

/// How one player type moves.
#[derive(Debug, Clone)]
pub struct TypeMotion {
    pub decay: f64,
    pub inertia_moment: f64,
    pub effort_max: f64,
    pub kickable_area: f64,
    /// Longest catch reach (m): the far corner of the stretched catch rectangle.
    pub catch_reach: f64,
    /// Catch length within which a catch always succeeds (m).
    pub catch_sure_length: f64,
    /// Catch length beyond which a catch always fails (m).
    pub catch_max_length: f64,
    /// How far behind the body's centre (m) the catch region reaches:
    /// half the rectangle's width when the catch direction is limited to
    /// +-90 deg of the body (v17+), unbounded when it may point anywhere.
    pub catch_back: f64,
    /// `dash_table[n]`: distance of `n` consecutive full dashes from rest at effort_max (m).
    pub dash_table: [f64; MAX_CYCLES + 1],
    /// The same without the speed cap: linear in the dash's effectiveness,
    /// so `rate * free_dash_table[n]` is what `n` dashes at a side angle cover.
    pub free_dash_table: [f64; MAX_CYCLES + 1],
    /// The omni-directional dash (v13+): `(side_dash_rate, back_dash_rate, dash_angle_step in rad)`;
    /// None on a server that dashes along the body only.
    pub omni: Option<(f64, f64, f64)>,
}

impl TypeMotion {
    pub fn new(profile: &Profile, pt: &PlayerType) -> Self {
        let sp = &profile.server;
        let accel = (sp.max_dash_power * pt.dash_power_rate * pt.effort_max).min(sp.player_accel_max);
        let mut dash_table = [0.0; MAX_CYCLES + 1];
        let mut free_dash_table = [0.0; MAX_CYCLES + 1];
        let (mut v, mut d, mut fv, mut fd) = (0.0_f64, 0.0, 0.0_f64, 0.0);
        for n in 1..=MAX_CYCLES {
            v = (v + accel).min(pt.player_speed_max);
            d += v;
            v *= pt.player_decay;
            dash_table[n] = d;
            fv += accel;
            fd += fv;
            fv *= pt.player_decay;
            free_dash_table[n] = fd;
        }
        let omni = profile.rules.dash_with_direction.then(|| (sp.side_dash_rate, sp.back_dash_rate, sp.dash_angle_step.max(1e-3).to_radians()));
        let stretch = if profile.rules.catch_stretch { pt.catchable_area_l_stretch } else { 1.0 };
        let l_max = sp.catchable_area_l * stretch;
        let l_min = sp.catchable_area_l * (2.0 - stretch);
        TypeMotion {
            decay: pt.player_decay,
            inertia_moment: pt.inertia_moment,
            effort_max: pt.effort_max,
            kickable_area: pt.kickable_area(sp),
            catch_reach: (l_max * l_max + sp.catchable_area_w * sp.catchable_area_w / 4.0).sqrt(),
            catch_sure_length: l_min.min(l_max),
            catch_max_length: l_max,
            catch_back: if sp.max_catch_angle >= 180.0 && sp.min_catch_angle <= -180.0 { f64::INFINITY } else { sp.catchable_area_w / 2.0 },
            dash_table,
            free_dash_table,
            omni,
        }
    }

    /// Distance of `n` dashes from rest at effectiveness `rate` (scaled by
    /// `scale` for a lower effort): exact below the speed cap, capped by the
    /// full-rate table above it (an upper bound).
    #[inline]
    fn dash_distance(&self, n: usize, rate: f64, scale: f64) -> f64 {
        if rate >= 1.0 {
            return self.dash_table[n] * scale;
        }
        (self.free_dash_table[n] * rate).min(self.dash_table[n]) * scale
    }

    /// The dash effectiveness at `angle` (rad, relative to the body), rcss-physics 5.2.
    #[inline]
    pub fn dash_rate(&self, angle: f64) -> f64 {
        let Some((side, back, _)) = self.omni else {
            return if angle.abs() < 1e-9 { 1.0 } else { 0.0 };
        };
        let a = angle.abs().to_degrees();
        if a <= 90.0 {
            side + (1.0 - side) * (1.0 - a / 90.0)
        } else {
            back - (back - side) * (1.0 - (a - 90.0) / 90.0)
        }
    }
}

/// The union of the catch rectangles (length L, width W) over the catch
/// directions of +-90 deg of the body (rcss-physics 7, v17+) is the disc of
/// the rectangle's far corner, sqrt(L^2 + W^2/4), cut by the line W/2
/// behind the body's centre: a rectangle turned to +-90 deg covers W/2 of
/// the back, and no direction covers more. `rel` is ball - goalie in the
/// body frame (x forward); `radius` at most the far corner's distance.
#[inline]
pub fn in_catch_region(rel: Vec2, radius: f64, back: f64) -> bool {
    rel.norm_sq() <= radius * radius && rel.x >= -back
}

/// Offsets (cos, sin) of the catch region's rim points tried around the
/// target's direction: the best point is rarely straight at it, since a
/// dash is fastest along the body.
const RIM_OFFSETS: [(f64, f64); 11] = [
    (1.0, 0.0),
    (0.984_807_753_012_208, 0.173_648_177_666_930_35),
    (0.984_807_753_012_208, -0.173_648_177_666_930_35),
    (0.939_692_620_785_908_4, 0.342_020_143_325_668_7),
    (0.939_692_620_785_908_4, -0.342_020_143_325_668_7),
    (0.866_025_403_784_438_6, 0.5),
    (0.866_025_403_784_438_6, -0.5),
    (std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2),
    (std::f64::consts::FRAC_1_SQRT_2, -std::f64::consts::FRAC_1_SQRT_2),
    (0.5, 0.866_025_403_784_438_6),
    (0.5, -0.866_025_403_784_438_6),
];

/// A run that ends with the ball inside the catch region: `turns` turns
/// (to the body direction `body`, rad, global), then dashes (at any angle
/// to that body) to `end` (global), `cycles` in all.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CatchPlan {
    pub turns: u32,
    pub body: f64,
    pub end: Vec2,
    pub cycles: u32,
}

/// One way of running at a point: `turns` turns first, then dashes at
/// `dash_dir` (rad, relative to the body after the turns), `cycles` in all.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunPlan {
    pub turns: u32,
    pub dash_dir: f64,
    pub cycles: u32,
}

/// The reach model of one match: one [`TypeMotion`] per player type.
#[derive(Debug, Clone)]
pub struct ReachModel {
    /// Indexed by type id (the list a match gives need not be in id order;
    /// an id missing from it moves as the default type).
    pub types: Vec<TypeMotion>,
    pub ball_decay: f64,
    fingerprint: (usize, u64, u64),
}

/// A player as the reach model needs it (any coordinate frame, as long as
/// ball and player share it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mover {
    pub pos: Vec2,
    pub vel: Vec2,
    /// Body direction (rad).
    pub body: f64,
    pub player_type: usize,
    pub effort: f64,
}

impl Mover {
    /// From a frame's player (global coordinates).
    pub fn from_state(p: &PlayerState) -> Self {
        Mover { pos: p.pos, vel: p.vel, body: p.body.to_radians(), player_type: p.player_type as usize, effort: p.effort }
    }
}

fn fingerprint(profile: &Profile, types: &[PlayerType]) -> (usize, u64, u64) {
    let mut h: u64 = 0;
    for t in types {
        h = h.wrapping_mul(31).wrapping_add(t.player_decay.to_bits() ^ t.dash_power_rate.to_bits().rotate_left(7) ^ t.id as u64);
    }
    (types.len(), h, profile.server.ball_decay.to_bits() ^ profile.server.catchable_area_l.to_bits())
}

impl ReachModel {
    pub fn new(profile: &Profile, player_types: &[PlayerType]) -> Self {
        // Ids are small (rcssserver: 0..player_types); a wild one is left out.
        let id = |pt: &PlayerType| usize::try_from(pt.id).ok().filter(|&i| i < 1024);
        let slots = player_types.iter().filter_map(id).max().map_or(1, |m| m + 1);
        let mut types = vec![TypeMotion::new(profile, &PlayerType::default_of(&profile.server)); slots];
        for pt in player_types {
            if let Some(i) = id(pt) {
                types[i] = TypeMotion::new(profile, pt);
            }
        }
        ReachModel { types, ball_decay: profile.server.ball_decay, fingerprint: fingerprint(profile, player_types) }
    }

    /// Whether this model was built for these parameters (policies keep one as a cache).
    pub fn fits(&self, profile: &Profile, player_types: &[PlayerType]) -> bool {
        self.fingerprint == fingerprint(profile, player_types)
    }

    pub fn motion(&self, player_type: usize) -> &TypeMotion {
        &self.types[player_type.min(self.types.len() - 1)]
    }

    /// Where the player drifts to without any command.
    #[inline]
    pub fn inertia_point(&self, m: &Mover) -> Vec2 {
        let t = self.motion(m.player_type);
        m.pos + m.vel * (1.0 / (1.0 - t.decay))
    }

    /// Where the player drifts to in `t` cycles without any command (its
    /// velocity decays each step). Player motion is linear below the speed
    /// cap, so a run of `t` cycles ends at this point plus what the dashes
    /// alone would cover from rest: for a point of the ball's path `t`
    /// cycles ahead this is the exact start of the dash table, where
    /// [`Self::inertia_point`] (the drift to rest) overshoots a moving
    /// player by `vel * decay^t / (1 - decay)`.
    #[inline]
    pub fn drift_point(&self, m: &Mover, t: usize) -> Vec2 {
        let d = self.motion(m.player_type).decay;
        m.pos + m.vel * ((1.0 - math::powi(d, t.min(MAX_CYCLES) as i32)) / (1.0 - d))
    }

    /// Turns needed before dashing at `target` from the drift point `from`.
    #[inline]
    fn turns(&self, m: &Mover, from: Vec2, target: Vec2, radius: f64) -> u32 {
        let to = target - from;
        let dist = to.norm();
        if dist <= radius {
            return 0;
        }
        let diff = normalize_angle(to.angle() - m.body).abs();
        // Close enough in direction if a straight dash passes within the radius,
        // but never demand better than ~12 degrees.
        let tolerance = math::asin((radius / dist).min(1.0)).max(0.21);
        if diff <= tolerance {
            return 0;
        }
        let t = self.motion(m.player_type);
        let mut left = diff - tolerance;
        let mut speed = m.vel.norm();
        let mut n = 0;
        while left > 0.0 && n < 4 {
            left -= PI / (1.0 + t.inertia_moment * speed);
            speed *= t.decay;
            n += 1;
        }
        n
    }

    /// Cycles the player needs to have `target` within `radius` (capped at `MAX_CYCLES`).
    pub fn cycles_to(&self, m: &Mover, target: Vec2, radius: f64) -> u32 {
        let t = self.motion(m.player_type);
        let from = self.inertia_point(m);
        let need = from.dist(target) - radius;
        if need <= 0.0 {
            return if m.pos.dist(target) <= radius { 0 } else { 1 };
        }
        let turns = self.turns(m, from, target, radius);
        let scale = (m.effort / t.effort_max).clamp(0.1, 1.0);
        let mut n = 1;
        while n < MAX_CYCLES && t.dash_table[n] * scale < need {
            n += 1;
        }
        (n as u32 + turns).min(MAX_CYCLES as u32)
    }

    /// Whether the player can have `target` within `radius` after `cycles` cycles.
    #[inline]
    pub fn can_reach(&self, m: &Mover, from: Vec2, target: Vec2, radius: f64, cycles: usize) -> bool {
        let t = self.motion(m.player_type);
        let cycles = cycles.min(MAX_CYCLES);
        let scale = (m.effort / t.effort_max).clamp(0.1, 1.0);
        let d2 = from.dist_sq(target);
        let bound = t.dash_table[cycles] * scale + radius;
        if d2 > bound * bound {
            return false;
        }
        let turns = self.turns(m, from, target, radius) as usize;
        if turns > cycles {
            return false;
        }
        let reach = t.dash_table[cycles - turns] * scale + radius;
        d2 <= reach * reach
    }

    /// The angle (rad) the body can still turn in each of the next turns at
    /// the player's current speed.
    fn turn_capacities(&self, m: &Mover) -> [f64; MAX_TURNS] {
        let t = self.motion(m.player_type);
        let mut speed = m.vel.norm();
        std::array::from_fn(|_| {
            let c = PI / (1.0 + t.inertia_moment * speed);
            speed *= t.decay;
            c
        })
    }

    /// The fastest way to have `target` within `radius` from the drift
    /// point `from`, over turning 0..=4 times and then dashing straight
    /// (v19: dashing at an angle, at that angle's effectiveness, so that a
    /// goalie facing the ball needs no turn for a shot that passes it).
    /// The dash direction is the target's, less the tolerance within which a
    /// dash still passes within the radius. None beyond `MAX_CYCLES`.
    pub fn plan_run(&self, m: &Mover, from: Vec2, target: Vec2, radius: f64) -> Option<RunPlan> {
        let t = self.motion(m.player_type);
        let to = target - from;
        let dist = to.norm();
        if dist <= radius {
            let cycles = if m.pos.dist(target) <= radius { 0 } else { 1 };
            return Some(RunPlan { turns: 0, dash_dir: 0.0, cycles });
        }
        let scale = (m.effort / t.effort_max).clamp(0.1, 1.0);
        let need = dist - radius;
        let diff = normalize_angle(to.angle() - m.body);
        let tolerance = math::asin((radius / dist).min(1.0)).max(0.21);
        let caps = self.turn_capacities(m);
        let mut best: Option<RunPlan> = None;
        let mut turned = 0.0;
        for turns in 0..=MAX_TURNS {
            if turns > 0 {
                turned += caps[turns - 1];
            }
            let left = (diff.abs() - turned).max(0.0);
            // Any direction within the tolerance passes within the radius: the
            // best of them is at one end (the rate is least at 90 deg).
            let rate = match t.omni {
                Some(_) => t.dash_rate((left - tolerance).max(0.0)).max(t.dash_rate((left + tolerance).min(PI))),
                // Without angled dashes the last turn is taken as enough (as `turns` does).
                None if left > tolerance && turns < MAX_TURNS => 0.0,
                None => 1.0,
            };
            if rate <= 0.0 {
                continue;
            }
            // Only a strictly faster plan replaces one with fewer turns.
            let limit = best.map_or(MAX_CYCLES, |b| (b.cycles as usize).saturating_sub(1)).saturating_sub(turns);
            let Some(n) = (1..=limit).find(|&n| t.dash_distance(n, rate, scale) >= need) else { continue };
            let dir = match t.omni {
                Some((_, _, step)) => (left * diff.signum() / step).round() * step,
                None => 0.0,
            };
            best = Some(RunPlan { turns: turns as u32, dash_dir: dir, cycles: (turns + n) as u32 });
            if left <= tolerance {
                break;
            }
        }
        best
    }

    /// The fastest way to have `target` (a point of the ball's path) inside
    /// the catch region of radius `radius` ([`in_catch_region`]) from the
    /// drift point `from`: 0-4 turns towards the target, then dashes at any
    /// angle to the body at that angle's effectiveness, to a point from which
    /// the body's catch directions cover the ball (a goalie that back-dashes
    /// to a ball behind it cannot catch it). Without angled dashes, the run
    /// of [`Self::plan_run`] with the ball straight ahead. None beyond
    /// `MAX_CYCLES`.
    pub fn plan_catch(&self, m: &Mover, from: Vec2, target: Vec2, radius: f64) -> Option<CatchPlan> {
        let back = self.motion(m.player_type).catch_back.min(radius);
        self.plan_catch_cut(m, from, target, radius, back, 0.0)
    }

    /// [`Self::plan_catch`] into the region of radius `radius` cut `back` m
    /// behind the body's centre (negative: in front of it). `turn_noise`:
    /// the dashes after a turn counted that share of the turn off their
    /// angle (0: the noise-free plan).
    fn plan_catch_cut(&self, m: &Mover, from: Vec2, target: Vec2, radius: f64, back: f64, turn_noise: f64) -> Option<CatchPlan> {
        let t = self.motion(m.player_type);
        let to = target - from;
        let dist = to.norm();
        if t.omni.is_none() {
            let plan = self.plan_run(m, from, target, radius)?;
            let body = if plan.turns > 0 { to.angle() } else { m.body };
            let end = if dist > radius { target - to * (radius / dist) } else { from };
            return Some(CatchPlan { turns: plan.turns, body, end, cycles: plan.cycles });
        }
        if back <= -radius {
            return None;
        }
        let rim_y = (radius * radius - back * back).max(0.0).sqrt();
        let scale = (m.effort / t.effort_max).clamp(0.1, 1.0);
        let diff = normalize_angle(to.angle() - m.body);
        let caps = self.turn_capacities(m);
        let mut best: Option<CatchPlan> = None;
        let mut turned = 0.0;
        for turns in 0..=MAX_TURNS {
            if turns > 0 {
                if turned >= diff.abs() {
                    break; // facing the target already: more turns cannot help
                }
                turned += caps[turns - 1];
            }
            let turn = turned.min(diff.abs());
            let body = normalize_angle(m.body + diff.signum() * turn);
            let slip = turn_noise * turn;
            let w = to.rotate(-body);
            if in_catch_region(w, radius, back) {
                let cycles = if turns == 0 && !in_catch_region((target - m.pos).rotate(-m.body), radius, back) { 1 } else { turns as u32 };
                if best.is_none_or(|b| cycles < b.cycles) {
                    best = Some(CatchPlan { turns: turns as u32, body, end: from, cycles });
                }
                break;
            }
            let limit = best.map_or(MAX_CYCLES, |b| (b.cycles as usize).saturating_sub(1)).saturating_sub(turns);
            if limit == 0 || t.dash_table[limit] * scale + radius < dist {
                continue;
            }
            let u = w / dist;
            let mut found: Option<(usize, Vec2)> = None;
            let mut try_rim = |c: Vec2| {
                if c.x < -back - 1e-9 {
                    return;
                }
                let e = w - c;
                let need = e.norm();
                let rate = t.dash_rate((e.angle().abs() + slip).min(PI));
                let top = found.map_or(limit, |(n, _)| n - 1);
                if top == 0 || t.dash_distance(top, rate, scale) < need {
                    return;
                }
                let n = (1..=top).find(|&n| t.dash_distance(n, rate, scale) >= need).unwrap_or(top);
                found = Some((n, e));
            };
            for (c, s) in RIM_OFFSETS {
                try_rim(Vec2::new(u.x * c - u.y * s, u.x * s + u.y * c) * radius);
            }
            if w.y.abs() < radius {
                // Where a dash along the body enters the region, and a dash
                // straight back: the full forward rate (or the back rate) with
                // no angle lost, which the points around the target's
                // direction only approach (a goalie a few degrees off the
                // ball loses a few per cent of every dash aiming at it).
                let half = (radius * radius - w.y * w.y).sqrt();
                try_rim(Vec2::new(half, w.y));
                try_rim(Vec2::new(-half, w.y));
            }
            if back < radius {
                try_rim(Vec2::new(-back, rim_y));
                try_rim(Vec2::new(-back, -rim_y));
                try_rim(Vec2::new(-back, w.y.clamp(-rim_y, rim_y)));
            }
            if let Some((n, e)) = found {
                best = Some(CatchPlan { turns: turns as u32, body, end: from + e.rotate(body), cycles: (turns + n) as u32 });
            }
        }
        best
    }

    /// Cycles to have `target` inside the catch region of radius `radius` ([`Self::plan_catch`], capped at `MAX_CYCLES`).
    /// `inset`: the ball at least that far inside the region (as [`Self::catch_plan_at`] counts it).
    /// `turn_noise`: a turn may leave the body off by up to that share of
    /// the turn (rcss-physics 5.3: the server's `player_rand`), and the
    /// dashes after it count as run that far off their angle (0: the
    /// noise-free plan the save bound counts).
    pub fn cycles_to_catch(&self, m: &Mover, target: Vec2, radius: f64, inset: f64, turn_noise: f64) -> u32 {
        let from = self.inertia_point(m);
        let back = self.motion(m.player_type).catch_back.min(radius) - inset;
        self.plan_catch_cut(m, from, target, radius - inset, back, turn_noise).map_or(MAX_CYCLES as u32, |p| p.cycles.min(MAX_CYCLES as u32))
    }

    /// Cycles to have `target` within `radius` with turns and angled dashes
    /// ([`Self::plan_run`], capped at `MAX_CYCLES`).
    pub fn cycles_to_omni(&self, m: &Mover, target: Vec2, radius: f64) -> u32 {
        let from = self.inertia_point(m);
        self.plan_run(m, from, target, radius).map_or(MAX_CYCLES as u32, |p| p.cycles.min(MAX_CYCLES as u32))
    }

    /// Whether [`Self::plan_run`] has `target` within `radius` after `cycles` cycles.
    pub fn can_reach_omni(&self, m: &Mover, from: Vec2, target: Vec2, radius: f64, cycles: usize) -> bool {
        let t = self.motion(m.player_type);
        let scale = (m.effort / t.effort_max).clamp(0.1, 1.0);
        let bound = t.dash_table[cycles.min(MAX_CYCLES)] * scale + radius;
        if from.dist_sq(target) > bound * bound {
            return false;
        }
        self.plan_run(m, from, target, radius).is_some_and(|p| p.cycles as usize <= cycles)
    }

    /// The first cycle `t` (1-based index into `path`, where `path[t]` is the
    /// ball after `t` steps) at which the player reaches the ball, and the
    /// point. None if not within the path.
    pub fn intercept(&self, m: &Mover, path: &[Vec2], radius: f64) -> Option<(u32, Vec2)> {
        let from = self.inertia_point(m);
        if let Some(&b0) = path.first() {
            if m.pos.dist(b0) <= radius {
                return Some((0, b0));
            }
        }
        for (t, &b) in path.iter().enumerate().skip(1) {
            if self.can_reach(m, from, b, radius, t) {
                return Some((t as u32, b));
            }
        }
        None
    }

    /// The fastest catch plan that has path point `target` (the ball after
    /// `cycles` steps) at least `inset` m inside the catch region of radius
    /// `radius` by then (negative: at most that far outside), from where the
    /// player's drift leaves it at that cycle ([`Self::drift_point`]: exact
    /// below the speed cap); None if no plan is in time. At `cycles` = 0
    /// only a ball inside the region now counts (a catch in the next cycle's
    /// command, before anything moves).
    pub fn catch_plan_at(&self, m: &Mover, target: Vec2, cycles: usize, radius: f64, inset: f64) -> Option<CatchPlan> {
        let motion = self.motion(m.player_type);
        let (r, back) = (radius - inset, motion.catch_back.min(radius) - inset);
        if r <= 0.0 {
            return None;
        }
        if cycles == 0 {
            return in_catch_region((target - m.pos).rotate(-m.body), r, back).then_some(CatchPlan { turns: 0, body: m.body, end: m.pos, cycles: 0 });
        }
        let from = self.drift_point(m, cycles);
        let scale = (m.effort / motion.effort_max).clamp(0.1, 1.0);
        let bound = motion.dash_table[cycles.min(MAX_CYCLES)] * scale + r;
        if from.dist_sq(target) > bound * bound {
            return None;
        }
        self.plan_catch_cut(m, from, target, r, back, 0.0).filter(|p| p.cycles as usize <= cycles)
    }

    /// How deep (m) inside the catch region of radius `radius` the player can
    /// have path point `target` after `cycles` cycles: the largest inset
    /// (to 1 cm, at most `radius`) for which [`Self::catch_plan_at`] has a
    /// plan, and that plan. Negative down to `-beyond`: the ball passes that
    /// far outside at best. None if farther still. A ball deeper inside
    /// survives more of the movement noise the goalie cannot see before the
    /// catch (rcss-physics 3: up to `ball_rand * |v|` a step).
    pub fn catch_depth(&self, m: &Mover, target: Vec2, cycles: usize, radius: f64, beyond: f64) -> Option<(f64, CatchPlan)> {
        let mut plan = self.catch_plan_at(m, target, cycles, radius, -beyond)?;
        let (mut lo, mut hi) = (-beyond, radius);
        while hi - lo > 0.01 {
            let mid = 0.5 * (lo + hi);
            match self.catch_plan_at(m, target, cycles, radius, mid) {
                Some(p) => {
                    lo = mid;
                    plan = p;
                }
                None => hi = mid,
            }
        }
        Some((lo, plan))
    }

    /// The physics bound of a save: the first cycle `t` at which a goalie
    /// moving as `m` (same frame as the ball) could have the ball inside its
    /// catch region (stretch included: the far corner of the catch
    /// rectangle, within the catch directions, [`Self::catch_plan_at`], the
    /// plan the goalie runs) at a point of `path` (`path[t]` = the ball after
    /// `t` steps) that is still in front of the goal line `line_x` and for
    /// which `catchable(point)` holds (the goalie's penalty area). None if
    /// the ball crosses the line (or the path ends) first.
    pub fn first_catch_cycle(
        &self,
        m: &Mover,
        path: &[Vec2],
        line_x: f64,
        catchable: impl Fn(Vec2) -> bool,
    ) -> Option<u32> {
        let reach = self.motion(m.player_type).catch_reach;
        let ahead = |b: Vec2| (b.x - line_x) * line_x.signum() < 0.0;
        for (t, &b) in path.iter().enumerate() {
            if !ahead(b) {
                return None;
            }
            if catchable(b) && self.catch_plan_at(m, b, t, reach, 0.0).is_some() {
                return Some(t as u32);
            }
        }
        None
    }

    /// The noise-free path of a ball from `pos` whose next move is `vel`
    /// (a frame's velocity, already decayed once, moves the ball next step):
    /// `out[t]` is the ball after `t` steps. Stops early once the ball has
    /// all but stopped or left `bounds` (half length, half width). Returns
    /// the number of points written.
    pub fn ball_path(&self, pos: Vec2, vel: Vec2, bounds: Vec2, out: &mut [Vec2]) -> usize {
        let mut p = pos;
        let mut v = vel;
        let mut n = 0;
        for slot in out.iter_mut() {
            *slot = p;
            n += 1;
            if v.norm_sq() < 1e-4 || p.x.abs() > bounds.x || p.y.abs() > bounds.y {
                break;
            }
            p += v;
            v *= self.ball_decay;
        }
        n
    }
}

trait DistSq {
    fn dist_sq(self, other: Vec2) -> f64;
}

impl DistSq for Vec2 {
    #[inline]
    fn dist_sq(self, other: Vec2) -> f64 {
        (self - other).norm_sq()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use goalmine_core::pitch;

    const LINE: f64 = -pitch::HALF_LENGTH;

    fn model() -> (Profile, ReachModel) {
        let profile = Profile::v19();
        let model = ReachModel::new(&profile, &[]);
        (profile, model)
    }

    fn standing(pos: Vec2, body_deg: f64) -> Mover {
        Mover {
            pos,
            vel: Vec2::ZERO,
            body: body_deg.to_radians(),
            player_type: 0,
            effort: 1.0,
        }
    }

    fn path_of(model: &ReachModel, pos: Vec2, vel: Vec2) -> Vec<Vec2> {
        let mut out = [Vec2::ZERO; MAX_CYCLES + 1];
        let n = model.ball_path(pos, vel, Vec2::new(60.0, 40.0), &mut out);
        out[..n].to_vec()
    }

    #[test]
    fn the_drift_point_follows_the_decaying_velocity_to_the_inertia_point() {
        let (_, model) = model();
        let mut me = standing(Vec2::new(-40.0, 5.0), 0.0);
        me.vel = Vec2::new(0.3, -0.2);
        // Type 0 decays by 0.4: 0.3, then 0.12 more, then 0.048 more, ... to 0.3 / 0.6 = 0.5.
        assert_eq!(model.drift_point(&me, 0), me.pos);
        let one = model.drift_point(&me, 1) - me.pos;
        assert!((one.x - 0.3).abs() < 1e-12 && (one.y + 0.2).abs() < 1e-12, "{one:?}");
        let two = model.drift_point(&me, 2) - me.pos;
        assert!((two.x - 0.42).abs() < 1e-12 && (two.y + 0.28).abs() < 1e-12, "{two:?}");
        assert!(model.drift_point(&me, MAX_CYCLES).dist(model.inertia_point(&me)) < 1e-9);
    }

    #[test]
    fn a_point_close_behind_is_reached_by_a_back_dash_sooner_than_by_turning() {
        let (_, model) = model();
        let me = standing(Vec2::ZERO, 0.0);
        // 1.5 m to cover behind: back dashes accelerate 0.6 * 0.7 = 0.42 and
        // cover 0.42, 1.008, 1.663 m; turning first costs a cycle, then
        // 0.6, 1.44, 2.376 m.
        let plan = model.plan_run(&me, me.pos, Vec2::new(-2.0, 0.0), 0.5).expect("a plan");
        assert_eq!((plan.turns, plan.cycles), (0, 3), "{plan:?}");
        assert!((plan.dash_dir.abs() - PI).abs() < 1e-9, "{plan:?}");
        assert_eq!(model.cycles_to(&me, Vec2::new(-2.0, 0.0), 0.5), 4);
        // Far behind, turning and running forward wins.
        let far = model.plan_run(&me, me.pos, Vec2::new(-12.0, 0.0), 0.5).expect("a plan");
        assert_eq!(far.turns, 1, "{far:?}");
    }

    #[test]
    fn angled_dashes_never_slow_a_run_and_the_old_server_has_none() {
        let (_, v19) = model();
        let v11 = ReachModel::new(&Profile::v11(), &[]);
        for body in [0.0, 45.0, 90.0, 135.0, 180.0, -100.0] {
            for &(x, y) in &[(3.0, 0.0), (0.0, 3.0), (-2.0, 1.0), (-6.0, -4.0), (1.0, -8.0), (10.0, 10.0)] {
                let mut me = standing(Vec2::ZERO, body);
                me.vel = Vec2::new(0.3, -0.2);
                let target = Vec2::new(x, y);
                for radius in [0.0, 1.0, 2.0] {
                    let forward = v19.cycles_to(&me, target, radius);
                    let omni = v19.cycles_to_omni(&me, target, radius);
                    assert!(omni <= forward, "body {body} target {target:?}: {omni} > {forward}");
                    assert_eq!(v11.cycles_to_omni(&me, target, radius), v11.cycles_to(&me, target, radius), "v11, body {body} target {target:?}");
                }
            }
        }
    }

    #[test]
    fn the_catch_region_is_the_union_of_the_catch_rectangles() {
        let (profile, model) = model();
        let sp = &profile.server;
        let t = model.motion(0);
        for i in -20..=20 {
            for j in -20..=20 {
                let rel = Vec2::new(i as f64 * 0.07, j as f64 * 0.07);
                // Some catch direction in [-90, 90] deg (0.1 deg steps) holds it in its rectangle.
                let covered = |inset: f64| {
                    (0..=1800).any(|s| {
                        let r = rel.rotate(-(-90.0 + s as f64 * 0.1_f64).to_radians());
                        r.x >= inset && r.x <= sp.catchable_area_l - inset && r.y.abs() <= sp.catchable_area_w / 2.0 - inset
                    })
                };
                let inside = in_catch_region(rel, t.catch_reach, t.catch_back);
                if covered(1e-3) {
                    assert!(inside, "{rel:?} is covered");
                }
                if inside {
                    assert!(covered(-2e-3), "{rel:?} is not covered");
                }
            }
        }
    }

    #[test]
    fn a_catch_run_ends_with_the_ball_in_the_region_and_is_never_faster_than_a_run_at_the_ball() {
        let (_, model) = model();
        let t = model.motion(0);
        for body in [0.0, 60.0, 90.0, 135.0, 180.0, -90.0] {
            for &(x, y) in &[(3.0, 0.0), (0.0, 3.0), (0.0, -3.0), (-2.0, 1.0), (-6.0, -4.0), (1.0, -8.0), (0.3, 1.6)] {
                let me = standing(Vec2::ZERO, body);
                let target = Vec2::new(x, y);
                let plan = model.plan_catch(&me, me.pos, target, t.catch_reach).expect("a plan");
                let rel = (target - plan.end).rotate(-plan.body);
                assert!(in_catch_region(rel, t.catch_reach + 1e-9, t.catch_back + 1e-9), "body {body} target {target:?}: {plan:?}");
                let run = model.plan_run(&me, me.pos, target, t.catch_reach).expect("a run");
                assert!(plan.cycles >= run.cycles, "body {body} target {target:?}: {plan:?} {run:?}");
            }
        }
        // Side-on along the line (facing +y), a ball 3 m to its back: a back
        // dash would leave the ball behind the shoulders, so it turns first.
        let me = standing(Vec2::ZERO, 90.0);
        let plan = model.plan_catch(&me, me.pos, Vec2::new(0.0, -3.0), t.catch_reach).expect("a plan");
        let run = model.plan_run(&me, me.pos, Vec2::new(0.0, -3.0), t.catch_reach).expect("a run");
        assert_eq!((run.turns, plan.turns), (0, 1), "{run:?} {plan:?}");
        assert!(plan.cycles >= run.cycles, "{run:?} {plan:?}");
    }

    #[test]
    fn a_ball_just_off_the_body_axis_is_met_by_dashing_along_the_body() {
        // The default type at rest facing +x, the ball at (2.7, 0.2), the
        // catch reach sqrt(1.2^2 + 0.5^2) = 1.3 m. Dashes from rest cover
        // 0.6 and 0.6 + 0.84 = 1.44 m. Along the body the region holds the
        // ball from 2.7 - sqrt(1.3^2 - 0.2^2) = 1.4155 m on: two dashes. Aimed
        // at the ball (4.24 deg off the body, 0.4 + 0.6 * (1 - 4.24 / 90) =
        // 0.9717 of the rate) the run must cover |(2.7, 0.2)| - 1.3 = 1.407 m
        // and two dashes give 1.44 * 0.9717 = 1.399 m: three.
        let (_, model) = model();
        let t = model.motion(0);
        assert!((t.catch_reach - 1.3).abs() < 1e-9, "{}", t.catch_reach);
        let me = standing(Vec2::ZERO, 0.0);
        let ball = Vec2::new(2.7, 0.2);
        let plan = model.plan_catch(&me, me.pos, ball, t.catch_reach).expect("a plan");
        assert_eq!((plan.turns, plan.cycles), (0, 2), "{plan:?}");
        let s = 2.7 - (1.69_f64 - 0.04).sqrt();
        assert!(plan.end.dist(Vec2::new(s, 0.0)) < 1e-9, "{plan:?}");
        // The bound counts it too: the ball on that point two cycles on.
        assert!(model.catch_plan_at(&me, ball, 2, t.catch_reach, 0.0).is_some());
        assert!(model.catch_plan_at(&me, ball, 1, t.catch_reach, 0.0).is_none());
    }

    #[test]
    fn a_turn_counted_with_its_noise_costs_the_dashes_after_it() {
        // At rest side-on (facing +y), a ball 3.5 m behind: one turn of 180
        // deg, then straight at it, 3.5 - 1.3 = 2.2 m of dashes; three cover
        // 0.6 + 0.84 + 0.936 = 2.376 m: 4 cycles. With the turn up to 10 %
        // off (18 deg), the dashes run at 0.4 + 0.6 * (1 - 18 / 90) = 0.88:
        // three cover 2.091 m, short; a back dash without a turn leaves the
        // ball behind the shoulders until it is 0.5 m behind the body's
        // centre, 3.0 m at 0.7: five dashes (4.34 * 0.7 = 3.04 m). 5 cycles.
        let (_, model) = model();
        let me = standing(Vec2::ZERO, 90.0);
        let ball = Vec2::new(0.0, -3.5);
        let reach = model.motion(0).catch_reach;
        assert_eq!(model.cycles_to_catch(&me, ball, reach, 0.0, 0.0), 4);
        assert_eq!(model.cycles_to_catch(&me, ball, reach, 0.0, 0.1), 5);
        // Without a turn the noise costs nothing: a ball 3.5 m ahead.
        let ahead = Vec2::new(0.0, 3.5);
        assert_eq!(model.cycles_to_catch(&me, ahead, reach, 0.0, 0.1), model.cycles_to_catch(&me, ahead, reach, 0.0, 0.0));
    }

    #[test]
    fn the_catch_depth_is_how_far_inside_the_region_the_best_run_has_the_ball() {
        let (_, model) = model();
        let t = model.motion(0);
        // Facing +y at rest, the ball 2.0 m ahead after 2 cycles: two full
        // dashes cover 0.6 + 1.44 m (accel 0.6, decay 0.4), so the ball is at
        // best 0.56 m ahead: 1.30 - 0.56 = 0.74 m inside the rim (and 1.06 m
        // in front of the back cut 0.5 m behind the centre).
        let me = standing(Vec2::ZERO, 90.0);
        let target = Vec2::new(0.0, 2.0);
        let (depth, plan) = model.catch_depth(&me, target, 2, t.catch_reach, 1.0).expect("in time");
        assert!((depth - (t.catch_reach - 0.56)).abs() < 0.011, "{depth} {plan:?}");
        assert_eq!((plan.turns, plan.cycles), (0, 2), "{plan:?}");
        // One dash leaves it 1.4 m ahead: 0.10 m outside the reach.
        let (short, _) = model.catch_depth(&me, target, 1, t.catch_reach, 1.0).expect("within 1 m");
        assert!((short - (t.catch_reach - 1.4)).abs() < 0.011, "{short}");
        // The bound saves it from cycle 2 on, not at cycle 1.
        assert!(model.catch_plan_at(&me, target, 1, t.catch_reach, 0.0).is_none());
        assert!(model.catch_plan_at(&me, target, 2, t.catch_reach, 0.0).is_some());
        // Behind the body's back the cut counts: a ball 0.45 m behind the
        // centre is inside by 0.05 m, whatever the radius leaves.
        let behind = Vec2::new(0.0, -0.45);
        let (d0, _) = model.catch_depth(&me, behind, 0, t.catch_reach, 1.0).expect("inside now");
        assert!((d0 - 0.05).abs() < 0.011, "{d0}");
    }

    #[test]
    fn the_bound_starts_a_moving_goalie_from_its_drift_at_each_cycle() {
        let (_, model) = model();
        let t = model.motion(0);
        // Drifting at 0.9 m/cycle towards -x, facing +x: after one cycle its
        // drift leaves it at x = -0.9 (not at its drift to rest, -1.5), and one
        // dash of 0.6 brings it to -0.3: a ball at x = 0.95 then is 1.25 m
        // straight ahead, inside the reach. From the drift to rest it would
        // be 2.45 m off, beyond a dash plus the reach (1.9 m).
        let mut me = standing(Vec2::ZERO, 0.0);
        me.vel = Vec2::new(-0.9, 0.0);
        let path = [Vec2::new(10.0, 0.0), Vec2::new(0.95, 0.0)];
        assert_eq!(model.first_catch_cycle(&me, &path, LINE, |_| true), Some(1));
        assert!(model.inertia_point(&me).dist(path[1]) > t.dash_table[1] + t.catch_reach);
    }

    #[test]
    fn a_ball_straight_at_a_standing_goalie_is_saveable() {
        let (_, model) = model();
        let goalie = standing(Vec2::new(LINE + 1.0, 0.0), 0.0);
        // x: -42.5, -45.0, -47.35, -49.56, -51.64 (0.14 m from the goalie), then over the line.
        let path = path_of(&model, Vec2::new(-42.5, 0.0), Vec2::new(-2.5, 0.0));
        let t = model
            .first_catch_cycle(&goalie, &path, LINE, |_| true)
            .expect("saveable");
        assert!(
            t <= 4,
            "even without a dash the ball passes within reach at cycle 4, got {t}"
        );
        assert!(path[t as usize].x > LINE);
    }

    #[test]
    fn the_far_corner_from_ten_metres_with_the_goalie_at_the_near_post_is_not() {
        let (profile, model) = model();
        let goal = Vec2::new(LINE, 0.0);
        let ball = goal + Vec2::polar(10.0, (-40.0_f64).to_radians());
        let far_corner = Vec2::new(LINE, profile.server.goal_half_width() - 0.2);
        let u = (far_corner - ball) / (far_corner - ball).norm();
        let v0 = profile.server.ball_accel_max;
        let path = path_of(&model, ball + u * v0, u * v0 * profile.server.ball_decay);
        let goalie = standing(
            Vec2::new(LINE + 0.5, -profile.server.goal_half_width() + 0.5),
            0.0,
        );
        // Independent of the dash table: no player outruns player_speed_max per cycle.
        let pt = PlayerType::default_of(&profile.server);
        let reach = model.motion(0).catch_reach;
        let mut crossed = false;
        for (t, b) in path.iter().enumerate() {
            if b.x <= LINE {
                crossed = true;
                break;
            }
            assert!(
                goalie.pos.dist(*b) > reach + pt.player_speed_max * t as f64,
                "cycle {t}: within running reach"
            );
        }
        assert!(crossed, "the shot reaches the line");
        assert_eq!(
            model.first_catch_cycle(&goalie, &path, LINE, |_| true),
            None
        );
        // The same shot at a goalie standing on its path is saveable.
        let on_path = standing(path[3], 0.0);
        assert!(model
            .first_catch_cycle(&on_path, &path, LINE, |_| true)
            .is_some());
    }

    #[test]
    fn no_save_behind_the_line_or_outside_the_area() {
        let (_, model) = model();
        let goalie = standing(Vec2::new(LINE - 0.5, 0.0), 0.0);
        let path = [Vec2::new(LINE - 0.2, 0.0), Vec2::new(LINE - 1.0, 0.0)];
        assert_eq!(
            model.first_catch_cycle(&goalie, &path, LINE, |_| true),
            None
        );
        let inside = standing(Vec2::new(LINE + 1.0, 0.0), 0.0);
        let path = path_of(&model, Vec2::new(-42.5, 0.0), Vec2::new(-2.5, 0.0));
        assert_eq!(
            model.first_catch_cycle(&inside, &path, LINE, |_| false),
            None
        );
    }
}
