//! Monitors (rcss-protocol.md 10): `(dispinit version 5)` on the player
//! port, then the parameters and, after every simulation step, one `show`
//! message: the game log's v6 show line with the play mode and the teams
//! inline, built once per step and sent to every monitor.

use super::socket::ClientSocket;
use goalmine_core::Frame;
use goalmine_log::rcg::{show_line, WriteVersion};
use std::io::Write;

/// The monitor protocol versions served (rcssmonitor's and soccerwindow2's default).
pub const SUPPORTED_VERSIONS: &[i64] = &[5];

#[derive(Debug)]
pub struct MonitorConn {
    pub socket: ClientSocket,
    pub version: i64,
}

/// What a monitor asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MonitorCommand {
    /// `(dispstart)`: kick off.
    Start,
    /// `(dispbye)`: the monitor leaves.
    Bye,
    /// Anything else: `(msg T 1 "(error illegal_command_form)")`.
    Unsupported,
}

pub fn parse_command(text: &[u8]) -> MonitorCommand {
    match text.strip_suffix(b"\n").unwrap_or(text) {
        b"(dispstart)" => MonitorCommand::Start,
        b"(dispbye)" => MonitorCommand::Bye,
        _ => MonitorCommand::Unsupported,
    }
}

/// `(show T (pm N) (tm L R SL SR [LPS LPM RPS RPM]) ((b) ...) ((l 1) ...) ... ((r 11) ...))`.
pub fn show(out: &mut Vec<u8>, frame: &Frame, names: &[String; 2], penalties: Option<[u32; 4]>) {
    out.clear();
    show_line(out, frame, WriteVersion::V6);
    if out.last() == Some(&b'\n') {
        out.pop();
    }
    // Insert the inline items after `(show T`.
    let head = out.iter().skip(6).position(|&c| c == b' ').map_or(out.len(), |p| p + 6);
    let mut inline = Vec::with_capacity(64);
    let name = |n: &String| if n.is_empty() { "null".to_string() } else { n.clone() };
    let _ = write!(inline, " (pm {}) (tm {} {} {} {}", frame.play_mode.id(), name(&names[0]), name(&names[1]), frame.score[0], frame.score[1]);
    if let Some(p) = penalties {
        let _ = write!(inline, " {} {} {} {}", p[0], p[1], p[2], p[3]);
    }
    inline.push(b')');
    out.splice(head..head, inline);
}

#[cfg(test)]
mod tests {
    use super::*;
    use goalmine_core::PlayMode;

    #[test]
    fn show_has_the_inline_items_and_22_players() {
        let mut f = Frame::empty();
        f.time = 7;
        f.play_mode = PlayMode::KickOffL;
        let mut out = Vec::new();
        show(&mut out, &f, &["TeamA".into(), String::new()], None);
        let text = String::from_utf8(out).unwrap();
        assert!(text.starts_with("(show 7 (pm 4) (tm TeamA null 0 0) ((b) 0 0 0 0) ((l 1) "), "{text}");
        assert_eq!(text.matches("((l ").count() + text.matches("((r ").count(), 22);
        assert!(text.contains("(fp 0 0)") && text.ends_with("))"));
        assert_eq!(parse_command(b"(dispstart)"), MonitorCommand::Start);
    }
}
