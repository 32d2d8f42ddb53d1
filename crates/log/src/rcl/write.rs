//! RCL writer: `T,S<TAB>Recv TEAM_UNUM: TEXT` and `T,S<TAB>(referee MSG)` lines.

use super::Sender;
use std::io::{self, Write};

/// Writes command-log lines.
pub struct RclWriter<W: Write> {
    out: W,
}

impl<W: Write> RclWriter<W> {
    /// A writer over `out`.
    pub fn new(out: W) -> Self {
        RclWriter { out }
    }

    /// `T,S<TAB>Recv SENDER: TEXT` where TEXT is the message as sent
    /// (e.g. a [`goalmine_core::ClientCommand`]'s Display).
    pub fn command(&mut self, time: u32, stoppage: u32, sender: &Sender, text: &str) -> io::Result<()> {
        match sender {
            Sender::Player { team, unum } => writeln!(self.out, "{time},{stoppage}\tRecv {team}_{unum}: {text}"),
            Sender::Coach { team } => writeln!(self.out, "{time},{stoppage}\tRecv {team}_Coach: {text}"),
            Sender::Trainer => writeln!(self.out, "{time},{stoppage}\tRecv Coach: {text}"),
        }
    }

    /// `T,S<TAB>(referee MSG)`.
    pub fn referee(&mut self, time: u32, stoppage: u32, msg: &str) -> io::Result<()> {
        writeln!(self.out, "{time},{stoppage}\t(referee {msg})")
    }

    /// Flushes and returns the output.
    pub fn into_inner(mut self) -> io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}
