//! goalmine-net's integration tests, one binary: goalmine serve spoken to by
//! small raw clients; goalmine's client against a scripted server; the two
//! together over loopback UDP.

mod harness;
mod handshake;
mod synch;
mod client_fake_server;
mod client_fuzz;
mod loopback;
mod loopback_match;
