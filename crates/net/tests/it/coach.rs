//! The trainer and the online coach; hear of says and of coaches.

use crate::harness::{Client, Running};
use goalmine_net::server::ServeConfig;
use std::time::Duration;

const T: Duration = Duration::from_secs(3);

#[test]
fn trainer_moves_changes_mode_and_talks() {
    let server = Running::start(ServeConfig { coach_mode: true, ..ServeConfig::loopback() });
    let mut p = Client::new(server.ports.player);
    assert_eq!(p.init("(init A (version 19))"), "(init l 1 before_kick_off)");
    let mut t = Client::new(server.ports.trainer);
    assert_eq!(t.init("(init (version 19))"), "(init ok)");
    assert!(t.recv().starts_with("(server_param "));
    let mut t2 = Client::new(server.ports.trainer);
    assert_eq!(t2.init("(init (version 19))"), "(error already_have_offline_coach)");
    t.drain(Duration::from_millis(100));
    t.send("(move (ball) 10 5)");
    assert_eq!(t.recv_until("(ok", T).unwrap(), "(ok move)");
    t.send("(move (player A 1) -20 3 90)");
    assert_eq!(t.recv_until("(ok", T).unwrap(), "(ok move)");
    t.send("(move (p \"A\" 1) 0 0)");
    assert_eq!(t.recv_until("(error", T).unwrap(), "(error illegal_object_form)");
    t.send("(team_names)");
    assert_eq!(t.recv_until("(ok team", T).unwrap(), "(ok team_names (team l A))\n");
    t.send("(change_mode nonsense)");
    assert_eq!(t.recv_until("(error", T).unwrap(), "(error illegal_mode)");
    t.send("(fly)");
    assert_eq!(t.recv_until("(error", T).unwrap(), "(error unknown_command)");
    t.send("(eye on)");
    assert_eq!(t.recv_until("(ok eye", T).unwrap(), "(ok eye on)");
    let global = t.recv_until("(see_global", T).unwrap();
    assert!(global.contains("((b) 10 5 0 0)") && global.contains("((p \"A\" 1) -20 3 0 0 90 0)"), "{global}");
    t.send("(say hello)");
    assert_eq!(t.recv_until("(ok say", T).unwrap(), "(ok say)");
    assert!(p.recv_until("(hear", T).unwrap().ends_with(" coach \"hello\")"));
    t.send("(change_mode play_on)");
    assert_eq!(t.recv_until("(ok change", T).unwrap(), "(ok change_mode)");
    assert_eq!(p.recv_until("(hear", T).unwrap(), "(hear 0 referee play_on)");
    server.stop();
}

#[test]
fn online_coach_substitutes_and_players_hear_each_other() {
    let server = Running::start(ServeConfig::loopback());
    let mut a1 = Client::new(server.ports.player);
    let mut a2 = Client::new(server.ports.player);
    let mut b1 = Client::new(server.ports.player);
    a1.init("(init A (version 19))");
    a2.init("(init A (version 19))");
    b1.init("(init B (version 19))");
    let mut nobody = Client::new(server.ports.olcoach);
    assert_eq!(nobody.init("(init C (version 19))"), "(error no_such_team)");
    let mut coach = Client::new(server.ports.olcoach);
    assert_eq!(coach.init("(init A Boss (version 19))"), "(init l ok)");
    coach.drain(Duration::from_millis(100));
    coach.send("(change_player_type 2 5)");
    // The coach gets the broadcast as well as the ok: librcsc's coach (helios-base)
    // learns its team's types only from `(change_player_type UNUM TYPE)`.
    let to_coach = coach.drain(Duration::from_millis(100));
    assert!(to_coach.iter().any(|m| m == "(ok change_player_type 2 5)"), "{to_coach:?}");
    assert!(to_coach.iter().any(|m| m == "(change_player_type 2 5)"), "{to_coach:?}");
    assert_eq!(a1.recv_until("(change_player_type", T).unwrap(), "(change_player_type 2 5)");
    assert_eq!(b1.recv_until("(change_player_type", T).unwrap(), "(change_player_type 2)");
    coach.send("(change_player_type 1 5)");
    assert_eq!(coach.recv_until("(warning", T).unwrap(), "(warning max_of_that_type_on_field)");
    coach.send("(ear on)");
    assert_eq!(coach.recv_until("(error", T).unwrap(), "(error unknown_command)");
    a2.drain(Duration::from_millis(50));
    a1.send("(say \"pass\")");
    let heard = a2.recv_until("(hear", T).unwrap();
    assert!(heard.ends_with(" our 1 \"pass\")"), "{heard}");
    assert_eq!(a1.recv_until("(hear", T).unwrap(), "(hear 0 self \"pass\")");
    assert!(coach.recv_until("(hear", T).unwrap().ends_with("(p \"A\" 1) \"pass\")"));
    a1.send("(say \"far_too_long_message\")");
    assert!(a2.drain(Duration::from_millis(300)).iter().all(|m| !m.starts_with("(hear")), "an over-long say is dropped");
    server.stop();
}
