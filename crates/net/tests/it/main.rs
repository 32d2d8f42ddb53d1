//! goalmine-net's integration tests: one binary.

mod client_fake_server;
mod client_fuzz;
