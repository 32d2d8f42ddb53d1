//! What can go wrong when goalmine's team joins a server.

use goalmine_core::Side;
use std::net::SocketAddr;

#[derive(Debug, thiserror::Error)]
pub enum ClientError {
    #[error("cannot resolve the server address {host}:{port}: {source}")]
    Resolve { host: String, port: u16, source: std::io::Error },
    #[error("socket error for player {unum}: {source}")]
    Socket { unum: u8, source: std::io::Error },
    #[error("no reply from the server at {addr} to player {unum}'s init within {secs} s (is a server running there?)")]
    NoReply { addr: SocketAddr, unum: u8, secs: f64 },
    #[error("the server refused player {unum}: (error {reply})")]
    Refused { unum: u8, reply: String },
    #[error("player {unum}: the server's reply is not a message a player expects: {detail} (message: {message})")]
    BadMessage { unum: u8, detail: String, message: String },
    #[error("bad server parameters: {0}")]
    Params(String),
    #[error(
        "the server sends no fullstate to the {side} team, and goalmine's players play from fullstate: start rcssserver with server::{param}=true (goalmine serve --{flag})",
        side = side_name(*side),
        param = fullstate_param(*side),
        flag = fullstate_flag(*side)
    )]
    NoFullstate { side: Side },
    #[error("the server fell silent for {secs} s at cycle {time} before the match was over")]
    Silent { secs: f64, time: u32 },
    #[error("bad option: {0}")]
    Options(String),
}

impl ClientError {
    /// A stable slug for each kind.
    pub fn kind(&self) -> &'static str {
        match self {
            ClientError::Resolve { .. } => "resolve",
            ClientError::Socket { .. } => "socket",
            ClientError::NoReply { .. } => "no_reply",
            ClientError::Refused { .. } => "refused",
            ClientError::BadMessage { .. } => "bad_message",
            ClientError::Params(_) => "params",
            ClientError::NoFullstate { .. } => "no_fullstate",
            ClientError::Silent { .. } => "silent",
            ClientError::Options(_) => "options",
        }
    }
}

fn side_name(side: Side) -> &'static str {
    match side {
        Side::Left => "left",
        Side::Right => "right",
    }
}

/// rcssserver's option that switches fullstate on for `side`.
pub fn fullstate_param(side: Side) -> &'static str {
    match side {
        Side::Left => "fullstate_l",
        Side::Right => "fullstate_r",
    }
}

fn fullstate_flag(side: Side) -> &'static str {
    match side {
        Side::Left => "fullstate-l",
        Side::Right => "fullstate-r",
    }
}
