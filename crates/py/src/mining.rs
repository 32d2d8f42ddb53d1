//! Bindings of goalmine-mining: shot extraction from game logs in parallel
//! Rust threads (the GIL released), and the feature table's names.

use crate::detach;
use crate::error::Error;
use goalmine_core::Profile;
use goalmine_engine::lab;
use goalmine_log::LogError;
use goalmine_mining::{
    extract_logs, DetectorOptions, ExtractOptions, LogShots, ShotDetector, ShotTable, SigmaModel, FEATURES, FEATURE_NAMES, PAPER_FEATURE_NAMES,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The shot variables' names, in column order.
#[pyfunction]
pub fn feature_names() -> Vec<&'static str> {
    FEATURE_NAMES.to_vec()
}

/// The paper's raw variables (the head of `feature_names()`).
#[pyfunction]
pub fn paper_feature_names() -> Vec<&'static str> {
    PAPER_FEATURE_NAMES.to_vec()
}

/// (name, unit, doc, paper) of every shot variable.
#[pyfunction]
pub fn feature_table() -> Vec<(&'static str, &'static str, &'static str, bool)> {
    FEATURES.iter().map(|f| (f.name, f.unit, f.doc, f.paper)).collect()
}

/// Kok's sigma for a log's profile: Kok's fit, or the engine's one kick-noise
/// fit (measured once per profile per process and shared with the teams'
/// `refit` shoot policies).
fn sigma_for(profile: &Profile, refit: bool) -> SigmaModel {
    if !refit {
        return SigmaModel::KOK;
    }
    let (a, d_max) = lab::refit_kok_sigma(profile);
    SigmaModel { a, d_max }
}

/// A [`ShotTable`] as `{column: list}` in the dataset's names, what
/// `goalmine.data.shots_frame` turns into the Parquet table. Public for the
/// live path (a tournament building a `ShotTable` from `ShotDetector`s).
pub fn shot_table_dict<'py>(py: Python<'py>, t: &ShotTable) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("source", &t.source)?;
    d.set_item("match_id", &t.match_id)?;
    d.set_item("cycle", &t.cycle)?;
    d.set_item("stoppage", &t.stoppage)?;
    d.set_item("left_team", &t.left_team)?;
    d.set_item("right_team", &t.right_team)?;
    d.set_item("side", &t.side)?;
    d.set_item("shooter_unum", &t.shooter_unum)?;
    d.set_item("profile", &t.profile)?;
    for (name, col) in FEATURE_NAMES.iter().zip(&t.features) {
        d.set_item(*name, col)?;
    }
    d.set_item("goal", &t.goal)?;
    d.set_item("outcome", &t.outcome)?;
    d.set_item("outcome_cycle", &t.outcome_cycle)?;
    d.set_item("own_goal", &t.own_goal)?;
    d.set_item("set_play", &t.set_play)?;
    d.set_item("penalty_shootout", &t.penalty_shootout)?;
    d.set_item("touch", &t.touch)?;
    d.set_item("touch_side", &t.touch_side)?;
    d.set_item("touch_unum", &t.touch_unum)?;
    d.set_item("end_mode", &t.end_mode)?;
    d.set_item("then_goal", &t.then_goal)?;
    Ok(d)
}

/// Extracts the shots of game logs (.rcg any version, gzip or not) with
/// `workers` Rust threads, the GIL released. `progress(done, total, path)`
/// is called after each file. A file that fails to read is reported in
/// `files[i]["error"]` and does not stop the others.
///
/// Returns `{"shots": columns, "blocked": columns, "files": [summary...]}`.
// The signature's literal must be the detector's default (Python shows it).
const _: () = assert!(goalmine_mining::DEFAULT_MIN_GOAL_LINE_SPEED == 0.5);
#[pyfunction]
#[pyo3(signature = (paths, margin = 2.0, workers = 0, progress = None, lenient = false, sigma = "kok", min_kick_speed = 0.0, min_goal_line_speed = 0.5))]
#[allow(clippy::too_many_arguments)]
pub fn extract_files<'py>(
    py: Python<'py>,
    paths: Vec<String>,
    margin: f64,
    workers: usize,
    progress: Option<Py<PyAny>>,
    lenient: bool,
    sigma: &str,
    min_kick_speed: f64,
    min_goal_line_speed: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let refit = match sigma {
        "kok" => false,
        "refit" => true,
        other => return Err(Error::Choice { arg: "sigma", found: other.to_string(), expected: &["kok", "refit"] }.into()),
    };
    if !(margin.is_finite() && margin >= 0.0) {
        return Err(Error::Choice { arg: "margin", found: margin.to_string(), expected: &["a number >= 0"] }.into());
    }
    if !min_goal_line_speed.is_finite() {
        return Err(Error::Choice { arg: "min_goal_line_speed", found: min_goal_line_speed.to_string(), expected: &["a finite number (0: off)"] }.into());
    }
    let detector = DetectorOptions { margin, min_kick_speed, min_goal_line_speed, ..DetectorOptions::default() };
    let paths_in = paths.clone();
    let workers = if workers == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { workers };
    let results = detach::run(py, move || -> Result<Vec<Result<LogShots, LogError>>, Error> {
        let sigma = move |p: &Profile| sigma_for(p, refit);
        let opts = ExtractOptions { detector, lenient, sigma: &sigma };
        let mut report = |done: usize, total: usize, path: &str| {
            if let Some(cb) = &progress {
                // Progress is cosmetic: a failing callback must not stop the extraction.
                Python::attach(|py| {
                    let _ = cb.call1(py, (done, total, path));
                });
            }
        };
        Ok(extract_logs(&paths_in, &opts, workers, &mut report))
    })?;
    let mut shots = ShotTable::new();
    let mut blocked = ShotTable::new();
    let files = PyList::empty(py);
    for (path, r) in paths.iter().zip(results) {
        let d = PyDict::new(py);
        d.set_item("path", path)?;
        let empty = ShotTable::new();
        let (found, error) = match &r {
            Ok(found) => (Some(found), None),
            Err(e) => (None, Some(e.to_string())),
        };
        let (shots_of, blocked_of) = found.map_or((&empty, &empty), |f| (&f.shots, &f.blocked));
        let rcl = found.and_then(|f| f.rcl.as_ref());
        d.set_item("shots", shots_of.len())?;
        d.set_item("goals_in_shots", shots_of.goal.iter().filter(|&&g| g == 1).count())?;
        d.set_item("blocked", blocked_of.len())?;
        d.set_item("frames", found.map_or(0, |f| f.frames))?;
        d.set_item("goals", found.map_or(0, |f| f.goals))?;
        d.set_item("profile", found.map_or("", |f| f.profile.as_str()))?;
        d.set_item("warnings", found.map_or(&[][..], |f| f.warnings.as_slice()))?;
        d.set_item("error", error)?;
        d.set_item("rcl", rcl.map(|c| c.path.display().to_string()))?;
        d.set_item("rcl_confirmed", rcl.map_or(0, |c| c.confirmed))?;
        if let Ok(found) = r {
            shots.append(found.shots);
            blocked.append(found.blocked);
        }
        files.append(d)?;
    }
    let d = PyDict::new(py);
    d.set_item("shots", shot_table_dict(py, &shots)?)?;
    d.set_item("blocked", shot_table_dict(py, &blocked)?)?;
    d.set_item("files", files)?;
    Ok(d)
}

// -- live shot mining in tournaments ----------------------------------------------------------

/// Player state bits that mean a touch of the ball (or a try at one), kept
/// in the live touch log for the detection-quality check.
const TOUCH_BITS: u32 = goalmine_core::state::KICK
    | goalmine_core::state::KICK_FAULT
    | goalmine_core::state::CATCH
    | goalmine_core::state::CATCH_FAULT
    | goalmine_core::state::TACKLE
    | goalmine_core::state::TACKLE_FAULT
    | goalmine_core::state::BALL_TO_PLAYER
    | goalmine_core::state::PLAYER_TO_BALL;

/// One match watched live: a [`ShotDetector`] fed with every frame the game
/// log would hold, the shot intents (with the index of the frame that shows
/// each kick), and an independent record of what happened to the ball (who
/// touched it, play mode changes) so that the detector can be checked
/// against the teams' intents without the frames.
#[derive(Default)]
pub struct LiveMiner {
    detector: Option<ShotDetector>,
    frames: u32,
    last_mode: Option<goalmine_core::PlayMode>,
    /// (frame index showing the kick, intent).
    pub intents: Vec<(u32, goalmine_play::ShotIntent)>,
    /// Touch log: frame index, game time, side (0 left, 1 right), unum, state bits & [`TOUCH_BITS`].
    pub touch_seq: Vec<u32>,
    pub touch_time: Vec<u32>,
    pub touch_side: Vec<u8>,
    pub touch_unum: Vec<u8>,
    pub touch_flags: Vec<u32>,
    /// Play mode changes: frame index, game time, mode name.
    pub mode_seq: Vec<u32>,
    pub mode_time: Vec<u32>,
    pub mode_name: Vec<&'static str>,
    pub found: goalmine_mining::Detections,
    /// Per intent: the ball (position, velocity; global) in the frame that shows the kick.
    pub kicked_ball: Vec<[f64; 4]>,
    /// What the intents' shot variables need: the match's physics and types,
    /// and the last frame (the one the shooter decided on).
    profile: Option<goalmine_core::Profile>,
    player_types: Vec<goalmine_core::PlayerType>,
    last_frame: Option<goalmine_core::Frame>,
    /// Per intent: the cycle of the frame the shooter saw (the detected
    /// shot's `cycle`) and mining's shot variables of the planned kick
    /// (`goalmine_play::intent_features`; NaN before the first frame).
    pub intent_cycle: Vec<u32>,
    pub intent_features: Vec<goalmine_mining::Features>,
}

impl LiveMiner {
    /// Ends the stream: the detector's last kicks resolved.
    pub fn finish(&mut self) {
        if let Some(d) = self.detector.take() {
            self.found = d.finish();
        }
    }
}

impl goalmine_play::MatchObserver for LiveMiner {
    fn start(&mut self, start: &goalmine_play::MatchStart<'_>) {
        self.detector = Some(ShotDetector::new(start.profile, DetectorOptions::default()).with_player_types(start.player_types.to_vec()));
        self.profile = Some(start.profile.clone());
        self.player_types = start.player_types.to_vec();
    }

    fn frame(&mut self, frame: &goalmine_core::Frame) {
        let seq = self.frames;
        self.frames += 1;
        if let Some(d) = self.detector.as_mut() {
            d.push(frame);
        }
        if self.last_mode != Some(frame.play_mode) {
            self.last_mode = Some(frame.play_mode);
            self.mode_seq.push(seq);
            self.mode_time.push(frame.time);
            self.mode_name.push(frame.play_mode.name());
        }
        // The intents reported just before this frame are shown kicked in it.
        while self.kicked_ball.len() < self.intents.len() && self.intents[self.kicked_ball.len()].0 <= seq {
            let b = &frame.ball;
            self.kicked_ball.push([b.pos.x, b.pos.y, b.vel.x, b.vel.y]);
        }
        for p in &frame.players {
            let bits = p.state & TOUCH_BITS;
            if bits != 0 && p.is_enabled() {
                self.touch_seq.push(seq);
                self.touch_time.push(frame.time);
                self.touch_side.push(p.side.index() as u8);
                self.touch_unum.push(p.unum);
                self.touch_flags.push(bits);
            }
        }
        match self.last_frame.as_mut() {
            Some(last) => last.clone_from(frame),
            None => self.last_frame = Some(frame.clone()),
        }
    }

    fn intent(&mut self, intent: &goalmine_play::ShotIntent) {
        // Reported before the frame that shows the kick: that frame's index is `frames`.
        self.intents.push((self.frames, *intent));
        // The detector computes a kick's variables in the frame before the
        // one showing it, with the sigma of its (default) options: the same here.
        let (cycle, features) = match (&self.last_frame, &self.profile) {
            (Some(seen), Some(profile)) => {
                (seen.time, goalmine_play::intent_features(seen, intent, profile, &self.player_types, DetectorOptions::default().sigma))
            }
            _ => (intent.time, [f64::NAN; goalmine_mining::N_FEATURES]),
        };
        self.intent_cycle.push(cycle);
        self.intent_features.push(features);
    }
}

/// The live record of one match as Python objects: `intents` (columns, with
/// `seq`, the index of the frame showing the kick), `touches` and `modes`
/// (columns), and `frames`; `intent_features` (columns `match`, `cycle`,
/// `side`, `shooter_unum` and every shot variable: the planned kick's, one
/// row per intent, to join to the detected shots by match, cycle, side and
/// shooter).
pub fn live_dict<'py>(py: Python<'py>, m: &LiveMiner, match_index: usize) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let i = PyDict::new(py);
    i.set_item("seq", m.intents.iter().map(|(s, _)| *s).collect::<Vec<_>>())?;
    i.set_item("time", m.intents.iter().map(|(_, x)| x.time).collect::<Vec<_>>())?;
    i.set_item("side", m.intents.iter().map(|(_, x)| x.shooter.side.letter().to_string()).collect::<Vec<_>>())?;
    // u8 vectors would become bytes: shirt numbers go as ints.
    i.set_item("unum", m.intents.iter().map(|(_, x)| u32::from(x.shooter.unum)).collect::<Vec<_>>())?;
    i.set_item("target_x", m.intents.iter().map(|(_, x)| x.target.x).collect::<Vec<_>>())?;
    i.set_item("target_y", m.intents.iter().map(|(_, x)| x.target.y).collect::<Vec<_>>())?;
    i.set_item("speed", m.intents.iter().map(|(_, x)| x.speed).collect::<Vec<_>>())?;
    let ball = |k: usize| -> Vec<f64> { (0..m.intents.len()).map(|j| m.kicked_ball.get(j).map_or(f64::NAN, |b| b[k])).collect() };
    i.set_item("ball_x", ball(0))?;
    i.set_item("ball_y", ball(1))?;
    i.set_item("ball_vx", ball(2))?;
    i.set_item("ball_vy", ball(3))?;
    d.set_item("intents", i)?;
    let f = PyDict::new(py);
    f.set_item("match", vec![match_index; m.intent_features.len()])?;
    f.set_item("cycle", &m.intent_cycle)?;
    f.set_item("side", m.intents.iter().map(|(_, x)| x.shooter.side.letter().to_string()).collect::<Vec<_>>())?;
    f.set_item("shooter_unum", m.intents.iter().map(|(_, x)| u32::from(x.shooter.unum)).collect::<Vec<_>>())?;
    for (k, name) in FEATURE_NAMES.iter().enumerate() {
        f.set_item(*name, m.intent_features.iter().map(|x| x[k]).collect::<Vec<_>>())?;
    }
    d.set_item("intent_features", f)?;
    let t = PyDict::new(py);
    t.set_item("seq", &m.touch_seq)?;
    t.set_item("time", &m.touch_time)?;
    t.set_item("side", m.touch_side.iter().map(|&s| if s == 0 { "l" } else { "r" }).collect::<Vec<_>>())?;
    t.set_item("unum", m.touch_unum.iter().map(|&u| u32::from(u)).collect::<Vec<_>>())?;
    t.set_item("flags", &m.touch_flags)?;
    d.set_item("touches", t)?;
    let md = PyDict::new(py);
    md.set_item("seq", &m.mode_seq)?;
    md.set_item("time", &m.mode_time)?;
    md.set_item("mode", &m.mode_name)?;
    d.set_item("modes", md)?;
    d.set_item("frames", m.frames)?;
    Ok(d)
}
