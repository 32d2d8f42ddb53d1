//! Frames as columns (one row per frame), handed to Python as little-endian
//! byte buffers that numpy reads without copying element by element.

use goalmine_core::{Frame, PlayerId};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

/// A column of numbers.
enum Col {
    F64(Vec<f64>),
    I64(Vec<i64>),
}

/// Per-player columns, named `{side}{unum}_{field}` (`l1_x`, `r11_stamina`).
const PLAYER_FIELDS: &[&str] = &[
    "type", "state", "x", "y", "vx", "vy", "body", "neck", "view_width", "stamina", "effort", "recovery",
    "capacity", "kick_count", "dash_count", "turn_count", "catch_count", "move_count", "tackle_count",
];

fn columns(frames: &[Frame]) -> Vec<(String, Col)> {
    let n = frames.len();
    let mut cols: Vec<(String, Col)> = Vec::with_capacity(10 + 22 * PLAYER_FIELDS.len());
    let ints = |f: &dyn Fn(&Frame) -> i64| Col::I64(frames.iter().map(f).collect());
    let floats = |f: &dyn Fn(&Frame) -> f64| Col::F64(frames.iter().map(f).collect());
    cols.push(("time".into(), ints(&|f| f.time as i64)));
    cols.push(("stoppage".into(), ints(&|f| f.stoppage as i64)));
    cols.push(("play_mode_id".into(), ints(&|f| f.play_mode.id() as i64)));
    cols.push(("score_l".into(), ints(&|f| f.score[0] as i64)));
    cols.push(("score_r".into(), ints(&|f| f.score[1] as i64)));
    cols.push(("ball_x".into(), floats(&|f| f.ball.pos.x)));
    cols.push(("ball_y".into(), floats(&|f| f.ball.pos.y)));
    cols.push(("ball_vx".into(), floats(&|f| f.ball.vel.x)));
    cols.push(("ball_vy".into(), floats(&|f| f.ball.vel.y)));
    for i in 0..22 {
        let id = PlayerId::from_index(i);
        let prefix = format!("{}{}", id.side.letter(), id.unum);
        for &field in PLAYER_FIELDS {
            let col = match field {
                "type" => Col::I64(frames.iter().map(|f| f.players[i].player_type as i64).collect()),
                "state" => Col::I64(frames.iter().map(|f| f.players[i].state as i64).collect()),
                "kick_count" => Col::I64(frames.iter().map(|f| f.players[i].counters.kick as i64).collect()),
                "dash_count" => Col::I64(frames.iter().map(|f| f.players[i].counters.dash as i64).collect()),
                "turn_count" => Col::I64(frames.iter().map(|f| f.players[i].counters.turn as i64).collect()),
                "catch_count" => Col::I64(frames.iter().map(|f| f.players[i].counters.catch as i64).collect()),
                "move_count" => Col::I64(frames.iter().map(|f| f.players[i].counters.moves as i64).collect()),
                "tackle_count" => Col::I64(frames.iter().map(|f| f.players[i].counters.tackle as i64).collect()),
                _ => {
                    let mut v = Vec::with_capacity(n);
                    for f in frames {
                        let p = &f.players[i];
                        v.push(match field {
                            "x" => p.pos.x,
                            "y" => p.pos.y,
                            "vx" => p.vel.x,
                            "vy" => p.vel.y,
                            "body" => p.body,
                            "neck" => p.neck,
                            "view_width" => p.view_width,
                            "stamina" => p.stamina,
                            "effort" => p.effort,
                            "recovery" => p.recovery,
                            "capacity" => p.capacity.unwrap_or(f64::NAN),
                            _ => unreachable!("every field of PLAYER_FIELDS is handled"),
                        });
                    }
                    Col::F64(v)
                }
            };
            cols.push((format!("{prefix}_{field}"), col));
        }
    }
    cols
}

/// `{name: (dtype, bytes)}` with dtypes `<f8` and `<i8`.
pub fn frame_columns<'py>(py: Python<'py>, frames: &[Frame]) -> PyResult<Bound<'py, PyDict>> {
    let cols = py.detach(|| columns(frames));
    let dict = PyDict::new(py);
    for (name, col) in cols {
        let (dtype, bytes): (&str, Vec<u8>) = match col {
            Col::F64(v) => ("<f8", v.iter().flat_map(|x| x.to_le_bytes()).collect()),
            Col::I64(v) => ("<i8", v.iter().flat_map(|x| x.to_le_bytes()).collect()),
        };
        dict.set_item(name, (dtype, PyBytes::new(py, &bytes)))?;
    }
    Ok(dict)
}
