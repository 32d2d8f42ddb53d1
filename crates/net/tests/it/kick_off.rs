//! The first kick-off as rcssserver 19 plays it (observed with helios-base
//! on the real server): automatic player types, announced before the call.

use crate::harness::{synch_config, Client, Running};
use goalmine_net::server::ServeConfig;

/// Reads until `(think)`, answers `(done)`; returns what came.
fn cycle(c: &Client) -> Vec<String> {
    let mut got = Vec::new();
    loop {
        let m = c.recv();
        if m == "(think)" {
            break;
        }
        got.push(m);
    }
    c.send("(done)");
    got
}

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
            seen[k].extend(cycle(c).into_iter().filter(|m| m.starts_with("(change_player_type") || m.starts_with("(hear 0 referee")));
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
