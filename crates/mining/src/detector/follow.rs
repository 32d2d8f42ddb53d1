//! Followed kicks: a team's intended kick, judged by the detector's own
//! rules whatever its direction ([`ShotDetector::follow`]), so that live
//! matches, experiments and reports ask the detector what became of a shot
//! instead of judging it again.

use super::judge::{collision, goal_line_speed, goal_x, path_crossing, resolve, same_step_outcome, Direction, Flight, Kicks, Resolution};
use super::ShotDetector;
use crate::record::{Fate, KickFate, Outcome, Touch, TouchKind};
use goalmine_core::{Frame, PlayerId, Side};

impl ShotDetector {
    /// Asks for the fate of a kick by `shooter` that the next frame pushed
    /// shows (a team's shot intent, reported before that frame): it is
    /// judged as a candidate is, whatever its direction, and lands in
    /// [`Detections::fates`] ([`ShotDetector::fates`] while in flight).
    pub fn follow(&mut self, shooter: PlayerId) {
        let index = self.out.fates.len();
        self.out.fates.push(KickFate {
            shooter,
            cycle: self.prev.as_ref().map_or(0, |f| f.time),
            kick_frame: self.frames,
            path_y: f64::NAN,
            goal_line_speed: f64::NAN,
            within_margin: false,
            goal_directed: false,
            fate: Fate::InFlight,
            fate_frame: self.frames,
            fate_cycle: 0,
        });
        self.to_follow.push(index);
    }

    /// The followed kicks so far, in [`ShotDetector::follow`] order
    /// ([`Fate::InFlight`] for those not settled yet).
    pub fn fates(&self) -> &[KickFate] {
        &self.out.fates
    }

    /// The first frame has no step before it that could show a kick.
    pub(super) fn no_kick_in_first(&mut self, f: &Frame) {
        for i in std::mem::take(&mut self.to_follow) {
            self.settle(i, Fate::NoKick, f.time);
        }
    }

    pub(super) fn settle(&mut self, i: usize, fate: Fate, cycle: u32) {
        let k = &mut self.out.fates[i];
        k.fate = fate;
        k.fate_frame = self.frames.saturating_sub(1);
        k.fate_cycle = cycle;
    }

    /// The step from `prev` to `f` for the followed kicks: those in flight
    /// judged as candidates are, those this frame shows started.
    pub(super) fn follow_kicks(&mut self, prev: &Frame, f: &Frame, kickers: &Kicks) {
        let mut i = 0;
        while i < self.following.len() {
            let (k, flight) = &mut self.following[i];
            flight.cycles += 1;
            let fate = match resolve(&self.opts, flight, prev, f, kickers) {
                Resolution::Open => None,
                Resolution::Superseded => Some(Fate::Retouched),
                Resolution::Ends(outcome, touch, end_mode) => Some(Fate::Ended { outcome, touch, end_mode }),
            };
            match fate {
                Some(fate) => {
                    let k = *k;
                    self.following.swap_remove(i);
                    self.settle(k, fate, f.time);
                }
                None => i += 1,
            }
        }
        for k in std::mem::take(&mut self.to_follow) {
            let shooter = self.out.fates[k].shooter;
            if !kickers.contains(shooter) {
                self.settle(k, Fate::NoKick, f.time);
                continue;
            }
            let Direction { ball_vel, nearer_goal, goal } = self.direction(prev, f, shooter);
            let goal_side = match goal {
                Some((side, false)) => side,
                _ => nearer_goal,
            };
            let (b, x) = (prev.ball.pos, goal_x(goal_side));
            let normalised = if goal_side == Side::Right { 1.0 } else { -1.0 };
            let fate = &mut self.out.fates[k];
            fate.cycle = prev.time;
            fate.goal_directed = matches!(goal, Some((_, false)));
            if let Some(y) = path_crossing(b, ball_vel, x) {
                fate.path_y = y * normalised;
                fate.within_margin = y.abs() <= self.profile.server.goal_half_width() + self.opts.margin;
                fate.goal_line_speed = goal_line_speed(b, ball_vel, x, self.profile.server.ball_decay);
            }
            let flight = Flight { shooter, goal_side, own_goal_direction: false, cycles: 0 };
            if let Some(outcome) = same_step_outcome(&flight, prev, f) {
                self.settle(k, Fate::Ended { outcome, touch: None, end_mode: Some(f.play_mode) }, f.time);
            } else if let Some(by) = collision(f, shooter) {
                let touch = Touch { kind: TouchKind::Collision, by: Some(by), cycle: f.time };
                self.settle(k, Fate::Ended { outcome: Outcome::Blocked, touch: Some(touch), end_mode: None }, f.time);
            } else {
                self.following.push((k, flight));
            }
        }
    }
}

#[cfg(test)]
mod tests;
