//! A player's commands as text. Numbers are written with Rust's shortest
//! exact form (`36.226834508`, `-0`, `0.0000001`): the server's lexer takes
//! `[+-]?digits[.digits]` and reads back the very same double, so the engine
//! behind the socket executes what the team decided, bit for bit (6
//! significant digits, as the rcl prints them, would round the commands).

use goalmine_core::{BodyCommand, ClientCommand};
use std::fmt::Write;

fn num(out: &mut String, v: f64) {
    let _ = write!(out, "{v}");
}

/// The datagram text of one cycle's commands: `(kick 100 36.2)(turn_neck 30)`;
/// empty when there is nothing to send. A command with a non-finite
/// argument is left out (the server would reject the datagram).
pub fn command_text(cmd: &ClientCommand) -> String {
    let mut s = String::new();
    if let Some(b) = cmd.body.filter(BodyCommand::is_finite) {
        let mut args = |name: &str, vals: &[f64]| {
            s.push('(');
            s.push_str(name);
            for &v in vals {
                s.push(' ');
                num(&mut s, v);
            }
        };
        match b {
            BodyCommand::Dash { power, dir: 0.0 } => args("dash", &[power]),
            BodyCommand::Dash { power, dir } => args("dash", &[power, dir]),
            BodyCommand::DashBipedal { left, right } => {
                args("dash", &[]);
                s.push_str(" (l ");
                num(&mut s, left.0);
                s.push(' ');
                num(&mut s, left.1);
                s.push_str(") (r ");
                num(&mut s, right.0);
                s.push(' ');
                num(&mut s, right.1);
                s.push(')');
            }
            BodyCommand::Turn { moment } => args("turn", &[moment]),
            BodyCommand::Kick { power, dir } => args("kick", &[power, dir]),
            BodyCommand::Catch { dir } => args("catch", &[dir]),
            BodyCommand::Move { x, y } => args("move", &[x, y]),
            BodyCommand::Tackle { power_or_dir, foul } => {
                args("tackle", &[power_or_dir]);
                if foul {
                    s.push_str(" on");
                }
            }
        }
        s.push(')');
    }
    if let Some(a) = cmd.turn_neck.filter(|a| a.is_finite()) {
        s.push_str("(turn_neck ");
        num(&mut s, a);
        s.push(')');
    }
    s
}

/// How many commands `command_text` sends (the body command, turn_neck).
pub fn command_count(cmd: &ClientCommand) -> u32 {
    u32::from(cmd.body.is_some_and(|b| b.is_finite())) + u32::from(cmd.turn_neck.is_some_and(f64::is_finite))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_as_the_server_parses_them() {
        let kick = ClientCommand::body(BodyCommand::Kick { power: 100.0, dir: 36.226834508 }).with_neck(-0.0);
        assert_eq!(command_text(&kick), "(kick 100 36.226834508)(turn_neck -0)");
        assert_eq!(command_text(&ClientCommand::body(BodyCommand::Dash { power: 70.0, dir: 0.0 })), "(dash 70)");
        assert_eq!(command_text(&ClientCommand::body(BodyCommand::Dash { power: 1e-7, dir: -90.0 })), "(dash 0.0000001 -90)");
        assert_eq!(
            command_text(&ClientCommand::body(BodyCommand::DashBipedal { left: (50.0, 0.0), right: (60.0, 10.5) })),
            "(dash (l 50 0) (r 60 10.5))"
        );
        assert_eq!(command_text(&ClientCommand::body(BodyCommand::Tackle { power_or_dir: -9.0, foul: true })), "(tackle -9 on)");
        assert_eq!(command_text(&ClientCommand::body(BodyCommand::Move { x: -10.0, y: 3.25 })), "(move -10 3.25)");
        assert_eq!(command_text(&ClientCommand::NONE), "");
        let nan = ClientCommand::body(BodyCommand::Turn { moment: f64::NAN }).with_neck(20.0);
        assert_eq!((command_text(&nan), command_count(&nan)), ("(turn_neck 20)".to_string(), 1));
    }

    #[test]
    fn every_number_reads_back_exactly() {
        for v in [36.226834508123, -1e-300, 123456789.123, 0.1 + 0.2, -179.99999999999997] {
            let text = command_text(&ClientCommand::body(BodyCommand::Turn { moment: v }));
            let inner = text.trim_start_matches("(turn ").trim_end_matches(')');
            assert!(!inner.contains('e'), "{inner}");
            assert_eq!(inner.parse::<f64>().unwrap().to_bits(), v.to_bits());
        }
    }
}
