//! goalmine serve over loopback UDP, spoken to by small raw clients.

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
