//! goalmine-mining: what a shot is, found in a stream of [`goalmine_core::Frame`]s.
//!
//! * [`ShotDetector`]: a streaming detector (push one frame at a time, from a
//!   log reader or a live match) that applies the paper's rule: the shot is
//!   the last kick by an attacking player before the ball enters the goal, is
//!   caught by the opposing goalie, or crosses the goal line outside the posts.
//!   Goal-directed kicks touched first by another player go to a separate list
//!   of blocked kicks. It also follows the kicks it is asked to (a team's
//!   shot intents) and judges their [`Fate`] by the same rules: the one
//!   judge of a shot's outcome.
//! * [`shot_features`]: the shot variables, one small function each in the
//!   ordered table [`FEATURES`] ([`FEATURE_NAMES`]); the same function a player
//!   calls in a match when it weighs a target.
//! * [`ShotTable`]: [`ShotRecord`] rows as columns, for the Parquet writer
//!   (log extraction and live tournaments alike).
//! * [`extract_log`] / [`extract_logs`]: game logs -> detector -> tables, on
//!   worker threads, each log's kicks confirmed by the rcl beside it.
//!
//! Depends on goalmine-core and goalmine-log only: the engine knows nothing
//! of shots, and mining knows nothing of the engine.

mod context;
mod detector;
mod extract;
mod features;
mod record;
mod scene;
mod table;

pub use context::{normal_cdf, SigmaModel, ShotContext};
pub use detector::{DetectorOptions, Detections, ShotDetector, DEFAULT_MARGIN, DEFAULT_MIN_GOAL_LINE_SPEED};
pub use extract::{extract_log, extract_logs, match_id, rcl_beside, ExtractOptions, LogShots, RclCheck};
pub use features::{
    kok_variables, opening_angle_deg, p_between_posts, shot_features, shot_features_for_kicks, shot_features_into, Feature, Features, FEATURES, FEATURE_NAMES, N_FEATURES, N_PAPER_FEATURES,
    PAPER_FEATURE_NAMES,
};
pub use record::{Fate, KickFate, Outcome, ShotRecord, Touch, TouchKind};
pub use scene::goalie_catch_reach;
pub use table::{Provenance, ShotTable};
