//! Recording a match as rcssserver does: a game log (`.rcg`, text v5 by
//! default) and a command log (`.rcl`) written while the match runs, under
//! the temporary names `incomplete.rcg` / `incomplete.rcl` (plus `.gz` when
//! compressed), renamed to `YYYYMMDDhhmmss-LEFT_s-vs-RIGHT_s.rcg` /
//! `.rcl` by [`LogRecorder::finish`].
//!
//! The recorder knows nothing of a match engine: whoever runs the match
//! calls [`LogRecorder::on_frame`] once per step, [`LogRecorder::on_command`]
//! for what each client sent and [`LogRecorder::on_referee`] for each referee
//! call. What the rcg gets, as the server writes it:
//! * nothing while the play mode is `before_kick_off` (no show at cycle 0 or
//!   at half time);
//! * a `playmode` line whenever a frame's mode differs from the last one
//!   written, a `team` line on the first show and whenever names or score
//!   change, then the `show`;
//! * at the end `(msg T 1 "(result YYYYMMDDhhmm LEFT_s-vs-RIGHT_s)")` and the
//!   final `team` line.
//!
//! Two recorders must not share a directory at the same time (the server's
//! temporary names would collide, as they do for rcssserver).

use crate::name::{date_prefix, log_file_name};
use crate::rcg::{Header, RcgWriter, TeamRecord, WriteVersion};
use crate::rcl::{RclWriter, Sender};
use goalmine_core::{ClientCommand, Frame, PlayMode, PlayerId};
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Where and how to record.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordOptions {
    /// The directory both logs go to (created if missing).
    pub dir: PathBuf,
    /// Text version of the rcg (v5 default, as rcssserver 13-17).
    pub version: WriteVersion,
    /// gzip both files (`.rcg.gz`, `.rcl.gz`).
    pub gzip: bool,
    /// Write the command log too.
    pub rcl: bool,
    /// The match start time (Unix seconds, UTC) used for the file name and
    /// the result message; `None` = now. Fix it for reproducible output.
    pub start_unix_secs: Option<i64>,
}

impl RecordOptions {
    /// v5, uncompressed, with rcl, stamped with the current time.
    pub fn new(dir: impl Into<PathBuf>) -> Self {
        RecordOptions { dir: dir.into(), version: WriteVersion::V5, gzip: false, rcl: true, start_unix_secs: None }
    }
}

/// The files a finished recording left.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RecordedFiles {
    /// The game log.
    pub rcg: PathBuf,
    /// The command log, when one was written.
    pub rcl: Option<PathBuf>,
}

/// A plain or gzip-compressed file.
enum Out {
    Plain(BufWriter<File>),
    Gz(flate2::write::GzEncoder<BufWriter<File>>),
}

impl Out {
    fn create(path: &Path, gzip: bool) -> io::Result<Out> {
        let f = BufWriter::with_capacity(1 << 16, File::create(path)?);
        Ok(if gzip { Out::Gz(flate2::write::GzEncoder::new(f, flate2::Compression::default())) } else { Out::Plain(f) })
    }

    /// Flushes (and ends the gzip stream) and syncs nothing else.
    fn finish(self) -> io::Result<()> {
        match self {
            Out::Plain(mut f) => f.flush(),
            Out::Gz(g) => g.finish()?.flush(),
        }
    }
}

impl Write for Out {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match self {
            Out::Plain(f) => f.write(buf),
            Out::Gz(g) => g.write(buf),
        }
    }
    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        match self {
            Out::Plain(f) => f.write_all(buf),
            Out::Gz(g) => g.write_all(buf),
        }
    }
    fn flush(&mut self) -> io::Result<()> {
        match self {
            Out::Plain(f) => f.flush(),
            Out::Gz(g) => g.flush(),
        }
    }
}

/// Writes a match as rcssserver's rcg + rcl (see the module docs).
pub struct LogRecorder {
    opts: RecordOptions,
    rcg: RcgWriter<Out>,
    rcl: Option<RclWriter<Out>>,
    rcg_tmp: PathBuf,
    rcl_tmp: Option<PathBuf>,
    names: [Option<String>; 2],
    last_team: TeamRecord,
    prefix: String,
    shows: u64,
}

impl LogRecorder {
    /// Creates `incomplete.rcg[.gz]` (and `incomplete.rcl[.gz]`) in
    /// `opts.dir` and writes the rcg header (`ULGn`, parameters, player types).
    pub fn create(opts: RecordOptions, header: &Header) -> io::Result<Self> {
        std::fs::create_dir_all(&opts.dir)?;
        let gz = if opts.gzip { ".gz" } else { "" };
        let rcg_tmp = opts.dir.join(format!("incomplete.rcg{gz}"));
        let mut rcg = RcgWriter::new(Out::create(&rcg_tmp, opts.gzip)?, opts.version);
        rcg.write_header(header)?;
        let (rcl, rcl_tmp) = if opts.rcl {
            let p = opts.dir.join(format!("incomplete.rcl{gz}"));
            (Some(RclWriter::new(Out::create(&p, opts.gzip)?)), Some(p))
        } else {
            (None, None)
        };
        let secs = opts.start_unix_secs.unwrap_or_else(|| {
            std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs() as i64).unwrap_or(0)
        });
        Ok(LogRecorder {
            prefix: date_prefix(secs),
            opts,
            rcg,
            rcl,
            rcg_tmp,
            rcl_tmp,
            names: [None, None],
            last_team: TeamRecord::default(),
            shows: 0,
        })
    }

    /// The temporary path of the game log while recording.
    pub fn incomplete_rcg_path(&self) -> &Path {
        &self.rcg_tmp
    }

    /// Sets the team names [left, right] (`None` = no team yet, `null` in the
    /// log); a change writes a team line before the next show.
    pub fn set_team_names(&mut self, names: [Option<String>; 2]) {
        self.names = names.clone();
        self.rcg.set_team_names(names);
    }

    /// The team names as set.
    pub fn team_names(&self) -> &[Option<String>; 2] {
        &self.names
    }

    /// Shows written so far.
    pub fn shows_written(&self) -> u64 {
        self.shows
    }

    /// One step's frame: skipped while before_kick_off, otherwise a
    /// playmode line if the mode changed, a team line if names or score
    /// changed, and the show.
    pub fn on_frame(&mut self, f: &Frame) -> io::Result<()> {
        if f.play_mode == PlayMode::BeforeKickOff {
            return Ok(());
        }
        self.last_team = TeamRecord { time: f.time, names: self.names.clone(), score: f.score, penalty: self.last_team.penalty };
        self.shows += 1;
        self.rcg.write_frame(f)
    }

    /// A client's message, `T,S<TAB>Recv SENDER: TEXT` in the rcl. An empty
    /// command (nothing sent) writes nothing.
    pub fn on_command(&mut self, time: u32, stoppage: u32, sender: &Sender, cmd: &ClientCommand) -> io::Result<()> {
        if cmd.body.is_none() && cmd.turn_neck.is_none() {
            return Ok(());
        }
        self.on_command_text(time, stoppage, sender, &cmd.to_string())
    }

    /// [`LogRecorder::on_command`] for a player named by id: the sender is
    /// `TEAM_UNUM` with the team name of its side (`null` when unset).
    pub fn on_player_command(&mut self, time: u32, stoppage: u32, player: PlayerId, cmd: &ClientCommand) -> io::Result<()> {
        let team = self.names[player.side.index()].clone().unwrap_or_else(|| "null".into());
        self.on_command(time, stoppage, &Sender::Player { team, unum: player.unum }, cmd)
    }

    /// Any message text as received (init, say, coach commands...).
    pub fn on_command_text(&mut self, time: u32, stoppage: u32, sender: &Sender, text: &str) -> io::Result<()> {
        match &mut self.rcl {
            Some(w) => w.command(time, stoppage, sender, text),
            None => Ok(()),
        }
    }

    /// A referee call, `T,S<TAB>(referee TEXT)` in the rcl (e.g. `goal_l_1`).
    pub fn on_referee(&mut self, time: u32, stoppage: u32, text: &str) -> io::Result<()> {
        match &mut self.rcl {
            Some(w) => w.referee(time, stoppage, text),
            None => Ok(()),
        }
    }

    /// Writes the tail (result message and final team line), closes both
    /// files and renames them to `YYYYMMDDhhmmss-LEFT_s-vs-RIGHT_s.rcg[.gz]`
    /// / `.rcl[.gz]`. A recording that never kicked off gets no tail (as a
    /// server killed before kick-off) but is renamed all the same.
    pub fn finish(self) -> io::Result<RecordedFiles> {
        let LogRecorder { opts, rcg, rcl, rcg_tmp, rcl_tmp, names, mut last_team, prefix, shows } = self;
        last_team.names = names;
        let out = if shows > 0 {
            // rcssserver stamps the result with log_date_format minus the seconds.
            let stamp = &prefix[..prefix.len().saturating_sub(3)];
            rcg.finish(Some(stamp))?
        } else {
            rcg.into_inner()?
        };
        out.finish()?;
        if let Some(w) = rcl {
            w.into_inner()?.finish()?;
        }
        let rcg_path = opts.dir.join(log_file_name(&prefix, &last_team, "rcg", opts.gzip));
        std::fs::rename(&rcg_tmp, &rcg_path)?;
        let rcl_path = match rcl_tmp {
            Some(tmp) => {
                let p = opts.dir.join(log_file_name(&prefix, &last_team, "rcl", opts.gzip));
                std::fs::rename(&tmp, &p)?;
                Some(p)
            }
            None => None,
        };
        Ok(RecordedFiles { rcg: rcg_path, rcl: rcl_path })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{read_rcg, read_rcl, RclEvent};
    use goalmine_core::{state, BodyCommand, Side};

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("goalmine-log-record-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        d
    }

    fn frame(time: u32, mode: PlayMode, score: [u32; 2]) -> Frame {
        let mut f = Frame::empty();
        f.time = time;
        f.play_mode = mode;
        f.score = score;
        for p in f.players.iter_mut() {
            p.state = state::STAND;
            p.capacity = Some(130600.0);
        }
        f
    }

    #[test]
    fn writes_like_the_server_and_renames() {
        let dir = tmp("basic");
        let mut opts = RecordOptions::new(&dir);
        opts.start_unix_secs = Some(1_797_190_595); // 2026-12-13 19:36:35 UTC
        let mut r = LogRecorder::create(opts, &Header::default()).unwrap();
        r.set_team_names([Some("A".into()), Some("B".into())]);
        assert!(r.incomplete_rcg_path().ends_with("incomplete.rcg"));
        assert!(dir.join("incomplete.rcl").exists());
        r.on_frame(&frame(0, PlayMode::BeforeKickOff, [0, 0])).unwrap();
        r.on_referee(0, 5, "kick_off_l").unwrap();
        r.on_frame(&frame(1, PlayMode::KickOffL, [0, 0])).unwrap();
        let kick = ClientCommand::body(BodyCommand::Kick { power: 50.0, dir: 0.0 });
        r.on_player_command(1, 0, PlayerId::new(Side::Left, 9), &kick).unwrap();
        r.on_player_command(1, 0, PlayerId::new(Side::Left, 8), &ClientCommand::NONE).unwrap();
        r.on_frame(&frame(2, PlayMode::PlayOn, [0, 0])).unwrap();
        r.on_referee(2, 0, "goal_l_1").unwrap();
        r.on_frame(&frame(3, PlayMode::GoalL, [1, 0])).unwrap();
        let files = r.finish().unwrap();
        assert_eq!(files.rcg, dir.join("20261213193635-A_1-vs-B_0.rcg"));
        assert_eq!(files.rcl.as_deref(), Some(dir.join("20261213193635-A_1-vs-B_0.rcl").as_path()));
        assert!(!dir.join("incomplete.rcg").exists() && !dir.join("incomplete.rcl").exists());
        let text = std::fs::read_to_string(&files.rcg).unwrap();
        let lines: Vec<&str> = text.lines().filter(|l| !l.starts_with("(show") && !l.starts_with("(server_param") && !l.starts_with("(player_")).collect();
        assert_eq!(
            lines,
            [
                "ULG5",
                "(playmode 1 kick_off_l)",
                "(team 1 A B 0 0)",
                "(playmode 2 play_on)",
                "(playmode 3 goal_l)",
                "(team 3 A B 1 0)",
                "(msg 3 1 \"(result 202612131936 A_1-vs-B_0)\")",
                "(team 3 A B 1 0)",
            ]
        );
        let g = read_rcg(&files.rcg).unwrap();
        assert_eq!(g.frames.iter().map(|f| f.time).collect::<Vec<_>>(), [1, 2, 3]);
        let c = read_rcl(files.rcl.unwrap()).unwrap();
        assert_eq!(c.entries.len(), 3);
        assert_eq!(c.entries[1].body_command(), Some(("A", 9, &BodyCommand::Kick { power: 50.0, dir: 0.0 })));
        assert!(matches!(&c.entries[2].event, RclEvent::Referee(m) if m == "goal_l_1"));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn gzip_and_never_kicked_off() {
        let dir = tmp("gz");
        let mut opts = RecordOptions::new(&dir);
        opts.gzip = true;
        opts.rcl = false;
        opts.start_unix_secs = Some(0);
        let mut r = LogRecorder::create(opts, &Header::default()).unwrap();
        r.set_team_names([Some("A".into()), None]);
        assert!(dir.join("incomplete.rcg.gz").exists());
        r.on_frame(&frame(0, PlayMode::BeforeKickOff, [0, 0])).unwrap();
        let files = r.finish().unwrap();
        assert_eq!(files.rcg, dir.join("19700101000000-A_0-vs-null_0.rcg.gz"));
        assert_eq!(files.rcl, None);
        let bytes = std::fs::read(&files.rcg).unwrap();
        assert_eq!(&bytes[..2], &[0x1f, 0x8b]);
        let g = read_rcg(&files.rcg).unwrap();
        assert!(g.frames.is_empty() && g.team_changes.is_empty() && g.warnings.is_empty());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
