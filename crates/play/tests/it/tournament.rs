//! Tournaments: the schedule, determinism across worker counts, logs, progress.

use crate::common::{strongest, temp_dir, weakest};
use goalmine_core::Profile;
use goalmine_play::{play_preset_match, play_tournament, play_tournament_with, LogOptions, MatchConfig, MatchObserver, TournamentConfig};
use std::sync::atomic::{AtomicUsize, Ordering};

fn short_profile() -> Profile {
    MatchConfig::new(Profile::v19(), 0).with_cycles(200).unwrap().profile
}

#[test]
fn results_do_not_depend_on_the_number_of_workers() {
    let teams = [weakest(), strongest(), weakest()];
    let cfg = TournamentConfig::new(short_profile(), 1, 99, 1);
    let calls = AtomicUsize::new(0);
    let one = play_tournament(&cfg, &teams, &|done, total| {
        calls.fetch_add(1, Ordering::Relaxed);
        assert!(done <= total && total == 6);
        true
    })
    .unwrap();
    assert_eq!(calls.load(Ordering::Relaxed), 6);
    let two = play_tournament(&TournamentConfig { workers: 2, ..cfg.clone() }, &teams, &|_, _| true).unwrap();
    assert_eq!(one, two);
    assert_eq!(one.len(), 6);
    for (i, m) in one.iter().enumerate() {
        assert_eq!(m.spec.index, i);
        assert_eq!((m.left.as_str(), m.right.as_str()), (teams[m.spec.left].name.as_str(), teams[m.spec.right].name.as_str()));
        // Full time may overrun by a cycle, as rcssserver's does (a goal or an
        // offside in the last cycle: referee/clock.rs).
        assert!((200..=201).contains(&m.result.cycles), "{} cycles", m.result.cycles);
        // A tournament match is the match of its seed.
        let alone = play_preset_match(&MatchConfig::new(short_profile(), m.spec.seed), &teams[m.spec.left], &teams[m.spec.right], &mut ()).unwrap();
        assert_eq!(alone, m.result);
    }
}

struct CountFrames(usize);
impl MatchObserver for CountFrames {
    fn frame(&mut self, _: &goalmine_core::Frame) {
        self.0 += 1;
    }
}

#[test]
fn observers_logs_and_cancelling() {
    let dir = temp_dir("tour-logs");
    let teams = [weakest(), strongest()];
    let mut cfg = TournamentConfig::new(short_profile(), 2, 5, 2);
    cfg.log = Some(LogOptions::new(&dir).gzip(true));
    let played = play_tournament_with(&cfg, &teams, |_| CountFrames(0), &|_, _| true).unwrap();
    assert_eq!(played.len(), 4);
    let mut names: Vec<String> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    assert_eq!(names.len(), 8, "rcg + rcl per match, no staging left: {names:?}");
    for (rec, frames) in &played {
        let files = rec.result.log.as_ref().unwrap();
        let prefix = format!("{:04}-", rec.spec.index);
        assert!(files.rcg.file_name().unwrap().to_str().unwrap().starts_with(&prefix));
        let rcg = goalmine_log::read_rcg(&files.rcg).unwrap();
        assert_eq!(rcg.frames.len(), frames.0);
        assert_eq!(rcg.final_score(), Some(rec.result.score));
    }
    let _ = std::fs::remove_dir_all(&dir);

    let cfg = TournamentConfig::new(short_profile(), 3, 5, 1);
    let err = play_tournament(&cfg, &teams, &|done, _| done < 2).unwrap_err();
    assert_eq!(err.kind(), "cancelled");
    assert!(err.to_string().contains("after 2 of 6"), "{err}");
}
