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
mod features;
mod frames;
mod logs;
mod play;
mod mining;
mod net;
mod replay;
mod serve;
mod view;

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

/// The fixed pitch geometry (`goalmine_core::pitch`), so that Python never retypes it; the goal
/// width is a server parameter (`server_params(profile)["goal_width"]`).
#[pyfunction]
fn pitch_geometry() -> Vec<(&'static str, f64)> {
    use goalmine_core::pitch::*;
    vec![
        ("length", LENGTH),
        ("width", WIDTH),
        ("half_length", HALF_LENGTH),
        ("half_width", HALF_WIDTH),
        ("margin", MARGIN),
        ("goal_depth", GOAL_DEPTH),
        ("post_radius", POST_RADIUS),
        ("penalty_area_length", PENALTY_AREA_LENGTH),
        ("penalty_area_width", PENALTY_AREA_WIDTH),
        ("goal_area_length", GOAL_AREA_LENGTH),
        ("goal_area_width", GOAL_AREA_WIDTH),
        ("penalty_spot_dist", PENALTY_SPOT_DIST),
        ("center_circle_r", CENTER_CIRCLE_R),
        ("corner_arc_r", CORNER_ARC_R),
    ]
}

/// The player state bits of a show record (`goalmine_core::state`), as the `*_state` columns of
/// `read_rcg` hold them.
#[pyfunction]
fn player_state_bits() -> Vec<(&'static str, u32)> {
    use goalmine_core::state::*;
    vec![
        ("stand", STAND),
        ("kick", KICK),
        ("kick_fault", KICK_FAULT),
        ("goalie", GOALIE),
        ("catch", CATCH),
        ("catch_fault", CATCH_FAULT),
        ("ball_to_player", BALL_TO_PLAYER),
        ("player_to_ball", PLAYER_TO_BALL),
        ("discard", DISCARD),
        ("lost", LOST),
        ("ball_collide", BALL_COLLIDE),
        ("player_collide", PLAYER_COLLIDE),
        ("tackle", TACKLE),
        ("tackle_fault", TACKLE_FAULT),
        ("back_pass", BACK_PASS),
        ("free_kick_fault", FREE_KICK_FAULT),
        ("post_collide", POST_COLLIDE),
        ("foul_charged", FOUL_CHARGED),
        ("yellow_card", YELLOW_CARD),
        ("red_card", RED_CARD),
        ("illegal_defense", ILLEGAL_DEFENSE),
    ]
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The shot detector's default, so that Python (and the command line's help) never retypes it.
    m.add("DEFAULT_MIN_GOAL_LINE_SPEED", goalmine_mining::DEFAULT_MIN_GOAL_LINE_SPEED)?;
    m.add("DEFAULT_MARGIN", goalmine_mining::DEFAULT_MARGIN)?;
    // Kok et al.'s sigma(d) = -a ln(1 - d / d_max), the constants of `kinematics::kok_sigma`.
    m.add("KOK_SIGMA_A", goalmine_core::kinematics::KOK_A)?;
    m.add("KOK_SIGMA_D_MAX", goalmine_core::kinematics::KOK_D_MAX)?;
    m.add_function(wrap_pyfunction!(build_profile, m)?)?;
    m.add_function(wrap_pyfunction!(profile_names, m)?)?;
    m.add_function(wrap_pyfunction!(server_params, m)?)?;
    m.add_function(wrap_pyfunction!(pitch_geometry, m)?)?;
    m.add_function(wrap_pyfunction!(player_state_bits, m)?)?;
    m.add_function(wrap_pyfunction!(kick_noise, m)?)?;
    m.add_function(wrap_pyfunction!(replay::replay_logs, m)?)?;
    m.add_function(wrap_pyfunction!(logs::read_rcg, m)?)?;
    m.add_function(wrap_pyfunction!(logs::read_rcl, m)?)?;
    m.add_function(wrap_pyfunction!(logs::log_info, m)?)?;
    m.add_function(wrap_pyfunction!(play::presets, m)?)?;
    m.add_function(wrap_pyfunction!(play::play_match, m)?)?;
    m.add_function(wrap_pyfunction!(serve::serve, m)?)?;
    m.add_function(wrap_pyfunction!(play::play_tournament, m)?)?;
    m.add_function(wrap_pyfunction!(play::play_tournament_shots, m)?)?;
    m.add_function(wrap_pyfunction!(play::bench_goalie, m)?)?;
    m.add_function(wrap_pyfunction!(mining::extract_files, m)?)?;
    m.add_function(wrap_pyfunction!(mining::feature_names, m)?)?;
    m.add_function(wrap_pyfunction!(mining::paper_feature_names, m)?)?;
    m.add_function(wrap_pyfunction!(mining::feature_table, m)?)?;
    m.add_function(wrap_pyfunction!(experiment::play_experiment, m)?)?;
    m.add_function(wrap_pyfunction!(experiment::paired_schedule, m)?)?;
    m.add_function(wrap_pyfunction!(features::kok_variables, m)?)?;
    m.add_function(wrap_pyfunction!(view::shot_views, m)?)?;
    m.add_function(wrap_pyfunction!(view::score_features, m)?)?;
    m.add_function(wrap_pyfunction!(net::connect_team, m)?)?;
    m.add_function(wrap_pyfunction!(net::play_server_matches, m)?)?;
    m.add_function(wrap_pyfunction!(net::tournament_schedule, m)?)?;
    Ok(())
}
