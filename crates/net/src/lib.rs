//! goalmine-net: the rcssserver client protocol (version 19, as the real
//! server speaks it on the wire; see `shared/spec/rcss-protocol.md`), on both
//! sides of the socket.
//!
//! * [`server`]: the engine behind rcssserver's UDP ports, so that any
//!   rcssserver client (helios-base, agent2d, goalmine's own team) and any
//!   monitor can join it;
//! * [`client`]: goalmine's team as ordinary rcssserver clients, one UDP
//!   socket per player, against any server that speaks the protocol;
//! * [`udp`]: epoll and recvmmsg, the system calls both sides' loops use.

pub mod client;
pub mod server;
pub mod udp;
