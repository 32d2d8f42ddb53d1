//! goalmine's team against `goalmine serve --synch` over loopback UDP: the
//! whole protocol path (handshake, fullstate, think/done, the logs), next
//! to the in-process match of the same seed.

use crate::loopback::{udp_match, LOG_START};
use goalmine_core::{Frame, Profile};
use goalmine_log::rcl::{Command, RclEvent, Sender};
use goalmine_log::{read_rcg, read_rcl};
use goalmine_play::{play_preset_match, LogOptions, MatchConfig, MatchResult};
use goalmine_team::preset;
use std::path::{Path, PathBuf};

fn in_process(seed: u64, cycles: u32, dir: &Path) -> MatchResult {
    let mut log = LogOptions::new(dir);
    log.start_unix_secs = Some(LOG_START);
    let cfg = MatchConfig::new(Profile::v19(), seed).with_cycles(cycles).unwrap().with_log(log);
    let mid = preset("mid").unwrap();
    play_preset_match(&cfg, &mid, &mid, &mut ()).unwrap()
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("goalmine-net-it-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Body commands and turn_necks per side, as the server's rcl recorded them.
fn rcl_commands(path: &Path, names: &[String; 2]) -> [u64; 2] {
    let mut counts = [0u64; 2];
    for e in read_rcl(path).unwrap().entries {
        if let RclEvent::Commands { sender: Sender::Player { team, .. }, commands } = &e.event {
            let side = names.iter().position(|n| n == team).expect("a team of the match");
            counts[side] += commands.iter().filter(|c| matches!(c, Command::Body(_) | Command::TurnNeck(_))).count() as u64;
        }
    }
    counts
}

/// The first frame (index) where two frame streams differ, if any.
fn first_difference(a: &[Frame], b: &[Frame]) -> Option<usize> {
    a.iter().zip(b).position(|(x, y)| x != y).or((a.len() != b.len()).then(|| a.len().min(b.len())))
}

/// A frame as a v5 game log has it: the served log is ULG6 (as rcssserver
/// 19's), the in-process one ULG5, without focus points and change_focus.
fn as_v5(frames: &[Frame]) -> Vec<Frame> {
    let mut out = frames.to_vec();
    for p in out.iter_mut().flat_map(|f| f.players.iter_mut()) {
        p.focus = None;
        p.counters.change_focus = 0;
    }
    out
}

fn check_match(seed: u64, cycles: u32) {
    let dir = temp_dir(&format!("loopback-{seed}-{cycles}"));
    let udp = udp_match(seed, cycles, Some(&dir.join("udp")));
    let files = udp.server.log.clone().unwrap();
    assert!(udp.server.finished && udp.teams.iter().all(|t| t.finished), "{:?}", udp.server);
    assert_eq!(udp.server.cycles, cycles);
    assert_eq!(udp.server.missed_cycles, 0, "every think was answered");
    assert_eq!(udp.teams.iter().map(|t| t.side.index()).collect::<Vec<_>>(), [0, 1]);
    // Synch mode loses nothing: each command sent is in the server's rcl.
    let sent = [udp.teams[0].commands_sent, udp.teams[1].commands_sent];
    assert_eq!(rcl_commands(files.rcl.as_ref().unwrap(), &udp.server.team_names), sent);
    assert!(sent.iter().all(|&n| n > u64::from(cycles)), "{sent:?}");
    for t in &udp.teams {
        assert_eq!(t.score, udp.server.score, "the clients heard the goals");
    }

    // The same seeds over UDP again: the same match, frame for frame.
    let again = udp_match(seed, cycles, Some(&dir.join("again")));
    let frames = read_rcg(&files.rcg).unwrap().frames;
    let frames_again = read_rcg(&again.server.log.as_ref().unwrap().rcg).unwrap().frames;
    assert_eq!(first_difference(&frames, &frames_again), None, "deterministic over UDP");
    assert_eq!((again.server.score, again.teams[0].intents.len()), (udp.server.score, udp.teams[0].intents.len()));

    // In-process with the same seeds: both game logs start at show 1, as
    // rcssserver's (the server also records the frames after time over), and
    // the matches part at the first decision that the fullstate view changes
    // (see the README).
    let inproc = in_process(seed, cycles, &dir.join("inproc"));
    let frames_inproc = read_rcg(&inproc.log.as_ref().unwrap().rcg).unwrap().frames;
    assert_eq!((frames.first().map(|f| f.time), frames_inproc.first().map(|f| f.time)), (Some(1), Some(1)));
    let played = as_v5(&frames[..frames_inproc.len()]);
    let same_until = first_difference(&played, &frames_inproc).map(|i| frames_inproc[i].time);
    eprintln!(
        "seed {seed}, {cycles} cycles: UDP {:?} shots {:?}; in-process {:?} shots {:?}; game logs equal until cycle {:?}",
        udp.server.score,
        [udp.teams[0].intents.len(), udp.teams[1].intents.len()],
        inproc.score,
        [inproc.stats[0].shots, inproc.stats[1].shots],
        same_until
    );
    assert!(same_until.is_none_or(|t| t > 1), "the kick-off is the same");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_short_match_over_udp_loses_no_command_and_repeats_itself() {
    check_match(3, 200);
}

#[test]
#[ignore = "two full 6000-cycle matches over UDP and one in-process (~1 min in debug builds)"]
fn a_full_match_over_udp() {
    check_match(1, 6000);
}
