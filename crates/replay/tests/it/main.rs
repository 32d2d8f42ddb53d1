//! The replay harness against a log of goalmine's own engine (it must come
//! out calibrated, and a wrong parameter must show in the group it affects)
//! and against the real rcssserver logs (pairing, bad input).

mod conditioning;
mod engine_log;
mod real_logs;

use std::path::PathBuf;

pub fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("goalmine-replay-it-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}
