//! Linux system calls for many UDP sockets at once, for the hot loops of
//! both sides: epoll (a wait whose cost does not grow with the sockets
//! watched) and recvmmsg (every datagram queued on a socket in one call).
//! A synch-mode cycle moves some 90 datagrams over loopback, so the calls
//! around each one are a large part of what a match over UDP costs.

use std::io;
use std::os::fd::{AsRawFd, FromRawFd, OwnedFd, RawFd};

/// An epoll instance (level-triggered, input only).
#[derive(Debug)]
pub struct Epoll {
    fd: OwnedFd,
    events: Vec<libc::epoll_event>,
}

impl Epoll {
    pub fn new() -> io::Result<Self> {
        // SAFETY: a plain system call; the result is checked.
        let fd = unsafe { libc::epoll_create1(libc::EPOLL_CLOEXEC) };
        if fd < 0 {
            return Err(io::Error::last_os_error());
        }
        // SAFETY: `fd` is a fresh descriptor that nothing else owns.
        let fd = unsafe { OwnedFd::from_raw_fd(fd) };
        Ok(Epoll { fd, events: vec![libc::epoll_event { events: 0, u64: 0 }; 64] })
    }

    /// Watches `fd` for input; [`Epoll::wait`] reports it as `token`.
    /// Closing `fd` removes it.
    pub fn add(&self, fd: RawFd, token: u64) -> io::Result<()> {
        let mut ev = libc::epoll_event { events: libc::EPOLLIN as u32, u64: token };
        // SAFETY: both descriptors are open; `ev` is a valid event.
        if unsafe { libc::epoll_ctl(self.fd.as_raw_fd(), libc::EPOLL_CTL_ADD, fd, &mut ev) } < 0 {
            return Err(io::Error::last_os_error());
        }
        Ok(())
    }

    /// Blocks until a watched socket is readable (or has an error to
    /// report) or `timeout_ms` has passed (-1: no limit); returns the
    /// tokens of the ready ones.
    pub fn wait(&mut self, timeout_ms: i32) -> io::Result<impl Iterator<Item = u64> + '_> {
        loop {
            // SAFETY: `events` is a live array of its length.
            let n = unsafe { libc::epoll_wait(self.fd.as_raw_fd(), self.events.as_mut_ptr(), self.events.len() as i32, timeout_ms) };
            if n >= 0 {
                return Ok(self.events[..n as usize].iter().map(|e| e.u64));
            }
            let e = io::Error::last_os_error();
            if e.kind() != io::ErrorKind::Interrupted {
                return Err(e);
            }
        }
    }
}

/// Buffers for reading up to [`RecvBatch::CAPACITY`] datagrams with one recvmmsg.
pub struct RecvBatch {
    bufs: Vec<Vec<u8>>,
    lens: Vec<usize>,
}

impl std::fmt::Debug for RecvBatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RecvBatch").field("datagram_size", &self.bufs[0].len()).finish()
    }
}

impl RecvBatch {
    /// More than a player's socket gets in a cycle (sense_body, fullstate,
    /// see, hear, think); the rest waits for the next call.
    pub const CAPACITY: usize = 8;

    /// Room for datagrams of up to `size` bytes (longer ones are cut).
    pub fn new(size: usize) -> Self {
        RecvBatch { bufs: (0..Self::CAPACITY).map(|_| vec![0; size]).collect(), lens: vec![0; Self::CAPACITY] }
    }

    /// Reads what is queued on `fd` without waiting; returns how many
    /// datagrams (0: none queued). Read them with [`RecvBatch::get`].
    pub fn recv(&mut self, fd: RawFd) -> io::Result<usize> {
        let mut iovs: [libc::iovec; Self::CAPACITY] = std::array::from_fn(|_| libc::iovec { iov_base: std::ptr::null_mut(), iov_len: 0 });
        for (iov, b) in iovs.iter_mut().zip(self.bufs.iter_mut()) {
            *iov = libc::iovec { iov_base: b.as_mut_ptr().cast(), iov_len: b.len() };
        }
        // SAFETY: an all-zero mmsghdr is a valid empty one (no name, no control data).
        let mut hdrs: [libc::mmsghdr; Self::CAPACITY] = unsafe { std::mem::zeroed() };
        for (h, iov) in hdrs.iter_mut().zip(iovs.iter_mut()) {
            h.msg_hdr.msg_iov = iov;
            h.msg_hdr.msg_iovlen = 1;
        }
        loop {
            // SAFETY: each header points to one live iovec over a live buffer of its length.
            let n = unsafe { libc::recvmmsg(fd, hdrs.as_mut_ptr(), hdrs.len() as libc::c_uint, libc::MSG_DONTWAIT, std::ptr::null_mut()) };
            if n >= 0 {
                for (l, h) in self.lens.iter_mut().zip(&hdrs).take(n as usize) {
                    *l = h.msg_len as usize;
                }
                return Ok(n as usize);
            }
            let e = io::Error::last_os_error();
            match e.kind() {
                io::ErrorKind::WouldBlock => return Ok(0),
                io::ErrorKind::Interrupted => continue,
                _ => return Err(e),
            }
        }
    }

    /// Datagram `k` of the last [`RecvBatch::recv`].
    pub fn get(&self, k: usize) -> &[u8] {
        &self.bufs[k][..self.lens[k]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::net::UdpSocket;

    #[test]
    fn epoll_reports_the_ready_socket_and_recvmmsg_reads_its_queue() {
        let a = UdpSocket::bind("127.0.0.1:0").unwrap();
        let b = UdpSocket::bind("127.0.0.1:0").unwrap();
        let tx = UdpSocket::bind("127.0.0.1:0").unwrap();
        let mut ep = Epoll::new().unwrap();
        ep.add(a.as_raw_fd(), 7).unwrap();
        ep.add(b.as_raw_fd(), 9).unwrap();
        assert_eq!(ep.wait(0).unwrap().count(), 0);
        for m in [&b"one"[..], b"two", b"three"] {
            tx.send_to(m, b.local_addr().unwrap()).unwrap();
        }
        assert_eq!(ep.wait(1000).unwrap().collect::<Vec<_>>(), vec![9]);
        let mut batch = RecvBatch::new(16);
        // Loopback delivers at once; all three are queued.
        assert_eq!(batch.recv(b.as_raw_fd()).unwrap(), 3);
        assert_eq!((batch.get(0), batch.get(1), batch.get(2)), (&b"one"[..], &b"two"[..], &b"three"[..]));
        assert_eq!(batch.recv(b.as_raw_fd()).unwrap(), 0);
        assert_eq!(batch.recv(a.as_raw_fd()).unwrap(), 0);
        assert_eq!(ep.wait(0).unwrap().count(), 0);
    }
}
