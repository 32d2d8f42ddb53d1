//! The shared rcssserver-19 logs: pairing, refusal of a foreign or shifted
//! rcl, truncated files.

use crate::temp_dir;
use goalmine_replay::{load_match, replay, ReplayError, ReplayOptions};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// `shared/data/real-logs/rcssserver-19` in the nearest folder above the crate that has it.
fn real_logs() -> Option<PathBuf> {
    Path::new(env!("CARGO_MANIFEST_DIR")).ancestors().map(|a| a.join("shared/data/real-logs/rcssserver-19")).find(|d| d.is_dir())
}
const SHORT: &str = "20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4";
const OTHER: &str = "20261213191635-HELIOS_A_3-vs-HELIOS_B_3";

fn log(name: &str, ext: &str) -> Option<PathBuf> {
    let p = real_logs()?.join(format!("{name}.{ext}.gz"));
    p.exists().then_some(p)
}

fn gunzip(p: &Path) -> Vec<u8> {
    let mut out = Vec::new();
    flate2::read::GzDecoder::new(std::fs::File::open(p).unwrap()).read_to_end(&mut out).unwrap();
    out
}

#[test]
fn a_real_match_pairs_with_its_rcl() {
    let (Some(rcg), Some(rcl)) = (log(SHORT, "rcg"), log(SHORT, "rcl")) else { return };
    let m = load_match(&rcg, &rcl, false).unwrap();
    assert!(m.command_agreement > 0.99, "{}", m.command_agreement);
    assert!(m.cycles.len() > 2000, "{}", m.cycles.len());
    assert!(m.warnings.is_empty(), "{:?}", m.warnings);
}

#[test]
fn an_rcl_of_another_match_is_refused() {
    let (Some(rcg), Some(rcl)) = (log(SHORT, "rcg"), log(OTHER, "rcl")) else { return };
    let err = load_match(&rcg, &rcl, false).unwrap_err();
    assert_eq!(err.kind(), "rcl_not_this_match", "{err}");
    let msg = err.to_string();
    // Same team names (HELIOS_A, HELIOS_B): told apart by the commands.
    assert!(msg.contains("HELIOS_A_1_2") && msg.contains("HELIOS_A_3") && msg.contains("no more than"), "{msg}");
}

#[test]
fn an_rcl_of_other_teams_is_refused_by_name() {
    let (Some(rcg), Some(rcl)) = (log(SHORT, "rcg"), log(SHORT, "rcl")) else { return };
    let dir = temp_dir("teams");
    std::fs::create_dir_all(&dir).unwrap();
    let renamed = dir.join("renamed.rcl");
    std::fs::write(&renamed, String::from_utf8(gunzip(&rcl)).unwrap().replace("HELIOS_", "CYRUS_")).unwrap();
    let err = load_match(&rcg, &renamed, false).unwrap_err();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(err.kind(), "rcl_not_this_match", "{err}");
    assert!(err.to_string().contains("CYRUS_A"), "{err}");
}

/// The rcl with every time shifted by `shift` cycles.
fn shifted_rcl(rcl: &Path, shift: u32, dir: &Path) -> PathBuf {
    let text = String::from_utf8(gunzip(rcl)).unwrap();
    let mut out = String::new();
    for line in text.lines() {
        let (time, rest) = line.split_once(',').unwrap();
        out.push_str(&format!("{},{rest}\n", time.parse::<u32>().unwrap() + shift));
    }
    std::fs::create_dir_all(dir).unwrap();
    let p = dir.join("shifted.rcl");
    std::fs::write(&p, out).unwrap();
    p
}

#[test]
fn misaligned_cycles_are_refused_with_the_shift_that_would_fit() {
    let (Some(rcg), Some(rcl)) = (log(SHORT, "rcg"), log(SHORT, "rcl")) else { return };
    let dir = temp_dir("shift");
    let shifted = shifted_rcl(&rcl, 2, &dir);
    let err = load_match(&rcg, &shifted, false).unwrap_err();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(err.kind(), "rcl_misaligned", "{err}");
    let ReplayError::Misaligned { best_shift, agreement, .. } = &err else { unreachable!() };
    assert!(*agreement < 0.9);
    assert_eq!(best_shift.0, 2, "{err}");
    assert!(err.to_string().contains("shifted by +2 cycles"), "{err}");
}

#[test]
fn truncated_files_replay_what_they_hold_with_a_warning() {
    let (Some(rcg), Some(rcl)) = (log(SHORT, "rcg"), log(SHORT, "rcl")) else { return };
    let dir = temp_dir("trunc");
    std::fs::create_dir_all(&dir).unwrap();
    let full = load_match(&rcg, &rcl, false).unwrap();
    // The rcl cut in the middle of a line, at about a third.
    let text = gunzip(&rcl);
    let cut = dir.join("cut.rcl");
    std::fs::File::create(&cut).unwrap().write_all(&text[..text.len() / 3 + 7]).unwrap();
    let m = load_match(&rcg, &cut, false).unwrap();
    assert!(m.cycles.len() < full.cycles.len() / 2 && m.cycles.len() > full.cycles.len() / 5, "{} of {}", m.cycles.len(), full.cycles.len());
    assert!(m.warnings.iter().any(|w| w.contains("not replayed")), "{:?}", m.warnings);
    // The rcg cut (gzip stream ends early).
    let gz = std::fs::read(&rcg).unwrap();
    let cut_rcg = dir.join("cut.rcg.gz");
    std::fs::write(&cut_rcg, &gz[..gz.len() / 2]).unwrap();
    let opts = ReplayOptions { draws: 10, ..ReplayOptions::default() };
    let report = replay(&[(cut_rcg, rcl.clone())], &opts, &|_, _| true).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(report.cycles > 100 && report.cycles < full.cycles.len(), "{}", report.cycles);
    assert!(report.warnings.iter().any(|w| w.contains("truncated") || w.contains("ends early")), "{:?}", report.warnings);
}
