//! Golden checks on every real log in shared/data/real-logs.

use crate::common::{rcg, rcl, RCGS};
use goalmine_core::state;
use goalmine_log::{align::rcg_kicks, align_kicks, Format};

#[test]
fn show_counts_and_scores() {
    for &(rel, shows, score) in RCGS {
        let Some(r) = rcg(rel) else { return };
        assert_eq!(r.frames.len(), shows, "{rel}: show count");
        if shows == 0 {
            assert!(r.team_changes.is_empty() || r.final_score() == Some([0, 0]), "{rel}");
            continue;
        }
        let goals = r.goals_from_playmodes();
        let last = r.final_score().expect("a team line");
        assert_eq!(last, goals, "{rel}: final team line vs goal play modes");
        if !rel.contains("incomplete") {
            assert_eq!(last, score, "{rel}: score in the file name");
        }
        // Every frame carries the score of the team lines before it.
        assert_eq!(r.frames.last().unwrap().score, *r.team_changes.iter().rev().find(|t| t.time <= r.frames.last().unwrap().time).map(|t| &t.score).unwrap(), "{rel}");
    }
}

#[test]
fn formats_detected() {
    let cases = [
        ("rcssserver-19/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz", Format::V6),
        ("rcssserver-19/20261213192515-HELIOS_A_4-vs-HELIOS_B_3.rcg.gz", Format::V5),
        ("rcssserver-19/20261213193640-HELIOS_A_1-vs-HELIOS_B_4.rcg.gz", Format::Json),
        ("librcsc-converted/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.v3.rcg.gz", Format::V3),
        ("librcsc-converted/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.v4.rcg.gz", Format::V4),
    ];
    for (rel, f) in cases {
        let Some(r) = rcg(rel) else { return };
        assert_eq!(r.format, f, "{rel}");
        assert_eq!(r.header.player_types.len(), 18, "{rel}");
        // v3 stores parameters as value x 65536.
        let tol = if f == Format::V3 { 1e-4 } else { 0.0 };
        assert!((r.header.server.player_decay - 0.4).abs() <= tol, "{rel}");
        assert!((r.header.server.goal_width - 14.02).abs() <= tol, "{rel}");
        if f != Format::V3 {
            assert_eq!(r.header.server.ball_decay, 0.94, "{rel}");
        }
    }
}

#[test]
fn penalty_shootout_score() {
    let Some(r) = rcg("rcssserver-19/20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4.rcg.gz") else { return };
    let t = r.team_changes.last().unwrap();
    assert_eq!(t.penalty, Some([2, 2, 4, 0]));
    assert_eq!(goalmine_log::name::score_part(t), "HELIOS_A_1_2-vs-HELIOS_B_1_4");
    assert_eq!(r.frames.last().unwrap().penalty_score, Some([2, 4]));
}

#[test]
fn json_stoppage_matches_counted_stoppage() {
    // JSON records `stime`; text logs do not and we count repeats. Both must agree.
    let Some(r) = rcg("rcssserver-19/20261213193640-HELIOS_A_1-vs-HELIOS_B_4.rcg.gz") else { return };
    let mut last = None;
    let mut n = 0;
    for f in &r.frames {
        n = if last == Some(f.time) { n + 1 } else { 0 };
        last = Some(f.time);
        assert_eq!(f.stoppage, n, "cycle {}", f.time);
    }
    assert!(r.frames.iter().any(|f| f.stoppage > 40));
}

const PAIRS: &[(&str, &str)] = &[
    ("rcssserver-19/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz", "rcssserver-19/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcl.gz"),
    ("rcssserver-19/20261213192515-HELIOS_A_4-vs-HELIOS_B_3.rcg.gz", "rcssserver-19/20261213192515-HELIOS_A_4-vs-HELIOS_B_3.rcl.gz"),
    ("rcssserver-19/20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4.rcg.gz", "rcssserver-19/20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4.rcl.gz"),
    ("rcssserver-19/20261213193738-HELIOS_A_7-vs-HELIOS_B_1.rcg.gz", "rcssserver-19/20261213193738-HELIOS_A_7-vs-HELIOS_B_1.rcl.gz"),
    ("robocup-2018/20180611163218-HELIOS2017_0-vs-HillStone_0.rcg.gz", "robocup-2018/20180611163218-HELIOS2017_0-vs-HillStone_0.rcl.gz"),
    ("robocup-2018/20180626110758-Alice_0-vs-HELIOS2017_0.rcg.gz", "robocup-2018/20180626110758-Alice_0-vs-HELIOS2017_0.rcl.gz"),
    ("robocup-2018/20180629131934-Alice_0-vs-HELIOS2017_0.rcg.gz", "robocup-2018/20180629131934-Alice_0-vs-HELIOS2017_0.rcl.gz"),
    ("robocup-2018/20180710133049-Ri-one2017_0-vs-Oxsy_0.rcg.gz", "robocup-2018/20180710133049-Ri-one2017_0-vs-Oxsy_0.rcl.gz"),
    ("robocup-2018/20180720152819-Oxsy_0-vs-HELIOS2017_0.rcg.gz", "robocup-2018/20180720152819-Oxsy_0-vs-HELIOS2017_0.rcl.gz"),
    ("robocup-2018/20220510175848-insiraNome_0-vs-insiraOutroNome_0.rcg", "robocup-2018/20220510175848-insiraNome_0-vs-insiraOutroNome_0.rcl"),
];

#[test]
fn kicks_agree_with_rcl() {
    for &(g, l) in PAIRS {
        let (Some(r), Some(c)) = (rcg(g), rcl(l)) else { return };
        let kicks = rcg_kicks(&r);
        let m = align_kicks(&r, &c);
        let matched = m.iter().filter(|k| k.rcl_index.is_some()).count();
        let cmds: usize = goalmine_log::align::rcl_kicks(&r, &c).values().map(|v| v.len()).sum();
        let faults: usize = r.frames.iter().flat_map(|f| f.players.iter()).filter(|p| p.has(state::KICK) && p.has(state::KICK_FAULT)).count();
        // Every KICK flag (success or fault) comes from a kick command the rcl holds.
        assert!(matched + faults <= cmds, "{g}: {matched} kicks + {faults} faults from {cmds} commands");
        assert_eq!(matched, kicks.len(), "{g}: every successful rcg kick has its rcl command");
        for k in &m {
            let ct = k.command_time.unwrap();
            assert!(ct + 1 == k.show_time || ct == k.show_time, "{g}: kick at {} from command at {ct}", k.show_time);
        }
    }
}

/// v3, v4 and v6 of match 20261213191635 give the same frames, to the
/// precision each format keeps (v3: value x 65536, no tackle counter, no
/// capacity, no focus, 16 state bits; v4: no capacity, no change_focus).
#[test]
fn v3_v4_v6_same_frames() {
    let (Some(v6), Some(v4), Some(v3)) = (
        rcg("rcssserver-19/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz"),
        rcg("librcsc-converted/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.v4.rcg.gz"),
        rcg("librcsc-converted/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.v3.rcg.gz"),
    ) else {
        return;
    };
    assert_eq!(v6.frames.len(), v4.frames.len());
    assert_eq!(v6.frames.len(), v3.frames.len());
    // librcsc's converter stamps v4 playmode lines with the previous show's
    // cycle (e.g. `(playmode 0 kick_off_l)`), so compare the mode sequence;
    // the per-frame play modes below must still agree exactly.
    let modes = |r: &goalmine_log::Rcg| r.playmodes.iter().map(|p| p.1).collect::<Vec<_>>();
    assert_eq!(modes(&v6), modes(&v4));
    assert_eq!(v6.playmodes.iter().map(|p| p.1).collect::<Vec<_>>(), v3.playmodes.iter().map(|p| p.1).collect::<Vec<_>>());
    let close = |a: f64, b: f64, tol: f64| (a - b).abs() <= tol;
    for ((a, b), c) in v6.frames.iter().zip(&v4.frames).zip(&v3.frames) {
        assert_eq!((a.time, a.stoppage, a.play_mode, a.score), (b.time, b.stoppage, b.play_mode, b.score));
        assert_eq!((a.time, a.stoppage, a.play_mode, a.score), (c.time, c.stoppage, c.play_mode, c.score));
        assert!(close(a.ball.pos.x, c.ball.pos.x, 1e-4) && close(a.ball.pos.y, c.ball.pos.y, 1e-4), "ball at {}", a.time);
        assert!(close(a.ball.vel.x, c.ball.vel.x, 1e-4), "ball vx at {}", a.time);
        // librcsc's v3 serializer writes the ball's vx into the vy slot too
        // (checked on the raw bytes): the file has vy == vx, so vy is not compared.
        assert_eq!(c.ball.vel.x, c.ball.vel.y);
        for ((p, q), r) in a.players.iter().zip(&b.players).zip(&c.players) {
            assert_eq!((p.state, p.player_type, p.pos, p.vel, p.body, p.neck), (q.state, q.player_type, q.pos, q.vel, q.body, q.neck), "v4 at {}", a.time);
            assert_eq!((p.stamina, p.effort, p.recovery, p.attention), (q.stamina, q.effort, q.recovery, q.attention));
            let mut cq = q.counters;
            cq.change_focus = p.counters.change_focus;
            assert_eq!(p.counters, cq);
            assert_eq!(p.state & 0xffff, r.state, "v3 state at {}", a.time);
            assert_eq!(p.player_type, r.player_type);
            assert!(close(p.pos.x, r.pos.x, 1e-4) && close(p.pos.y, r.pos.y, 1e-4), "v3 pos at {}", a.time);
            assert!(close(p.vel.x, r.vel.x, 1e-4) && close(p.stamina, r.stamina, 1e-2));
            let dang = goalmine_core::normalize_deg(p.body - r.body).abs();
            assert!(dang <= 2e-3, "v3 body {} vs {} at {}", p.body, r.body, a.time);
            assert!((p.neck - r.neck).abs() <= 2e-3, "v3 neck {} vs {} at {}", p.neck, r.neck, a.time);
            assert!((p.view_width - r.view_width).abs() <= 1e-2, "v3 view width {} vs {}", p.view_width, r.view_width);
            let k = |x: &goalmine_core::Counters| (x.kick, x.dash, x.turn, x.say, x.turn_neck, x.catch, x.moves, x.change_view);
            assert_eq!(k(&p.counters), k(&r.counters), "v3 counters at {}", a.time);
        }
    }
    // v3 player types decode to the text values.
    for (t6, t3) in v6.header.player_types.iter().zip(&v3.header.player_types) {
        assert_eq!(t6.id, t3.id);
        assert!(close(t6.player_decay, t3.player_decay, 1e-4) && close(t6.kickable_margin, t3.kickable_margin, 1e-4));
        assert!(close(t6.effort_min, t3.effort_min, 1e-4) && close(t6.inertia_moment, t3.inertia_moment, 1e-4));
    }
}
