//! The referee (rcss-physics.md section 9). Each judge in its own file looks
//! at the world and returns what it calls; `apply_call` is the one place that
//! changes the play mode and places the ball. The judges run after the move in
//! rcssserver's order: clock, ball stuck, offside, free kick, touch (goal and
//! out of play), catch, foul. Reactions to kicks, tackles and catches run when
//! the command is parsed, as in the server.

pub mod catch;
pub mod clock;
pub mod foul;
pub mod free_kick;
pub mod offside;
pub mod penalty;
pub mod placement;
pub mod touch;

use crate::events::{Event, EventSink, RefereeCall};
use crate::world::World;
use goalmine_core::{PlayMode, PlayerId, Side, Vec2};
use serde::{Deserialize, Serialize};

/// Steps the after-goal stoppage lasts (rcssserver's AFTER_GOAL_WAIT).
pub const AFTER_GOAL_WAIT: u32 = 50;
/// Steps an offence stoppage lasts before the free kick.
pub const STOPPAGE_WAIT: u32 = 30;

/// What the referee remembers between steps.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct RefereeState {
    /// The current half, 1-based (0 before the first kick-off).
    pub half: u32,
    /// Steps since the play mode last changed.
    pub mode_steps: u32,
    /// The last player to touch the ball (kick, tackle, catch, collision).
    pub last_touch: Option<PlayerId>,
    /// The last player to kick or tackle the ball, and whether an opponent
    /// touched it since (back-pass rule).
    pub last_kicker: Option<PlayerId>,
    pub last_kick_time: u32,
    pub opponent_touched_since_kick: bool,
    /// Offside marks: for each player index, the mark if it is a candidate.
    pub offside_marks: Vec<Option<Vec2>>,
    /// The goalie holding the ball.
    pub holder: Option<usize>,
    pub goalie_moves: u32,
    /// The player who took the current free kick and whether it dashed since.
    pub free_kick_taker: Option<(usize, bool)>,
    /// A goal cannot be scored until a second player touches the ball.
    pub indirect_kicker: Option<usize>,
    /// Ball-stuck anchor and the steps the ball has stayed near it.
    pub stuck_anchor: Vec2,
    pub stuck_steps: u32,
    /// The restart that ends the current stoppage: (mode, ball placement).
    pub restart: Option<(PlayMode, Option<Vec2>)>,
    /// The side that kicks off next.
    pub next_kick_off: Option<Side>,
    /// Steps spent in before_kick_off (auto_mode).
    pub before_kick_off_steps: u32,
    /// Largest kick acceleration this cycle (the last toucher, v15.4+).
    pub cycle_kick_accel: f64,
    /// Ball position before the move (the goal test traces prev -> now).
    pub prev_ball: Vec2,
    /// The penalty shoot-out.
    pub penalty: penalty::PenaltyState,
}

impl RefereeState {
    pub fn is_candidate(&self, i: usize) -> Option<Vec2> {
        self.offside_marks.get(i).copied().flatten()
    }
}

/// What a judge decides.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Call {
    pub mode: PlayMode,
    /// Where the ball goes (velocity zeroed), if it moves.
    pub ball: Option<Vec2>,
    /// For stoppages: the mode that follows, and where the ball goes then.
    pub then: Option<(PlayMode, Option<Vec2>)>,
}

impl Call {
    pub fn new(mode: PlayMode) -> Self {
        Call { mode, ball: None, then: None }
    }
    pub fn at(mode: PlayMode, ball: Vec2) -> Self {
        Call { mode, ball: Some(ball), then: None }
    }
    pub fn then(mut self, mode: PlayMode, ball: Option<Vec2>) -> Self {
        self.then = Some((mode, ball));
        self
    }
}

/// How a player touched the ball.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Touch {
    Kick { accel: f64 },
    Tackle { accel: f64 },
    Punch,
    Collision,
}

/// The one place the play mode changes.
pub fn apply_call(world: &mut World, call: Call, sink: &mut impl EventSink) {
    let old = world.play_mode;
    if let Some(pos) = call.ball {
        world.ball.pos = pos;
        world.ball.vel = Vec2::ZERO;
        world.ball.accel = Vec2::ZERO;
    }
    world.play_mode = call.mode;
    world.referee.mode_steps = 0;
    world.referee.restart = call.then;
    if call.mode != PlayMode::PlayOn {
        world.referee.offside_marks.iter_mut().for_each(|m| *m = None);
        world.referee.stuck_steps = 0;
    }
    if !call.mode.is_free_kick_like() && call.mode != PlayMode::PlayOn {
        world.referee.free_kick_taker = None;
    }
    // A held ball is released by any mode other than the goalie's own free kick
    // (and play_on, which the goalie's kick starts).
    let keeps_holder = call.mode == PlayMode::PlayOn || call.mode == PlayMode::free_kick(Side::Left) || call.mode == PlayMode::free_kick(Side::Right);
    if !keeps_holder {
        world.referee.holder = None;
    }
    let goal_total = match call.mode {
        PlayMode::GoalL => Some(world.score[0]),
        PlayMode::GoalR => Some(world.score[1]),
        _ => None,
    };
    if old != call.mode || call.ball.is_some() {
        sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::PlayMode(call.mode, goal_total)));
    }
    placement::on_mode_change(world, call.mode);
    if call.mode == PlayMode::DropBall {
        // A drop ball clears the players and resumes play at once.
        apply_call(world, Call::new(PlayMode::PlayOn), sink);
    }
}

fn call_if(world: &mut World, call: Option<Call>, sink: &mut impl EventSink) -> bool {
    match call {
        Some(c) => {
            apply_call(world, c, sink);
            true
        }
        None => false,
    }
}

/// A kick, tackle, punch or collision by player `i`.
pub fn on_touch(world: &mut World, i: usize, touch: Touch, sink: &mut impl EventSink) {
    let id = world.players[i].id;
    if penalty::in_shoot_out(world.play_mode) {
        world.referee.last_touch = Some(id);
        match touch {
            Touch::Kick { .. } | Touch::Tackle { .. } => penalty::on_kick(world, i, sink),
            Touch::Punch => penalty::on_catch(world, i, sink),
            Touch::Collision => {}
        }
        return;
    }
    // Offside: a candidate who plays the ball.
    if call_if(world, offside::judge_touch(world, i), sink) {
        return;
    }
    let mode = world.play_mode;
    // The last toucher is the largest kick of the cycle (v15.4+).
    let accel = match touch {
        Touch::Kick { accel } | Touch::Tackle { accel } => accel,
        _ => 0.0,
    };
    let counts_as_last =
        !matches!(touch, Touch::Kick { .. } | Touch::Tackle { .. }) || accel >= world.referee.cycle_kick_accel;
    if counts_as_last {
        world.referee.last_touch = Some(id);
        if accel > 0.0 {
            world.referee.cycle_kick_accel = accel;
        }
    }
    match touch {
        Touch::Kick { .. } | Touch::Tackle { .. } => {
            world.referee.last_kicker = Some(id);
            world.referee.last_kick_time = world.time;
            world.referee.opponent_touched_since_kick = false;
        }
        _ => {
            if world.referee.last_kicker.is_some_and(|k| k.side != id.side) {
                world.referee.opponent_touched_since_kick = true;
            }
        }
    }
    if let Some(k) = world.referee.indirect_kicker {
        if k != i {
            world.referee.indirect_kicker = None;
        }
    }
    if world.referee.holder == Some(i) && matches!(touch, Touch::Kick { .. }) {
        world.referee.holder = None;
    }
    // Offside marks for the toucher's team (none from goal kicks, kick-ins, corners).
    let restart_without_offside = matches!(
        mode,
        PlayMode::GoalKickL | PlayMode::GoalKickR | PlayMode::KickInL | PlayMode::KickInR
            | PlayMode::CornerKickL | PlayMode::CornerKickR
    );
    offside::set_marks(world, i, restart_without_offside);
    // Free kicks: the first kick by the kicking team starts play.
    let call = free_kick::judge_touch(world, i, touch);
    call_if(world, call, sink);
}

/// A failed kick or tackle: v15+ counts it as an attempt to play the ball.
pub fn on_failed_attempt(world: &mut World, i: usize, sink: &mut impl EventSink) {
    let call = offside::judge_attempt(world, i);
    call_if(world, call, sink);
}

/// A successful catch by goalie `i`.
pub fn on_catch(world: &mut World, i: usize, sink: &mut impl EventSink) {
    let side = world.players[i].id.side;
    world.referee.last_touch = Some(world.players[i].id);
    if penalty::in_shoot_out(world.play_mode) {
        // CatchRef stays out of the shoot-out: no goalie_catch_ball call, no free kick.
        penalty::on_catch(world, i, sink);
        return;
    }
    if let Some(call) = catch::judge_catch(world, i) {
        apply_call(world, call, sink);
        return;
    }
    sink.event(world.time, world.stoppage, &Event::Referee(RefereeCall::GoalieCatch(side)));
    world.referee.goalie_moves = 0;
    world.referee.last_kicker = None;
    // The goalie's own free kick keeps the holder (see `apply_call`).
    world.referee.holder = Some(i);
    apply_call(world, Call::new(PlayMode::free_kick(side)), sink);
    place_held_ball(world);
}

/// Keeps a held ball in front of its goalie.
pub fn place_held_ball(world: &mut World) {
    if let Some(h) = world.referee.holder {
        let g = &world.players[h];
        let size = world.player_types[g.player_type].player_size;
        world.ball.pos = g.pos + Vec2::polar(size + world.profile.server.ball_size, g.body);
        world.ball.vel = Vec2::ZERO;
        world.ball.accel = Vec2::ZERO;
    }
}

/// The judges that run after the move, in rcssserver's order.
pub fn judge_after_move(world: &mut World, sink: &mut impl EventSink) {
    let clock_call = clock::judge(world, sink);
    if call_if(world, clock_call, sink) {
        return;
    }
    if penalty::in_shoot_out(world.play_mode) {
        // Only PenaltyRef acts in the shoot-out modes.
        penalty::judge(world, sink);
        return;
    }
    if world.play_mode == PlayMode::TimeOver || world.play_mode == PlayMode::BeforeKickOff {
        return;
    }
    if world.play_mode.is_stoppage() {
        // The ball is dead: only the clock (the restart) and the clearing run.
        placement::enforce(world);
        return;
    }
    let stuck = touch::judge_stuck(world);
    if call_if(world, stuck, sink) {
        return;
    }
    if call_if(world, offside::judge_proximity(world), sink) {
        return;
    }
    let free_kick_call = free_kick::judge(world);
    if call_if(world, free_kick_call, sink) {
        return;
    }
    let goal = touch::judge_goal(world);
    if let Some(side) = goal {
        touch::award_goal(world, side, sink);
        return;
    }
    if call_if(world, touch::judge_out_of_play(world), sink) {
        return;
    }
    if call_if(world, catch::judge_held_ball(world), sink) {
        return;
    }
    placement::enforce(world);
}
