//! The match runner with server and team processes: rows for every
//! outcome, the rest of the batch going on.

use crate::common::temp_dir;
use goalmine_core::Profile;
use goalmine_play::external::{play_server_matches, ServerMatch, ServerMatchStatus};
use goalmine_play::{play_preset_match, LogOptions, MatchConfig};
use std::time::{Duration, Instant};

/// A stand-in server: binds its player port, waits, then runs `then`.
fn stand_in_server(wait_secs: f64, then: &str) -> String {
    format!(
        "python3 -c \"import socket,time; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(('127.0.0.1', {{port}})); time.sleep({wait_secs})\"; {then}"
    )
}

#[test]
fn a_crashing_team_gets_its_row_and_the_other_match_goes_on() {
    let dir = temp_dir("server-runner");
    // The match the stand-in server "plays": its logs, written in-process.
    let played = dir.join("played");
    let cfg = MatchConfig::new(Profile::v19(), 5).with_cycles(40).unwrap().with_log(LogOptions::new(&played));
    let mid = goalmine_team::preset("mid").unwrap();
    let truth = play_preset_match(&cfg, &mid, &mid, &mut ()).unwrap();
    let files = truth.log.as_ref().unwrap();
    let rcl = files.rcl.clone().unwrap();

    let mut crash = ServerMatch::new(&stand_in_server(30.0, "true"), ["false", "sleep 30"], ["A", "B"], 1, dir.join("m0"));
    crash.timeout = Duration::from_secs(60);
    let copy = format!("cp '{}' '{}' {{log_dir}}/", files.rcg.display(), rcl.display());
    let good = ServerMatch::new(&stand_in_server(0.3, &copy), ["true", "true"], ["A", "B"], 2, dir.join("m1"));
    let started = Instant::now();
    let rows = play_server_matches(&[crash, good], 2, &|_, _| true);
    assert!(started.elapsed() < Duration::from_secs(20), "the crash ended its match at once: {:?}", started.elapsed());

    assert_eq!(rows[0].status, ServerMatchStatus::LeftCrashed, "{:?}", rows[0]);
    assert!(rows[0].detail.contains("exit code 1") && rows[0].detail.contains("false"), "{}", rows[0].detail);
    assert!(rows[0].logs.is_none());

    assert_eq!(rows[1].status, ServerMatchStatus::Ok, "{:?}", rows[1]);
    let logs = rows[1].logs.as_ref().unwrap();
    assert_eq!([logs.sides[0].goals, logs.sides[1].goals], truth.score);
    assert_eq!(logs.sides[0].name.as_deref(), Some(truth.team_names[0].as_str()));
    assert_eq!((logs.sides[0].players, logs.sides[1].players), (11, 11));
    assert_eq!(logs.last_cycle, truth.cycles);
    assert!(logs.rcl.is_some(), "the rcl beside the rcg is found");
    assert!(rows[0].ports.iter().all(|p| !rows[1].ports.contains(p)), "each match on its own ports");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_server_that_never_listens_or_writes_no_log_is_a_server_failure() {
    let dir = temp_dir("server-runner-fail");
    let mut deaf = ServerMatch::new("sleep 30 # {port}", ["true", "true"], ["A", "B"], 1, dir.join("m0"));
    deaf.server_start_timeout = Duration::from_millis(500);
    let quiet = ServerMatch::new(&stand_in_server(0.2, "true"), ["true", "true"], ["A", "B"], 2, dir.join("m1"));
    let rows = play_server_matches(&[deaf, quiet], 1, &|_, _| true);
    assert_eq!(rows[0].status, ServerMatchStatus::ServerFailed);
    assert!(rows[0].detail.contains("did not listen"), "{}", rows[0].detail);
    assert_eq!(rows[1].status, ServerMatchStatus::ServerFailed);
    assert!(rows[1].detail.contains("without writing a game log"), "{}", rows[1].detail);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_team_that_never_connects_ends_its_match_at_the_timeout_with_a_row() {
    let dir = temp_dir("server-runner-timeout");
    // A server that waits for players who never come, as auto mode does.
    let mut waiting = ServerMatch::new(&stand_in_server(30.0, "true"), ["true", "sleep 30"], ["A", "B"], 1, dir.join("m0"));
    waiting.timeout = Duration::from_secs(2);
    let crash = ServerMatch::new(&stand_in_server(30.0, "true"), ["true", "exit 4"], ["A", "B"], 2, dir.join("m1"));
    let rows = play_server_matches(&[waiting, crash], 2, &|_, _| true);
    assert_eq!(rows[0].status, ServerMatchStatus::Timeout);
    let d = &rows[0].detail;
    assert!(d.contains("the right team's command was still running") && d.contains("the left team's command had ended (exit code 0)"), "{d}");
    assert!(d.contains("waits for all 22 players"), "{d}");
    assert_eq!(rows[1].status, ServerMatchStatus::RightCrashed, "{:?}", rows[1]);
    assert!(rows[1].detail.contains("exit code 4"));
    std::fs::remove_dir_all(&dir).unwrap();
}
