//! goalmine serve over loopback UDP, spoken to by small raw clients.

mod bad_input;
mod fuzz;
mod handshake;
mod harness;
mod synch;
