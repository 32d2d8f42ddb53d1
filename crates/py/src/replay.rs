//! The one-step replay of logged matches (goalmine-replay), as JSON text.

use goalmine_replay::{replay, ReplayOptions};
use pyo3::prelude::*;
use std::path::PathBuf;

/// Replays each (rcg, rcl) pair cycle by cycle through the engine and
/// returns the report as JSON (`goalmine_replay::ReplayReport`).
#[pyfunction]
#[pyo3(signature = (pairs, draws = 200, seed = 1, threads = 0, all_modes = false, overrides = Vec::new(), progress = None, position_rounding = true))]
#[allow(clippy::too_many_arguments)]
pub fn replay_logs(
    py: Python<'_>,
    pairs: Vec<(String, String)>,
    draws: usize,
    seed: u64,
    threads: usize,
    all_modes: bool,
    overrides: Vec<(String, String)>,
    progress: Option<Py<PyAny>>,
    position_rounding: bool,
) -> PyResult<String> {
    let pairs: Vec<(PathBuf, PathBuf)> = pairs.into_iter().map(|(g, l)| (g.into(), l.into())).collect();
    let opts = ReplayOptions { draws: draws.max(1), seed, threads, all_modes, overrides, position_rounding, ..ReplayOptions::default() };
    let report = crate::detach::run_with_progress(py, progress.as_ref(), |report| replay(&pairs, &opts, report))?;
    // NaN (a z score with no spread, a check's PIT) becomes null.
    serde_json::to_string(&report).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
}
