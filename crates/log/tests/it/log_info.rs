//! `LogInfo` on the real logs, against what their README and rcl files say.

use crate::common::{rcg, rcl, real_logs, RCGS};
use goalmine_log::LogInfo;

const M1: &str = "rcssserver-19/20261213191635-HELIOS_A_3-vs-HELIOS_B_3";

#[test]
fn summary_of_a_real_v6_match() {
    let (Some(g), Some(c), Some(dir)) = (rcg(&format!("{M1}.rcg.gz")), rcl(&format!("{M1}.rcl.gz")), real_logs()) else { return };
    let path = dir.join(format!("{M1}.rcg.gz"));
    let info = LogInfo::from_rcg(&g, &path);
    assert_eq!(info.file, path.display().to_string());
    assert_eq!((info.version.as_str(), info.server_hint.as_str()), ("v6", "rcssserver >= 18"));
    assert_eq!(info.teams, [Some("HELIOS_A".to_string()), Some("HELIOS_B".to_string())]);
    assert_eq!((info.score, info.frames), ([3, 3], 6749));
    assert_eq!((info.first_cycle, info.last_cycle), (Some(1), Some(6000)));
    // Goals: the rcl's referee calls name the same cycles and sides.
    let rcl_goals: Vec<(u32, String)> =
        c.referee_calls().filter(|(_, _, m)| m.starts_with("goal_l_") || m.starts_with("goal_r_")).map(|(t, _, m)| (t, m[5..6].to_string())).collect();
    assert_eq!(rcl_goals.len(), 6);
    assert_eq!(info.goals.iter().map(|g| (g.cycle, g.side.clone())).collect::<Vec<_>>(), rcl_goals);
    // Catches: one successful CATCH per goalie_catch_ball call.
    assert_eq!(info.catches, c.referee_calls().filter(|(_, _, m)| m.starts_with("goalie_catch_ball_")).count());
    // Kicks: each is matched to an rcl kick command (real_logs::kicks_agree_with_rcl).
    assert_eq!(info.kicks, goalmine_log::align::rcg_kicks(&g).len());
    assert!(info.kicks > 500);
    // Tackles: at most one per executed tackle command (the tackle counters).
    let executed: u32 = g.frames.last().unwrap().players.iter().map(|p| p.counters.tackle).sum();
    assert!(info.tackles > 0 && info.tackles as u32 <= executed, "{} tackles, {executed} commands", info.tackles);
    assert!(info.warnings.is_empty());
    let v: serde_json::Value = serde_json::from_str(&info.to_json()).unwrap();
    assert_eq!(v["score"], serde_json::json!([3, 3]));
    assert_eq!(v["goals"][0], serde_json::json!({"cycle": 3597, "side": "l", "own_goal": false}));
}

#[test]
fn every_real_log_formats_and_hints() {
    let Some(dir) = real_logs() else { return };
    for &(rel, shows, score) in RCGS {
        let Some(g) = rcg(rel) else { return };
        let info = LogInfo::from_rcg(&g, dir.join(rel));
        assert_eq!((info.frames, info.score), (shows, score), "{rel}");
        assert_eq!(info.goals.len() as u32, g.goals_from_playmodes().iter().sum::<u32>(), "{rel}");
        let want = match rel {
            r if r.contains("193640") => ("json", "rcssserver 19.0.0"),
            r if r.contains("192515") => ("v5", "rcssserver >= 18"),
            r if r.starts_with("rcssserver-19") => ("v6", "rcssserver >= 18"),
            r if r.ends_with(".v3.rcg.gz") => ("v3", "rcssserver 8-11 (or converted)"),
            r if r.ends_with(".v4.rcg.gz") => ("v4", "converted from rcssserver >= 18"),
            // rcssserver 17.0.1 and 15.2.2 (README).
            r if r.contains("incomplete") || r.contains("20220510") => ("v5", "rcssserver 16-17"),
            r if r.contains("header-only") => ("v5", "rcssserver 15-16"),
            _ => ("v5", "rcssserver 13-15"),
        };
        assert_eq!((info.version.as_str(), info.server_hint.as_str()), want, "{rel}");
        assert_eq!(info.warnings.is_empty(), !rel.contains("incomplete"), "{rel}: {:?}", info.warnings);
    }
}
