//! The parameter messages a client gets at connection (`server_param`,
//! `player_param`, every `player_type`), and the server parameters that only
//! the protocol side uses (audio, arm, ports, timing), which the engine's
//! [`ServerParams`] does not carry.
//!
//! `server_param` is [`ServerParams`] (the physics and the referee) plus
//! [`ProtocolParams`] (what this server does with them) plus the rest of
//! rcssserver 19's parameters at its defaults ([`INERT_PARAMS`]: features
//! goalmine serve does not have, such as keepaway, CLang windows and the
//! server's own log naming), sorted by name as rcssserver sends them.

use goalmine_core::params::{push_float, ParamValue};
use goalmine_core::{math, pitch, PlayerParams, PlayerType, ServerParams};

/// Server parameters that only the protocol side uses, rcssserver 19's
/// defaults (rcss-protocol.md Appendix A).
#[derive(Debug, Clone, PartialEq)]
pub struct ProtocolParams {
    /// Players hear a say only within this distance (m).
    pub audio_cut_dist: f64,
    /// Hearing capacity per side: gained per cycle, the most kept, the cost of one message.
    pub hear_inc: i64,
    pub hear_max: i64,
    pub hear_decay: i64,
    /// Longest player say (characters); longer ones are dropped silently.
    pub say_msg_size: i64,
    /// Longest coach message, and how many freeform messages a coach may say.
    pub say_coach_msg_size: i64,
    pub say_coach_cnt_max: i64,
    /// Cycles before a new `pointto` is accepted, and how long one lasts.
    pub point_to_ban: i64,
    pub point_to_duration: i64,
    /// The three well-known ports: players and monitors, trainer, online coaches.
    pub port: i64,
    pub coach_port: i64,
    pub olcoach_port: i64,
    /// Trainer mode (the offline coach may connect).
    pub coach: bool,
    pub coach_w_referee: bool,
    /// Timing (ms): commands are read every `recv_step`, see every `send_step`
    /// (asynchronous), sense_body every `sense_body_step`, coach see every
    /// `send_vi_step`; synch mode sends `(think)` `synch_offset` after the step.
    pub recv_step: i64,
    pub send_step: i64,
    pub sense_body_step: i64,
    pub send_vi_step: i64,
    pub synch_offset: i64,
    pub synch_see_offset: i64,
    pub synch_micro_sleep: i64,
    /// Auto mode: cycles to wait for players before kicking off with fewer,
    /// and after time over before quitting.
    pub connect_wait: i64,
    pub game_over_wait: i64,
    /// `gaussian_see` noise rates (player/ball, flags).
    pub dist_noise_rate: f64,
    pub focus_dist_noise_rate: f64,
    pub land_dist_noise_rate: f64,
    pub land_focus_dist_noise_rate: f64,
}

impl Default for ProtocolParams {
    fn default() -> Self {
        ProtocolParams {
            audio_cut_dist: 50.0,
            hear_inc: 1,
            hear_max: 1,
            hear_decay: 1,
            say_msg_size: 10,
            say_coach_msg_size: 128,
            say_coach_cnt_max: 128,
            point_to_ban: 5,
            point_to_duration: 20,
            port: 6000,
            coach_port: 6001,
            olcoach_port: 6002,
            coach: false,
            coach_w_referee: false,
            recv_step: 10,
            send_step: 150,
            sense_body_step: 100,
            send_vi_step: 100,
            synch_offset: 60,
            synch_see_offset: 0,
            synch_micro_sleep: 1,
            connect_wait: 300,
            game_over_wait: 100,
            dist_noise_rate: 0.0125,
            focus_dist_noise_rate: 0.0125,
            land_dist_noise_rate: 0.00125,
            land_focus_dist_noise_rate: 0.00125,
        }
    }
}

impl ProtocolParams {
    /// (name, value) for every field.
    pub fn entries(&self) -> Vec<(&'static str, ParamValue)> {
        use ParamValue::{Bool, Float, Int};
        vec![
            ("audio_cut_dist", Float(self.audio_cut_dist)),
            ("hear_inc", Int(self.hear_inc)),
            ("hear_max", Int(self.hear_max)),
            ("hear_decay", Int(self.hear_decay)),
            ("say_msg_size", Int(self.say_msg_size)),
            ("say_coach_msg_size", Int(self.say_coach_msg_size)),
            ("say_coach_cnt_max", Int(self.say_coach_cnt_max)),
            ("point_to_ban", Int(self.point_to_ban)),
            ("point_to_duration", Int(self.point_to_duration)),
            ("port", Int(self.port)),
            ("coach_port", Int(self.coach_port)),
            ("olcoach_port", Int(self.olcoach_port)),
            ("coach", Bool(self.coach)),
            ("coach_w_referee", Bool(self.coach_w_referee)),
            ("recv_step", Int(self.recv_step)),
            ("send_step", Int(self.send_step)),
            ("sense_body_step", Int(self.sense_body_step)),
            ("send_vi_step", Int(self.send_vi_step)),
            ("synch_offset", Int(self.synch_offset)),
            ("synch_see_offset", Int(self.synch_see_offset)),
            ("synch_micro_sleep", Int(self.synch_micro_sleep)),
            ("connect_wait", Int(self.connect_wait)),
            ("game_over_wait", Int(self.game_over_wait)),
            ("dist_noise_rate", Float(self.dist_noise_rate)),
            ("focus_dist_noise_rate", Float(self.focus_dist_noise_rate)),
            ("land_dist_noise_rate", Float(self.land_dist_noise_rate)),
            ("land_focus_dist_noise_rate", Float(self.land_focus_dist_noise_rate)),
        ]
    }
}

/// rcssserver 19 parameters for features goalmine serve does not have, sent
/// at rcssserver's defaults so that clients find every name they expect.
pub const INERT_PARAMS: &[(&str, &str)] = &[
    ("clang_advice_win", "1"),
    ("clang_define_win", "1"),
    ("clang_del_win", "1"),
    ("clang_info_win", "1"),
    ("clang_mess_delay", "50"),
    ("clang_mess_per_cycle", "1"),
    ("clang_meta_win", "1"),
    ("clang_rule_win", "1"),
    ("clang_win_size", "300"),
    ("fixed_teamname_l", "\"\""),
    ("fixed_teamname_r", "\"\""),
    ("freeform_send_period", "20"),
    ("freeform_wait_period", "600"),
    ("game_log_dated", "1"),
    ("game_log_dir", "\"./\""),
    ("game_log_fixed", "0"),
    ("game_log_fixed_name", "\"rcssserver\""),
    ("game_logging", "1"),
    ("illegal_defense_dist_x", "16.5"),
    ("illegal_defense_duration", "20"),
    ("illegal_defense_width", "40.32"),
    ("keepaway", "0"),
    ("keepaway_length", "20"),
    ("keepaway_log_dated", "1"),
    ("keepaway_log_dir", "\"./\""),
    ("keepaway_log_fixed", "0"),
    ("keepaway_log_fixed_name", "\"rcssserver\""),
    ("keepaway_logging", "1"),
    ("keepaway_start", "-1"),
    ("keepaway_width", "20"),
    ("landmark_file", "\"~/.rcssserver-landmark.xml\""),
    ("log_times", "0"),
    ("old_coach_hear", "0"),
    ("pen_random_winner", "0"),
    ("profile", "0"),
    ("send_comms", "0"),
    ("slow_down_factor", "1"),
    ("start_goal_l", "0"),
    ("start_goal_r", "0"),
    ("team_actuator_noise", "0"),
    ("team_l_start", "\"\""),
    ("team_r_start", "\"\""),
    ("text_log_dated", "1"),
    ("text_log_dir", "\"./\""),
    ("text_log_fixed", "0"),
    ("text_log_fixed_name", "\"rcssserver\""),
    ("text_logging", "1"),
    ("verbose", "0"),
    ("wind_ang", "0"),
    ("wind_random", "0"),
];

/// Parameters only monitors get (the server builds their message for version 999).
const MONITOR_ONLY_PARAMS: &[(&str, &str)] = &[("coach_msg_file", "\"\""), ("max_monitors", "-1")];

/// The visual sensor's observation lengths (rcssserver 19's heteroplayer.cpp;
/// the same for every type): beyond `*_far` a detail may be dropped, beyond
/// `*_too_far` it always is; nothing is seen beyond `*_max_observation`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObservationLengths {
    pub unum_far: f64,
    pub unum_too_far: f64,
    pub team_far: f64,
    pub team_too_far: f64,
    pub player_max: f64,
    pub ball_vel_far: f64,
    pub ball_vel_too_far: f64,
    pub ball_max: f64,
    pub flag_chg_far: f64,
    pub flag_chg_too_far: f64,
    pub flag_max: f64,
}

impl ObservationLengths {
    /// rcssserver 19: 20 m / 40 m, and the pitch diagonal (125.096 m).
    pub fn v19() -> Self {
        let diagonal = math::hypot(pitch::LENGTH, pitch::WIDTH);
        ObservationLengths {
            unum_far: 20.0,
            unum_too_far: 40.0,
            team_far: diagonal,
            team_too_far: diagonal,
            player_max: diagonal,
            ball_vel_far: 20.0,
            ball_vel_too_far: 40.0,
            ball_max: diagonal,
            flag_chg_far: 20.0,
            flag_chg_too_far: 40.0,
            flag_max: diagonal,
        }
    }
}

fn push_value(out: &mut Vec<u8>, v: &ParamValue) {
    match v {
        ParamValue::Float(f) => push_float(out, *f),
        other => out.extend_from_slice(other.to_string().as_bytes()),
    }
}

fn push_pairs<'a>(out: &mut Vec<u8>, head: &str, pairs: impl Iterator<Item = (&'a str, ParamValue)>) {
    out.push(b'(');
    out.extend_from_slice(head.as_bytes());
    out.push(b' ');
    for (name, value) in pairs {
        out.push(b'(');
        out.extend_from_slice(name.as_bytes());
        out.push(b' ');
        push_value(out, &value);
        out.push(b')');
    }
    out.push(b')');
}

/// The `(server_param ...)` message: every parameter sorted by name;
/// monitors also get `coach_msg_file` and `max_monitors`. Built once per
/// server, so it may allocate.
pub fn server_param_message(sp: &ServerParams, proto: &ProtocolParams, for_monitor: bool) -> Vec<u8> {
    server_param_items(sp, proto, for_monitor, |_| true)
}

/// The four `gaussian_see` noise rates, which rcssserver 19 puts in
/// `server_param` only for clients of version 19 and above.
pub const V19_SERVER_PARAMS: [&str; 4] = ["dist_noise_rate", "focus_dist_noise_rate", "land_dist_noise_rate", "land_focus_dist_noise_rate"];

/// `server_param` as a player of version < 19 gets it (helios-base speaks
/// 18): without [`V19_SERVER_PARAMS`], 196 items (checked on the real server).
pub fn server_param_message_before_v19(sp: &ServerParams, proto: &ProtocolParams) -> Vec<u8> {
    server_param_items(sp, proto, false, |name| !V19_SERVER_PARAMS.contains(&name))
}

fn server_param_items(sp: &ServerParams, proto: &ProtocolParams, for_monitor: bool, keep: impl Fn(&str) -> bool) -> Vec<u8> {
    let text = |v: &ParamValue| {
        let mut b = Vec::new();
        push_value(&mut b, v);
        String::from_utf8(b).unwrap_or_default()
    };
    let mut all: Vec<(&str, String)> = sp.entries().iter().map(|(n, v)| (*n, text(v))).collect();
    all.extend(proto.entries().iter().map(|(n, v)| (*n, text(v))));
    let inert = INERT_PARAMS.iter().chain(if for_monitor { MONITOR_ONLY_PARAMS } else { &[] });
    all.extend(inert.map(|(n, v)| (*n, v.to_string())));
    all.sort_by(|a, b| a.0.cmp(b.0));
    all.dedup_by(|a, b| a.0 == b.0);
    all.retain(|(name, _)| keep(name));
    let mut out = Vec::with_capacity(4200);
    out.extend_from_slice(b"(server_param ");
    for (name, value) in &all {
        out.push(b'(');
        out.extend_from_slice(name.as_bytes());
        out.push(b' ');
        out.extend_from_slice(value.as_bytes());
        out.push(b')');
    }
    out.push(b')');
    out
}

/// The `(player_param ...)` message, sorted by name.
pub fn player_param_message(pp: &PlayerParams) -> Vec<u8> {
    let mut all = pp.entries();
    all.sort_by(|a, b| a.0.cmp(b.0));
    let mut out = Vec::with_capacity(1200);
    push_pairs(&mut out, "player_param", all.into_iter());
    out
}

/// One `(player_type ...)` message in rcssserver's fixed field order, as a
/// client of `version` gets it: fields 2-12 since v8, 13-15 since v14, the
/// observation lengths since v18, the noise rates since v19.
pub fn player_type_message(t: &PlayerType, version: u32, obs: &ObservationLengths, proto: &ProtocolParams) -> Vec<u8> {
    let entries = t.entries();
    let keep = match version {
        0..=7 => 1,
        8..=13 => 12,
        _ => entries.len(),
    };
    let mut out = Vec::with_capacity(900);
    let mut extra: Vec<(&str, ParamValue)> = Vec::new();
    if version >= 18 {
        use ParamValue::Float;
        extra.extend([
            ("unum_far_length", Float(obs.unum_far)),
            ("unum_too_far_length", Float(obs.unum_too_far)),
            ("team_far_length", Float(obs.team_far)),
            ("team_too_far_length", Float(obs.team_too_far)),
            ("player_max_observation_length", Float(obs.player_max)),
            ("ball_vel_far_length", Float(obs.ball_vel_far)),
            ("ball_vel_too_far_length", Float(obs.ball_vel_too_far)),
            ("ball_max_observation_length", Float(obs.ball_max)),
            ("flag_chg_far_length", Float(obs.flag_chg_far)),
            ("flag_chg_too_far_length", Float(obs.flag_chg_too_far)),
            ("flag_max_observation_length", Float(obs.flag_max)),
        ]);
    }
    if version >= 19 {
        use ParamValue::Float;
        extra.extend([
            ("dist_noise_rate", Float(proto.dist_noise_rate)),
            ("focus_dist_noise_rate", Float(proto.focus_dist_noise_rate)),
            ("land_dist_noise_rate", Float(proto.land_dist_noise_rate)),
            ("land_focus_dist_noise_rate", Float(proto.land_focus_dist_noise_rate)),
        ]);
    }
    push_pairs(&mut out, "player_type", entries.into_iter().take(keep).chain(extra));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn items(msg: &[u8]) -> Vec<(String, String)> {
        let text = std::str::from_utf8(msg).unwrap();
        let body = text.split_once(' ').unwrap().1;
        body[..body.len() - 1]
            .split(")(")
            .map(|p| {
                let p = p.trim_matches(|c| c == '(' || c == ')');
                let (n, v) = p.split_once(' ').unwrap();
                (n.to_string(), v.to_string())
            })
            .collect()
    }

    #[test]
    fn server_param_has_rcssserver_19s_200_items_sorted() {
        let msg = server_param_message(&ServerParams::default(), &ProtocolParams::default(), false);
        let got = items(&msg);
        assert_eq!(got.len(), 200, "{}", String::from_utf8_lossy(&msg));
        assert!(got.windows(2).all(|w| w[0].0 < w[1].0));
        let get = |n: &str| got.iter().find(|(k, _)| k == n).map(|(_, v)| v.as_str());
        assert_eq!(get("audio_cut_dist"), Some("50"));
        assert_eq!(get("landmark_file"), Some("\"~/.rcssserver-landmark.xml\""));
        assert_eq!(get("ball_decay"), Some("0.94"));
        assert_eq!(get("synch_mode"), Some("0"));
        assert_eq!(get("log_date_format"), Some("\"%Y%m%d%H%M%S-\""));
        assert!(msg.len() < 8192);
        let mon = items(&server_param_message(&ServerParams::default(), &ProtocolParams::default(), true));
        assert_eq!(mon.len(), 202);
        // The real rcssserver 19.0.0 sends a version-18 client 196 items: the
        // same without the four noise rates.
        let v18 = items(&server_param_message_before_v19(&ServerParams::default(), &ProtocolParams::default()));
        assert_eq!(v18.len(), 196);
        assert!(v18.iter().all(|(k, _)| !V19_SERVER_PARAMS.contains(&k.as_str())));
        assert_eq!(v18, got.into_iter().filter(|(k, _)| !V19_SERVER_PARAMS.contains(&k.as_str())).collect::<Vec<_>>());
    }

    #[test]
    fn player_type_in_rcssserver_order() {
        let t = PlayerType::default();
        let msg = player_type_message(&t, 19, &ObservationLengths::v19(), &ProtocolParams::default());
        let text = String::from_utf8(msg).unwrap();
        assert!(text.starts_with("(player_type (id 0)(player_speed_max 1.05)(stamina_inc_max 45)(player_decay 0.4)"), "{text}");
        assert!(text.contains("(catchable_area_l_stretch 1)(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)"));
        assert!(text.ends_with("(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125))"));
        let v13 = String::from_utf8(player_type_message(&t, 13, &ObservationLengths::v19(), &ProtocolParams::default())).unwrap();
        assert!(v13.ends_with("(effort_min 0.6))"), "{v13}");
        let pp = String::from_utf8(player_param_message(&PlayerParams::default())).unwrap();
        assert!(pp.starts_with("(player_param (allow_mult_default_type 0)(catchable_area_l_stretch_max 1.3)"), "{pp}");
        assert_eq!(items(pp.as_bytes()).len(), 29);
    }
}
