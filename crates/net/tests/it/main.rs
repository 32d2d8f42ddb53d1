//! goalmine serve over loopback UDP, spoken to by small raw clients.

mod harness;
mod handshake;
mod synch;
