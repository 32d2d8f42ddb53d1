//! goalmine-team integration tests: one binary (STYLE.md section 11).

mod support;

mod defence;
mod dribble;
mod goalie;
mod kick;
mod matches;
mod policies;
mod reach;
mod model_policies;
