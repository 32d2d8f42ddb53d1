//! Shot extraction (log -> detector -> table) on the real rcssserver-19 logs
//! of shared/data/real-logs, against what is read here independently: the
//! show lines and goals of the README's table, the teams and match id of
//! the file names, and the rcl's kick commands aligned by goalmine-log's
//! `align_kicks` on the whole files; and the kicks the detector follows
//! against the shots it detects.

use goalmine_log::{align_kicks, read_rcg, read_rcl};
use goalmine_mining::{extract_log, extract_logs, match_id, DetectorOptions, ExtractOptions, Fate, LogShots, ShotDetector, ShotTable};
use std::path::PathBuf;

/// The repository's `../shared/data/real-logs` (or `$GOALMINE_REAL_LOGS`, for a
/// checkout elsewhere, e.g. a git worktree), `rcssserver-19/` in it.
fn dir() -> PathBuf {
    let root = std::env::var_os("GOALMINE_REAL_LOGS")
        .map_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/real-logs"), PathBuf::from);
    root.join("rcssserver-19")
}

/// The game logs, or None (the test skips, saying so) when the folder is absent.
fn logs() -> Option<Vec<String>> {
    let mut v: Vec<String> = std::fs::read_dir(dir())
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path().display().to_string())).filter(|p| p.contains(".rcg")).collect())
        .unwrap_or_default();
    v.sort();
    if v.is_empty() {
        eprintln!("SKIPPED: {} not found", dir().display());
        return None;
    }
    Some(v)
}

/// (file name part, show lines, goals incl. none of the shoot-out): the README of real-logs.
const TABLE: [(&str, u64, u32); 5] = [
    ("HELIOS_A_3-vs-HELIOS_B_3", 6749, 6),
    ("HELIOS_A_4-vs-HELIOS_B_3", 6859, 7),
    ("HELIOS_A_1_2-vs-HELIOS_B_1_4", 3838, 2),
    ("HELIOS_A_1-vs-HELIOS_B_4", 6789, 5),
    ("HELIOS_A_7-vs-HELIOS_B_1", 6789, 8),
];

#[test]
fn every_log_gives_its_shows_goals_teams_and_profile() {
    let Some(paths) = logs() else { return };
    assert_eq!(paths.len(), TABLE.len());
    for path in &paths {
        let (_, shows, goals) = TABLE.iter().find(|(name, ..)| path.contains(&format!("-{name}.rcg"))).expect("a log of the table");
        let got = extract_log(path, &ExtractOptions::default()).unwrap();
        assert_eq!((got.frames, got.goals), (*shows, *goals), "{path}");
        assert_eq!(got.profile, "v19", "{path}: named for the era of the log's own server_param line");
        assert!(!got.shots.is_empty() && got.warnings.is_empty(), "{path}");
        let id = match_id(path);
        assert!(path.ends_with(&format!("{id}.rcg.gz")) && id.starts_with("2026121319"), "{path}: {id}");
        for t in [&got.shots, &got.blocked] {
            assert!(t.source.iter().all(|s| s == path) && t.match_id.iter().all(|m| *m == id));
            assert!(t.left_team.iter().all(|n| n == "HELIOS_A") && t.right_team.iter().all(|n| n == "HELIOS_B"));
        }
    }
}

/// How many rows of `t` `align_kicks` ties to a kick command of the rcl: the
/// rcg kick shown at `cycle + 1` by that shooter has a command.
fn aligned(t: &ShotTable, matches: &[goalmine_log::KickMatch]) -> usize {
    (0..t.len())
        .filter(|&i| {
            let side = if t.side[i] == "l" { goalmine_core::Side::Left } else { goalmine_core::Side::Right };
            let show = t.cycle[i] as u32 + 1;
            matches.iter().any(|m| m.show_time == show && m.player.side == side && m.player.unum == t.shooter_unum[i] as u8 && m.rcl_index.is_some())
        })
        .count()
}

#[test]
fn the_rcl_beside_a_log_confirms_its_kicks() {
    let Some(paths) = logs() else { return };
    let mut checked = 0;
    for path in &paths {
        let got = extract_log(path, &ExtractOptions::default()).unwrap();
        let Some(rcl) = &got.rcl else {
            // The JSON log has no rcl beside it.
            assert!(path.contains("HELIOS_A_1-vs-HELIOS_B_4"), "{path}: no rcl found");
            continue;
        };
        assert!(rcl.path.display().to_string().ends_with(".rcl.gz"));
        let rows = got.shots.len() + got.blocked.len();
        // Kicks and tackles: align_kicks ties the kicks to their commands; a
        // tackle (HELIOS shoots with tackles too) has its own command.
        let matches = align_kicks(&read_rcg(path).unwrap(), &read_rcl(&rcl.path).unwrap());
        let by_align = aligned(&got.shots, &matches) + aligned(&got.blocked, &matches);
        eprintln!("{path}: {rows} kicks, {} confirmed, {by_align} aligned", rcl.confirmed);
        assert!(rcl.confirmed >= by_align && rcl.confirmed <= rows, "{path}");
        assert!(rcl.confirmed * 100 >= rows * 95, "{path}: a real server logs every kick's command");
        checked += 1;
    }
    assert_eq!(checked, 4);
}

#[test]
fn many_logs_on_threads_give_the_files_in_order_and_failures_apart() {
    let Some(mut paths) = logs() else { return };
    paths.truncate(2);
    paths.insert(1, dir().join("no-such-log.rcg").display().to_string());
    let mut seen = vec![];
    let got = extract_logs(&paths, &ExtractOptions::default(), 2, &mut |done, total, path| seen.push((done, total, path.to_string())));
    assert_eq!(got.len(), 3);
    assert_eq!(seen.iter().map(|s| s.0).collect::<Vec<_>>(), [1, 2, 3]);
    assert!(seen.iter().all(|s| s.1 == 3));
    let err = got[1].as_ref().unwrap_err().to_string();
    assert!(err.contains("no-such-log.rcg"), "{err}");
    for i in [0, 2] {
        let one: LogShots = extract_log(&paths[i], &ExtractOptions::default()).unwrap();
        // Debug text: NaN variables (no such defender) compare equal there.
        assert_eq!(format!("{:?}", got[i].as_ref().unwrap()), format!("{one:?}"), "{}", paths[i]);
    }
}

#[test]
fn every_kick_followed_has_the_fate_of_its_detected_shot() {
    let Some(path) = logs().and_then(|v| v.into_iter().next()) else { return };
    let rcg = read_rcg(&path).unwrap();
    let profile = rcg.header.profile();
    let mut det = ShotDetector::new(&profile, DetectorOptions::default()).with_player_types(rcg.header.player_types.clone());
    for f in &rcg.frames {
        // Every kick and tackle this frame shows, asked for before the frame (as an intent is).
        for p in f.players.iter().filter(|p| p.is_enabled() && (p.kicked() || p.has(goalmine_core::state::TACKLE))) {
            det.follow(p.id());
        }
        det.push(f);
    }
    let found = det.finish();
    assert!(found.fates.len() > 1000, "a full match has over a thousand kicks: {}", found.fates.len());
    for s in found.shots.iter().chain(&found.blocked) {
        let k = found.fates.iter().find(|k| k.shooter == s.shooter && k.cycle == s.cycle).unwrap_or_else(|| panic!("the kick of {s:?} is followed"));
        assert!(k.goal_directed, "{s:?}");
        match k.fate {
            Fate::Ended { outcome, .. } => assert_eq!(outcome, s.outcome, "{s:?} / {k:?}"),
            other => panic!("{s:?} / {other:?}"),
        }
    }
    let shots = found.fates.iter().filter(|k| k.goal_directed && k.fate.is_shot()).count();
    assert_eq!(shots, found.shots.len(), "the goal-directed kicks that end as shots are the detector's shots");
}
