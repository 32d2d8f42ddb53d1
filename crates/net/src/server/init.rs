//! What arrives on the well-known ports before a client has its own socket:
//! player `init` / `reconnect` and monitor `dispinit` on the player port,
//! trainer and online coach `init`s, with rcssserver's exact error replies
//! (rcss-protocol.md 2.2-2.4).

/// A first message on the player port.
#[derive(Debug, Clone, PartialEq)]
pub enum PlayerPortHello {
    Init { team: String, version: f64, goalie: bool },
    Reconnect { team: String, unum: u8 },
    /// `(dispinit [version N])`: N = 1 without a version.
    Monitor { version: i64 },
}

/// An init the server refuses, with rcssserver's reply.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InitError {
    UnknownCommand,
    IllegalTeamname,
    IllegalTeamnameOrTooLong,
    IllegalCommandForm,
    NoMoreTeam,
    NoMorePlayerOrGoalieOrIllegalVersion,
    CannotReconnectWhilePlayOn,
    NoSuchTeamOrPlayer,
    RedCardedPlayer,
    IllegalClientVersion,
    NoSuchTeam,
    AlreadyHaveCoach,
    IllegalCoachname,
    AlreadyHaveOfflineCoach,
    OfflineCoachWithoutCoachMode,
    ConnectionFailed,
}

impl InitError {
    /// The reply text.
    pub fn reply(self) -> &'static str {
        match self {
            InitError::UnknownCommand => "(error unknown_command)",
            InitError::IllegalTeamname => "(error illegal_teamname)",
            InitError::IllegalTeamnameOrTooLong => "(error illegal_teamname_or_too_long_teamname)",
            InitError::IllegalCommandForm => "(error illegal_command_form)",
            InitError::NoMoreTeam => "(error no_more_team)",
            InitError::NoMorePlayerOrGoalieOrIllegalVersion => "(error no_more_player_or_goalie_or_illegal_client_version)",
            InitError::CannotReconnectWhilePlayOn => "(error cannot_reconnect_while_playon)",
            InitError::NoSuchTeamOrPlayer => "(error no_such_team_or_player)",
            InitError::RedCardedPlayer => "(error red_carded_player)",
            InitError::IllegalClientVersion => "(error illegal_client_version)",
            InitError::NoSuchTeam => "(error no_such_team)",
            InitError::AlreadyHaveCoach => "(error already_have_coach)",
            InitError::IllegalCoachname => "(error illegal_coachname_or_too_long_coachname)",
            InitError::AlreadyHaveOfflineCoach => "(error already_have_offline_coach)",
            InitError::OfflineCoachWithoutCoachMode => "(error connected_offline_coach_without_coach_mode)",
            InitError::ConnectionFailed => "(error connection_failed)",
        }
    }
}

/// The longest team (and coach) name.
pub const MAX_NAME: usize = 15;

/// The characters rcssserver's `[+-_a-zA-Z0-9]` scanf class accepts: the
/// range `+`..`_` plus `a-z` (so `.`, `:` and `/` are in, `!` is out).
fn name_char(c: u8) -> bool {
    (0x2B..=0x5F).contains(&c) || c.is_ascii_lowercase()
}

/// Reads a team name at the start of `s`: the name and the rest.
fn team_name(s: &[u8]) -> Result<(&str, &[u8]), InitError> {
    let n = s.iter().take_while(|&&c| name_char(c)).count();
    if n == 0 {
        return Err(InitError::IllegalTeamname);
    }
    let rest = &s[n..];
    if n > MAX_NAME || !matches!(rest.first(), None | Some(b' ' | b'(' | b')')) {
        return Err(InitError::IllegalTeamnameOrTooLong);
    }
    Ok((std::str::from_utf8(&s[..n]).unwrap_or_default(), rest))
}

fn skip_blanks(s: &[u8]) -> &[u8] {
    let n = s.iter().take_while(|c| c.is_ascii_whitespace()).count();
    &s[n..]
}

/// `(version V)` at the start of `s`: V and the rest.
fn version_option(s: &[u8]) -> Option<(f64, &[u8])> {
    let s = s.strip_prefix(b"(version")?;
    let s = skip_blanks(s);
    let end = s.iter().position(|&c| c == b')')?;
    let v: f64 = std::str::from_utf8(&s[..end]).ok()?.trim().parse().ok()?;
    v.is_finite().then_some((v, &s[end + 1..]))
}

/// Parses a datagram's text on the player port (NUL and a trailing newline
/// already removed).
pub fn parse_player_port(text: &[u8]) -> Result<PlayerPortHello, InitError> {
    let text = text.strip_suffix(b"\n").unwrap_or(text);
    if let Some(rest) = text.strip_prefix(b"(dispinit") {
        let rest = skip_blanks(rest);
        if rest == b")" {
            return Ok(PlayerPortHello::Monitor { version: 1 });
        }
        let v = rest.strip_prefix(b"version").and_then(|r| std::str::from_utf8(r).ok()).and_then(|r| {
            let r = r.trim().strip_suffix(')')?;
            r.trim().parse::<f64>().ok()
        });
        return match v {
            Some(v) if v.is_finite() => Ok(PlayerPortHello::Monitor { version: v as i64 }),
            _ => Err(InitError::IllegalCommandForm),
        };
    }
    if let Some(rest) = text.strip_prefix(b"(reconnect ") {
        let (team, rest) = team_name(skip_blanks(rest))?;
        let rest = skip_blanks(rest);
        let digits = rest.iter().take_while(|c| c.is_ascii_digit()).count();
        let unum: u32 = std::str::from_utf8(&rest[..digits]).ok().and_then(|d| d.parse().ok()).ok_or(InitError::IllegalCommandForm)?;
        if skip_blanks(&rest[digits..]) != b")" {
            return Err(InitError::IllegalCommandForm);
        }
        if !(1..=11).contains(&unum) {
            return Err(InitError::NoSuchTeamOrPlayer);
        }
        return Ok(PlayerPortHello::Reconnect { team: team.to_string(), unum: unum as u8 });
    }
    let Some(rest) = text.strip_prefix(b"(init ") else { return Err(InitError::UnknownCommand) };
    let (team, mut rest) = team_name(skip_blanks(rest))?;
    let mut version = 3.0;
    let mut goalie = false;
    loop {
        rest = skip_blanks(rest);
        if rest == b")" {
            break;
        }
        if let Some(r) = rest.strip_prefix(b"(goalie)") {
            goalie = true;
            rest = r;
        } else if let Some((v, r)) = version_option(rest) {
            version = v;
            rest = r;
        } else {
            return Err(InitError::IllegalCommandForm);
        }
    }
    Ok(PlayerPortHello::Init { team: team.to_string(), version, goalie })
}

/// A protocol version is the integer part of what the client sent.
pub fn player_version_supported(version: f64) -> bool {
    (1.0..20.0).contains(&version)
}

/// An online coach's `(init TEAM [COACHNAME] [(version V)])`.
#[derive(Debug, Clone, PartialEq)]
pub struct CoachHello {
    pub team: String,
    pub coach_name: Option<String>,
    pub version: f64,
}

pub fn parse_online_coach_init(text: &[u8]) -> Result<CoachHello, InitError> {
    let text = text.strip_suffix(b"\n").unwrap_or(text);
    let Some(rest) = text.strip_prefix(b"(init ") else { return Err(InitError::UnknownCommand) };
    let (team, rest) = team_name(skip_blanks(rest)).map_err(|_| InitError::IllegalCommandForm)?;
    let mut rest = skip_blanks(rest);
    let mut coach_name = None;
    if rest.first().is_some_and(|&c| c != b'(' && c != b')') {
        let (name, r) = team_name(rest).map_err(|_| InitError::IllegalCoachname)?;
        coach_name = Some(name.to_string());
        rest = skip_blanks(r);
    }
    let mut version = 5.0;
    if let Some((v, r)) = version_option(rest) {
        version = v;
        rest = skip_blanks(r);
    }
    if rest != b")" {
        return Err(InitError::IllegalCommandForm);
    }
    if version < 5.0 {
        return Err(InitError::IllegalClientVersion);
    }
    Ok(CoachHello { team: team.to_string(), coach_name, version })
}

/// The trainer's `(init [(version V)])`: its version (default 3).
pub fn parse_trainer_init(text: &[u8]) -> Option<Result<f64, InitError>> {
    let text = text.strip_suffix(b"\n").unwrap_or(text);
    let rest = text.strip_prefix(b"(init")?;
    let rest = skip_blanks(rest);
    if rest == b")" {
        return Some(Ok(3.0));
    }
    Some(match version_option(rest) {
        Some((v, r)) if skip_blanks(r) == b")" => Ok(v),
        _ => Err(InitError::IllegalCommandForm),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use PlayerPortHello as H;

    #[test]
    fn player_inits_as_rcssserver_reads_them() {
        assert_eq!(
            parse_player_port(b"(init TeamA (version 19) (goalie))"),
            Ok(H::Init { team: "TeamA".into(), version: 19.0, goalie: true })
        );
        assert_eq!(parse_player_port(b"(init Te:m)\n"), Ok(H::Init { team: "Te:m".into(), version: 3.0, goalie: false }));
        assert_eq!(parse_player_port(b"(init Team.A(goalie)(version 18.5))").map(|h| matches!(h, H::Init { goalie: true, .. })), Ok(true));
        assert_eq!(parse_player_port(b"(init)"), Err(InitError::UnknownCommand));
        assert_eq!(parse_player_port(b"(init (version 19))"), Err(InitError::IllegalTeamname));
        assert_eq!(parse_player_port(b"(init Team!A (version 19))"), Err(InitError::IllegalTeamnameOrTooLong));
        assert_eq!(parse_player_port(b"(init ABCDEFGHIJKLMNOP)"), Err(InitError::IllegalTeamnameOrTooLong));
        assert_eq!(parse_player_port(b"(init A (goalee))"), Err(InitError::IllegalCommandForm));
        assert_eq!(parse_player_port(b"(init A (version x))"), Err(InitError::IllegalCommandForm));
        assert_eq!(parse_player_port(b"(dash 100)"), Err(InitError::UnknownCommand));
        assert_eq!(parse_player_port(b"(reconnect A 5)"), Ok(H::Reconnect { team: "A".into(), unum: 5 }));
        assert_eq!(parse_player_port(b"(reconnect A 12)"), Err(InitError::NoSuchTeamOrPlayer));
        assert_eq!(parse_player_port(b"(dispinit version 5)"), Ok(H::Monitor { version: 5 }));
        assert_eq!(parse_player_port(b"(dispinit)"), Ok(H::Monitor { version: 1 }));
        assert!(player_version_supported(19.9) && !player_version_supported(20.0) && !player_version_supported(0.5));
    }

    #[test]
    fn coach_inits() {
        let c = parse_online_coach_init(b"(init TeamA Boss (version 19))").unwrap();
        assert_eq!((c.team.as_str(), c.coach_name.as_deref(), c.version), ("TeamA", Some("Boss"), 19.0));
        assert_eq!(parse_online_coach_init(b"(init TeamA (version 4))"), Err(InitError::IllegalClientVersion));
        assert_eq!(parse_trainer_init(b"(init (version 19))"), Some(Ok(19.0)));
        assert_eq!(parse_trainer_init(b"(init)"), Some(Ok(3.0)));
        assert_eq!(parse_trainer_init(b"(start)"), None);
    }
}
