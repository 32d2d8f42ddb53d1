//! Bad input: each gets rcssserver's reply or behaviour, and the server keeps running.

use crate::harness::{synch_config, Client, Running};
use goalmine_net::server::ServeConfig;
use std::time::Duration;

#[test]
fn garbage_and_oversized_datagrams_get_errors_and_the_server_goes_on() {
    let server = Running::start(ServeConfig::loopback());
    let port = server.ports.player;
    let c = Client::new(port);
    for junk in [&b"\xff\xfe\x00garbage"[..], b"", b"((((((", b"(init", &[0u8; 3][..]] {
        c.send_raw(junk);
        assert_eq!(c.recv(), "(error unknown_command)", "{junk:?}");
    }
    let mut big = b"(init ".to_vec();
    big.resize(20_000, b'x');
    c.send_raw(&big);
    assert_eq!(c.recv(), "(error illegal_teamname_or_too_long_teamname)");
    let mut p = Client::new(port);
    assert_eq!(p.init("(init A (version 19))"), "(init l 1 before_kick_off)");
    p.drain(Duration::from_millis(100));
    let mut huge = b"(dash 10)(say \"".to_vec();
    huge.resize(30_000, b'a');
    p.send_raw(&huge);
    assert_eq!(p.recv_until("(error", Duration::from_secs(2)).unwrap(), "(error illegal_command_form)");
    for bad in ["(flyaway)", "(dash)", "(dash 1.)", "(dash nan)", "(turn 10", "(change_view huge)", "(kick 10 20 30)", "dash 10"] {
        p.send(bad);
        assert_eq!(p.recv_until("(error", Duration::from_secs(2)).unwrap(), "(error illegal_command_form)", "{bad}");
    }
    p.send("(score)");
    assert_eq!(p.recv_until("(score", Duration::from_secs(2)).unwrap(), "(score 0 0 0)", "still served");
    server.stop();
}

#[test]
fn a_client_that_vanishes_mid_match_is_taken_off_and_the_match_goes_on() {
    let config = ServeConfig { auto: true, kick_off_wait: Some(1), players_expected: 2, fullstate: [true, true], ..synch_config() };
    let server = Running::start(config);
    let mut stays = Client::new(server.ports.player);
    let mut leaves = Client::new(server.ports.player);
    assert_eq!(stays.init("(init A (version 19))"), "(init l 1 before_kick_off)");
    assert_eq!(leaves.init("(init B (version 19))"), "(init r 1 before_kick_off)");
    let answer = |c: &Client| -> Vec<String> {
        let mut got = Vec::new();
        loop {
            let m = c.recv();
            if m == "(think)" {
                c.send("(dash 30)(done)");
                return got;
            }
            got.push(m);
        }
    };
    for _ in 0..5 {
        answer(&stays);
        answer(&leaves);
    }
    drop(leaves);
    let mut last = Vec::new();
    for _ in 0..20 {
        last = answer(&stays);
    }
    let fs = last.iter().find(|m| m.starts_with("(fullstate")).expect("a fullstate");
    assert!(fs.contains("((p l 1 ") && !fs.contains("((p r 1 "), "the vanished player is off the pitch: {fs}");
    let report = server.stop();
    assert!(report.missed_cycles <= 1, "{report:?}");
}
