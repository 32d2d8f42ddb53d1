//! The first kick-off as rcssserver 19 plays it (observed with helios-base
//! on the real server): automatic player types, announced before the call.

use crate::harness::{logged_auto_config, synch_config, Client, Running};
use crate::synch::cycle;
use goalmine_net::server::ServeConfig;

#[test]
fn first_kick_off_gives_distinct_types_goalie_first_and_announces_them_before_the_call() {
    let config = ServeConfig { auto: true, kick_off_wait: Some(2), players_expected: 3, ..synch_config() };
    let server = Running::start(config);
    let mut field = Client::new(server.ports.player);
    assert_eq!(field.init("(init A (version 18))"), "(init l 1 before_kick_off)");
    let mut keeper = Client::new(server.ports.player);
    assert_eq!(keeper.init("(init A (version 18) (goalie))"), "(init l 2 before_kick_off)");
    let mut opponent = Client::new(server.ports.player);
    assert_eq!(opponent.init("(init B (version 18))"), "(init r 1 before_kick_off)");
    let mut seen: [Vec<String>; 3] = Default::default();
    for _ in 0..12 {
        for (k, c) in [&field, &keeper, &opponent].into_iter().enumerate() {
            seen[k].extend(cycle(c, "").into_iter().filter(|m| m.starts_with("(change_player_type") || m.starts_with("(hear 0 referee")));
        }
    }
    server.stop();
    // The goalie is served first and keeps type 0; the next player gets the
    // lowest free type, 1. Team B's only player takes type 0: no change.
    let kick_off = "(hear 0 referee kick_off_l)".to_string();
    assert_eq!(seen[0], ["(change_player_type 1 1)".to_string(), kick_off.clone()]);
    assert_eq!(seen[1], ["(change_player_type 1 1)".to_string(), kick_off.clone()]);
    assert_eq!(seen[2], ["(change_player_type 1)".to_string(), kick_off]);
}

/// rcssserver's rcl stamps the steps before kick-off as stoppage: the real
/// match's log has `0,11 Recv HEL_A_1: (turn 0)...`, `0,12 ...`, one a step,
/// then `0,139 (referee kick_off_l)`; after half time `300,1`, `300,2`, ...
#[test]
fn the_rcl_counts_steps_before_kick_off_as_stoppage() {
    let (config, dir) = logged_auto_config("bko", 1, 1, 4);
    let server = Running::start(config);
    let mut c = Client::new(server.ports.player);
    assert_eq!(c.init("(init A (version 18))"), "(init l 1 before_kick_off)");
    'outer: loop {
        loop {
            match c.recv_from() {
                Some((m, _)) if m == "(think)" => break,
                Some(_) => {}
                None => break 'outer,
            }
        }
        c.send("(turn 1)(done)");
    }
    let report = server.join();
    let files = report.log.expect("logs");
    // As the real rcg: no show for the step that ended before_kick_off; the
    // first is `(show 1` in kick_off_l (the real match: `(playmode 1 kick_off_l)`).
    let rcg = goalmine_log::read_rcg(&files.rcg).expect("the rcg reads back");
    assert_eq!(rcg.frames.first().map(|f| (f.time, f.play_mode)), Some((1, goalmine_core::PlayMode::KickOffL)));
    assert!(!rcg.frames.iter().any(|f| f.time == 10 && f.stoppage > 0 && f.play_mode == goalmine_core::PlayMode::KickOffR));
    let rcl = goalmine_log::read_rcl(files.rcl.as_ref().unwrap()).expect("the rcl reads back");
    let _ = std::fs::remove_dir_all(&dir);
    let turns: Vec<(u32, Option<u32>)> = rcl.entries.iter().filter(|e| e.body_command().is_some()).map(|e| (e.time, e.stoppage)).collect();
    let first_half: Vec<u32> = turns.iter().filter(|(t, _)| *t == 0).map(|(_, s)| s.unwrap()).collect();
    assert!(first_half.len() >= 3 && first_half.windows(2).all(|w| w[1] == w[0] + 1), "{turns:?}");
    let second: Vec<u32> = turns.iter().filter(|(t, _)| *t == 10).map(|(_, s)| s.unwrap()).collect();
    assert!(second.len() >= 3 && second.windows(2).all(|w| w[1] == w[0] + 1), "{turns:?}");
    let kick_offs: Vec<(u32, u32)> =
        rcl.referee_calls().filter(|(_, _, m)| m.starts_with("kick_off")).map(|(t, s, _)| (t, s.unwrap_or(0))).collect();
    assert!(kick_offs.len() == 2 && kick_offs.iter().all(|&(_, s)| s >= 4), "{kick_offs:?}");
}
