//! goalmine-log integration tests: real rcssserver logs, round trips, fuzzing.

mod common;
mod engine_round_trip;
mod fuzz;
mod pitfalls;
mod real_logs;
mod roundtrip;
