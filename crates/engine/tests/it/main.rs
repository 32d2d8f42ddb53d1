//! Engine integration tests: every check of rcss-physics.md section 12, the
//! referee's decisions in constructed situations, determinism, bad input.

mod determinism;
mod goalie;
mod penalty;
mod physics;
mod referee;
mod support;
