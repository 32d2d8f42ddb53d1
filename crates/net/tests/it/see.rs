//! A `see` parsed back and checked against the true state, to within its quantisation.

use crate::harness::{synch_config, Client, Running};
use goalmine_core::{math, Vec2};

/// The top-level `((name) v1 v2 ...)` objects of a see message.
fn objects(see: &str) -> Vec<(String, Vec<f64>)> {
    let body = see.trim_start_matches("(see ");
    let mut out = Vec::new();
    let mut rest = body.split_once(' ').map_or("", |(_, r)| r);
    while let Some(start) = rest.find("((") {
        let after = &rest[start + 2..];
        let name_end = after.find(')').unwrap();
        let name = after[..name_end].to_string();
        let tail = &after[name_end + 1..];
        let close = tail.find(')').unwrap();
        let vals = tail[..close].split_whitespace().filter_map(|t| t.parse().ok()).collect();
        out.push((name, vals));
        rest = &tail[close + 1..];
    }
    out
}

/// rcssserver's log-space quantisation, written out from the protocol specification.
fn expected_distance(d: f64, q: f64) -> f64 {
    let qd = math::exp((math::ln(d + 1e-10) / q).round_ties_even() * q);
    (qd / 0.1).round_ties_even() * 0.1
}

#[test]
fn flags_ball_and_lines_seen_where_they_are() {
    let server = Running::start(synch_config());
    let mut c = Client::new(server.ports.player);
    assert_eq!(c.init("(init A (version 19))"), "(init l 1 before_kick_off)");
    let mut sees = Vec::new();
    for k in 0..8 {
        loop {
            let m = c.recv();
            if m == "(think)" {
                break;
            }
            if m.starts_with("(see ") && k >= 3 {
                sees.push(m);
            }
        }
        c.send(if k == 0 { "(move -10 0)(done)" } else { "(done)" });
    }
    server.stop();
    assert!(sees.len() >= 2, "normal view width: a see every second cycle");
    let me = Vec2::new(-10.0, 0.0);
    let flags = [
        ("f c", 0.0, 0.0), ("f r t", 52.5, -34.0), ("f g r b", 52.5, 7.01), ("g r", 52.5, 0.0), ("f p r c", 36.0, 0.0),
        ("f t r 10", 10.0, -39.0), ("f t 0", 0.0, -39.0), ("f r 0", 57.5, 0.0), ("f b r 30", 30.0, 39.0),
    ];
    let objs = objects(&sees[0]);
    for (name, x, y) in flags {
        let rel = Vec2::new(x, y) - me;
        let dir = rel.angle().to_degrees();
        let found = objs.iter().find(|(n, _)| n == name);
        if dir.abs() < 60.0 {
            let (_, v) = found.unwrap_or_else(|| panic!("{name} is in the 120-degree cone: {}", sees[0]));
            assert!((v[0] - expected_distance(rel.norm(), 0.01)).abs() < 1e-6, "{name}: {v:?} vs {}", rel.norm());
            assert_eq!(v[1], dir.round_ties_even(), "{name}");
            assert!(v[0] > rel.norm() * 0.99 - 0.05 && v[0] < rel.norm() * 1.01 + 0.05);
        } else {
            assert!(found.is_none(), "{name} at {dir} deg is outside the cone");
        }
    }
    assert!(!objs.iter().any(|(n, _)| n.starts_with("f l") || n == "g l"), "nothing behind the player");
    let (_, ball) = objs.iter().find(|(n, _)| n == "b").expect("the ball at the centre spot");
    assert!((ball[0] - expected_distance(10.0, 0.1)).abs() < 1e-6 && ball[1] == 0.0, "{ball:?}");
    let (_, line) = objs.iter().find(|(n, _)| n == "l r").expect("the right goal line straight ahead");
    assert!((line[0] - expected_distance(62.5, 0.01)).abs() < 1e-6 && line[1] == 90.0, "{line:?}");
    assert_eq!(objs.iter().filter(|(n, _)| n.starts_with("l ")).count(), 1, "one line inside the pitch");
}
