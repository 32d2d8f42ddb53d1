//! Frames -> write (v4/v5/v6) -> read gives the same frames to printed precision.

use crate::common::rcg;
use goalmine_core::{Counters, Frame, PlayMode, PlayerId, Side, Vec2};
use goalmine_log::{Header, Rcg, RcgWriter, ReadOptions, TeamRecord, WriteVersion};

fn frames() -> Vec<Frame> {
    let mut out = Vec::new();
    let modes = [PlayMode::KickOffL, PlayMode::PlayOn, PlayMode::PlayOn, PlayMode::GoalL, PlayMode::GoalL, PlayMode::KickOffR];
    let times = [1, 2, 3, 4, 4, 5];
    for (k, (&m, &t)) in modes.iter().zip(&times).enumerate() {
        let mut f = Frame::empty();
        f.time = t;
        f.stoppage = if k == 4 { 1 } else { 0 };
        f.play_mode = m;
        f.score = if k >= 3 { [1, 0] } else { [0, 0] };
        f.ball.pos = Vec2::new(-0.0001 * k as f64 + 12.3456, -33.9999);
        f.ball.vel = Vec2::new(2.1375, -0.0);
        for (i, p) in f.players.iter_mut().enumerate() {
            if i == 5 {
                p.pos = Vec2::new(-30.0, -37.0);
                continue;
            }
            p.state = if i == 0 { 0x9 } else if i == 3 && k == 2 { 0x20001 } else { 0x1 };
            p.player_type = (i % 18) as u16;
            p.pos = Vec2::new(-52.5 + i as f64 * 4.1234, 7.0001 * (k as f64 - 2.0));
            p.vel = Vec2::new(0.0367, -0.0201);
            p.body = -179.999 + i as f64;
            p.neck = 90.0 - i as f64;
            p.point_to = (i == 9).then(|| Vec2::new(35.9456, -4.9738));
            p.attention = (i % 2 == 0).then_some(PlayerId { side: Side::Right, unum: 3 });
            p.view_width = 120.0;
            p.stamina = 7750.22;
            p.effort = 0.971129;
            p.recovery = 1.0;
            p.capacity = Some(117348.0);
            p.focus = Some((0.0, 0.0));
            p.counters = Counters::from_slice(&[3, 186, 493, 0, 1, 683, 25, 69, 1, 10, 140, 4]);
        }
        out.push(f);
    }
    out
}

fn write(frames: &[Frame], v: WriteVersion) -> Vec<u8> {
    let mut w = RcgWriter::new(Vec::new(), v);
    w.write_header(&Header::default()).unwrap();
    w.set_team_names([Some("HELIOS_A".into()), None]);
    for f in frames {
        w.write_frame(f).unwrap();
    }
    w.finish(Some("202612131916")).unwrap()
}

#[test]
fn v5_v6_v4_round_trip() {
    let fs = frames();
    for v in [WriteVersion::V5, WriteVersion::V6, WriteVersion::V4] {
        let bytes = write(&fs, v);
        let r = Rcg::from_bytes(&bytes, ReadOptions::default()).unwrap();
        assert!(r.warnings.is_empty());
        let mut want = fs.clone();
        for f in &mut want {
            for p in &mut f.players {
                if v == WriteVersion::V4 {
                    p.capacity = None;
                }
                if v != WriteVersion::V6 {
                    p.focus = None;
                    p.counters.change_focus = 0;
                }
                if p.state == 0 {
                    // written as the disconnected defaults it has
                }
            }
        }
        for (a, b) in r.frames.iter().zip(&want) {
            assert_eq!((a.time, a.stoppage, a.play_mode, a.score), (b.time, b.stoppage, b.play_mode, b.score));
            for (p, q) in a.players.iter().zip(&b.players) {
                assert!((p.pos.x - q.pos.x).abs() < 5e-5 && (p.pos.y - q.pos.y).abs() < 5e-5, "{v:?} at {}", b.time);
                assert!((p.body - q.body).abs() < 5e-4 && (p.neck - q.neck).abs() < 5e-4);
                assert_eq!((p.state, p.player_type, p.point_to, p.attention, p.counters), (q.state, q.player_type, q.point_to, q.attention, q.counters));
                assert_eq!((p.stamina, p.effort), (q.stamina, q.effort));
                if q.state != 0 {
                    assert_eq!((p.capacity, p.focus), (q.capacity, q.focus));
                }
            }
        }
        // Writing what was read gives the same bytes (idempotent to printed precision).
        assert_eq!(write(&r.frames, v), bytes);
        assert_eq!(r.frames.len(), want.len());
        let text = String::from_utf8(bytes).unwrap();
        assert!(text.contains("(playmode 1 kick_off_l)\n(team 1 HELIOS_A null 0 0)\n(show 1 "), "{v:?}");
        assert!(text.contains("(playmode 4 goal_l)\n(team 4 HELIOS_A null 1 0)\n(show 4 "));
        assert!(text.ends_with("(msg 5 1 \"(result 202612131916 HELIOS_A_1-vs-null_0)\")\n(team 5 HELIOS_A null 1 0)\n"));
        assert!(text.contains(" 0x20001 ") && text.contains("((l 6) 0 0 -30 -37 0 0 0 0 (v h 90)"));
        assert_eq!(r.frames[4].stoppage, 1);
    }
}

#[test]
fn real_v6_rewrites_identically() {
    // Parse a real ULG6, write it back as v6: every show line is byte-identical.
    let Some(r) = rcg("rcssserver-19/20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4.rcg.gz") else { return };
    let mut w = RcgWriter::new(Vec::new(), WriteVersion::V6);
    w.write_header(&r.header).unwrap();
    let mut teams = r.team_changes.iter().peekable();
    for f in &r.frames {
        while let Some(t) = teams.peek() {
            if t.time <= f.time && t.score == f.score {
                let t: &TeamRecord = teams.next().unwrap();
                if t.time == f.time { w.write_team(t).unwrap(); }
            } else {
                break;
            }
        }
        w.write_frame(f).unwrap();
    }
    let out = String::from_utf8(w.into_inner().unwrap()).unwrap();
    let dir = crate::common::real_logs().unwrap();
    let mut orig = String::new();
    use std::io::Read;
    flate2::read::GzDecoder::new(std::fs::File::open(dir.join("rcssserver-19/20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4.rcg.gz")).unwrap()).read_to_string(&mut orig).unwrap();
    let a: Vec<&str> = orig.lines().filter(|l| l.starts_with("(show")).collect();
    let b: Vec<&str> = out.lines().filter(|l| l.starts_with("(show")).collect();
    assert_eq!(a.len(), b.len());
    let diff = a.iter().zip(&b).filter(|(x, y)| x != y).count();
    if diff > 0 {
        let (x, y) = a.iter().zip(&b).find(|(x, y)| x != y).unwrap();
        panic!("{diff} show lines differ, first:\n{x}\n{y}");
    }
}
