//! fullstate parsed back exactly: the served match is the engine's match, value for value.

use crate::harness::{synch_config, Client, Running};
use goalmine_core::params::format_float;
use goalmine_core::{BodyCommand, ClientCommand, Frame, PlayMode, PlayerId, Profile, Side};
use goalmine_engine::{trainer, World};
use goalmine_net::server::ServeConfig;

/// The command the scripted client sends in cycle `k`, as text and as the engine's command.
fn script(k: u32) -> (String, ClientCommand) {
    if k == 0 {
        return ("(move -10 5)".into(), ClientCommand::body(BodyCommand::Move { x: -10.0, y: 5.0 }));
    }
    if k.is_multiple_of(5) {
        return ("(turn 35)".into(), ClientCommand::body(BodyCommand::Turn { moment: 35.0 }));
    }
    let dir = f64::from((k * 37) % 180) - 90.0;
    (format!("(dash 70 {dir})(turn_neck 7)"), ClientCommand::body(BodyCommand::Dash { power: 70.0, dir }).with_neck(7.0))
}

/// `x y vx vy` of the ball and `x y vx vy body neck` of l1 in a fullstate.
fn parse(fs: &str) -> (Vec<String>, Vec<String>) {
    let ball = fs.split("((b) ").nth(1).unwrap().split(')').next().unwrap().split(' ').map(String::from).collect();
    let me = fs.split("((p l 1 0) ").nth(1).unwrap().split(" (").next().unwrap().split(' ').map(String::from).collect();
    (ball, me)
}

#[test]
fn fullstate_equals_the_in_process_engine_to_the_printed_digit() {
    let seed = 20_261_217;
    let config = ServeConfig { auto: true, kick_off_wait: Some(2), players_expected: 1, seed, fullstate: [true, false], ..synch_config() };
    let server = Running::start(config);
    let mut c = Client::new(server.ports.player);
    assert_eq!(c.init("(init Solo (version 19))"), "(init l 1 before_kick_off)");
    let cycles = 40;
    let mut served = Vec::new();
    for k in 0..cycles {
        let mut fs = None;
        loop {
            let m = c.recv();
            if m == "(think)" {
                break;
            }
            if m.starts_with("(fullstate") {
                fs = Some(m);
            }
        }
        served.push(fs.expect("a fullstate every cycle"));
        c.send(&format!("{}(done)", script(k).0));
    }
    server.stop();

    let mut world = World::new(Profile::v19(), seed).unwrap();
    let me = PlayerId::new(Side::Left, 1);
    world.connect(me, false);
    world.team_names = ["Solo".into(), String::new()];
    let mut frame = Frame::empty();
    for (k, fs) in served.iter().enumerate() {
        if world.play_mode == PlayMode::BeforeKickOff && world.referee.before_kick_off_steps >= 2 {
            trainer::start(&mut world, &mut ());
        }
        world.write_frame(&mut frame);
        let p = frame.player(me);
        let b = frame.ball;
        let want_ball: Vec<String> = [b.pos.x, b.pos.y, b.vel.x, b.vel.y].map(format_float).to_vec();
        let want_me: Vec<String> = [p.pos.x, p.pos.y, p.vel.x, p.vel.y, p.body, p.neck].map(format_float).to_vec();
        let (ball, mine) = parse(fs);
        assert_eq!(ball, want_ball, "ball at cycle {k}: {fs}");
        assert_eq!(mine, want_me, "l1 at cycle {k}: {fs}");
        assert!(fs.contains(&format!("(pmode {})", world.play_mode.name())), "{fs}");
        let mut commands = [ClientCommand::NONE; 22];
        commands[0] = script(k as u32).1;
        goalmine_engine::step(&mut world, &commands, &mut ());
    }
    assert!(world.time > 30, "the match ran: {}", world.time);
}
