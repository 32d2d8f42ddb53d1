//! goalmine-py: the Python module `goalmine._core`. Bindings only: every
//! function converts its arguments, calls core or engine, and converts back.
//! Long calls go through [`detach::run`], which releases the GIL and maps
//! errors to the classes of `goalmine.errors`.

// goalmine-log's `LogError` is large (it carries its location); it only
// travels the cold error path of these calls.
#![allow(clippy::result_large_err)]

mod conversion;
mod detach;
mod error;
mod experiment;
mod frames;
mod logs;
mod play;
mod mining;

use goalmine_core::{Profile, ServerParams};
use goalmine_engine::lab;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// "release" or "debug": lets benchmarks refuse a debug build.
#[pyfunction]
fn build_profile() -> &'static str {
    if cfg!(debug_assertions) {
        "debug"
    } else {
        "release"
    }
}

/// The profile names `server_params` and `kick_noise` accept.
#[pyfunction]
fn profile_names() -> Vec<&'static str> {
    Profile::NAMES.to_vec()
}

/// Every server parameter of a profile, in table order.
#[pyfunction]
fn server_params<'py>(py: Python<'py>, profile: &str) -> PyResult<Bound<'py, PyDict>> {
    let profile = conversion::profile(profile)?;
    conversion::params_dict(py, &ServerParams::entries(&profile.server))
}

/// Kicks `trials` balls and measures their lateral spread at each distance.
#[pyfunction]
#[pyo3(signature = (profile, trials, seed, distances, source = "kick"))]
fn kick_noise<'py>(
    py: Python<'py>,
    profile: &str,
    trials: usize,
    seed: u64,
    distances: Vec<f64>,
    source: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let profile = conversion::profile(profile)?;
    let source = conversion::kick_source(source)?;
    let report = detach::run(py, move || lab::kick_noise(&profile, trials, seed, &distances, source))?;
    conversion::kick_noise_dict(py, &report)
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(build_profile, m)?)?;
    m.add_function(wrap_pyfunction!(profile_names, m)?)?;
    m.add_function(wrap_pyfunction!(server_params, m)?)?;
    m.add_function(wrap_pyfunction!(kick_noise, m)?)?;
    m.add_function(wrap_pyfunction!(logs::read_rcg, m)?)?;
    m.add_function(wrap_pyfunction!(logs::read_rcl, m)?)?;
    m.add_function(wrap_pyfunction!(logs::log_info, m)?)?;
    m.add_function(wrap_pyfunction!(play::presets, m)?)?;
    m.add_function(wrap_pyfunction!(play::play_match, m)?)?;
    m.add_function(wrap_pyfunction!(play::play_tournament, m)?)?;
    m.add_function(wrap_pyfunction!(play::play_tournament_shots, m)?)?;
    m.add_function(wrap_pyfunction!(play::bench_goalie, m)?)?;
    m.add_function(wrap_pyfunction!(mining::extract_files, m)?)?;
    m.add_function(wrap_pyfunction!(mining::feature_names, m)?)?;
    m.add_function(wrap_pyfunction!(mining::paper_feature_names, m)?)?;
    m.add_function(wrap_pyfunction!(mining::feature_table, m)?)?;
    m.add_function(wrap_pyfunction!(experiment::play_experiment, m)?)?;
    Ok(())
}
