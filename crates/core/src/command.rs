//! What an rcssserver client may send in one cycle, shared by the engine (its
//! client boundary) and the rcl reader/writer (its text form).

use serde::{Deserialize, Serialize};
use std::fmt;

/// One body command: at most one per player per cycle. Arguments are as the
/// client sends them (degrees, relative to the body; right-team `move`s in the
/// team's own coordinates, mirrored by the server).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum BodyCommand {
    /// `(dash POWER [DIR])`.
    Dash { power: f64, dir: f64 },
    /// `(dash (l P D) (r P D))`, rcssserver 19's bipedal dash.
    DashBipedal { left: (f64, f64), right: (f64, f64) },
    /// `(turn MOMENT)`.
    Turn { moment: f64 },
    /// `(kick POWER DIR)`.
    Kick { power: f64, dir: f64 },
    /// `(catch DIR)`, goalie only.
    Catch { dir: f64 },
    /// `(move X Y)`.
    Move { x: f64, y: f64 },
    /// `(tackle POWER_OR_DIR [on|off])`; `foul` = an intentional foul.
    Tackle { power_or_dir: f64, foul: bool },
}

impl BodyCommand {
    /// The command's name as in the protocol.
    pub fn name(&self) -> &'static str {
        match self {
            BodyCommand::Dash { .. } | BodyCommand::DashBipedal { .. } => "dash",
            BodyCommand::Turn { .. } => "turn",
            BodyCommand::Kick { .. } => "kick",
            BodyCommand::Catch { .. } => "catch",
            BodyCommand::Move { .. } => "move",
            BodyCommand::Tackle { .. } => "tackle",
        }
    }

    /// Every argument is a finite number (rcssserver ignores a command that is not).
    pub fn is_finite(&self) -> bool {
        match *self {
            BodyCommand::Dash { power, dir } | BodyCommand::Kick { power, dir } => power.is_finite() && dir.is_finite(),
            BodyCommand::DashBipedal { left, right } => {
                left.0.is_finite() && left.1.is_finite() && right.0.is_finite() && right.1.is_finite()
            }
            BodyCommand::Turn { moment } => moment.is_finite(),
            BodyCommand::Catch { dir } => dir.is_finite(),
            BodyCommand::Move { x, y } => x.is_finite() && y.is_finite(),
            BodyCommand::Tackle { power_or_dir, .. } => power_or_dir.is_finite(),
        }
    }
}

impl fmt::Display for BodyCommand {
    /// The protocol text, e.g. `(kick 100 0)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use crate::params::format_float as n;
        match *self {
            BodyCommand::Dash { power, dir: 0.0 } => write!(f, "(dash {})", n(power)),
            BodyCommand::Dash { power, dir } => write!(f, "(dash {} {})", n(power), n(dir)),
            BodyCommand::DashBipedal { left, right } => {
                write!(f, "(dash (l {} {}) (r {} {}))", n(left.0), n(left.1), n(right.0), n(right.1))
            }
            BodyCommand::Turn { moment } => write!(f, "(turn {})", n(moment)),
            BodyCommand::Kick { power, dir } => write!(f, "(kick {} {})", n(power), n(dir)),
            BodyCommand::Catch { dir } => write!(f, "(catch {})", n(dir)),
            BodyCommand::Move { x, y } => write!(f, "(move {} {})", n(x), n(y)),
            BodyCommand::Tackle { power_or_dir, foul } => {
                write!(f, "(tackle {}{})", n(power_or_dir), if foul { " on" } else { "" })
            }
        }
    }
}

/// What one player sends in one cycle through the engine's client boundary:
/// at most one body command, plus an optional turn_neck.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ClientCommand {
    pub body: Option<BodyCommand>,
    /// `(turn_neck ANGLE)`, degrees.
    pub turn_neck: Option<f64>,
}

impl ClientCommand {
    pub const NONE: ClientCommand = ClientCommand { body: None, turn_neck: None };

    pub fn body(cmd: BodyCommand) -> Self {
        ClientCommand { body: Some(cmd), turn_neck: None }
    }

    pub fn with_neck(mut self, angle: f64) -> Self {
        self.turn_neck = Some(angle);
        self
    }
}

impl fmt::Display for ClientCommand {
    /// The message text as the rcl records it: `(kick 100 0)(turn_neck 30)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(b) = &self.body {
            write!(f, "{b}")?;
        }
        if let Some(a) = self.turn_neck {
            write!(f, "(turn_neck {})", crate::params::format_float(a))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn protocol_text() {
        let c = ClientCommand::body(BodyCommand::Kick { power: 100.0, dir: 36.2268 }).with_neck(-134.0);
        assert_eq!(c.to_string(), "(kick 100 36.2268)(turn_neck -134)");
        assert_eq!(BodyCommand::Tackle { power_or_dir: -9.0, foul: true }.to_string(), "(tackle -9 on)");
        assert_eq!(BodyCommand::Dash { power: 70.0, dir: -90.0 }.to_string(), "(dash 70 -90)");
        assert!(!BodyCommand::Kick { power: f64::NAN, dir: 0.0 }.is_finite());
    }
}
