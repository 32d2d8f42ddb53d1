//! The engine as an rcssserver: sockets, handshake, sensors, commands, monitor.
