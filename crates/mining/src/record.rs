//! What the detector reports: one row per goal-directed kick, with its
//! variables, how it ended, and who touched it first if anyone did.

use crate::features::Features;
use goalmine_core::{PlayMode, PlayerId};

/// How a goal-directed kick ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Outcome {
    /// The ball entered the goal it was kicked at (label 1).
    Goal,
    /// The opposing goalie caught it.
    Caught,
    /// It crossed the goal line outside the posts on the shooter's left
    /// (normalised y < 0; a goal kick, or a corner after the goalie's touch, followed).
    OutLeft,
    /// Same, on the shooter's right (normalised y > 0).
    OutRight,
    /// The kicker's team conceded from the kicker's own kick (a kick at its
    /// own goal, followed by the other side's goal).
    OwnGoal,
    /// A shoot-out kick that did not score (`penalty_miss_*`) without a catch.
    PenaltyMiss,
    /// Another player touched the ball first: the kick was blocked (see the
    /// record's `touch`).
    Blocked,
    /// The ball went over the touch line (a kick-in) without a touch seen in
    /// the frames: its path was heading for the goal, so something deflected it.
    Deflected,
    /// The ball stopped, or play stopped (offside, foul, half time...)
    /// before any of the above.
    Interrupted,
}

impl Outcome {
    /// The `outcome` column's value.
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Goal => "goal",
            Outcome::Caught => "caught",
            Outcome::OutLeft => "out_left",
            Outcome::OutRight => "out_right",
            Outcome::OwnGoal => "own_goal",
            Outcome::PenaltyMiss => "penalty_miss",
            Outcome::Blocked => "blocked",
            Outcome::Deflected => "deflected",
            Outcome::Interrupted => "interrupted",
        }
    }

    /// Shots (the paper's rule) as opposed to blocked or interrupted kicks.
    pub fn is_shot(self) -> bool {
        matches!(self, Outcome::Goal | Outcome::Caught | Outcome::OutLeft | Outcome::OutRight | Outcome::OwnGoal | Outcome::PenaltyMiss)
    }
}

/// How another player touched the ball.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TouchKind {
    Kick,
    Tackle,
    /// A goalie's catch (of the kicker's own goalie) or failed catch that deflected the ball.
    Catch,
    /// A collision flag (ball to player, player to ball, ball collide).
    Collision,
    /// Over the touch line: a kick-in.
    KickIn,
    /// The ball stopped before reaching the goal line.
    Stopped,
    /// Play stopped (the play mode is kept in `ShotRecord::end_mode`).
    PlayStopped,
    /// The log ended.
    EndOfStream,
}

impl TouchKind {
    pub fn name(self) -> &'static str {
        match self {
            TouchKind::Kick => "kick",
            TouchKind::Tackle => "tackle",
            TouchKind::Catch => "catch",
            TouchKind::Collision => "collision",
            TouchKind::KickIn => "kick_in",
            TouchKind::Stopped => "stopped",
            TouchKind::PlayStopped => "play_stopped",
            TouchKind::EndOfStream => "end_of_stream",
        }
    }
}

/// The first touch by another player (or the event that ended the kick).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Touch {
    pub kind: TouchKind,
    /// The player, when a player touched it.
    pub by: Option<PlayerId>,
    /// Game cycle of the show that records it.
    pub cycle: u32,
}

/// One goal-directed kick: its variables at the kick and how it ended.
#[derive(Debug, Clone, PartialEq)]
pub struct ShotRecord {
    /// The kick cycle: the game time of the show the kicker saw (the rcl
    /// command time `T` of `(kick ...)`; the KICK flag is in show `T + 1`).
    pub cycle: u32,
    /// Stoppage steps within that cycle.
    pub stoppage: u32,
    /// The kicker.
    pub shooter: PlayerId,
    /// The variables (see [`crate::FEATURES`]).
    pub features: Features,
    pub outcome: Outcome,
    /// Game cycle of the show where the outcome was seen.
    pub outcome_cycle: u32,
    /// Kicked in a set play (the play mode at the kick was not play_on).
    pub set_play: bool,
    /// Kicked in a penalty shoot-out.
    pub penalty_shootout: bool,
    /// For blocked, deflected and interrupted kicks: what stopped them.
    pub touch: Option<Touch>,
    /// The play mode that ended the kick (goal_l, goal_kick_r, free_kick_l, ...).
    pub end_mode: Option<goalmine_core::PlayMode>,
    /// For a blocked, deflected or interrupted kick: whether the kicker's side
    /// scored before play next stopped (a deflected goal). False for shots.
    pub then_goal: bool,
}

impl ShotRecord {
    /// The label: 1 for a goal, else 0.
    pub fn goal(&self) -> bool {
        self.outcome == Outcome::Goal
    }

    pub fn own_goal(&self) -> bool {
        self.outcome == Outcome::OwnGoal
    }

    /// A shot by the paper's rule (goes to the shot table).
    pub fn is_shot(&self) -> bool {
        self.outcome.is_shot()
    }
}

/// What became of a kick the detector was asked to follow
/// ([`crate::ShotDetector::follow`]), judged by the same rules as its
/// candidates, whatever the kick's direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fate {
    /// Not judged yet: the ball is still on its way.
    InFlight,
    /// The frame after the command shows no successful kick (or tackle) by the shooter.
    NoKick,
    /// The shooter moved the ball again before anything else happened (a dribble).
    Retouched,
    /// It ended as a candidate does: a shot's outcome (goal, caught, out,
    /// penalty miss), or blocked, deflected or interrupted (`touch` says
    /// how; [`TouchKind::EndOfStream`] when the stream ended first).
    Ended { outcome: Outcome, touch: Option<Touch>, end_mode: Option<PlayMode> },
}

impl Fate {
    /// `in_flight`, `no_kick`, `retouched`, or the outcome's [`Outcome::name`].
    pub fn name(&self) -> &'static str {
        match self {
            Fate::InFlight => "in_flight",
            Fate::NoKick => "no_kick",
            Fate::Retouched => "retouched",
            Fate::Ended { outcome, .. } => outcome.name(),
        }
    }

    /// The kick reached one of the paper's shot outcomes with no other touch.
    pub fn is_shot(&self) -> bool {
        matches!(self, Fate::Ended { outcome, .. } if outcome.is_shot())
    }
}

/// A followed kick: where it headed, and its [`Fate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KickFate {
    pub shooter: PlayerId,
    /// Game time of the frame before the one showing the kick (the kick
    /// command's cycle, a detected shot's `cycle`).
    pub cycle: u32,
    /// Index of the frame showing the kick in the detector's stream (0 = the first pushed).
    pub kick_frame: u64,
    /// Where the kicked ball's straight path crosses the goal line it is
    /// judged against (the attacked one; in a shoot-out, the one in use),
    /// y normalised so that the shooter attacks +x; NaN when the ball moves
    /// away from that line or its velocity is not shown (no kick, a catch or
    /// a goal in the kick's own step).
    pub path_y: f64,
    /// The noise-free ball's speed when that path reaches the goal line
    /// (m/cycle, negative when it stops short; NaN with `path_y`): what
    /// [`crate::DetectorOptions::min_goal_line_speed`] is compared with.
    pub goal_line_speed: f64,
    /// That path crosses the goal line within the posts plus the detector's
    /// margin (the paper's "towards the goal", without the speed tests).
    pub within_margin: bool,
    /// The kick passes the detector's test for a candidate at that goal
    /// (posts + margin, kick and goal-line speeds): it would be in the
    /// detector's shots or blocked kicks.
    pub goal_directed: bool,
    pub fate: Fate,
    /// Index and game time of the frame that settled the fate (the kick's
    /// own frame for `NoKick` and for outcomes in the kick's step).
    pub fate_frame: u64,
    pub fate_cycle: u32,
}
