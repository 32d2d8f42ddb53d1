//! UDP as rcssserver uses it: well-known ports that take `init`s, and one
//! connected socket per client from which every later message goes out.
//! Every message is one datagram ending in a NUL byte.

use std::io;
use std::net::{SocketAddr, UdpSocket};
use std::os::fd::{AsRawFd, RawFd};
use std::time::Duration;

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

    pub fn fd(&self) -> RawFd {
        self.socket.as_raw_fd()
    }

    /// Sends `msg` plus the terminating NUL, built in `scratch` (no allocation
    /// once it has grown). An error means the client is gone (ECONNREFUSED).
    pub fn send(&self, msg: &[u8], scratch: &mut Vec<u8>) -> io::Result<()> {
        scratch.clear();
        scratch.extend_from_slice(msg);
        scratch.push(0);
        send_buffer(&self.socket, scratch, None)
    }

    /// Sends every message of `outbox`, in order, with as few sendmmsg
    /// calls as it takes (one, mostly). An error means the client is gone.
    pub fn send_all(&self, outbox: &Outbox) -> io::Result<()> {
        send_outbox(self.socket.as_raw_fd(), outbox)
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

/// A client's messages of one moment, gathered to go out together
/// ([`ClientSocket::send_all`]): each is still its own datagram, with its
/// NUL, but the kernel is entered once for them all.
#[derive(Debug, Default)]
pub struct Outbox {
    bytes: Vec<u8>,
    /// The end of each message in `bytes` (its NUL included).
    ends: Vec<usize>,
}

impl Outbox {
    pub fn push(&mut self, msg: &[u8]) {
        self.bytes.extend_from_slice(msg);
        self.bytes.push(0);
        self.ends.push(self.bytes.len());
    }

    pub fn is_empty(&self) -> bool {
        self.ends.is_empty()
    }

    pub fn clear(&mut self) {
        self.bytes.clear();
        self.ends.clear();
    }
}

/// [`ClientSocket::send_all`] on a descriptor: what the sensors' second
/// thread ([`super::sender`]) is given, the socket staying with its slot.
pub(crate) fn send_outbox(fd: RawFd, outbox: &Outbox) -> io::Result<()> {
    const CHUNK: usize = 16;
    let mut next = 0;
    let mut tries = 0;
    while next < outbox.ends.len() {
        let upto = (next + CHUNK).min(outbox.ends.len());
        let mut iovs = [libc::iovec { iov_base: std::ptr::null_mut(), iov_len: 0 }; CHUNK];
        for (iov, k) in iovs.iter_mut().zip(next..upto) {
            let start = if k == 0 { 0 } else { outbox.ends[k - 1] };
            let msg = &outbox.bytes[start..outbox.ends[k]];
            *iov = libc::iovec { iov_base: msg.as_ptr() as *mut libc::c_void, iov_len: msg.len() };
        }
        // SAFETY: an all-zero mmsghdr is a valid empty one (no address: the socket is connected).
        let mut hdrs: [libc::mmsghdr; CHUNK] = unsafe { std::mem::zeroed() };
        for (h, iov) in hdrs.iter_mut().zip(iovs.iter_mut()) {
            h.msg_hdr.msg_iov = iov;
            h.msg_hdr.msg_iovlen = 1;
        }
        // SAFETY: the first `upto - next` headers each point to one iovec over live bytes of `outbox`.
        let sent = unsafe { libc::sendmmsg(fd, hdrs.as_mut_ptr(), (upto - next) as libc::c_uint, 0) };
        if sent > 0 {
            next += sent as usize;
            continue;
        }
        let e = io::Error::last_os_error();
        match e.kind() {
            io::ErrorKind::Interrupted => {}
            // A full socket buffer: wait a moment rather than lose a message.
            io::ErrorKind::WouldBlock if tries < 100 => {
                tries += 1;
                std::thread::sleep(std::time::Duration::from_micros(50));
            }
            _ => return Err(e),
        }
    }
    Ok(())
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

    pub fn fd(&self) -> RawFd {
        self.socket.as_raw_fd()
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

/// Blocks until one of `fds` is readable (or has an error to report) or
/// `timeout` has passed; returns how many are ready. Negative fds are
/// skipped, so a slot without a socket can keep its place in the array.
/// Waiting in the kernel rather than polling every socket in a loop is what
/// keeps synch mode's idle time off the CPU.
pub fn wait_readable(fds: &mut [libc::pollfd], timeout: Duration) -> io::Result<usize> {
    let ts = libc::timespec {
        tv_sec: timeout.as_secs().min(i64::MAX as u64) as libc::time_t,
        tv_nsec: libc::c_long::from(timeout.subsec_nanos() as i32),
    };
    loop {
        // SAFETY: `fds` is a live array of `fds.len()` pollfd structs and `ts` a valid timespec.
        let r = unsafe { libc::ppoll(fds.as_mut_ptr(), fds.len() as libc::nfds_t, &ts, std::ptr::null()) };
        if r >= 0 {
            return Ok(r as usize);
        }
        let e = io::Error::last_os_error();
        if e.kind() != io::ErrorKind::Interrupted {
            return Err(e);
        }
    }
}

/// A pollfd waiting for input on `fd` (-1: none).
pub fn pollfd(fd: RawFd) -> libc::pollfd {
    libc::pollfd { fd, events: libc::POLLIN, revents: 0 }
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
