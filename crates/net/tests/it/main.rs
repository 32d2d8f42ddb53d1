//! goalmine-net's integration tests, one binary: goalmine serve spoken to by
//! small raw clients; goalmine's client against a scripted server; the two
//! together over loopback UDP.

mod bad_input;
mod coach;
mod determinism;
mod fullstate;
mod fuzz;
mod handshake;
mod monitor;
mod harness;
mod kick_off;
mod see;
mod synch;
mod client_fake_server;
mod client_fuzz;
mod loopback;
mod loopback_match;
