//! UDP as rcssserver uses it: well-known ports that take `init`s, and one
//! connected socket per client from which every later message goes out.
//! Every message is one datagram ending in a NUL byte.

use std::io;
use std::net::{SocketAddr, UdpSocket};

/// The most bytes the server reads of one datagram (rcssserver's `MaxMesg`).
pub const MAX_MESSAGE: usize = 8192;

/// A client's own server socket, connected to the client's address.
#[derive(Debug)]
pub struct ClientSocket {
    socket: UdpSocket,
    peer: SocketAddr,
}

impl ClientSocket {
    /// A fresh ephemeral socket on `local_ip`, connected to `peer`.
    pub fn open(local: SocketAddr, peer: SocketAddr) -> io::Result<Self> {
        let socket = UdpSocket::bind(SocketAddr::new(local.ip(), 0))?;
        socket.connect(peer)?;
        socket.set_nonblocking(true)?;
        Ok(ClientSocket { socket, peer })
    }

    pub fn peer(&self) -> SocketAddr {
        self.peer
    }

    /// Sends `msg` plus the terminating NUL, built in `scratch` (no allocation
    /// once it has grown). An error means the client is gone (ECONNREFUSED).
    pub fn send(&self, msg: &[u8], scratch: &mut Vec<u8>) -> io::Result<()> {
        scratch.clear();
        scratch.extend_from_slice(msg);
        scratch.push(0);
        send_buffer(&self.socket, scratch, None)
    }

    /// The next pending datagram (`Ok(None)` when there is none).
    pub fn recv<'b>(&self, buf: &'b mut [u8]) -> io::Result<Option<&'b [u8]>> {
        match self.socket.recv(buf) {
            Ok(n) => Ok(Some(&buf[..n])),
            Err(e) if e.kind() == io::ErrorKind::WouldBlock => Ok(None),
            Err(e) => Err(e),
        }
    }
}

/// One well-known port.
#[derive(Debug)]
pub struct Listener {
    socket: UdpSocket,
}

impl Listener {
    pub fn bind(addr: SocketAddr) -> io::Result<Self> {
        let socket = UdpSocket::bind(addr)?;
        socket.set_nonblocking(true)?;
        Ok(Listener { socket })
    }

    pub fn local_addr(&self) -> io::Result<SocketAddr> {
        self.socket.local_addr()
    }

    /// The next pending datagram and its sender.
    pub fn recv<'b>(&self, buf: &'b mut [u8]) -> io::Result<Option<(&'b [u8], SocketAddr)>> {
        loop {
            match self.socket.recv_from(buf) {
                Ok((n, from)) => return Ok(Some((&buf[..n], from))),
                Err(e) if e.kind() == io::ErrorKind::WouldBlock => return Ok(None),
                // An ICMP error for an earlier reply to a client that left:
                // the well-known port itself is fine.
                Err(e) if e.kind() == io::ErrorKind::ConnectionRefused || e.kind() == io::ErrorKind::ConnectionReset => continue,
                Err(e) => return Err(e),
            }
        }
    }

    /// A reply from the well-known port (init errors), NUL-terminated.
    pub fn send_to(&self, msg: &[u8], to: SocketAddr, scratch: &mut Vec<u8>) {
        scratch.clear();
        scratch.extend_from_slice(msg);
        scratch.push(0);
        // A reply that cannot be sent is lost, as UDP loses it anyway.
        let _ = send_buffer(&self.socket, scratch, Some(to));
    }
}

fn send_buffer(socket: &UdpSocket, buf: &[u8], to: Option<SocketAddr>) -> io::Result<()> {
    let mut tries = 0;
    loop {
        let r = match to {
            Some(a) => socket.send_to(buf, a),
            None => socket.send(buf),
        };
        match r {
            Ok(_) => return Ok(()),
            // A full socket buffer: wait a moment rather than lose a message.
            Err(e) if e.kind() == io::ErrorKind::WouldBlock && tries < 100 => {
                tries += 1;
                std::thread::sleep(std::time::Duration::from_micros(50));
            }
            Err(e) => return Err(e),
        }
    }
}

/// The bytes of a received datagram as text to parse: cut at the first NUL,
/// and whether the datagram was NUL-terminated at all.
pub fn message_text(datagram: &[u8]) -> (&[u8], bool) {
    match datagram.iter().position(|&b| b == 0) {
        Some(p) => (&datagram[..p], true),
        None => (datagram, false),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nul_terminated_text() {
        assert_eq!(message_text(b"(init A)\0"), (&b"(init A)"[..], true));
        assert_eq!(message_text(b"(init A)"), (&b"(init A)"[..], false));
        assert_eq!(message_text(b"(a)\0(b)"), (&b"(a)"[..], true));
    }
}
