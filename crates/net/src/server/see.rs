//! The visual sensor `see` (rcss-protocol.md 5): what a player sees in its
//! view cone, quantised as rcssserver 19 quantises it, with team, number and
//! velocity dropped with distance.
//!
//! About 450 lines of sensor (objects, lines, quantisation) and 100 of tests
//! against hand-computed sightings: one sensor, one file.

use super::params::ObservationLengths;
use super::player::Slot;
use goalmine_core::params::push_float;
use goalmine_core::{math, normalize_angle, pitch, Rng, ServerParams, Vec2, ViewQuality};
use goalmine_engine::World;
use std::f64::consts::PI;
use std::io::Write;

/// `EPS` of rcssserver's log quantisation.
const EPS: f64 = 1e-10;

/// A flag or a goal.
#[derive(Debug, Clone, PartialEq)]
pub struct Landmark {
    /// As sent: `f r t`, `g l`.
    pub name: &'static str,
    pub pos: Vec2,
    pub goal: bool,
}

/// The 55 landmarks in the order of rcssserver's default landmark table.
pub fn landmarks(sp: &ServerParams) -> Vec<Landmark> {
    let (hl, hw, gy) = (pitch::HALF_LENGTH, pitch::HALF_WIDTH, sp.goal_width / 2.0);
    let (ox, oy) = (hl + pitch::MARGIN, hw + pitch::MARGIN);
    let pen_x = hl - pitch::PENALTY_AREA_LENGTH;
    let pen_y = pitch::PENALTY_AREA_WIDTH / 2.0;
    let mut v: Vec<(&'static str, f64, f64)> = vec![
        ("f c", 0.0, 0.0),
        ("f c t", 0.0, -hw),
        ("f c b", 0.0, hw),
        ("f r t", hl, -hw),
        ("f r b", hl, hw),
        ("f l t", -hl, -hw),
        ("f l b", -hl, hw),
        ("f g r b", hl, gy),
        ("g r", hl, 0.0),
        ("f g r t", hl, -gy),
        ("f g l b", -hl, gy),
        ("g l", -hl, 0.0),
        ("f g l t", -hl, -gy),
        ("f p r b", pen_x, pen_y),
        ("f p r c", pen_x, 0.0),
        ("f p r t", pen_x, -pen_y),
        ("f p l b", -pen_x, pen_y),
        ("f p l c", -pen_x, 0.0),
        ("f p l t", -pen_x, -pen_y),
        ("f t 0", 0.0, -oy),
    ];
    const TOP_R: [&str; 5] = ["f t r 10", "f t r 20", "f t r 30", "f t r 40", "f t r 50"];
    const TOP_L: [&str; 5] = ["f t l 10", "f t l 20", "f t l 30", "f t l 40", "f t l 50"];
    const BOT_R: [&str; 5] = ["f b r 10", "f b r 20", "f b r 30", "f b r 40", "f b r 50"];
    const BOT_L: [&str; 5] = ["f b l 10", "f b l 20", "f b l 30", "f b l 40", "f b l 50"];
    const RIGHT_T: [&str; 3] = ["f r t 10", "f r t 20", "f r t 30"];
    const RIGHT_B: [&str; 3] = ["f r b 10", "f r b 20", "f r b 30"];
    const LEFT_T: [&str; 3] = ["f l t 10", "f l t 20", "f l t 30"];
    const LEFT_B: [&str; 3] = ["f l b 10", "f l b 20", "f l b 30"];
    let tens = |k: usize| 10.0 * (k + 1) as f64;
    v.extend(TOP_R.iter().enumerate().map(|(k, n)| (*n, tens(k), -oy)));
    v.extend(TOP_L.iter().enumerate().map(|(k, n)| (*n, -tens(k), -oy)));
    v.push(("f b 0", 0.0, oy));
    v.extend(BOT_R.iter().enumerate().map(|(k, n)| (*n, tens(k), oy)));
    v.extend(BOT_L.iter().enumerate().map(|(k, n)| (*n, -tens(k), oy)));
    v.push(("f r 0", ox, 0.0));
    v.extend(RIGHT_T.iter().enumerate().map(|(k, n)| (*n, ox, -tens(k))));
    v.extend(RIGHT_B.iter().enumerate().map(|(k, n)| (*n, ox, tens(k))));
    v.push(("f l 0", -ox, 0.0));
    v.extend(LEFT_T.iter().enumerate().map(|(k, n)| (*n, -ox, -tens(k))));
    v.extend(LEFT_B.iter().enumerate().map(|(k, n)| (*n, -ox, tens(k))));
    v.into_iter().map(|(name, x, y)| Landmark { name, pos: Vec2::new(x, y), goal: name.starts_with('g') }).collect()
}

/// `exp(rint(ln(x + EPS) / q) * q)`: rcssserver's quantisation in log space.
/// The `exp` of the default steps (0.1, 0.01) comes from a table of the same
/// values, built once.
pub fn qlog(x: f64, q: f64) -> f64 {
    let k = (math::ln(x + EPS) / q).round_ties_even();
    let tables = EXP_TABLES.get_or_init(|| [ExpTable::new(0.1), ExpTable::new(0.01)]);
    tables.iter().find(|t| t.step == q).and_then(|t| t.get(k)).unwrap_or_else(|| math::exp(k * q))
}

/// `exp(k * step)` for the whole numbers k a distance on the pitch can give.
struct ExpTable {
    step: f64,
    values: Vec<f64>,
}

/// The lowest k of a table: ln(EPS) / 0.01 is about -2303.
const EXP_TABLE_LOW: i64 = -2400;

impl ExpTable {
    fn new(step: f64) -> Self {
        // Up to ln(1000 m) / step.
        let high = (math::ln(1000.0) / step).ceil() as i64;
        ExpTable { step, values: (EXP_TABLE_LOW..=high).map(|k| math::exp(k as f64 * step)).collect() }
    }

    fn get(&self, k: f64) -> Option<f64> {
        let i = k as i64 - EXP_TABLE_LOW;
        (i >= 0).then(|| self.values.get(i as usize).copied()).flatten()
    }
}

static EXP_TABLES: std::sync::OnceLock<[ExpTable; 2]> = std::sync::OnceLock::new();

/// `rint(v / step) * step`.
fn quantize(v: f64, step: f64) -> f64 {
    (v / step).round_ties_even() * step
}

/// The distance a player sees (rcss-protocol.md 5.4): `d` the exact distance,
/// `f` the object's distance to the focus point, `q` the quantise step.
pub fn seen_distance(d: f64, f: f64, q: f64) -> f64 {
    let qd = qlog(d, q);
    // Without change_focus the focus point is the eye itself: f == d.
    let qf = if f == d { qd } else { qlog(f, q) };
    let seen = (d - ((f - qf) + (d - qd)) / 2.0).max(0.0);
    quantize(seen, 0.1)
}

/// Prints a value already quantised to 0.1 (`rint(x / 0.1) * 0.1`), as
/// [`push_float`] would print it (`24.5`, `53`, `-0.3`), without the general
/// float formatter: see messages are mostly such numbers.
pub fn push_tenths(out: &mut Vec<u8>, v: f64) {
    if !v.is_finite() || v.abs() >= 1e5 {
        push_float(out, v);
        return;
    }
    let tenths = (v * 10.0).round() as i64;
    if tenths == 0 {
        // `-0` for a negative zero, as push_float (and C++) print it.
        push_float(out, v);
        return;
    }
    let start = out.len();
    push_int(out, tenths / 10);
    out.remove(start);
    if tenths < 0 && tenths / 10 == 0 {
        out.insert(start, b'-');
    }
    let frac = tenths.unsigned_abs() % 10;
    if frac != 0 {
        out.push(b'.');
        out.push(b'0' + frac as u8);
    }
}

/// `decide(p)`: yes for p >= 1, no for p <= 0 (or undefined), else a draw.
fn decide(p: f64, rng: &mut Rng) -> bool {
    if p >= 1.0 {
        true
    } else if p > 0.0 {
        rng.unit() < p
    } else {
        false
    }
}

/// The chance of dropping a detail at quantised distance `dist`.
fn drop_chance(dist: f64, far: f64, too_far: f64) -> f64 {
    if too_far > far {
        (dist - far) / (too_far - far)
    } else if dist >= too_far {
        1.0
    } else {
        0.0
    }
}

/// A standard normal draw (Box-Muller, through goalmine_core::math).
fn gaussian(rng: &mut Rng) -> f64 {
    let u1 = rng.unit().max(1e-300);
    let u2 = rng.unit();
    (-2.0 * math::ln(u1)).sqrt() * math::cos(2.0 * PI * u2)
}

/// The observer: position, velocity, head direction (rad) and focus point.
struct Eye {
    pos: Vec2,
    vel: Vec2,
    head: f64,
    /// The head direction as a unit vector, and the cosine of a cone a
    /// little wider than the view cone: objects outside it skip the atan2.
    head_unit: Vec2,
    cos_outer: f64,
    focus: Vec2,
    half_cone: f64,
    high: bool,
}

/// What one object looks like from the eye.
struct Sight {
    d: f64,
    dir_rad: f64,
    rel: Vec2,
}

impl Eye {
    fn sight(&self, pos: Vec2) -> Sight {
        let rel = pos - self.pos;
        Sight { d: rel.norm(), dir_rad: normalize_angle(rel.angle() - self.head), rel }
    }

    /// Whether an object at `pos` is certainly neither in the cone nor close
    /// (the exact test in [`visibility`] decides everything else).
    fn surely_unseen(&self, pos: Vec2, visible_distance: f64) -> bool {
        let rel = pos - self.pos;
        let d = rel.norm();
        d > visible_distance && rel.dot(self.head_unit) < d * self.cos_outer
    }
}

/// ` N` for an integer, without the formatting machinery.
fn push_int(out: &mut Vec<u8>, v: i64) {
    out.push(b' ');
    goalmine_core::params::push_int(out, v);
}

fn push_dir(out: &mut Vec<u8>, rad: f64) {
    push_int(out, rad.to_degrees().round_ties_even() as i64);
}

/// Appends ` dist_chg dir_chg` for an object moving at `vel`.
fn push_changes(out: &mut Vec<u8>, eye: &Eye, s: &Sight, vel: Vec2, dist: f64) {
    let (dist_chg, dir_chg) = if s.d > 0.0 {
        let v = vel - eye.vel;
        let e = s.rel * (1.0 / s.d);
        let dist_raw = v.dot(e);
        let dir_raw = ((v.y * e.x - v.x * e.y) / s.d).to_degrees();
        let dir_chg = if dir_raw == 0.0 { 0.0 } else { quantize(dir_raw, 0.1) };
        (dist * quantize(dist_raw / s.d, 0.02), dir_chg)
    } else {
        (0.0, 0.0)
    };
    out.push(b' ');
    push_float(out, dist_chg);
    out.push(b' ');
    push_tenths(out, dir_chg);
}

/// What is seen of an object: in the cone (named), close (anonymous) or nothing.
enum Seen {
    Named,
    Close,
    No,
}

fn visibility(s: &Sight, eye: &Eye, max_len: f64, visible_distance: f64) -> Seen {
    if s.dir_rad.abs() < eye.half_cone && s.d < max_len {
        Seen::Named
    } else if s.d <= visible_distance {
        Seen::Close
    } else {
        Seen::No
    }
}

/// `(see T ...)` for player `me`.
#[allow(clippy::too_many_arguments)]
pub fn see(out: &mut Vec<u8>, world: &World, slots: &[Slot], me: usize, marks: &[Landmark], obs: &ObservationLengths, rng: &mut Rng) {
    let sp = &world.profile.server;
    let p = &world.players[me];
    let slot = &slots[me];
    let head = p.body + p.neck;
    let half_cone = (p.view_width / 2.0).to_radians();
    let eye = Eye {
        pos: p.pos,
        vel: p.vel,
        head,
        head_unit: Vec2::polar(1.0, head),
        cos_outer: if half_cone + 0.01 >= PI { -2.0 } else { math::cos(half_cone + 0.01) },
        focus: p.pos + Vec2::polar(slot.focus.0, head + slot.focus.1.to_radians()),
        half_cone,
        high: p.view_quality == ViewQuality::High,
    };
    out.clear();
    out.extend_from_slice(b"(see");
    push_int(out, i64::from(world.time));
    for m in marks {
        if eye.surely_unseen(m.pos, sp.visible_distance) {
            continue;
        }
        let s = eye.sight(m.pos);
        let close = match visibility(&s, &eye, obs.flag_max, sp.visible_distance) {
            Seen::No => continue,
            Seen::Close => true,
            Seen::Named => false,
        };
        let name = match (close, m.goal) {
            (true, true) => "G",
            (true, false) => "F",
            (false, _) => m.name,
        };
        out.extend_from_slice(b" ((");
        out.extend_from_slice(name.as_bytes());
        out.push(b')');
        if !eye.high {
            push_dir(out, s.dir_rad);
            out.push(b')');
            continue;
        }
        let dist = seen_distance(s.d, m.pos.dist(eye.focus), sp.quantize_step_l);
        out.push(b' ');
        push_tenths(out, dist);
        push_dir(out, s.dir_rad);
        if !close && !decide(drop_chance(dist, obs.flag_chg_far, obs.flag_chg_too_far), rng) {
            push_changes(out, &eye, &s, Vec2::ZERO, dist);
        }
        out.push(b')');
    }
    let ball = &world.ball;
    let s = eye.sight(ball.pos);
    let ball_seen = visibility(&s, &eye, obs.ball_max, sp.visible_distance);
    if !matches!(ball_seen, Seen::No) {
        let close = matches!(ball_seen, Seen::Close);
        out.extend_from_slice(if close { b" ((B)" } else { b" ((b)" });
        if eye.high {
            let dist = seen_distance(s.d, ball.pos.dist(eye.focus), sp.quantize_step);
            out.push(b' ');
            push_tenths(out, dist);
            push_dir(out, s.dir_rad);
            if !close && !decide(drop_chance(dist, obs.ball_vel_far, obs.ball_vel_too_far), rng) {
                push_changes(out, &eye, &s, ball.vel, dist);
            }
        } else {
            push_dir(out, s.dir_rad);
        }
        out.push(b')');
    }
    for (k, q) in world.players.iter().enumerate() {
        if k == me || !q.enabled || eye.surely_unseen(q.pos, sp.visible_distance) {
            continue;
        }
        let s = eye.sight(q.pos);
        let close = match visibility(&s, &eye, obs.player_max, sp.visible_distance) {
            Seen::No => continue,
            Seen::Close => true,
            Seen::Named => false,
        };
        if close {
            out.extend_from_slice(b" ((P)");
            if eye.high {
                let dist = seen_distance(s.d, q.pos.dist(eye.focus), sp.quantize_step);
                out.push(b' ');
                push_tenths(out, dist);
            }
            push_dir(out, s.dir_rad);
            out.push(b')');
            continue;
        }
        let dist = seen_distance(s.d, q.pos.dist(eye.focus), sp.quantize_step);
        let team_known = !decide(drop_chance(dist, obs.team_far, obs.team_too_far), rng);
        let unum_known = team_known && !decide(drop_chance(dist, obs.unum_far, obs.unum_too_far), rng);
        let team = &world.team_names[q.id.side.index()];
        match (team_known, unum_known) {
            (false, _) => out.extend_from_slice(b" ((p)"),
            (true, known) => {
                out.extend_from_slice(b" ((p \"");
                out.extend_from_slice(team.as_bytes());
                out.push(b'"');
                if known {
                    push_int(out, i64::from(q.id.unum));
                    if q.goalie {
                        out.extend_from_slice(b" goalie");
                    }
                }
                out.push(b')');
            }
        }
        if !eye.high {
            push_dir(out, s.dir_rad);
            out.push(b')');
            continue;
        }
        out.push(b' ');
        push_tenths(out, dist);
        push_dir(out, s.dir_rad);
        if unum_known {
            push_changes(out, &eye, &s, q.vel, dist);
            push_dir(out, normalize_angle(q.body - head));
            push_dir(out, normalize_angle(q.body + q.neck - head));
        }
        if team_known {
            if let Some(t) = slots[k].arm.target.filter(|_| slots[k].arm.expires > 0) {
                let sigma = math::powi(s.d / obs.team_too_far, 4) * (PI - 1.25f64.to_radians()) + 1.25f64.to_radians();
                let true_dir = (t - eye.pos).angle() - head;
                push_dir(out, normalize_angle(true_dir + sigma * gaussian(rng)));
            }
            if q.tackle_cycles > 0 {
                out.extend_from_slice(b" t");
            } else if slots[k].kick_marker {
                out.extend_from_slice(b" k");
            }
        }
        out.push(b')');
    }
    lines(out, &eye);
    out.push(b')');
}

/// The pitch lines seen along the centre line of sight (rcss-protocol.md 5.7).
fn lines(out: &mut Vec<u8>, eye: &Eye) {
    let (hl, hw) = (pitch::HALF_LENGTH, pitch::HALF_WIDTH);
    let inside = eye.pos.x.abs() < hl && eye.pos.y.abs() < hw;
    // name, a point of the line, outward normal, whether the line runs along x
    let all: [(&str, f64, Vec2, bool); 4] = [
        ("l l", -hl, Vec2::new(-1.0, 0.0), false),
        ("l r", hl, Vec2::new(1.0, 0.0), false),
        ("l t", -hw, Vec2::new(0.0, -1.0), true),
        ("l b", hw, Vec2::new(0.0, 1.0), true),
    ];
    let mut seen = 0;
    for (name, at, normal, along_x) in all {
        let own = if along_x { eye.pos.y } else { eye.pos.x };
        let beyond = (own - at) * (if along_x { normal.y } else { normal.x }) > 0.0;
        let normal = if beyond { normal * -1.0 } else { normal };
        // The normal's direction minus the head's (rcssserver's sign): a line
        // on the left of the line of sight has a positive direction.
        let a = normalize_angle(normal.angle() - eye.head);
        if a.abs() >= PI / 2.0 {
            continue;
        }
        let perp = (own - at).abs();
        let along = perp / math::cos(a);
        let hit = eye.pos + Vec2::polar(along, eye.head);
        let on_segment = if along_x { hit.x.abs() <= hl } else { hit.y.abs() <= hw };
        if !on_segment {
            continue;
        }
        let _ = write!(out, " (({name})");
        if eye.high {
            out.push(b' ');
            push_tenths(out, quantize(qlog(along.abs(), 0.01), 0.1));
        }
        push_dir(out, if a > 0.0 { a - PI / 2.0 } else { a + PI / 2.0 });
        out.push(b')');
        seen += 1;
        if inside && seen == 1 {
            break;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn players_lose_number_and_velocity_with_distance() {
        use goalmine_core::{PlayerId, Profile, Side};
        let mut w = World::new(Profile::v19(), 1).unwrap();
        w.team_names = ["A".into(), "B".into()];
        let me = PlayerId::new(Side::Left, 1);
        let (near, far, keeper) = (PlayerId::new(Side::Right, 2), PlayerId::new(Side::Right, 3), PlayerId::new(Side::Right, 1));
        for (id, pos, body) in [(me, (0.0, 0.0), 0.0), (near, (10.0, 0.0), 90.0), (far, (45.0, 20.0), 0.0), (keeper, (0.0, 2.0), 0.0)] {
            w.connect(id, id == keeper);
            let p = w.player_mut(id);
            p.pos = Vec2::new(pos.0, pos.1);
            p.body = f64::to_radians(body);
        }
        let slots: Vec<Slot> = (0..22).map(|i| Slot::new(PlayerId::from_index(i))).collect();
        let marks = landmarks(&w.profile.server);
        let mut out = Vec::new();
        see(&mut out, &w, &slots, me.index(), &marks, &ObservationLengths::v19(), &mut Rng::new(5));
        let text = String::from_utf8(out).unwrap();
        // 10 m: everything; dist quantised in log space, body 90 deg relative to mine.
        assert!(text.contains(" ((p \"B\" 2) 10 0 0 0 90 90)"), "{text}");
        // 49 m: beyond unum_too_far_length (40): team only, no velocity.
        let d = seen_distance(Vec2::new(45.0, 20.0).norm(), Vec2::new(45.0, 20.0).norm(), 0.1);
        let dir = (Vec2::new(45.0, 20.0).angle().to_degrees()).round_ties_even();
        let mut expect = Vec::new();
        push_tenths(&mut expect, d);
        assert!(text.contains(&format!(" ((p \"B\") {} {dir})", String::from_utf8(expect).unwrap())), "{text}");
        // 2 m behind the cone edge (90 deg off, cone 120): within visible_distance, anonymous.
        assert!(text.contains(" ((P) 2 90)"), "{text}");
    }

    /// Player states from a real rcssserver 19.0.0 match (the rcg's show T)
    /// and the line each got in its see at T (helios-base, protocol 18).
    #[test]
    fn lines_as_the_real_server_sent_them() {
        let cases = [
            // x, y, body, neck (degrees), what the real server sent
            (-13.8116, 11.3378, 49.941, -90.0, " ((l t) 70.1 40)"),
            (23.2445, -10.8851, -154.128, -78.0, " ((l b) 56.8 52)"),
            (-21.9203, 9.9712, 14.165, -27.0, " ((l r) 76.7 -77)"),
            (21.6277, -4.5078, 177.748, -10.0, " ((l l) 75.9 -78)"),
        ];
        for (x, y, body, neck, sent) in cases {
            let head = f64::to_radians(body + neck);
            let eye = Eye {
                pos: Vec2::new(x, y),
                vel: Vec2::ZERO,
                head,
                head_unit: Vec2::polar(1.0, head),
                cos_outer: 0.0,
                focus: Vec2::new(x, y),
                half_cone: PI / 3.0,
                high: true,
            };
            let mut out = Vec::new();
            lines(&mut out, &eye);
            assert_eq!(String::from_utf8(out).unwrap(), sent, "at ({x}, {y}) head {}", body + neck);
        }
    }

    #[test]
    fn tenths_print_as_the_general_formatter_does() {
        for k in -20000i64..20000 {
            let v = quantize(k as f64 * 0.1 + 0.01, 0.1);
            let (mut a, mut b) = (Vec::new(), Vec::new());
            push_tenths(&mut a, v);
            push_float(&mut b, v);
            assert_eq!(a, b, "{v}");
        }
        // Small negatives quantise to a negative zero, which C++ prints `-0`.
        for v in [-0.0, quantize(-0.04, 0.1), 0.0] {
            let (mut a, mut b) = (Vec::new(), Vec::new());
            push_tenths(&mut a, v);
            push_float(&mut b, v);
            assert_eq!(a, b, "{v}");
        }
        let mut a = Vec::new();
        push_tenths(&mut a, quantize(-0.04, 0.1));
        assert_eq!(a, b"-0");
    }

    /// rcssserver's change of a still flag seen by a slowly moving player
    /// (`calcVel`): dist_chg = quant_dist * Quantize(-0.0001, 0.02) and
    /// dir_chg = Quantize(-0.0029 deg, 0.1) are negative zeros, printed `-0`
    /// by its ostream (rcss-protocol.md 5.1's real example has
    /// `((f p r c) 35.9 0 -0 -0)`); a change that is exactly zero stays `0`
    /// (its `dir_chg == 0.0 ? 0.0 : ...`).
    #[test]
    fn small_negative_changes_print_as_negative_zeros() {
        let eye = |vel: Vec2| Eye {
            pos: Vec2::new(0.0, 0.0),
            vel,
            head: 0.0,
            head_unit: Vec2::new(1.0, 0.0),
            cos_outer: 0.0,
            focus: Vec2::new(0.0, 0.0),
            half_cone: PI / 3.0,
            high: true,
        };
        let flag = Vec2::new(10.0, 0.0);
        let e = eye(Vec2::new(0.001, 0.0005));
        let mut out = Vec::new();
        push_changes(&mut out, &e, &e.sight(flag), Vec2::new(0.0, 0.0), 10.0);
        assert_eq!(String::from_utf8(out).unwrap(), " -0 -0");
        let e = eye(Vec2::new(0.0, 0.0));
        let mut out = Vec::new();
        push_changes(&mut out, &e, &e.sight(flag), Vec2::new(0.0, 0.0), 10.0);
        assert_eq!(String::from_utf8(out).unwrap(), " 0 0");
    }

    #[test]
    fn the_exp_table_gives_the_same_bits() {
        for i in 0..20000 {
            let x = i as f64 * 0.0137;
            for q in [0.1, 0.01] {
                let direct = math::exp((math::ln(x + EPS) / q).round_ties_even() * q);
                assert_eq!(qlog(x, q).to_bits(), direct.to_bits(), "{x} {q}");
            }
        }
    }

    #[test]
    fn landmark_table() {
        let m = landmarks(&ServerParams::default());
        assert_eq!(m.len(), 55);
        let get = |n: &str| m.iter().find(|l| l.name == n).unwrap().pos;
        assert_eq!(get("f g r t"), Vec2::new(52.5, -7.01));
        assert_eq!(get("f t l 30"), Vec2::new(-30.0, -39.0));
        assert_eq!(get("f r b 20"), Vec2::new(57.5, 20.0));
        assert_eq!(get("f p l b"), Vec2::new(-36.0, 20.16));
        assert_eq!(m.iter().filter(|l| l.goal).count(), 2);
    }

    #[test]
    fn quantised_distances_match_the_spec_examples() {
        assert!((seen_distance(23.4, 23.4, 0.1) - 24.5).abs() < 1e-9);
        assert!((seen_distance(20.0, 20.0, 0.1) - 20.1).abs() < 1e-9);
        assert!((seen_distance(55.0, 55.0, 0.01) - 55.1).abs() < 1e-9);
    }
}
