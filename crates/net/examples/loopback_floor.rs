//! What the kernel alone charges for one synch-mode cycle's datagrams over
//! loopback, with none of goalmine's work around them: the floor under
//! `udp_match_time`'s protocol cost.
//!
//! * one thread moves a cycle's traffic through 22 connected socket pairs:
//!   to each player one sendmmsg of sense_body, fullstate, `(think)` and
//!   every other cycle a see (sizes as goalmine serve sends them to a
//!   fullstate v19 player in play: 460, 2400, 8 and 600 bytes), read with
//!   one recvmmsg; back from each player one datagram of commands and
//!   `(done)` (40 bytes), read with one recvmmsg. No thread sleeps, so
//!   this is the system calls' and the loopback delivery's CPU alone;
//! * two threads pass one datagram back and forth: the cost of one
//!   wake-up across cores (the synch cycle's chain has about three).
//!
//! Run: `cargo run --release -p goalmine-net --example loopback_floor -- [CYCLES]`

use goalmine_net::udp::RecvBatch;
use std::net::UdpSocket;
use std::os::fd::AsRawFd;
use std::time::Instant;

fn pair() -> (UdpSocket, UdpSocket) {
    let a = UdpSocket::bind("127.0.0.1:0").unwrap();
    let b = UdpSocket::bind("127.0.0.1:0").unwrap();
    a.connect(b.local_addr().unwrap()).unwrap();
    b.connect(a.local_addr().unwrap()).unwrap();
    a.set_nonblocking(true).unwrap();
    b.set_nonblocking(true).unwrap();
    (a, b)
}

fn sendmmsg(fd: i32, msgs: &[&[u8]]) {
    let mut iovs: Vec<libc::iovec> = msgs.iter().map(|m| libc::iovec { iov_base: m.as_ptr() as *mut libc::c_void, iov_len: m.len() }).collect();
    // SAFETY: all-zero headers are valid empty ones; each then points to one live iovec.
    let mut hdrs: Vec<libc::mmsghdr> = (0..msgs.len()).map(|_| unsafe { std::mem::zeroed() }).collect();
    for (h, iov) in hdrs.iter_mut().zip(iovs.iter_mut()) {
        h.msg_hdr.msg_iov = iov;
        h.msg_hdr.msg_iovlen = 1;
    }
    // SAFETY: the headers point to live buffers of their lengths.
    let n = unsafe { libc::sendmmsg(fd, hdrs.as_mut_ptr(), hdrs.len() as libc::c_uint, 0) };
    assert_eq!(n as usize, msgs.len());
}

fn thread_cpu() -> f64 {
    // SAFETY: getrusage fills the struct it is given.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_THREAD, &mut u) };
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(u.ru_utime) + t(u.ru_stime)
}

fn main() {
    let cycles: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(6000);
    let players: Vec<(UdpSocket, UdpSocket)> = (0..22).map(|_| pair()).collect();
    let (sense_body, fullstate, see, think, answer) = (vec![b'x'; 460], vec![b'x'; 2400], vec![b'x'; 600], vec![b'x'; 8], vec![b'x'; 40]);
    let mut batch = RecvBatch::new(8192);
    let (mut datagrams, mut bytes) = (0u64, 0u64);
    // Time in each of the four calls (wall clock of a thread that never sleeps).
    let mut phase = [0f64; 4];
    let mut timed = |k: usize, f: &mut dyn FnMut()| {
        let t = Instant::now();
        f();
        phase[k] += t.elapsed().as_secs_f64();
    };
    let (w, c) = (Instant::now(), thread_cpu());
    for cycle in 0..cycles {
        for (server, client) in &players {
            let mut msgs: Vec<&[u8]> = vec![&sense_body, &fullstate];
            if cycle % 2 == 0 {
                msgs.push(&see);
            }
            msgs.push(&think);
            datagrams += msgs.len() as u64 + 1;
            bytes += msgs.iter().map(|m| m.len() as u64).sum::<u64>() + answer.len() as u64;
            timed(0, &mut || sendmmsg(server.as_raw_fd(), &msgs));
            timed(1, &mut || assert_eq!(batch.recv(client.as_raw_fd()).unwrap(), msgs.len()));
        }
        for (server, client) in &players {
            timed(2, &mut || {
                client.send(&answer).unwrap();
            });
            timed(3, &mut || assert_eq!(batch.recv(server.as_raw_fd()).unwrap(), 1));
        }
    }
    let (wall, cpu) = (w.elapsed().as_secs_f64(), thread_cpu() - c);
    let per = |x: f64| 1e6 * x / cycles as f64;
    println!(
        "per cycle: server's 22 sendmmsg {:.0} us, players' 22 recvmmsg {:.0} us, players' 22 sends {:.0} us, server's 22 recvmmsg {:.0} us",
        per(phase[0]),
        per(phase[1]),
        per(phase[2]),
        per(phase[3])
    );
    println!(
        "{cycles} cycles, {:.1} datagrams ({:.0} bytes) a cycle: {:.0} us CPU a cycle ({:.2} us a datagram), {:.2} s for {cycles} cycles (wall {:.2} s)",
        datagrams as f64 / cycles as f64,
        bytes as f64 / cycles as f64,
        1e6 * cpu / cycles as f64,
        1e6 * cpu / datagrams as f64,
        cpu,
        wall
    );

    // Ping-pong: each one-way trip wakes the other thread, blocked in recv.
    let (a, b) = pair();
    a.set_nonblocking(false).unwrap();
    b.set_nonblocking(false).unwrap();
    let trips = 20_000;
    let echo = std::thread::spawn(move || {
        let mut buf = [0u8; 64];
        for _ in 0..trips {
            let n = b.recv(&mut buf).unwrap();
            b.send(&buf[..n]).unwrap();
        }
    });
    let mut buf = [0u8; 64];
    let w = Instant::now();
    for _ in 0..trips {
        a.send(b"(think)").unwrap();
        a.recv(&mut buf).unwrap();
    }
    let wall = w.elapsed().as_secs_f64();
    echo.join().unwrap();
    println!("ping-pong: {:.1} us a one-way trip with a wake-up ({trips} round trips)", 1e6 * wall / (2 * trips) as f64);
}
