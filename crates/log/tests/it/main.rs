//! goalmine-log integration tests: real rcssserver logs, round trips, fuzzing.

mod common;
mod engine_round_trip;
mod fuzz;
mod log_info;
mod pitfalls;
mod real_logs;
mod roundtrip;
