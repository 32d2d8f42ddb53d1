//! libgoalmine: the paper's shooting decision and the shot variables for C
//! and C++ teams, computed by the same Rust code goalmine's players and shot
//! mining use (goalmine-team's `paper_decision` / `kok_decision`,
//! goalmine-mining's `shot_features_for_kicks`, goalmine-model's model files,
//! goalmine-core's parameters). The header `include/goalmine.h` is generated
//! from this crate by cbindgen (`tests/header.rs` fails when it is stale).
//!
//! * [`types`]: the plain C structs (`gm_scene`, `gm_options`, `gm_decision`)
//!   and constants;
//! * [`api`]: the functions (`gm_params_*`, `gm_model_*`, `gm_decide`,
//!   `gm_decide_kok`, `gm_features`, `gm_feature_names`);
//! * [`error`]: result codes, `gm_last_error()` per thread, the panic guard.
//!
//! Built as `libgoalmine.so` / `libgoalmine.a` (and an rlib for the tests).

// The C names are the header's names.
#![allow(non_camel_case_types)]

pub mod api;
pub mod error;
mod scene;
pub mod types;

pub use api::*;
pub use error::gm_last_error;
pub use types::*;
