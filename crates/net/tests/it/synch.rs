//! Synch mode: sense_body, (think), (done), the referee's play modes, fullstate.

use crate::harness::{logged_auto_config, synch_config, Client, Running};
use goalmine_net::server::ServeConfig;

/// One synch cycle of a client: everything up to `(think)`, then the reply and `(done)`.
pub fn cycle(c: &Client, commands: &str) -> Vec<String> {
    let mut got = Vec::new();
    loop {
        let m = c.recv();
        if m == "(think)" {
            break;
        }
        got.push(m);
    }
    c.send(&format!("{commands}(done)"));
    got
}

#[test]
fn synch_cycles_kick_off_and_hear_the_referee() {
    let config = ServeConfig { auto: true, kick_off_wait: Some(2), players_expected: 1, ..synch_config() };
    let server = Running::start(config);
    let mut c = Client::new(server.ports.player);
    assert_eq!(c.init("(init A (version 19))"), "(init l 1 before_kick_off)");
    let mut heard = Vec::new();
    let mut times = Vec::new();
    for k in 0..8 {
        let msgs = cycle(&c, if k == 0 { "(move -10 0)" } else { "(dash 50)" });
        for m in &msgs {
            if let Some(rest) = m.strip_prefix("(sense_body ") {
                times.push(rest.split(' ').next().unwrap().parse::<u32>().unwrap());
            }
            if m.starts_with("(hear ") {
                heard.push(m.clone());
            }
        }
    }
    assert!(heard.contains(&"(hear 0 referee kick_off_l)".to_string()), "{heard:?}");
    assert_eq!(times.first(), Some(&0));
    assert!(times.windows(2).all(|w| w[1] >= w[0]) && *times.last().unwrap() >= 4, "{times:?}");
    let report = server.stop();
    assert!(report.steps >= 7 && report.missed_cycles == 0, "{report:?}");
}

#[test]
fn auto_mode_plays_both_halves_writes_the_logs_and_quits() {
    let (config, dir) = logged_auto_config("auto", 2, 2, 2);
    let config = ServeConfig { fullstate: [true, false], ..config };
    let server = Running::start(config);
    let mut a = Client::new(server.ports.player);
    let mut b = Client::new(server.ports.player);
    assert_eq!(a.init("(init Alpha (version 19))"), "(init l 1 before_kick_off)");
    assert_eq!(b.init("(init Beta (version 19) (goalie))"), "(init r 1 before_kick_off)");
    let mut fullstates = 0;
    let mut heard = Vec::new();
    // Both answer every think until the server has gone.
    'outer: loop {
        for (c, cmd) in [(&a, "(dash 80)"), (&b, "(turn 10)")] {
            let mut msgs = Vec::new();
            loop {
                match c.recv_from() {
                    Some((m, _)) if m == "(think)" => break,
                    Some((m, _)) => msgs.push(m),
                    None => {
                        heard.extend(msgs.into_iter().filter(|m| m.starts_with("(hear")));
                        break 'outer;
                    }
                }
            }
            fullstates += msgs.iter().filter(|m| m.starts_with("(fullstate")).count() * usize::from(std::ptr::eq(c, &a));
            assert!(std::ptr::eq(c, &a) || msgs.iter().all(|m| !m.starts_with("(fullstate")), "no fullstate for the right side");
            heard.extend(msgs.into_iter().filter(|m| m.starts_with("(hear")));
            c.send(&format!("{cmd}(done)"));
        }
    }
    let report = server.join();
    assert!(report.finished && report.cycles == 40, "{report:?}");
    assert!(fullstates > 40);
    for h in ["(hear 0 referee kick_off_l)", "(hear 20 referee half_time)", "(hear 20 referee kick_off_r)", "(hear 40 referee time_up)"] {
        assert!(heard.iter().any(|m| m == h), "{h} in {heard:?}");
    }
    let files = report.log.expect("logs");
    assert!(std::fs::read(&files.rcg).unwrap().starts_with(b"ULG6\n"), "the game log is v6, as rcssserver 19's");
    let rcg = goalmine_log::read_rcg(&files.rcg).expect("the rcg reads back");
    assert_eq!(rcg.frames.last().map(|f| f.time), Some(40));
    assert!(rcg.frames.iter().all(|f| f.players.iter().filter(|p| p.is_enabled()).all(|p| p.focus.is_some())), "with focus points");
    let rcl = goalmine_log::read_rcl(files.rcl.as_ref().unwrap()).expect("the rcl reads back");
    let calls: Vec<&str> = rcl.referee_calls().map(|(_, _, m)| m).collect();
    assert_eq!(calls.first(), Some(&"kick_off_l"));
    assert!(rcl.entries.iter().any(|e| e.body_command().is_some_and(|(team, unum, _)| team == "Alpha" && unum == 1)));
    let _ = std::fs::remove_dir_all(&dir);
}

/// As rcssserver 19 by default (`nr_extra_halfs` 2, `penalty_shoot_outs` 1,
/// which server_param reports): a match level after normal time goes to two
/// extra halves, then to a penalty shoot-out, each announced to the players.
/// The extra halves and the shoot-out are shortened here (extra_half_time
/// 1 s, no sudden-death kicks, shorter waits).
#[test]
fn a_level_match_goes_to_extra_time_then_penalties_as_on_rcssserver() {
    let (config, dir) = logged_auto_config("extra", 2, 1, 2);
    let mut profile = ServeConfig::default().profile;
    assert_eq!((profile.server.nr_extra_halfs, profile.server.penalty_shoot_outs), (2, true));
    let sp = &mut profile.server;
    (sp.extra_half_time, sp.pen_nr_kicks, sp.pen_max_extra_kicks, sp.pen_setup_wait) = (1, 2, 0, 5);
    let server = Running::start(ServeConfig { profile, ..config });
    let mut a = Client::new(server.ports.player);
    let mut b = Client::new(server.ports.player);
    assert_eq!(a.init("(init Alpha (version 19) (goalie))"), "(init l 1 before_kick_off)");
    let param = a.recv();
    assert!(param.contains("(nr_extra_halfs 2)") && param.contains("(penalty_shoot_outs 1)"), "{param}");
    assert_eq!(b.init("(init Beta (version 19) (goalie))"), "(init r 1 before_kick_off)");
    let mut heard = Vec::new();
    'outer: loop {
        for c in [&a, &b] {
            loop {
                match c.recv_from() {
                    Some((m, _)) if m == "(think)" => break,
                    Some((m, _)) if m.starts_with("(hear") && std::ptr::eq(c, &a) => heard.push(m),
                    Some(_) => {}
                    None => break 'outer,
                }
            }
            c.send("(done)");
        }
    }
    let report = server.join();
    assert!(report.finished, "{report:?}");
    let calls: Vec<&str> = heard.iter().filter_map(|m| m.split(" referee ").nth(1)).map(|m| m.trim_end_matches(')')).collect();
    let at = |call: &str| heard.iter().find(|m| m.ends_with(&format!(" referee {call})"))).map(|m| m.split(' ').nth(1).unwrap().to_string());
    // Normal time 2 x 10 cycles, extra time 2 x 10 (kick-offs alternate), then the shoot-out.
    assert_eq!(at("time_extended").as_deref(), Some("20"), "{calls:?}");
    assert_eq!(calls.iter().filter(|c| c.starts_with("kick_off_")).count(), 4, "{calls:?}");
    assert!(calls.iter().any(|c| c.starts_with("penalty_onfield_")), "{calls:?}");
    assert!(calls.iter().any(|c| c.starts_with("penalty_setup_")), "{calls:?}");
    for side in ["l", "r"] {
        let misses = calls.iter().filter(|c| **c == format!("penalty_miss_{side}")).count();
        assert!(misses >= 2, "pen_nr_kicks kicks each at least, none taken: {calls:?}");
    }
    assert!(calls.contains(&"penalty_draw") && calls.last() == Some(&"time_over"), "{calls:?}");
    let _ = std::fs::remove_dir_all(&dir);
}
