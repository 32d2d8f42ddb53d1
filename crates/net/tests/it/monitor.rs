//! A monitor that sends `(dispinit version 5)` gets show messages goalmine-log reads.

use crate::harness::{Client, Running};
use goalmine_core::{Frame, PlayMode};
use goalmine_net::server::ServeConfig;
use std::time::Duration;

#[test]
fn monitor_v5_shows_parse_with_the_projects_log_reader() {
    let server = Running::start(ServeConfig::loopback());
    let mut p = Client::new(server.ports.player);
    p.init("(init A (version 19) (goalie))");
    let mon = Client::new(server.ports.player);
    mon.send("(dispinit version 5)");
    let (first, from) = mon.recv_from().unwrap();
    assert!(first.starts_with("(server_param "), "{first}");
    assert_eq!(first.matches(")(").count() + 1, 202, "monitors also get coach_msg_file and max_monitors");
    let mon = Client { socket: mon.socket, server: from };
    let shows: Vec<String> = mon.drain(Duration::from_millis(350)).into_iter().filter(|m| m.starts_with("(show ")).collect();
    assert!(shows.len() >= 2, "a show after every step");
    let mut f = Frame::empty();
    let mut text = String::new();
    text.push_str("ULG5\n");
    for s in &shows {
        text.push_str(s);
        text.push('\n');
    }
    let rcg = goalmine_log::rcg::Rcg::from_bytes(text.as_bytes(), Default::default()).expect("goalmine-log reads the monitor's shows");
    assert_eq!(rcg.frames.len(), shows.len());
    f.clone_from(rcg.frames.last().unwrap());
    assert_eq!(f.play_mode, PlayMode::BeforeKickOff);
    let l1 = f.players[0];
    assert!(l1.state & goalmine_core::state::GOALIE != 0 && l1.state & goalmine_core::state::STAND != 0);
    mon.send("(dispstart)");
    assert_eq!(p.recv_until("(hear", Duration::from_secs(2)).unwrap(), "(hear 0 referee kick_off_l)");
    mon.send("(dispfoul 0 0 1)");
    assert!(mon.recv_until("(msg", Duration::from_secs(2)).unwrap().ends_with("1 \"(error illegal_command_form)\")"));
    let bad = Client::new(server.ports.player);
    bad.send("(dispinit version 9)");
    assert_eq!(bad.recv(), "(error illegal_client_version)");
    server.stop();
}
