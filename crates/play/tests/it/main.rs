//! goalmine-play integration tests: full matches, determinism, statistics
//! against the logs, tournaments.

mod common;
mod full_match;
mod goalie_bench;
mod determinism;
mod stats_vs_log;
mod soccer;
mod tournament;
mod experiment;
mod server_runner;
mod live;
