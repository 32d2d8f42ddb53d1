//! The server's clock (rcss-protocol.md 3): in real time a step every
//! `simulator_step` ms with commands read in between; in synch mode a step
//! as soon as every player has answered `(think)` with `(done)`. After each
//! step: the referee's calls as `hear`, the logs, then each player's
//! sense_body, fullstate and see.

use super::body;
use super::stadium::Stadium;
use super::ServeError;
use goalmine_core::{Frame, PlayMode};
use goalmine_engine::{trainer, Event, EventSink, RefereeCall, World};
use std::io::Write;
use std::time::{Duration, Instant};

/// Synch mode gives up waiting for `(done)` after this long.
const SYNCH_TIMEOUT: Duration = Duration::from_millis(1250);
/// Before kick-off in synch mode the server waits this long per cycle for
/// clients to connect (rcssserver sleeps 50 ms while T <= 0).
const SYNCH_IDLE: Duration = Duration::from_millis(50);
/// The longest a wait for datagrams blocks before `stop()` is asked again.
const STOP_CHECK: Duration = Duration::from_millis(100);

/// Collects the referee's calls of a step or a trainer action.
pub(crate) struct CallSink<'a> {
    pub calls: &'a mut Vec<(u32, u32, goalmine_engine::RefereeCall)>,
}

impl EventSink for CallSink<'_> {
    fn event(&mut self, time: u32, stoppage: u32, event: &Event) {
        if let Event::Referee(call) = event {
            self.calls.push((time, stoppage, *call));
        }
    }
}

pub(crate) fn run(st: &mut Stadium, stop: &dyn Fn() -> bool) -> Result<(), ServeError> {
    let start = Instant::now();
    let r = run_loop(st, stop);
    st.timing.wall = start.elapsed();
    r
}

fn run_loop(st: &mut Stadium, stop: &dyn Fn() -> bool) -> Result<(), ServeError> {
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
                    sense(st, false);
                }
                continue;
            }
            // Nobody to wait for: keep to 50 ms a cycle rather than spin
            // (rcssserver sleeps only while T <= 0). Not in auto mode's
            // game_over_wait after time over: rcssserver, with no one to
            // wait for, runs those cycles at once and quits (at 50 ms each
            // the 100 cycles after the players' bye took 5 s a match).
            let game_over = st.config.auto && st.world.play_mode == PlayMode::TimeOver;
            if st.connected() == 0 && !game_over {
                idle(st, SYNCH_IDLE, stop)?;
            }
            auto_kick_off(st);
            sense(st, true);
            think_and_wait(st, stop)?;
        } else {
            auto_kick_off(st);
            sense(st, false);
            while let Some(left) = next_step.checked_duration_since(Instant::now()).filter(|d| !d.is_zero()) {
                if stop() {
                    return Ok(());
                }
                st.wait_and_receive(left.min(STOP_CHECK))?;
            }
            next_step += step_interval(&st.world);
        }
        step(st, &mut frame);
    }
}

fn step_interval(world: &World) -> Duration {
    Duration::from_millis(world.profile.server.simulator_step.max(1) as u64)
}

/// Receives for `how_long` (synch mode before anyone is in).
fn idle(st: &mut Stadium, how_long: Duration, stop: &dyn Fn() -> bool) -> Result<(), ServeError> {
    let until = Instant::now() + how_long;
    while let Some(left) = until.checked_duration_since(Instant::now()).filter(|d| !d.is_zero()) {
        if stop() {
            break;
        }
        st.wait_and_receive(left.min(STOP_CHECK))?;
    }
    Ok(())
}

/// Synch mode, after the players' `(think)` ([`sense`]): `(think)` to the
/// coaches whose eye is on, then read until each has sent `(done)`.
fn think_and_wait(st: &mut Stadium, stop: &dyn Fn() -> bool) -> Result<(), ServeError> {
    for who in [None, Some(goalmine_core::Side::Left), Some(goalmine_core::Side::Right)] {
        let eye = match who {
            None => st.trainer.as_ref().is_some_and(|c| c.eye),
            Some(s) => st.olcoaches[s.index()].as_ref().is_some_and(|c| c.eye),
        };
        if eye {
            st.send_to_coach(who, b"(think)");
        }
    }
    let start = Instant::now();
    let pending = |st: &Stadium| -> [bool; 22] {
        std::array::from_fn(|i| st.slots[i].socket.is_some() && st.world.players[i].enabled && !st.slots[i].done)
    };
    loop {
        let before = pending(st);
        let coaches = st.coach_conns().any(|c| c.eye && !c.done);
        if !before.contains(&true) && !coaches {
            return Ok(());
        }
        let Some(left) = SYNCH_TIMEOUT.checked_sub(start.elapsed()) else {
            st.missed_cycles += 1;
            st.last_done = None;
            return Ok(());
        };
        let left = left.min(STOP_CHECK);
        // Asleep in poll(2) until a datagram comes (rcssserver spins with
        // 1 us sleeps; the kernel's wake-up is as prompt and costs no CPU).
        // The clients answer in the same order every cycle: when the one
        // whose (done) came last is known, sleep on its socket alone, then
        // read what every socket has, instead of waking for each answer.
        let got = match st.last_done.filter(|&k| before[k] && !coaches) {
            Some(k) => {
                if st.wait_for_player(k, left)? {
                    let got = st.wait_and_receive(Duration::ZERO)?;
                    if pending(st).contains(&true) {
                        st.last_done = None;
                    }
                    got
                } else {
                    st.last_done = None;
                    0
                }
            }
            None => {
                let got = st.wait_and_receive(left)?;
                let after = pending(st);
                if !after.contains(&true) {
                    st.last_done = (0..22).rev().find(|&i| before[i]);
                }
                got
            }
        };
        if got == 0 && stop() {
            return Ok(());
        }
    }
}

/// rcssserver's auto mode: kick off once the players are in and
/// `kick_off_wait` cycles have passed in before_kick_off. Checked after a
/// step and before the sensors, so that the players see the kick-off mode
/// before they act (as in-process matches do).
fn auto_kick_off(st: &mut Stadium) {
    if !st.config.auto || st.world.play_mode != PlayMode::BeforeKickOff {
        return;
    }
    let wait = st.world.profile.server.kick_off_wait.max(0) as u32;
    if st.all_in_at.is_none() && st.connected() > 0 && st.players_in() {
        st.all_in_at = Some(st.world.stats.steps);
    }
    // kick_off_wait counts from when the players are in (the first half) and
    // from the start of before_kick_off (every half).
    let since_all_in = st.all_in_at.map_or(0, |at| st.world.stats.steps - at);
    if st.world.referee.before_kick_off_steps >= wait && since_all_in >= u64::from(wait) && st.connected() > 0 {
        let mut sink = CallSink { calls: &mut st.calls };
        trainer::start(&mut st.world, &mut sink);
        announce_calls(st);
    }
}

/// The step, then the referee's calls, the logs and the slots' per-step state.
fn step(st: &mut Stadium, frame: &mut Frame) {
    let start = Instant::now();
    st.flush_rcl();
    let commands: [goalmine_core::ClientCommand; 22] = std::array::from_fn(|i| st.slots[i].pending);
    let mut sink = CallSink { calls: &mut st.calls };
    // rcssserver's rcg has no show for the step that ends before_kick_off
    // (its first show is `(show 1`, after the first kick-off step).
    let was_before_kick_off = st.world.play_mode == PlayMode::BeforeKickOff;
    goalmine_engine::step(&mut st.world, &commands, &mut sink);
    st.timing.step += start.elapsed();
    st.timing.cycles += 1;
    announce_calls(st);
    st.world.write_frame(frame);
    for (p, s) in frame.players.iter_mut().zip(&st.slots) {
        p.point_to = s.arm.target.filter(|_| s.arm.expires > 0);
        p.focus = Some(s.focus);
        p.attention = s.attention;
    }
    let f = &*frame;
    if !was_before_kick_off {
        st.log(|r| r.on_frame(f));
    }
    if !st.monitors.is_empty() {
        let mut msg = std::mem::take(&mut st.msg);
        super::monitor::show(&mut msg, f, &st.world.team_names, None);
        st.send_to_monitors(&msg);
        st.msg = msg;
    }
    for s in st.slots.iter_mut() {
        s.after_step();
    }
    st.to_hear = std::mem::take(&mut st.said);
    st.coach_to_hear = std::mem::take(&mut st.coach_audio);
    for c in st.coach_conns_mut() {
        c.done = false;
    }
}

/// `(hear T referee MSG)` to every player, and the rcl's referee lines.
pub(crate) fn announce_calls(st: &mut Stadium) {
    if st.calls.is_empty() {
        return;
    }
    st.flush_rcl();
    let first_kick_off = st.world.time == 0
        && st.calls.iter().any(|(_, _, c)| matches!(c, RefereeCall::PlayMode(PlayMode::KickOffL | PlayMode::KickOffR, _)));
    if first_kick_off {
        // Announced before the kick-off itself, as rcssserver does.
        st.assign_first_kick_off_types();
    }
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
        let msg = std::mem::take(&mut st.msg);
        for side in [goalmine_core::Side::Left, goalmine_core::Side::Right] {
            st.send_to_coach(Some(side), &msg);
        }
        st.msg = msg;
        if st.trainer.as_ref().is_some_and(|t| t.ear) {
            // The trainer hears the referee in another order (a server quirk).
            st.msg.clear();
            let _ = write!(st.msg, "(hear referee {time} {text})");
            let msg = std::mem::take(&mut st.msg);
            st.send_to_coach(None, &msg);
            st.msg = msg;
        }
    }
    st.calls = calls;
    st.calls.clear();
}

/// Each connected player's sensors for the state the last step left:
/// sense_body, fullstate, what it hears, then its synchronous see, and with
/// `think` (synch mode) `(think)`; then one cycle's worth of the
/// asynchronous visual timer.
///
/// rcssserver sends every player's sensors, then every `(think)`. A client
/// sees the same sequence on its socket either way; a player's messages
/// back to back let its team's thread wake once for them, not once for
/// each datagram as the others' sensors are being sent.
fn sense(st: &mut Stadium, think: bool) {
    let start = Instant::now();
    sense_untimed(st, think);
    st.timing.sense += start.elapsed();
}

fn sense_untimed(st: &mut Stadium, think: bool) {
    // The players' part of fullstate is the same for every receiver: built once.
    let mut cache: [Option<Vec<u8>>; 2] = [None, None];
    // The left team's batches go out on a second thread while the right
    // team's are built and sent here (see `sender`).
    st.defer_batches();
    for i in 0..22 {
        if i == 11 {
            st.hand_over_deferred();
        }
        if st.slots[i].socket.is_none() || !st.world.players[i].enabled {
            continue;
        }
        st.batch_for(i);
        body::sense_body(&mut st.msg, &st.world, &st.slots[i]);
        st.send_msg_to_player(i);
        if st.config.fullstate_for(st.slots[i].id.side) {
            let generation = usize::from(st.slots[i].version >= 18);
            let players = cache[generation].get_or_insert_with(|| {
                let mut b = std::mem::take(&mut st.fullstate_players[generation]);
                body::fullstate_players(&mut b, &st.world, &st.slots, generation == 1);
                b
            });
            body::fullstate_with(&mut st.msg, &st.world, &st.slots, i, players);
            st.send_msg_to_player(i);
        }
        hear(st, i);
        if st.slots[i].synch_see {
            let slot = &mut st.slots[i];
            slot.see_counter += 1;
            if slot.see_counter >= slot.view.synch_interval() {
                slot.see_counter = 0;
                send_see(st, i);
            }
        }
        if think {
            st.send_to_player(i, b"(think)");
        }
        st.flush_batch();
    }
    st.send_deferred();
    for (k, c) in cache.into_iter().enumerate() {
        if let Some(b) = c {
            st.fullstate_players[k] = b;
        }
    }
    st.to_hear.clear();
    st.coach_to_hear = Default::default();
    for who in [None, Some(goalmine_core::Side::Left), Some(goalmine_core::Side::Right)] {
        let eye = match who {
            None => st.trainer.as_ref().is_some_and(|c| c.eye),
            Some(s) => st.olcoaches[s.index()].as_ref().is_some_and(|c| c.eye),
        };
        if eye {
            super::coach::see_global(&mut st.msg, &st.world, Some(&st.slots), false);
            let msg = std::mem::take(&mut st.msg);
            st.send_to_coach(who, &msg);
            st.msg = msg;
        }
    }
    // The asynchronous timer ticks every send_step / 4 (37.5 ms): 2 or 3 times a cycle.
    let tick = (st.proto.send_step.max(4) as u64 * 2) / 4;
    let before = st.visual_clock / tick;
    st.visual_clock += st.world.profile.server.simulator_step.max(1) as u64 * 2;
    for _ in before..st.visual_clock / tick {
        async_visual(st);
    }
}

/// What player `i` hears at this sense tick.
fn hear(st: &mut Stadium, i: usize) {
    if st.to_hear.is_empty() && st.coach_to_hear == Default::default() {
        return;
    }
    let mut out = Vec::new();
    super::audio::deliver(&st.world, &mut st.slots[i], &st.to_hear, &st.coach_to_hear, &st.proto, &mut st.sensor_rng, &mut out);
    for m in &out {
        st.send_to_player(i, m);
    }
}

fn send_see(st: &mut Stadium, i: usize) {
    super::see::see(&mut st.msg, &st.world, &st.slots, i, &st.landmarks, &st.obs, &mut st.sensor_rng);
    st.send_msg_to_player(i);
}

/// One tick of the asynchronous visual timer: a see every 2/4/8 ticks
/// (narrow/normal/wide, high quality; half that in low quality).
fn async_visual(st: &mut Stadium) {
    for i in 0..22 {
        let slot = &mut st.slots[i];
        if slot.synch_see || slot.socket.is_none() || !st.world.players[i].enabled {
            continue;
        }
        let ticks = 2u32 << (slot.view.synch_interval() - 1).min(2);
        let ticks = if st.world.players[i].view_quality == goalmine_core::ViewQuality::Low { ticks / 2 } else { ticks };
        slot.see_counter += 1;
        if slot.see_counter >= ticks {
            slot.see_counter = 0;
            send_see(st, i);
        }
    }
}
