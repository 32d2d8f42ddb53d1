//! The one frame a team of clients reads each cycle, built from its
//! players' fullstate messages: what the in-process match hands the team,
//! as far as fullstate carries it (see [`Fullstate::write_frame`]).

use super::fullstate::Fullstate;
use goalmine_core::{Counters, Frame, PlayMode, PlayerId, Side};

/// A team's view of the match, one step at a time.
#[derive(Debug, Clone)]
pub struct TeamView {
    side: Side,
    frame: Frame,
    last_step: Option<(u32, PlayMode)>,
}

impl TeamView {
    pub fn new(side: Side) -> Self {
        TeamView { side, frame: Frame::empty(), last_step: None }
    }

    /// A new step: the world of `fs` (any of the team's players' fullstate;
    /// they differ only in the receiver's own counters and arm).
    pub fn step(&mut self, fs: &Fullstate) {
        let stoppage = self.frame.stoppage;
        fs.write_frame(self.side, &mut self.frame);
        // The engine's clock stands in stoppages and before kick-off; its
        // frames then count the steps in `stoppage` (before kick-off they do not).
        let step = (self.frame.time, self.frame.play_mode);
        self.frame.stoppage = match self.last_step {
            Some((t, _)) if t == step.0 && step.1 != PlayMode::BeforeKickOff => stoppage + 1,
            Some((t, _)) if t == step.0 => stoppage,
            _ => 0,
        };
        self.last_step = Some(step);
    }

    /// A player's own counters: fullstate's `(count ...)` (kick dash turn
    /// catch move turn_neck change_view say change_focus) and sense_body's tackles.
    pub fn own_counters(&mut self, id: PlayerId, count: [u32; 9], tackles: u32) {
        let c = &mut self.frame.players[id.index()].counters;
        let [kick, dash, turn, catch, moves, turn_neck, change_view, say, change_focus] = count;
        *c = Counters { kick, dash, turn, catch, moves, turn_neck, change_view, say, change_focus, tackle: tackles, ..*c };
    }

    pub fn frame(&self) -> &Frame {
        &self.frame
    }
}
