//! The logs a server wrote for one match, and what they show.

use goalmine_log::read_rcg;
use std::path::{Path, PathBuf};

/// What the game log shows of one side.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SideSeen {
    /// The team name of the log's team record.
    pub name: Option<String>,
    /// The most players of the side enabled in one frame.
    pub players: usize,
    pub goals: u32,
}

/// A match's logs.
#[derive(Debug, Clone, PartialEq)]
pub struct MatchLogs {
    pub rcg: PathBuf,
    pub rcl: Option<PathBuf>,
    pub sides: [SideSeen; 2],
    pub last_cycle: u32,
    pub frames: usize,
}

fn is_rcg(p: &Path) -> bool {
    let n = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    n.ends_with(".rcg") || n.ends_with(".rcg.gz")
}

impl MatchLogs {
    /// The newest game log in `dir` (and its rcl), read; `None` when there is none.
    pub fn find(dir: &Path) -> Result<Option<MatchLogs>, Box<goalmine_log::LogError>> {
        let mut rcgs: Vec<PathBuf> = std::fs::read_dir(dir).map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| is_rcg(p)).collect()).unwrap_or_default();
        rcgs.sort_by_key(|p| std::fs::metadata(p).and_then(|m| m.modified()).ok());
        let Some(rcg) = rcgs.pop() else { return Ok(None) };
        let name = rcg.to_string_lossy().into_owned();
        let stem = name.strip_suffix(".gz").unwrap_or(&name).strip_suffix(".rcg").unwrap_or(&name).to_string();
        let rcl = [format!("{stem}.rcl"), format!("{stem}.rcl.gz")].into_iter().map(PathBuf::from).find(|p| p.exists());
        let log = read_rcg(&rcg).map_err(Box::new)?;
        let mut sides: [SideSeen; 2] = Default::default();
        for (k, side) in sides.iter_mut().enumerate() {
            side.name = log.teams[k].clone();
            side.players = log.frames.iter().map(|f| f.players[k * 11..k * 11 + 11].iter().filter(|p| p.is_enabled()).count()).max().unwrap_or(0);
        }
        let last = log.frames.last();
        if let Some(f) = last {
            sides[0].goals = f.score[0];
            sides[1].goals = f.score[1];
        }
        Ok(Some(MatchLogs { rcg, rcl, sides, last_cycle: last.map_or(0, |f| f.time), frames: log.frames.len() }))
    }
}
