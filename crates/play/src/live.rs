//! Live shot mining: a [`MatchObserver`] that feeds mining's
//! [`ShotDetector`] every frame the game log would hold, has it follow every
//! shot intent (so the detector itself judges what became of each intended
//! shot), and keeps the shot variables of each intent as planned.

use crate::intent::intent_features;
use crate::runner::{MatchObserver, MatchStart};
use goalmine_core::{Frame, PlayerType, Profile};
use goalmine_mining::{DetectorOptions, Detections, Features, Provenance, ShotDetector, ShotTable, N_FEATURES};
use goalmine_team::ShotIntent;

/// One match watched live.
#[derive(Debug, Default)]
pub struct LiveMiner {
    detector: Option<ShotDetector>,
    frames: u32,
    /// (index of the frame showing the kick, intent), in report order.
    pub intents: Vec<(u32, ShotIntent)>,
    /// After [`LiveMiner::finish`]: the shots, the blocked kicks, and one
    /// [`goalmine_mining::KickFate`] per intent, in the order of `intents`.
    pub found: Detections,
    /// What the intents' shot variables need: the match's physics and types,
    /// and the last frame (the one the shooter decided on).
    profile: Option<Profile>,
    player_types: Vec<PlayerType>,
    last_frame: Option<Frame>,
    /// Per intent: the cycle of the frame the shooter saw (the detected
    /// shot's `cycle`) and mining's shot variables of the planned kick
    /// ([`intent_features`]; NaN before the first frame).
    pub intent_cycle: Vec<u32>,
    pub intent_features: Vec<Features>,
}

impl LiveMiner {
    /// Frames seen.
    pub fn frames(&self) -> u32 {
        self.frames
    }

    /// Adds the shots and the blocked kicks found (after [`LiveMiner::finish`])
    /// to `shots` and `blocked`, each row from `from`.
    pub fn add_to(&self, from: &Provenance, shots: &mut ShotTable, blocked: &mut ShotTable) {
        shots.extend(&self.found.shots, from);
        blocked.extend(&self.found.blocked, from);
    }

    /// Ends the stream: the detector's last kicks resolved.
    pub fn finish(&mut self) {
        if let Some(d) = self.detector.take() {
            self.found = d.finish();
        }
    }
}

impl MatchObserver for LiveMiner {
    fn start(&mut self, start: &MatchStart<'_>) {
        self.detector = Some(ShotDetector::new(start.profile, DetectorOptions::default()).with_player_types(start.player_types.to_vec()));
        self.profile = Some(start.profile.clone());
        self.player_types = start.player_types.to_vec();
    }

    fn frame(&mut self, frame: &Frame) {
        self.frames += 1;
        if let Some(d) = self.detector.as_mut() {
            d.push(frame);
        }
        match self.last_frame.as_mut() {
            Some(last) => last.clone_from(frame),
            None => self.last_frame = Some(frame.clone()),
        }
    }

    fn intent(&mut self, intent: &ShotIntent) {
        // Reported before the frame that shows the kick: that frame's index is `frames`.
        self.intents.push((self.frames, *intent));
        if let Some(d) = self.detector.as_mut() {
            d.follow(intent.shooter);
        }
        // The detector computes a kick's variables in the frame before the
        // one showing it, with the sigma of its (default) options: the same here.
        let (cycle, features) = match (&self.last_frame, &self.profile) {
            (Some(seen), Some(profile)) => {
                (seen.time, intent_features(seen, intent, profile, &self.player_types, DetectorOptions::default().sigma))
            }
            _ => (intent.time, [f64::NAN; N_FEATURES]),
        };
        self.intent_cycle.push(cycle);
        self.intent_features.push(features);
    }
}
