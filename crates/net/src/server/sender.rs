//! A second thread for the sensors' system calls.
//!
//! Over loopback most of what a cycle's sensors cost the server is the
//! kernel's work for each datagram (some 77 a cycle to 22 players: the
//! send, and the delivery into the receiver's queue, done by the sender).
//! The messages are built on the server's thread, in player order, so the
//! sensors' random draws and every byte stay the same; the left team's
//! batches then go out on this thread while the server's thread builds and
//! sends the right team's. Each team's players get their messages as
//! soon as they would from one thread, the two halves in parallel on two
//! cores, and the server's thread waits for this one before it goes on
//! (before anything else is sent to a player or a socket is closed).

use super::socket::{send_outbox, Outbox};
use std::os::fd::RawFd;
use std::sync::mpsc;

/// One player's batch: its slot index, its socket, its messages.
pub(crate) type Batch = (usize, RawFd, Outbox);

/// Batches handed over, and the slots whose send failed (the client is gone).
struct Job {
    batches: Vec<Batch>,
    failed: Vec<usize>,
}

pub(crate) struct SenderThread {
    jobs: mpsc::Sender<Job>,
    done: mpsc::Receiver<Job>,
    busy: bool,
}

impl SenderThread {
    /// Starts the thread; it ends when this value is dropped.
    pub fn start() -> std::io::Result<Self> {
        let (jobs, rx) = mpsc::channel::<Job>();
        let (tx, done) = mpsc::channel::<Job>();
        std::thread::Builder::new().name("goalmine-send".into()).spawn(move || {
            for mut job in rx {
                job.failed.clear();
                for (i, fd, outbox) in &job.batches {
                    if send_outbox(*fd, outbox).is_err() {
                        job.failed.push(*i);
                    }
                }
                if tx.send(job).is_err() {
                    return;
                }
            }
        })?;
        Ok(SenderThread { jobs, done, busy: false })
    }

    /// Hands `batches` over (at most one job at a time: [`SenderThread::wait`]
    /// first). The descriptors must stay open until `wait` returns.
    pub fn hand_over(&mut self, batches: Vec<Batch>) -> Result<(), Vec<Batch>> {
        assert!(!self.busy, "one job at a time");
        match self.jobs.send(Job { batches, failed: Vec::new() }) {
            Ok(()) => {
                self.busy = true;
                Ok(())
            }
            Err(mpsc::SendError(job)) => Err(job.batches),
        }
    }

    /// A job was handed over and not yet waited for.
    pub fn busy(&self) -> bool {
        self.busy
    }

    /// Waits for the job handed over, if any: its batches (sent) and the
    /// slots whose send failed. None: nothing was handed over, or the thread is gone.
    pub fn wait(&mut self) -> Option<(Vec<Batch>, Vec<usize>)> {
        if !std::mem::take(&mut self.busy) {
            return None;
        }
        self.done.recv().ok().map(|j| (j.batches, j.failed))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::net::UdpSocket;
    use std::os::fd::AsRawFd;

    #[test]
    fn the_thread_sends_each_batch_in_order_and_reports_failures() {
        let rx = UdpSocket::bind("127.0.0.1:0").unwrap();
        let tx = UdpSocket::bind("127.0.0.1:0").unwrap();
        tx.connect(rx.local_addr().unwrap()).unwrap();
        // A connected socket whose peer is closed: the second send fails (ECONNREFUSED).
        let gone = UdpSocket::bind("127.0.0.1:0").unwrap();
        let dead = UdpSocket::bind("127.0.0.1:0").unwrap();
        dead.connect(gone.local_addr().unwrap()).unwrap();
        drop(gone);
        let mut a = Outbox::default();
        a.push(b"(sense_body 1)");
        a.push(b"(think)");
        let mut b = Outbox::default();
        b.push(b"(x)");
        dead.send(b"(x)").unwrap();
        let mut t = SenderThread::start().unwrap();
        assert!(t.wait().is_none(), "nothing handed over");
        t.hand_over(vec![(3, tx.as_raw_fd(), a), (7, dead.as_raw_fd(), b)]).map_err(|_| ()).unwrap();
        let (batches, failed) = t.wait().unwrap();
        assert_eq!((batches.len(), failed), (2, vec![7]));
        let mut buf = [0u8; 64];
        let n = rx.recv(&mut buf).unwrap();
        assert_eq!(&buf[..n], b"(sense_body 1)\0");
        let n = rx.recv(&mut buf).unwrap();
        assert_eq!(&buf[..n], b"(think)\0");
    }
}
