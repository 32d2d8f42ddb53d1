//! The server's clock (rcss-protocol.md 3): in real time a step every
//! `simulator_step` ms with commands read in between; in synch mode a step
//! as soon as every player has answered `(think)` with `(done)`. After each
//! step: the referee's calls as `hear`, the logs, then each player's
//! sense_body, fullstate and see.

use super::body;
use super::stadium::Stadium;
use super::ServeError;
use goalmine_core::{Frame, PlayMode};
use goalmine_engine::{trainer, Event, EventSink, World};
use std::io::Write;
use std::time::{Duration, Instant};

/// Synch mode gives up waiting for `(done)` after this long.
const SYNCH_TIMEOUT: Duration = Duration::from_millis(1250);
/// Before kick-off in synch mode the server waits this long per cycle for
/// clients to connect (rcssserver sleeps 50 ms while T <= 0).
const SYNCH_IDLE: Duration = Duration::from_millis(50);
/// How long a wait sleeps when nothing arrived.
const POLL_SLEEP: Duration = Duration::from_micros(20);

/// Collects the referee's calls of a step or a trainer action.
struct CallSink<'a> {
    calls: &'a mut Vec<(u32, u32, goalmine_engine::RefereeCall)>,
}

impl EventSink for CallSink<'_> {
    fn event(&mut self, time: u32, stoppage: u32, event: &Event) {
        if let Event::Referee(call) = event {
            self.calls.push((time, stoppage, *call));
        }
    }
}

pub(crate) fn run(st: &mut Stadium, stop: &dyn Fn() -> bool) -> Result<(), ServeError> {
    let mut frame = Frame::empty();
    let mut next_step = Instant::now() + step_interval(&st.world);
    let mut game_over_steps = 0i64;
    loop {
        if stop() {
            return Ok(());
        }
        if st.config.auto && st.world.play_mode == PlayMode::TimeOver {
            game_over_steps += 1;
            if game_over_steps > st.proto.game_over_wait {
                return Ok(());
            }
        }
        if st.config.synch {
            // Auto mode holds the clock at kick-off time until the 22 players
            // are in, so that the match does not depend on how fast they came.
            let holding = st.config.auto
                && st.world.play_mode == PlayMode::BeforeKickOff
                && st.world.referee.half == 0
                && !st.players_in();
            if holding || (st.world.time == 0 && st.connected() == 0) {
                idle(st, SYNCH_IDLE, stop)?;
                if holding {
                    sense(st);
                }
                continue;
            }
            sense(st);
            think_and_wait(st, stop)?;
        } else {
            sense(st);
            while Instant::now() < next_step {
                if stop() {
                    return Ok(());
                }
                if st.receive_all()? == 0 {
                    std::thread::sleep(Duration::from_millis(1).min(next_step.saturating_duration_since(Instant::now())));
                }
            }
            next_step += step_interval(&st.world);
        }
        auto_kick_off(st);
        step(st, &mut frame);
    }
}

fn step_interval(world: &World) -> Duration {
    Duration::from_millis(world.profile.server.simulator_step.max(1) as u64)
}

/// Receives for `how_long` (synch mode before anyone is in).
fn idle(st: &mut Stadium, how_long: Duration, stop: &dyn Fn() -> bool) -> Result<(), ServeError> {
    let until = Instant::now() + how_long;
    while Instant::now() < until && !stop() {
        if st.receive_all()? == 0 {
            std::thread::sleep(Duration::from_millis(1));
        }
    }
    Ok(())
}

/// Synch mode: `(think)` to every player, then read until each has sent `(done)`.
fn think_and_wait(st: &mut Stadium, stop: &dyn Fn() -> bool) -> Result<(), ServeError> {
    for i in 0..22 {
        if st.world.players[i].enabled {
            st.send_to_player(i, b"(think)");
        }
    }
    let start = Instant::now();
    let mut rounds = 0u32;
    loop {
        let got = st.receive_all()?;
        let waiting = st.slots.iter().any(|s| s.socket.is_some() && st.world.players[s.id.index()].enabled && !s.done);
        if !waiting {
            return Ok(());
        }
        if start.elapsed() > SYNCH_TIMEOUT {
            st.missed_cycles += 1;
            return Ok(());
        }
        rounds += 1;
        if got == 0 && rounds.is_multiple_of(64) && stop() {
            return Ok(());
        }
        if got == 0 {
            std::thread::sleep(POLL_SLEEP);
        }
    }
}

/// rcssserver's auto mode: kick off once the players are in and
/// `kick_off_wait` cycles have passed in before_kick_off.
fn auto_kick_off(st: &mut Stadium) {
    if !st.config.auto || st.world.play_mode != PlayMode::BeforeKickOff {
        return;
    }
    let wait = st.world.profile.server.kick_off_wait.max(0) as u32;
    if st.world.referee.before_kick_off_steps >= wait && st.connected() > 0 && st.players_in() {
        let mut sink = CallSink { calls: &mut st.calls };
        trainer::start(&mut st.world, &mut sink);
        announce_calls(st);
    }
}

/// The step, then the referee's calls, the logs and the slots' per-step state.
fn step(st: &mut Stadium, frame: &mut Frame) {
    let commands: [goalmine_core::ClientCommand; 22] = std::array::from_fn(|i| st.slots[i].pending);
    let mut sink = CallSink { calls: &mut st.calls };
    goalmine_engine::step(&mut st.world, &commands, &mut sink);
    announce_calls(st);
    st.world.write_frame(frame);
    for (p, s) in frame.players.iter_mut().zip(&st.slots) {
        p.point_to = s.arm.target.filter(|_| s.arm.expires > 0);
        p.focus = Some(s.focus);
        p.attention = s.attention;
    }
    let f = &*frame;
    st.log(|r| r.on_frame(f));
    for s in st.slots.iter_mut() {
        s.after_step();
    }
}

/// `(hear T referee MSG)` to every player, and the rcl's referee lines.
pub(crate) fn announce_calls(st: &mut Stadium) {
    let calls = std::mem::take(&mut st.calls);
    for (time, stoppage, call) in &calls {
        let text = call.to_string();
        st.log(|r| r.on_referee(*time, *stoppage, &text));
        st.msg.clear();
        let _ = write!(st.msg, "(hear {time} referee {text})");
        for i in 0..22 {
            if st.slots[i].socket.is_some() {
                st.send_msg_to_player(i);
            }
        }
    }
    st.calls = calls;
    st.calls.clear();
}

/// Each connected player's sensors for the state the last step left.
fn sense(st: &mut Stadium) {
    for i in 0..22 {
        if st.slots[i].socket.is_none() || !st.world.players[i].enabled {
            continue;
        }
        body::sense_body(&mut st.msg, &st.world, &st.slots[i]);
        st.send_msg_to_player(i);
        if st.config.fullstate_for(st.slots[i].id.side) {
            body::fullstate(&mut st.msg, &st.world, &st.slots, i);
            st.send_msg_to_player(i);
        }
    }
}
