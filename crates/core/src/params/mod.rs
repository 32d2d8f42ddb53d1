//! Parameters in one place: `ServerParams`, `PlayerParams`, `PlayerType`, the
//! era `Rules`, and named profiles (`v19`, `v11`, or one read from a log).

mod player;
mod server;
mod value;

pub use player::{player_type_of, PlayerParams, PlayerType};
pub use server::{NoiseModel, OffsideRule, Rules, ServerParams};
pub(crate) use value::param_table;
pub use value::{format_float, push_float, push_int, push_uint, ParamType, ParamValue};

use serde::{Deserialize, Serialize};

/// A parameter that is out of range or does not parse.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    #[error("parameter `{param}` = {value} is out of range: expected {expected}")]
    OutOfRange { param: &'static str, value: f64, expected: &'static str },
    #[error("parameter `{param}`: cannot read `{found}` as {expected}")]
    BadValue { param: &'static str, found: String, expected: &'static str },
    #[error("unknown profile `{0}`: expected one of v19, v11")]
    UnknownProfile(String),
    #[error("{} parameter problems: {}", .0.len(), .0.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; "))]
    Many(Vec<ParamError>),
}

impl ParamError {
    /// A stable slug naming the kind of problem.
    pub fn kind(&self) -> &'static str {
        match self {
            ParamError::OutOfRange { .. } => "param_out_of_range",
            ParamError::BadValue { .. } => "param_bad_value",
            ParamError::UnknownProfile(_) => "unknown_profile",
            ParamError::Many(_) => "param_problems",
        }
    }

    pub(crate) fn collect(mut problems: Vec<ParamError>) -> Result<(), ParamError> {
        match problems.len() {
            0 => Ok(()),
            1 => Err(problems.pop().unwrap()),
            _ => Err(ParamError::Many(problems)),
        }
    }
}

/// Everything that fixes the physics and rules of a match.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    /// A short name (`v19`, `v11`, or `log` for one read from a file).
    pub name: String,
    pub server: ServerParams,
    pub player: PlayerParams,
    pub rules: Rules,
}

impl Profile {
    /// rcssserver 19.0.0 defaults, except that extra time and penalties are
    /// off (goalmine's matches end after normal time unless asked otherwise;
    /// `ServerParams::default()` keeps rcssserver's own 2 extra halves).
    pub fn v19() -> Self {
        let server = ServerParams { nr_extra_halfs: 0, penalty_shoot_outs: false, ..ServerParams::default() };
        Profile { name: "v19".into(), server, player: PlayerParams::default(), rules: Rules::v19() }
    }

    /// The 2005-2007 era (rcssserver 9.x-11.1), the physics of the paper's
    /// data; extra time and penalties off as in [`Profile::v19`].
    pub fn v11() -> Self {
        let server = ServerParams { nr_extra_halfs: 0, penalty_shoot_outs: false, ..ServerParams::v11() };
        Profile { name: "v11".into(), server, player: PlayerParams::v11(), rules: Rules::v11() }
    }

    /// Turns on extra time (`halves` extra halves) and a penalty shoot-out.
    pub fn with_extra_time(mut self, halves: i64, penalties: bool) -> Self {
        self.server.nr_extra_halfs = halves;
        self.server.penalty_shoot_outs = penalties;
        self
    }

    /// A named profile.
    pub fn by_name(name: &str) -> Result<Self, ParamError> {
        match name {
            "v19" => Ok(Self::v19()),
            "v11" => Ok(Self::v11()),
            other => Err(ParamError::UnknownProfile(other.to_string())),
        }
    }

    /// The names `by_name` accepts.
    pub const NAMES: &'static [&'static str] = &["v19", "v11"];

    /// Rules guessed from a server's parameters, for profiles read from logs
    /// (a log names no server version; these parameters changed with it).
    pub fn rules_for(server: &ServerParams) -> Rules {
        if server.ball_speed_max <= 2.7 + 1e-9 && server.kick_rand == 0.0 && server.stamina_max <= 4000.0 {
            Rules::v11()
        } else {
            Rules::v19()
        }
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        self.server.validate()
    }
}

impl Default for Profile {
    fn default() -> Self {
        Profile::v19()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_by_name_reads_log_text() {
        let mut sp = ServerParams::default();
        assert!(sp.set_by_name("ball_speed_max", "2.7").unwrap());
        assert!(sp.set_by_name("back_passes", "true").unwrap());
        assert!(sp.set_by_name("log_date_format", "\"%Y\"").unwrap());
        assert_eq!(sp.log_date_format, "%Y");
        assert!(!sp.set_by_name("clang_win_size", "300").unwrap());
        // rcssserver 19 writes `(pen_coach_moves_players 1)`; on by default.
        assert!(sp.pen_coach_moves_players);
        assert!(sp.set_by_name("pen_coach_moves_players", "0").unwrap());
        assert!(!sp.pen_coach_moves_players);
        assert_eq!(sp.ball_speed_max, 2.7);
        let err = sp.set_by_name("ball_decay", "abc").unwrap_err();
        assert_eq!(err.kind(), "param_bad_value");
        assert!(err.to_string().contains("ball_decay"));
    }

    #[test]
    fn validation_names_every_bad_parameter() {
        let sp = ServerParams { ball_decay: -0.1, goal_width: 0.0, ..ServerParams::default() };
        let err = sp.validate().unwrap_err();
        let text = err.to_string();
        assert!(text.contains("ball_decay") && text.contains("goal_width"), "{text}");
        assert!(ServerParams::default().validate().is_ok());
        assert!(ServerParams::v11().validate().is_ok());
    }

    #[test]
    fn v11_profile_has_era_values() {
        let p = Profile::v11();
        assert_eq!(p.server.ball_speed_max, 2.7);
        assert_eq!(p.server.kick_rand, 0.0);
        assert_eq!(p.server.catchable_area_l, 2.0);
        assert_eq!(p.server.stamina_max, 4000.0);
        assert_eq!(p.server.player_speed_max, 1.2);
        assert_eq!(p.server.extra_half_time_cycles(), 3000);
        assert_eq!(p.player.player_types, 7);
        assert_eq!(p.rules.noise_model, NoiseModel::Square);
        assert_eq!(Profile::rules_for(&p.server), Rules::v11());
        assert_eq!(Profile::rules_for(&ServerParams::default()), Rules::v19());
    }

    #[test]
    fn derived_values() {
        let sp = ServerParams::default();
        assert!((sp.kickable_area() - 1.085).abs() < 1e-12);
        assert!((sp.max_kick_travel() - 45.0).abs() < 1e-9);
        assert_eq!(sp.half_time_cycles(), Some(3000));
        assert_eq!(sp.extra_half_time_cycles(), 1000);
    }
}
