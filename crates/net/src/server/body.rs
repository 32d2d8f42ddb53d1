//! The body sensors: `sense_body` (rcss-protocol.md 4) and `fullstate` (6),
//! in the formats of the client's protocol version, written into a reused
//! buffer.

use super::player::Slot;
use goalmine_core::params::{push_float, push_int};
use goalmine_core::{math, normalize_angle, state, PlayMode, Side, ViewQuality};
use goalmine_engine::World;
use std::io::Write;

/// `rint(v / step) * step` (round half to even), as rcssserver's `Quantize`.
pub fn quantize(v: f64, step: f64) -> f64 {
    (v / step).round_ties_even() * step
}

/// Degrees truncated toward zero (rcssserver's `Rad2IDeg`).
fn trunc_deg(rad: f64) -> i64 {
    rad.to_degrees() as i64
}

fn quality_name(q: ViewQuality) -> &'static str {
    match q {
        ViewQuality::High => "high",
        ViewQuality::Low => "low",
    }
}

fn card_name(p: &goalmine_engine::Player) -> &'static str {
    if p.red_card {
        "red"
    } else if p.yellow_card {
        "yellow"
    } else {
        "none"
    }
}

/// The arm as sense_body reports it: the target's distance (rounded to
/// 0.1 m) and direction (integer degrees) relative to the current head.
fn arm_target(world: &World, slot: &Slot) -> (f64, i64) {
    let p = &world.players[slot.id.index()];
    match slot.arm.target {
        Some(t) if slot.arm.expires > 0 => {
            let rel = t - p.pos;
            let dir = normalize_angle(rel.angle() - p.body - p.neck);
            (quantize(rel.norm(), 0.1), dir.to_degrees().round_ties_even() as i64)
        }
        _ => (0.0, 0),
    }
}

/// Appends `label` and the integer `v`, without the formatting machinery
/// (the sensors print some 40 integers per player and cycle).
fn tag(out: &mut Vec<u8>, label: &str, v: impl Into<i64>) {
    out.extend_from_slice(label.as_bytes());
    push_int(out, v.into());
}

fn text(out: &mut Vec<u8>, parts: &[&str]) {
    for p in parts {
        out.extend_from_slice(p.as_bytes());
    }
}

/// `(sense_body T ...)` for `slot`'s player.
pub fn sense_body(out: &mut Vec<u8>, world: &World, slot: &Slot) {
    let v = slot.version;
    let p = &world.players[slot.id.index()];
    let c = &p.counters;
    out.clear();
    tag(out, "(sense_body ", world.time);
    text(out, &[" (view_mode ", quality_name(p.view_quality), " ", slot.view.name(), ") (stamina "]);
    push_float(out, p.stamina);
    out.push(b' ');
    push_float(out, p.effort);
    if v >= 13 {
        out.push(b' ');
        push_float(out, p.capacity);
    }
    out.extend_from_slice(b") (speed ");
    push_float(out, quantize(p.vel.norm(), 0.01));
    if v >= 6 {
        let dir = normalize_angle(math::atan2(p.vel.y, p.vel.x) - p.body - p.neck);
        tag(out, " ", trunc_deg(dir));
    }
    out.push(b')');
    if v >= 5 {
        tag(out, " (head_angle ", trunc_deg(p.neck));
        out.push(b')');
    }
    tag(out, " (kick ", c.kick);
    tag(out, ") (dash ", c.dash);
    tag(out, ") (turn ", c.turn);
    tag(out, ") (say ", c.say);
    out.push(b')');
    if v >= 5 {
        tag(out, " (turn_neck ", c.turn_neck);
        out.push(b')');
    }
    if v >= 7 {
        tag(out, " (catch ", c.catch);
        tag(out, ") (move ", c.moves);
        tag(out, ") (change_view ", c.change_view);
        out.push(b')');
    }
    if v >= 18 {
        tag(out, " (change_focus ", c.change_focus);
        out.push(b')');
    }
    if v >= 8 {
        let (dist, dir) = arm_target(world, slot);
        tag(out, " (arm (movable ", slot.arm.movable);
        tag(out, ") (expires ", slot.arm.expires);
        out.extend_from_slice(b") (target ");
        push_float(out, dist);
        tag(out, " ", dir);
        tag(out, ") (count ", c.pointto);
        out.extend_from_slice(b"))");
        match slot.attention {
            Some(t) => {
                let _ = write!(out, " (focus (target {} {}) (count {}))", t.side.letter(), t.unum, c.attentionto);
            }
            None => {
                tag(out, " (focus (target none) (count ", c.attentionto);
                out.extend_from_slice(b"))");
            }
        }
        tag(out, " (tackle (expires ", p.tackle_cycles);
        tag(out, ") (count ", c.tackle);
        out.extend_from_slice(b"))");
    }
    if v >= 12 {
        out.extend_from_slice(b" (collision");
        let any = p.state & (state::BALL_COLLIDE | state::PLAYER_COLLIDE | state::POST_COLLIDE) != 0;
        if !any {
            out.extend_from_slice(b" none");
        }
        for (bit, name) in [(state::BALL_COLLIDE, " (ball)"), (state::PLAYER_COLLIDE, " (player)"), (state::POST_COLLIDE, " (post)")] {
            if p.state & bit != 0 {
                out.extend_from_slice(name.as_bytes());
            }
        }
        out.push(b')');
    }
    if v >= 14 {
        tag(out, " (foul (charged ", p.foul_cycles);
        text(out, &[") (card ", card_name(p), "))"]);
    }
    if v >= 18 {
        out.extend_from_slice(b" (focus_point ");
        push_float(out, slot.focus.0);
        out.push(b' ');
        push_float(out, slot.focus.1);
        out.push(b')');
    }
    out.push(b')');
}

/// The play mode fullstate reports: a free kick after a goalie's catch is
/// `goalie_catch_ball_l/r`.
fn fullstate_mode(world: &World) -> &'static str {
    match (world.play_mode, world.referee.holder) {
        (PlayMode::FreeKickL, Some(_)) => "goalie_catch_ball_l",
        (PlayMode::FreeKickR, Some(_)) => "goalie_catch_ball_r",
        (m, _) => m.name(),
    }
}

fn push_floats(out: &mut Vec<u8>, values: &[f64]) {
    for v in values {
        out.push(b' ');
        push_float(out, *v);
    }
}

/// `(fullstate T ...)` (v13+ form; v18+ adds focus points and change_focus)
/// for `slot`'s player: exact, absolute values of every enabled player.
pub fn fullstate(out: &mut Vec<u8>, world: &World, slots: &[Slot], me: usize) {
    let mut players = Vec::new();
    fullstate_players(&mut players, world, slots, slots[me].version >= 18);
    fullstate_with(out, world, slots, me, &players);
}

/// The fullstate of player `me` around `players`, the part that is the same
/// for every receiver ([`fullstate_players`], built once per cycle).
pub fn fullstate_with(out: &mut Vec<u8>, world: &World, slots: &[Slot], me: usize, players: &[u8]) {
    let slot = &slots[me];
    let v = slot.version;
    let p = &world.players[me];
    let c = &p.counters;
    out.clear();
    tag(out, "(fullstate ", world.time);
    text(out, &[" (pmode ", fullstate_mode(world), ") (vmode ", quality_name(p.view_quality), " ", slot.view.name(), ") (count"]);
    for n in [c.kick, c.dash, c.turn, c.catch, c.moves, c.turn_neck, c.change_view, c.say] {
        tag(out, " ", n);
    }
    if v >= 18 {
        tag(out, " ", c.change_focus);
    }
    let target = match slot.arm.target {
        Some(t) if slot.arm.expires > 0 => {
            let rel = t - p.pos;
            (rel.norm(), normalize_angle(rel.angle() - p.body - p.neck).to_degrees().round_ties_even())
        }
        _ => (0.0, 0.0),
    };
    tag(out, ") (arm (movable ", slot.arm.movable);
    tag(out, ") (expires ", slot.arm.expires);
    out.extend_from_slice(b") (target ");
    push_float(out, target.0);
    // Whole degrees as a float: `-0` stays `-0`.
    let _ = write!(out, " {}", target.1);
    tag(out, ") (count ", c.pointto);
    let (us, them) = (slot.id.side.index(), slot.id.side.opponent().index());
    tag(out, ")) (score ", world.score[us]);
    tag(out, " ", world.score[them]);
    out.push(b')');
    out.extend_from_slice(players);
    out.push(b')');
}

/// The ball and every enabled player as fullstate lists them (the same for
/// every receiver of a protocol generation: `focus_points` for v18+).
pub fn fullstate_players(out: &mut Vec<u8>, world: &World, slots: &[Slot], focus_points: bool) {
    out.clear();
    out.extend_from_slice(b" ((b)");
    push_floats(out, &[world.ball.pos.x, world.ball.pos.y, world.ball.vel.x, world.ball.vel.y]);
    out.push(b')');
    for (q, s) in world.players.iter().zip(slots) {
        if !q.enabled {
            continue;
        }
        let side = if q.id.side == Side::Left { 'l' } else { 'r' };
        let _ = write!(out, " ((p {} {}{} {})", side, q.id.unum, if q.goalie { " g" } else { "" }, q.player_type);
        push_floats(out, &[q.pos.x, q.pos.y, q.vel.x, q.vel.y, q.body.to_degrees(), q.neck.to_degrees()]);
        if let Some(t) = s.arm.target.filter(|_| s.arm.expires > 0) {
            let rel = t - q.pos;
            // rcssserver prints the pointing direction in radians here.
            push_floats(out, &[rel.norm(), normalize_angle(rel.angle() - q.body - q.neck)]);
        }
        if focus_points {
            out.extend_from_slice(b" (focus_point");
            push_floats(out, &[s.focus.0, s.focus.1]);
            out.push(b')');
        }
        out.extend_from_slice(b" (stamina");
        push_floats(out, &[q.stamina, q.effort, q.recovery, q.capacity]);
        out.push(b')');
        if q.tackle_cycles > 0 {
            out.extend_from_slice(b" t");
        } else if s.kick_marker {
            out.extend_from_slice(b" k");
        } else if q.foul_cycles > 0 {
            out.extend_from_slice(b" f");
        }
        if q.red_card {
            out.extend_from_slice(b" r");
        } else if q.yellow_card {
            out.extend_from_slice(b" y");
        }
        out.push(b')');
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use super::super::player::ViewWidth;
    use goalmine_core::{PlayerId, Profile, Vec2};
    use std::f64::consts::PI;

    fn world_with(id: PlayerId) -> World {
        let mut w = World::new(Profile::v19(), 1).unwrap();
        w.connect(id, false);
        w
    }

    #[test]
    fn sense_body_v19_as_rcssserver_prints_it() {
        let id = PlayerId::new(Side::Left, 2);
        let mut w = world_with(id);
        w.time = 95;
        let p = w.player_mut(id);
        p.vel = Vec2::new(0.27, 0.0141);
        p.counters.kick = 1;
        let mut slot = Slot::new(id);
        slot.version = 19;
        let mut out = Vec::new();
        sense_body(&mut out, &w, &slot);
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "(sense_body 95 (view_mode high normal) (stamina 8000 1 130600) (speed 0.27 2) (head_angle 0) (kick 1) \
             (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (change_focus 0) (arm (movable 0) \
             (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) \
             (collision none) (foul (charged 0) (card none)) (focus_point 0 0))"
        );
    }

    #[test]
    fn fullstate_v19_lists_every_enabled_player() {
        let id = PlayerId::new(Side::Left, 1);
        let mut w = world_with(id);
        w.connect(PlayerId::new(Side::Right, 1), true);
        w.time = 2;
        w.player_mut(id).pos = Vec2::new(-50.0, 0.0);
        let mut slots: Vec<Slot> = (0..22).map(|i| Slot::new(PlayerId::from_index(i))).collect();
        slots[0].version = 19;
        let mut out = Vec::new();
        fullstate(&mut out, &w, &slots, 0);
        let text = String::from_utf8(out).unwrap();
        assert!(text.starts_with("(fullstate 2 (pmode before_kick_off) (vmode high normal) (count 0 0 0 0 0 0 0 0 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 0) ((b) 0 0 0 0) ((p l 1 0) -50 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600))"), "{text}");
        assert!(text.ends_with("((p r 1 g 0) 3 -37 0 0 180 0 (focus_point 0 0) (stamina 8000 1 1 130600)))"), "{text}");
    }

    /// C++'s `ostream << double` at its default precision, from Rust's
    /// exact exponent form (`%g`'s rule: fixed notation for decimal
    /// exponents -4..5, trailing zeros dropped), written without
    /// `push_float`. A zero keeps its sign (`-0`), as C++ prints it.
    fn cpp_double(v: f64) -> String {
        if v == 0.0 {
            return if v.is_sign_negative() { "-0" } else { "0" }.into();
        }
        let e = format!("{v:.5e}");
        let (mantissa, exp) = e.split_once('e').unwrap();
        let exp: i32 = exp.parse().unwrap();
        let trim = |t: &str| if t.contains('.') { t.trim_end_matches('0').trim_end_matches('.').to_string() } else { t.to_string() };
        if (-4..6).contains(&exp) {
            trim(&format!("{:.*}", (5 - exp) as usize, v))
        } else {
            format!("{}e{}{:02}", trim(mantissa), if exp < 0 { '-' } else { '+' }, exp.abs())
        }
    }

    /// A fullstate printed the plain way, one receiver at a time, with
    /// `format!` (rcss-protocol.md section 6).
    fn fullstate_reference(world: &World, slots: &[Slot], me: usize) -> String {
        let n = cpp_double;
        let slot = &slots[me];
        let p = &world.players[me];
        let c = &p.counters;
        let mode = match (world.play_mode, world.referee.holder) {
            (PlayMode::FreeKickL, Some(_)) => "goalie_catch_ball_l".to_string(),
            (PlayMode::FreeKickR, Some(_)) => "goalie_catch_ball_r".to_string(),
            (m, _) => m.name().to_string(),
        };
        let q = if p.view_quality == ViewQuality::High { "high" } else { "low" };
        let mut t = format!(
            "(fullstate {} (pmode {mode}) (vmode {q} {}) (count {} {} {} {} {} {} {} {}",
            world.time,
            slot.view.name(),
            c.kick,
            c.dash,
            c.turn,
            c.catch,
            c.moves,
            c.turn_neck,
            c.change_view,
            c.say
        );
        if slot.version >= 18 {
            t += &format!(" {}", c.change_focus);
        }
        let (dist, dir) = match slot.arm.target.filter(|_| slot.arm.expires > 0) {
            Some(target) => {
                let rel = target - p.pos;
                (rel.norm(), normalize_angle(rel.angle() - p.body - p.neck).to_degrees().round_ties_even())
            }
            None => (0.0, 0.0),
        };
        t += &format!(") (arm (movable {}) (expires {}) (target {} {}) (count {}))", slot.arm.movable, slot.arm.expires, n(dist), dir, c.pointto);
        let us = slot.id.side.index();
        t += &format!(" (score {} {})", world.score[us], world.score[1 - us]);
        let b = &world.ball;
        t += &format!(" ((b) {} {} {} {})", n(b.pos.x), n(b.pos.y), n(b.vel.x), n(b.vel.y));
        for (q, s) in world.players.iter().zip(slots).filter(|(q, _)| q.enabled) {
            let side = if q.id.side == Side::Left { "l" } else { "r" };
            let goalie = if q.goalie { " g" } else { "" };
            t += &format!(" ((p {side} {}{goalie} {})", q.id.unum, q.player_type);
            for v in [q.pos.x, q.pos.y, q.vel.x, q.vel.y, q.body.to_degrees(), q.neck.to_degrees()] {
                t += &format!(" {}", n(v));
            }
            if let Some(target) = s.arm.target.filter(|_| s.arm.expires > 0) {
                let rel = target - q.pos;
                t += &format!(" {} {}", n(rel.norm()), n(normalize_angle(rel.angle() - q.body - q.neck)));
            }
            if slot.version >= 18 {
                t += &format!(" (focus_point {} {})", n(s.focus.0), n(s.focus.1));
            }
            t += &format!(" (stamina {} {} {} {})", n(q.stamina), n(q.effort), n(q.recovery), n(q.capacity));
            let action = if q.tackle_cycles > 0 {
                " t"
            } else if s.kick_marker {
                " k"
            } else if q.foul_cycles > 0 {
                " f"
            } else {
                ""
            };
            let card = if q.red_card {
                " r"
            } else if q.yellow_card {
                " y"
            } else {
                ""
            };
            t += &format!("{action}{card})");
        }
        t + ")"
    }

    /// The server's way (the ball and players printed once per protocol
    /// generation and shared by the cycle's receivers, [`push_float`]'s fast
    /// path) gives the very bytes of the plain way, on many random states.
    #[test]
    fn the_shared_fullstate_equals_the_plain_one_byte_for_byte() {
        use goalmine_core::Rng;
        let mut rng = Rng::new(20_261_221);
        let mut w = World::new(Profile::v19(), 3).unwrap();
        for i in 0..22 {
            w.connect(PlayerId::from_index(i), i % 11 == 0);
        }
        let mut slots: Vec<Slot> = (0..22).map(|i| Slot::new(PlayerId::from_index(i))).collect();
        // Values where printing is delicate: halves at the 6th digit, the
        // carry into 1e+06, the ends of fixed notation, signed zeros.
        let special = [0.0, -0.0, 0.5, 123456.5, 999999.7, 1e-4, 9.99999e-5, 1e-7, -2.5e-7, 99.99996, 0.1, 130600.0, 1e6, 52.5];
        let value = |rng: &mut Rng, lo: f64, hi: f64| {
            if rng.below(12) == 0 {
                special[rng.below(special.len())] * if rng.below(2) == 0 { 1.0 } else { -1.0 }
            } else {
                rng.uniform(lo, hi)
            }
        };
        let modes = [PlayMode::PlayOn, PlayMode::KickOffL, PlayMode::FreeKickL, PlayMode::FreeKickR, PlayMode::GoalKickR, PlayMode::BeforeKickOff, PlayMode::TimeOver];
        let (mut players, mut out) = (Vec::new(), Vec::new());
        for round in 0..100 {
            w.time = rng.below(6000) as u32;
            w.play_mode = modes[rng.below(modes.len())];
            w.referee.holder = (rng.below(3) == 0).then_some(0);
            w.score = [rng.below(5) as u32, rng.below(5) as u32];
            w.ball.pos = Vec2::new(value(&mut rng, -55.0, 55.0), value(&mut rng, -36.0, 36.0));
            w.ball.vel = Vec2::new(value(&mut rng, -3.0, 3.0), value(&mut rng, -3.0, 3.0));
            for (p, s) in w.players.iter_mut().zip(slots.iter_mut()) {
                p.enabled = rng.below(10) != 0;
                p.pos = Vec2::new(value(&mut rng, -55.0, 55.0), value(&mut rng, -36.0, 36.0));
                p.vel = Vec2::new(value(&mut rng, -1.2, 1.2), value(&mut rng, -1.2, 1.2));
                p.body = value(&mut rng, -PI, PI);
                p.neck = value(&mut rng, -PI / 2.0, PI / 2.0);
                p.stamina = value(&mut rng, 0.0, 8000.0);
                p.effort = value(&mut rng, 0.6, 1.0);
                p.recovery = value(&mut rng, 0.5, 1.0);
                p.capacity = value(&mut rng, 0.0, 130600.0);
                p.player_type = rng.below(18);
                p.tackle_cycles = if rng.below(8) == 0 { 1 + rng.below(9) as u32 } else { 0 };
                p.foul_cycles = if rng.below(8) == 0 { 1 + rng.below(4) as u32 } else { 0 };
                p.yellow_card = rng.below(6) == 0;
                p.red_card = rng.below(20) == 0;
                p.view_quality = if rng.below(4) == 0 { ViewQuality::Low } else { ViewQuality::High };
                p.counters.kick = rng.below(300) as u32;
                p.counters.dash = rng.below(3000) as u32;
                p.counters.change_focus = rng.below(50) as u32;
                p.counters.pointto = rng.below(9) as u32;
                s.kick_marker = rng.below(6) == 0;
                s.arm.target = (rng.below(4) == 0).then(|| Vec2::new(value(&mut rng, -60.0, 60.0), value(&mut rng, -40.0, 40.0)));
                s.arm.expires = rng.below(21) as u32;
                s.arm.movable = rng.below(6) as u32;
                s.focus = (value(&mut rng, 0.0, 40.0), value(&mut rng, -90.0, 90.0));
                s.version = [13, 17, 18, 19][rng.below(4)];
                s.view = [ViewWidth::Narrow, ViewWidth::Normal, ViewWidth::Wide][rng.below(3)];
            }
            for generation in [false, true] {
                fullstate_players(&mut players, &w, &slots, generation);
                for me in (0..22).filter(|&i| (slots[i].version >= 18) == generation) {
                    fullstate_with(&mut out, &w, &slots, me, &players);
                    assert_eq!(String::from_utf8(out.clone()).unwrap(), fullstate_reference(&w, &slots, me), "round {round}, receiver {me}");
                }
            }
        }
    }
}
