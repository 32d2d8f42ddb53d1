//! The init handshake and its errors, as rcssserver 19 answers them.

use crate::harness::{Client, Running};
use goalmine_net::server::ServeConfig;
use std::time::Duration;

#[test]
fn v19_init_gets_the_reply_sequence_from_its_own_port() {
    let server = Running::start(ServeConfig::loopback());
    let mut c = Client::new(server.ports.player);
    let reply = c.init("(init TeamA (version 19) (goalie))");
    assert_eq!(reply, "(init l 1 before_kick_off)");
    assert_ne!(c.server, server.ports.player, "the reply comes from the client's own socket");
    let sp = c.recv();
    assert!(sp.starts_with("(server_param (audio_cut_dist 50)(auto_mode 0)(back_dash_rate 0.7)"), "{sp}");
    assert_eq!(sp.matches(")(").count() + 1, 200);
    let pp = c.recv();
    assert!(pp.starts_with("(player_param (allow_mult_default_type 0)"), "{pp}");
    for id in 0..18 {
        let t = c.recv();
        assert!(t.starts_with(&format!("(player_type (id {id})(player_speed_max ")), "{t}");
        assert!(t.ends_with("(land_focus_dist_noise_rate 0.00125))"));
    }
    assert_eq!(c.recv(), "(ok synch_see)");
    // A second player of the same team gets number 2; another team the right side.
    let mut c2 = Client::new(server.ports.player);
    assert_eq!(c2.init("(init TeamA (version 19))"), "(init l 2 before_kick_off)");
    let mut c3 = Client::new(server.ports.player);
    assert_eq!(c3.init("(init TeamB (version 15))"), "(init r 1 before_kick_off)");
    let types: Vec<String> = c3.drain(Duration::from_millis(200));
    assert!(types.iter().all(|m| m != "(ok synch_see)"), "v15 is not switched to synch see");
    let t0 = types.iter().find(|m| m.starts_with("(player_type (id 0)")).unwrap();
    assert!(t0.ends_with("(catchable_area_l_stretch 1))"), "v15 gets the v14 field list: {t0}");
    server.stop();
}

#[test]
fn init_errors_come_from_the_well_known_port() {
    let server = Running::start(ServeConfig::loopback());
    let port = server.ports.player;
    let expect = |text: &str, reply: &str| {
        let mut c = Client::new(port);
        assert_eq!(c.init(text), reply, "{text}");
        assert_eq!(c.server, port);
    };
    expect("(init)", "(error unknown_command)");
    expect("(dash 100)", "(error unknown_command)");
    expect("(init (version 19))", "(error illegal_teamname)");
    expect("(init Team!A (version 19))", "(error illegal_teamname_or_too_long_teamname)");
    expect("(init ABCDEFGHIJKLMNOP (version 19))", "(error illegal_teamname_or_too_long_teamname)");
    expect("(init A (goalee))", "(error illegal_command_form)");
    // The name is claimed even though the version is refused.
    expect("(init A (version 20))", "(error no_more_player_or_goalie_or_illegal_client_version)");
    let mut right = Client::new(port);
    assert_eq!(right.init("(init B (version 19))"), "(init r 1 before_kick_off)");
    expect("(init C (version 19))", "(error no_more_team)");
    expect("(reconnect C 1)", "(error no_such_team_or_player)");
    let mut keep = Vec::new();
    let mut goalie = Client::new(port);
    assert_eq!(goalie.init("(init A (version 19) (goalie))"), "(init l 1 before_kick_off)");
    expect("(init A (version 19) (goalie))", "(error no_more_player_or_goalie_or_illegal_client_version)");
    for unum in 2..=11 {
        let mut c = Client::new(port);
        assert_eq!(c.init("(init A (version 19))"), format!("(init l {unum} before_kick_off)"));
        keep.push(c);
    }
    expect("(init A (version 19))", "(error no_more_player_or_goalie_or_illegal_client_version)");
    server.stop();
}

#[test]
fn player_messages_on_the_players_own_socket() {
    let server = Running::start(ServeConfig::loopback());
    let mut c = Client::new(server.ports.player);
    c.init("(init A (version 19))");
    c.drain(Duration::from_millis(100));
    c.send("(score)");
    assert_eq!(c.recv_until("(score", Duration::from_secs(2)).unwrap(), "(score 0 0 0)");
    c.send("(turn 30)(bar)(dash 10)");
    assert_eq!(c.recv_until("(error", Duration::from_secs(2)).unwrap(), "(error illegal_command_form)");
    c.send_raw(b"(synch_see)");
    assert_eq!(c.recv_until("(warning", Duration::from_secs(2)).unwrap(), "(warning message_not_null_terminated)");
    assert_eq!(c.recv_until("(ok", Duration::from_secs(2)).unwrap(), "(ok synch_see)");
    // Still writing to the well-known port after init.
    let well_known = Client { socket: c.socket.try_clone().unwrap(), server: server.ports.player };
    well_known.send("(dash 100)");
    assert_eq!(c.recv_until("(error", Duration::from_secs(2)).unwrap(), "(error only_init_allowed_on_init_port)");
    c.send("(ear (off Nobody))");
    assert_eq!(c.recv_until("(error", Duration::from_secs(2)).unwrap(), "(error no team with name Nobody)");
    c.send("(sense_body)");
    let sb = c.recv_until("(sense_body", Duration::from_secs(2)).unwrap();
    assert!(sb.starts_with("(sense_body 0 (view_mode high normal) (stamina 8000 1 130600)"), "{sb}");
    server.stop();
}

#[test]
fn bye_then_reconnect_keeps_the_slot() {
    let server = Running::start(ServeConfig::loopback());
    let mut c = Client::new(server.ports.player);
    c.init("(init A (version 19))");
    c.send("(bye)");
    std::thread::sleep(Duration::from_millis(100));
    let mut again = Client::new(server.ports.player);
    assert_eq!(again.init("(reconnect A 1)"), "(reconnect l before_kick_off)");
    let rest = again.drain(Duration::from_millis(200));
    assert!(rest[0].starts_with("(server_param "));
    assert!(rest.iter().all(|m| m != "(ok synch_see)"), "no ok synch_see after a reconnect");
    // A new init does not reuse number 1.
    let mut other = Client::new(server.ports.player);
    assert_eq!(other.init("(init A (version 19))"), "(init l 2 before_kick_off)");
    server.stop();
}
