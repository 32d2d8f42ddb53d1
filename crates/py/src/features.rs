//! Bindings of goalmine-mining's shot variables that Python recomputes for a table lacking them.

use goalmine_core::Vec2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Kok et al.'s two variables (`goalmine_mining::kok_variables`) of each shot: the ball at
/// (`ball_x[i]`, `ball_y[i]`), the goalie at (`goalie_x[i]`, `goalie_y[i]`) and the target on the
/// goal line at (`goal_x`, `target_y[i]`). Returns (angle_ball_goalie_target in degrees,
/// dist_ball_goalie in m), NaN where a coordinate is NaN.
#[pyfunction]
pub fn kok_variables(
    ball_x: Vec<f64>,
    ball_y: Vec<f64>,
    goalie_x: Vec<f64>,
    goalie_y: Vec<f64>,
    target_y: Vec<f64>,
    goal_x: f64,
) -> PyResult<(Vec<f64>, Vec<f64>)> {
    let n = ball_x.len();
    if [ball_y.len(), goalie_x.len(), goalie_y.len(), target_y.len()].iter().any(|&k| k != n) {
        return Err(PyValueError::new_err("kok_variables: the five coordinate lists must have the same length"));
    }
    let (mut angle, mut dist) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for i in 0..n {
        let (a, d) = goalmine_mining::kok_variables(
            Vec2::new(ball_x[i], ball_y[i]),
            Vec2::new(goalie_x[i], goalie_y[i]),
            Vec2::new(goal_x, target_y[i]),
        );
        angle.push(a);
        dist.push(d);
    }
    Ok((angle, dist))
}
