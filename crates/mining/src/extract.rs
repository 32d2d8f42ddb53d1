//! Shot extraction from game logs: log -> [`ShotDetector`] -> [`ShotTable`],
//! one file or many on worker threads, each file's kicks confirmed against
//! the command log beside it when there is one.
//!
//! The detector is built from the log's own header ([`Header::profile`],
//! its player types), so a log of any server version is judged with the
//! physics that played it.

// `LogError` carries its whole location (path, line, offset; see goalmine-log):
// large, but only on the cold error path.
#![allow(clippy::result_large_err)]

use crate::context::SigmaModel;
use crate::detector::{DetectorOptions, ShotDetector};
use crate::table::{Provenance, ShotTable};
use goalmine_core::{PlayMode, Profile};
use goalmine_log::{read_rcl_with, BallCommands, Header, LogError, RcgReader, ReadOptions, Record};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;

/// How to extract.
#[derive(Clone, Copy)]
pub struct ExtractOptions<'a> {
    /// The detector's options; its `sigma` is replaced by `sigma(profile)`.
    pub detector: DetectorOptions,
    /// Reads malformed records as warnings instead of failing the file.
    pub lenient: bool,
    /// Kok's kick-noise model for a log's physics profile (Kok's fit, or a
    /// refit to the profile, which needs the engine: the caller supplies it).
    pub sigma: &'a (dyn Fn(&Profile) -> SigmaModel + Sync),
}

impl Default for ExtractOptions<'_> {
    fn default() -> Self {
        ExtractOptions { detector: DetectorOptions::default(), lenient: false, sigma: &|_| SigmaModel::KOK }
    }
}

impl std::fmt::Debug for ExtractOptions<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ExtractOptions").field("detector", &self.detector).field("lenient", &self.lenient).finish_non_exhaustive()
    }
}

/// The command log beside a game log and what it confirms.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RclCheck {
    pub path: PathBuf,
    /// Detected kicks (shots and blocked) it has a `(kick ...)` or
    /// `(tackle ...)` by the kicker for, in the alignment window of
    /// `goalmine_log::align_kicks`; 0 when the rcl cannot be read.
    pub confirmed: usize,
}

/// What one game log gave.
#[derive(Debug, Clone, PartialEq)]
pub struct LogShots {
    pub path: String,
    pub shots: ShotTable,
    pub blocked: ShotTable,
    /// Shows read.
    pub frames: u64,
    /// Goals by the play modes (each change into `goal_l` / `goal_r`).
    pub goals: u32,
    /// The reader's warnings (lenient reads).
    pub warnings: Vec<String>,
    /// The physics profile's name (from the log's header).
    pub profile: String,
    pub rcl: Option<RclCheck>,
}

/// `20261213191635-HELIOS_A_3-vs-HELIOS_B_3` for `.../20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz`.
pub fn match_id(path: &str) -> String {
    let name = Path::new(path).file_name().map_or_else(|| path.to_string(), |n| n.to_string_lossy().into_owned());
    let name = name.strip_suffix(".gz").unwrap_or(&name);
    name.strip_suffix(".rcg").unwrap_or(name).to_string()
}

/// The detector for a log whose header is `h`.
fn detector_for(h: &Header, opts: &ExtractOptions<'_>) -> ShotDetector {
    let profile = h.profile();
    let detector = DetectorOptions { sigma: (opts.sigma)(&profile), ..opts.detector };
    ShotDetector::new(&profile, detector).with_player_types(h.player_types.clone())
}

/// The shots and blocked kicks of one game log (.rcg of any version, gzip or not).
pub fn extract_log(path: &str, opts: &ExtractOptions<'_>) -> Result<LogShots, LogError> {
    let mut reader = RcgReader::open(path, ReadOptions { lenient: opts.lenient, ..ReadOptions::default() })?;
    let mut det: Option<ShotDetector> = None;
    let mut teams: [Option<String>; 2] = [None, None];
    let mut goals = 0;
    let mut last_mode = PlayMode::BeforeKickOff;
    while let Some(rec) = reader.next() {
        match rec? {
            Record::Show(f) => {
                let d = det.get_or_insert_with(|| detector_for(reader.header(), opts));
                if f.play_mode != last_mode && f.play_mode.is_goal() {
                    goals += 1;
                }
                last_mode = f.play_mode;
                d.push_owned(f);
            }
            Record::Team(t) => {
                for (slot, name) in teams.iter_mut().zip(t.names) {
                    if name.is_some() {
                        *slot = name;
                    }
                }
            }
            _ => {}
        }
    }
    let warnings = reader.warnings().iter().map(|w| w.to_string()).collect();
    let (frames, profile, found) = match det {
        Some(d) => (d.frames_seen(), d.profile().name.clone(), d.finish()),
        None => (0, reader.header().profile().name, Default::default()),
    };
    let [left_team, right_team] = teams.map(Option::unwrap_or_default);
    let from = Provenance { source: path.to_string(), match_id: match_id(path), left_team, right_team, profile: profile.clone() };
    let mut shots = ShotTable::new();
    shots.extend(&found.shots, &from);
    let mut blocked = ShotTable::new();
    blocked.extend(&found.blocked, &from);
    let rcl = rcl_beside(path).map(|rcl_path| {
        let confirmed = confirmed_by_rcl(&rcl_path, &[&shots, &blocked]);
        RclCheck { path: rcl_path, confirmed }
    });
    Ok(LogShots { path: path.to_string(), shots, blocked, frames, goals, warnings, profile, rcl })
}

/// `x.rcg.gz` -> `x.rcl.gz` (or `x.rcl`), when it exists.
pub fn rcl_beside(path: &str) -> Option<PathBuf> {
    let p = Path::new(path);
    let name = p.file_name()?.to_string_lossy().into_owned();
    let stem = name.strip_suffix(".gz").unwrap_or(&name).strip_suffix(".rcg")?;
    [format!("{stem}.rcl.gz"), format!("{stem}.rcl")].into_iter().map(|n| p.with_file_name(n)).find(|c| c.is_file())
}

/// How many rows of `tables` the rcl at `rcl_path` has a ball command for
/// (read leniently; a broken rcl confirms nothing). A row's `cycle` is the
/// kick command's; the show with its KICK bit is the next one.
fn confirmed_by_rcl(rcl_path: &Path, tables: &[&ShotTable]) -> usize {
    let Ok(rcl) = read_rcl_with(rcl_path, ReadOptions::lenient()) else { return 0 };
    let commands = BallCommands::of(&rcl);
    let mut confirmed = 0;
    for t in tables {
        for i in 0..t.len() {
            let team = if t.side[i] == "l" { &t.left_team[i] } else { &t.right_team[i] };
            let show_time = t.cycle[i].max(0) as u32 + 1;
            confirmed += usize::from(commands.confirm(team, t.shooter_unum[i] as u8, show_time));
        }
    }
    confirmed
}

/// [`extract_log`] over many files on `workers` threads (at least 1),
/// results in the order of `paths`. `progress(done, total, path)` is called
/// on the calling thread as each file finishes. A file that fails to read
/// does not stop the others.
pub fn extract_logs(
    paths: &[String],
    opts: &ExtractOptions<'_>,
    workers: usize,
    progress: &mut dyn FnMut(usize, usize, &str),
) -> Vec<Result<LogShots, LogError>> {
    let total = paths.len();
    let workers = workers.clamp(1, total.max(1));
    let next = AtomicUsize::new(0);
    let (tx, rx) = mpsc::channel::<(usize, Result<LogShots, LogError>)>();
    let mut out: Vec<Option<Result<LogShots, LogError>>> = (0..total).map(|_| None).collect();
    std::thread::scope(|s| {
        for _ in 0..workers {
            let tx = tx.clone();
            let next = &next;
            s.spawn(move || loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(path) = paths.get(i) else { break };
                if tx.send((i, extract_log(path, opts))).is_err() {
                    break;
                }
            });
        }
        drop(tx);
        for (done, (i, r)) in rx.iter().enumerate() {
            progress(done + 1, total, &paths[i]);
            out[i] = Some(r);
        }
    });
    out.into_iter().flatten().collect()
}
