//! Child processes the runner starts: each in its own process group (a team
//! script such as helios-base's `start.sh` starts eleven players in the
//! background), its output in a file, and killed by group, never by name.

use std::fs::File;
use std::io::{Read, Seek, SeekFrom};
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// A started command.
pub struct Launched {
    pub role: &'static str,
    pub command: String,
    child: Child,
    pub output: PathBuf,
    pub exit: Option<ExitStatus>,
}

impl Launched {
    /// Runs `command` with `sh -c` in `dir`, stdout and stderr to `dir/<role>.log`.
    pub fn start(role: &'static str, command: &str, dir: &Path) -> std::io::Result<Launched> {
        let output = dir.join(format!("{role}.log"));
        let out = File::create(&output)?;
        let err = out.try_clone()?;
        let child = Command::new("sh")
            .arg("-c")
            .arg(command)
            .current_dir(dir)
            .stdin(Stdio::null())
            .stdout(out)
            .stderr(err)
            .process_group(0)
            .spawn()?;
        Ok(Launched { role, command: command.to_string(), child, output, exit: None })
    }

    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// The exit status once the shell has ended (its background children may live on).
    pub fn poll(&mut self) -> Option<ExitStatus> {
        if self.exit.is_none() {
            self.exit = self.child.try_wait().ok().flatten();
        }
        self.exit
    }

    /// Whether any process of the group is still alive.
    fn group_alive(&self) -> bool {
        // Signal 0 checks for existence; the group id is the shell's pid.
        unsafe { libc::kill(-(self.pid() as libc::pid_t), 0) == 0 }
    }

    /// Ends the whole process group: SIGTERM, then SIGKILL after `grace`.
    pub fn kill_group(&mut self, grace: Duration) {
        let pgid = self.pid() as libc::pid_t;
        if self.group_alive() {
            unsafe {
                libc::kill(-pgid, libc::SIGTERM);
            }
            let until = Instant::now() + grace;
            while self.group_alive() && Instant::now() < until {
                let _ = self.poll();
                std::thread::sleep(Duration::from_millis(20));
            }
            if self.group_alive() {
                unsafe {
                    libc::kill(-pgid, libc::SIGKILL);
                }
            }
        }
        if self.exit.is_none() {
            self.exit = self.child.wait().ok();
        }
    }

    /// The last `bytes` of the output, as text.
    pub fn output_tail(&self, bytes: u64) -> String {
        tail(&self.output, bytes)
    }
}

/// The last `bytes` of a file, lossy UTF-8, from the start of a line when cut.
pub fn tail(path: &Path, bytes: u64) -> String {
    let Ok(mut f) = File::open(path) else { return String::new() };
    let len = f.metadata().map(|m| m.len()).unwrap_or(0);
    let from = len.saturating_sub(bytes);
    if f.seek(SeekFrom::Start(from)).is_err() {
        return String::new();
    }
    let mut buf = Vec::new();
    let _ = f.read_to_end(&mut buf);
    let text = String::from_utf8_lossy(&buf).into_owned();
    match (from > 0, text.find('\n')) {
        (true, Some(i)) => text[i + 1..].to_string(),
        _ => text,
    }
}

/// What a shell exit status says, for a row.
pub fn describe(status: ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (Some(c), _) => format!("exit code {c}"),
        (None, Some(s)) => format!("killed by signal {s}"),
        _ => "ended".into(),
    }
}

/// Whether a UDP port on this host is bound by someone (Linux: /proc/net/udp, udp6).
pub fn udp_port_bound(port: u16) -> bool {
    let hex = format!(":{port:04X} ");
    ["/proc/net/udp", "/proc/net/udp6"].iter().any(|p| {
        std::fs::read_to_string(p).is_ok_and(|t| t.lines().skip(1).any(|l| l.split_whitespace().nth(1).is_some_and(|a| format!("{a} ").ends_with(&hex))))
    })
}

/// Open sockets of the processes in process group `pgid` (Linux: /proc).
/// A server opens one per client at init (rcssserver, goalmine serve), so a
/// rise shows that a team's first player is in.
pub fn group_sockets(pgid: u32) -> usize {
    let Ok(procs) = std::fs::read_dir("/proc") else { return 0 };
    let mut count = 0;
    for entry in procs.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().filter(|n| n.bytes().all(|b| b.is_ascii_digit())) else { continue };
        // Field 5 of stat is the process group; the command name (field 2) may hold blanks, so count after its `)`.
        let Ok(stat) = std::fs::read_to_string(format!("/proc/{pid}/stat")) else { continue };
        let after = stat.rsplit_once(')').map_or("", |(_, rest)| rest);
        if after.split_whitespace().nth(2).and_then(|g| g.parse::<u32>().ok()) != Some(pgid) {
            continue;
        }
        if let Ok(fds) = std::fs::read_dir(format!("/proc/{pid}/fd")) {
            count += fds.flatten().filter(|fd| std::fs::read_link(fd.path()).is_ok_and(|l| l.to_string_lossy().starts_with("socket:"))).count();
        }
    }
    count
}

/// Three consecutive UDP ports free on this host right now, as rcssserver's
/// defaults are (6000, 6001, 6002): team scripts such as helios-base's
/// `start.sh` find the online coach at the player port + 2.
pub fn free_udp_port_triple() -> std::io::Result<[u16; 3]> {
    use std::net::UdpSocket;
    let mut last = None;
    for _ in 0..200 {
        let first = UdpSocket::bind("127.0.0.1:0")?;
        let base = first.local_addr()?.port();
        if base > u16::MAX - 2 {
            continue;
        }
        let next = (UdpSocket::bind(("127.0.0.1", base + 1)), UdpSocket::bind(("127.0.0.1", base + 2)));
        match next {
            (Ok(_), Ok(_)) => return Ok([base, base + 1, base + 2]),
            (Err(e), _) | (_, Err(e)) => last = Some(e),
        }
    }
    Err(last.unwrap_or_else(|| std::io::Error::new(std::io::ErrorKind::AddrInUse, "no three consecutive free UDP ports")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_group_is_killed_with_its_background_children() {
        let dir = std::env::temp_dir().join(format!("goalmine-process-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut p = Launched::start("team", "sleep 30 & sleep 30 & echo started; wait", &dir).unwrap();
        std::thread::sleep(Duration::from_millis(200));
        assert!(p.poll().is_none() && p.group_alive());
        p.kill_group(Duration::from_secs(2));
        assert!(!p.group_alive(), "no process of the group is left");
        assert!(p.output_tail(100).contains("started"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_groups_sockets_are_counted() {
        let dir = std::env::temp_dir();
        let code = "import socket,time; a=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); b=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); time.sleep(5)";
        let mut p = Launched::start("sockets", &format!("python3 -c '{code}'"), &dir).unwrap();
        let until = Instant::now() + Duration::from_secs(5);
        while group_sockets(p.pid()) < 2 && Instant::now() < until {
            std::thread::sleep(Duration::from_millis(20));
        }
        assert_eq!(group_sockets(p.pid()), 2);
        p.kill_group(Duration::from_secs(1));
    }

    #[test]
    fn ports_and_status() {
        let s = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
        assert!(udp_port_bound(s.local_addr().unwrap().port()));
        let [a, b, c] = free_udp_port_triple().unwrap();
        assert!(b == a + 1 && c == a + 2);
        let dir = std::env::temp_dir();
        let mut p = Launched::start("false", "exit 3", &dir).unwrap();
        while p.poll().is_none() {
            std::thread::sleep(Duration::from_millis(10));
        }
        assert_eq!(describe(p.exit.unwrap()), "exit code 3");
    }
}
