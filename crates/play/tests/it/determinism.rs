//! Same seed, same match: result, frames and log bytes.

use crate::common::{strongest, temp_dir, weakest, Keep};
use goalmine_core::Profile;
use goalmine_play::{play_preset_match, LogOptions, MatchConfig, MatchResult};

fn run(seed: u64, tag: &str) -> (MatchResult, Keep, Vec<u8>, Vec<u8>) {
    let dir = temp_dir(tag);
    let mut log = LogOptions::new(&dir);
    log.start_unix_secs = Some(1_797_190_595);
    let cfg = MatchConfig::new(Profile::v19(), seed).with_cycles(1000).unwrap().with_log(log);
    let mut keep = Keep::default();
    let mut res = play_preset_match(&cfg, &weakest(), &strongest(), &mut keep).unwrap();
    let files = res.log.take().unwrap();
    let rcg = std::fs::read(&files.rcg).unwrap();
    let rcl = std::fs::read(files.rcl.unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    (res, keep, rcg, rcl)
}

#[test]
fn same_seed_same_result_and_same_log_bytes() {
    let (a, ka, rcg_a, rcl_a) = run(17, "det-a");
    let (b, kb, rcg_b, rcl_b) = run(17, "det-b");
    assert_eq!(a, b);
    assert_eq!(ka.frames, kb.frames);
    assert!(rcg_a == rcg_b, "same rcg bytes");
    assert!(rcl_a == rcl_b, "same rcl bytes");
    let (c, kc, rcg_c, _) = run(18, "det-c");
    assert_eq!(c.seed, 18);
    assert!(kc.frames != ka.frames && rcg_c != rcg_a, "another seed, another match");
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

/// The full bits of every frame (the logs keep 4 decimals, which hide a last-bit difference for a while).
fn frame_bits(frames: &[goalmine_core::Frame]) -> Vec<u8> {
    let mut out = Vec::new();
    for f in frames {
        out.extend(f.time.to_le_bytes());
        for v in [f.ball.pos.x, f.ball.pos.y, f.ball.vel.x, f.ball.vel.y] {
            out.extend(v.to_bits().to_le_bytes());
        }
        for p in &f.players {
            for v in [p.pos.x, p.pos.y, p.vel.x, p.vel.y, p.body, p.neck, p.stamina] {
                out.extend(v.to_bits().to_le_bytes());
            }
        }
    }
    out
}

/// FNV-1a of the frames' bits and of the rcg and rcl bytes of `run(17)`, written by this code on one
/// machine. The test holds on any x86-64 or aarch64 machine because every float the engine, the
/// teams and the log writer compute is IEEE arithmetic or `goalmine_core::math` (docs/DETERMINISM.md).
const PINNED_MATCH_FNV: (u64, u64, u64) = (0xe2b2_023f_e82e_a098, 0xc17a_005e_7555_24b2, 0x8835_e706_4225_216a);

#[test]
fn the_same_match_and_log_bytes_on_every_machine() {
    let (_, keep, rcg, rcl) = run(17, "det-pin");
    let got = (fnv1a(&frame_bits(&keep.frames)), fnv1a(&rcg), fnv1a(&rcl));
    assert_eq!(
        got, PINNED_MATCH_FNV,
        "the match of seed 17 changed (frames, rcg, rcl: {got:#018x?}). If the engine, a team or the log writer changed on \
         purpose, pin the new value and say so in the commit; if nothing changed, a result depends on the \
         machine, which docs/DETERMINISM.md says it must not"
    );
}
