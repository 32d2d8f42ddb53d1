//! `hear` of what players and coaches say (rcss-protocol.md 7): messages of
//! cycle T are delivered at the next sense tick, after sense_body/fullstate
//! and before see, each listener taking at most what its hearing capacity
//! allows per side (by default one teammate and one opponent message), the
//! attentionto target first, the rest in random order.

use super::player::Slot;
use super::ProtocolParams;
use goalmine_core::{normalize_angle, PlayerId, Rng, Side, Vec2};
use goalmine_engine::World;
use std::io::Write;

/// A say waiting for the next sense tick.
#[derive(Debug, Clone, PartialEq)]
pub struct Said {
    pub speaker: PlayerId,
    /// Where the speaker stood when it spoke.
    pub at: Vec2,
    pub text: String,
}

/// What coaches said this cycle, heard by the players next cycle.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CoachAudio {
    /// The trainer's `(say MSG)`: `(hear T coach "MSG")` (the text as given).
    pub trainer: Vec<String>,
    /// Each side's online coach freeform messages.
    pub online: [Vec<String>; 2],
}

/// Builds the hear messages of one listener into `out` (one datagram each).
pub fn deliver(
    world: &World,
    listener: &mut Slot,
    said: &[Said],
    coaches: &CoachAudio,
    proto: &ProtocolParams,
    rng: &mut Rng,
    out: &mut Vec<Vec<u8>>,
) {
    let t = world.time;
    let me = listener.id;
    let p = &world.players[me.index()];
    for text in &coaches.trainer {
        out.push(format!("(hear {t} coach \"{text}\")").into_bytes());
    }
    for side in [Side::Left, Side::Right] {
        let who = if side == Side::Left { "online_coach_left" } else { "online_coach_right" };
        for text in &coaches.online[side.index()] {
            let msg = if listener.clang.is_some_and(|(lo, hi)| lo <= 8 && hi >= 7) {
                format!("(hear {t} {who} (freeform \"{text}\"))")
            } else {
                format!("(hear {t} {who} (unsupported_clang))")
            };
            out.push(msg.into_bytes());
        }
    }
    if let Some(s) = said.iter().find(|s| s.speaker == me) {
        out.push(format!("(hear {t} self \"{}\")", s.text).into_bytes());
    }
    // Capacity per side (ours, theirs) grows by hear_inc up to hear_max.
    for c in listener.hear_capacity.iter_mut() {
        *c = (*c + proto.hear_inc).min(proto.hear_max);
    }
    let mut order: Vec<usize> = (0..said.len())
        .filter(|&k| said[k].speaker != me && said[k].at.dist(p.pos) <= proto.audio_cut_dist)
        .collect();
    rng.shuffle(&mut order);
    if let Some(target) = listener.attention {
        order.sort_by_key(|&k| said[k].speaker != target);
    }
    for k in order {
        let s = &said[k];
        let ours = s.speaker.side == me.side;
        let ear = listener.ear[usize::from(!ours)];
        let cap = &mut listener.hear_capacity[usize::from(!ours)];
        let mut m = Vec::with_capacity(48);
        if ear[1] && *cap >= proto.hear_decay {
            *cap -= proto.hear_decay;
            let dir = normalize_angle((s.at - p.pos).angle() - p.body).to_degrees() as i64;
            if ours {
                let _ = write!(m, "(hear {t} {dir} our {} \"{}\")", s.speaker.unum, s.text);
            } else {
                let _ = write!(m, "(hear {t} {dir} opp \"{}\")", s.text);
            }
        } else if ear[0] {
            if ours {
                let _ = write!(m, "(hear {t} our {})", s.speaker.unum);
            } else {
                let _ = write!(m, "(hear {t} opp)");
            }
        } else {
            continue;
        }
        out.push(m);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use goalmine_core::Profile;

    fn world() -> World {
        let mut w = World::new(Profile::v19(), 1).unwrap();
        for i in [0, 1, 2, 11, 12] {
            w.connect(PlayerId::from_index(i), false);
            w.players[i].pos = Vec2::new(i as f64, 0.0);
        }
        w.time = 7;
        w
    }

    #[test]
    fn one_teammate_and_one_opponent_per_cycle_within_50_m() {
        let w = world();
        let said = |i: usize, text: &str| Said { speaker: PlayerId::from_index(i), at: w.players[i].pos, text: text.into() };
        let far = Said { speaker: PlayerId::from_index(12), at: Vec2::new(60.0, 0.0), text: "far".into() };
        let all = [said(1, "a"), said(2, "b"), said(11, "c"), far, said(0, "me")];
        let mut slot = Slot::new(PlayerId::from_index(0));
        let mut rng = Rng::new(3);
        let mut out = Vec::new();
        deliver(&w, &mut slot, &all, &CoachAudio::default(), &ProtocolParams::default(), &mut rng, &mut out);
        let text: Vec<String> = out.iter().map(|m| String::from_utf8(m.clone()).unwrap()).collect();
        assert_eq!(text[0], "(hear 7 self \"me\")");
        assert_eq!(text.len(), 3, "{text:?}");
        assert!(text.iter().filter(|m| m.contains(" our ")).count() == 1);
        assert!(text.contains(&"(hear 7 0 opp \"c\")".to_string()), "{text:?}");
        // With attention on number 3, its message is the one heard.
        slot.attention = Some(PlayerId::from_index(2));
        for _ in 0..5 {
            out.clear();
            deliver(&w, &mut slot, &all, &CoachAudio::default(), &ProtocolParams::default(), &mut rng, &mut out);
            assert!(out.iter().any(|m| m == b"(hear 7 0 our 3 \"b\")"));
        }
    }
}
