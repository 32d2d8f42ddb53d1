//! Live shot mining in a match: the detector follows every shot intent, and
//! what it judges of an intent is what it judged of the same kick as a shot.

use crate::common::{eager_team, strongest};
use goalmine_core::{Profile, Side};
use goalmine_mining::{Fate, Outcome};
use goalmine_play::{play_match, LiveMiner, MatchConfig};

#[test]
fn every_intent_gets_the_detector_s_fate_and_a_detected_shot_keeps_its_outcome() {
    let cfg = MatchConfig::new(Profile::v19(), 5).with_cycles(2000).unwrap();
    let mid = goalmine_team::preset("mid").expect("the mid preset");
    let mut miner = LiveMiner::default();
    // Teams that shoot whenever they may within 30 m: many intents, wide ones too.
    let (left, right) = (eager_team(Side::Left, &mid, 1), eager_team(Side::Right, &strongest(), 2));
    let r = play_match(&cfg, left, right, &mut miner).unwrap();
    miner.finish();
    let fates = &miner.found.fates;
    assert!(miner.intents.len() >= 3, "{} intents", miner.intents.len());
    assert_eq!(fates.len(), miner.intents.len(), "one fate per intent, in order");
    for ((seq, intent), k) in miner.intents.iter().zip(fates) {
        assert_eq!((k.shooter, k.kick_frame), (intent.shooter, u64::from(*seq)));
        assert!(k.fate != Fate::InFlight && k.fate_frame >= k.kick_frame, "{k:?}");
    }
    let mut matched = 0;
    for s in &miner.found.shots {
        let Some(k) = fates.iter().find(|k| k.shooter == s.shooter && k.cycle == s.cycle) else { continue };
        assert!(k.goal_directed, "{k:?}");
        assert!(matches!(k.fate, Fate::Ended { outcome, .. } if outcome == s.outcome), "{s:?} / {k:?}");
        matched += 1;
    }
    assert!(matched >= 1, "some intents are detected shots");
    // A shot caught by the other side's goalie ends in one of its goalie's catches. Several kicks
    // may end in the same catch (a wide kick, then a mate's kick in the very step the goalie
    // catches: both are caught, in the same frame), so the catches bound the frames, not the kicks.
    for side in 0..2 {
        let mut frames: Vec<u64> = fates
            .iter()
            .filter(|k| k.shooter.side.index() == side && matches!(k.fate, Fate::Ended { outcome: Outcome::Caught, .. }))
            .map(|k| k.fate_frame)
            .collect();
        frames.sort_unstable();
        frames.dedup();
        assert!(frames.len() as u32 <= r.stats[1 - side].goalie_catches, "side {side}: caught in {} frames: {frames:?}", frames.len());
    }
}
