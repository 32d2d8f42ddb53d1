//! Bounded fuzzing: random bytes and mutated real lines never panic.

use goalmine_log::{Rcg, Rcl, ReadOptions};
use proptest::prelude::*;

const LINES: &[&str] = &[
    "(show 7 ((b) 0 0 0 0) ((l 1) 0 0x9 -49.3418 -0.0808 -0.0003 -0.0001 88.999 -90 (v h 180) (fp 0 0) (s 8000 1 1 130555) (f l 7) (c 0 1 166 0 1 168 1 1 0 0 7 0)) ((l 10) 7 0x3 39.8893 -5.0781 0.0367 -0.0201 -23.774 58 35.9456 -4.9738 (v h 60) (s 7750.22 0.971129 1 117348) (f l 2) (c 3 186 493 0 1 683 25 69 0 10 140)))",
    "(playmode 296 goal_r)",
    "(team 3591 HELIOS_A HELIOS_B 1 1 2 2 4 0)",
    "(msg 0 1 \"(team_graphic_r (23 5 \"8 8 2 1\" \".\tc #FCFEFB\"))\")",
    "(server_param (ball_decay 0.94)(log_date_format \"%Y\")(back_passes true))",
    "(player_type (id 1)(player_speed_max 1.05)(kick_rand 0.1))",
];
const RCL: &[&str] = &[
    "3,0\tRecv MT2018_11: (kick 100 36.2268)(turn_neck -134)(change_view narrow)(attentionto our 4)",
    "0,60\tRecv MT2018_1: (init MT2018 (version 14) (goalie))",
    "92,0\tRecv YuShan2018_4: (tackle -9 on)(dash (l 100 0) (r 50 10))",
    "455,51\t(referee kick_off_r)",
];

fn mutate(s: &str, edits: &[(usize, u8)]) -> Vec<u8> {
    let mut b = s.as_bytes().to_vec();
    for &(i, c) in edits {
        if b.is_empty() {
            break;
        }
        let i = i % b.len();
        match c % 3 {
            0 => b[i] = c,
            1 => {
                b.remove(i);
            }
            _ => b.insert(i, c),
        }
    }
    b
}

fn check(bytes: &[u8]) {
    for opts in [ReadOptions::default(), ReadOptions::lenient()] {
        let _ = Rcg::from_bytes(bytes, opts);
        let _ = Rcl::from_bytes(bytes, opts);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1500, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes(head in 0usize..6, body in proptest::collection::vec(any::<u8>(), 0..600)) {
        let prefix: &[u8] = [&b"ULG5\n"[..], b"ULG6\n", b"ULG4\n", b"ULG\x03", b"[", b"\x1f\x8b\x08\x00"][head];
        let mut v = prefix.to_vec();
        v.extend_from_slice(&body);
        check(&v);
    }

    #[test]
    fn mutated_lines(k in 0usize..6, edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..8)) {
        let mut v = b"ULG5\n".to_vec();
        v.extend(mutate(LINES[k], &edits));
        v.push(b'\n');
        check(&v);
        let mut j = b"[\n{\"show\":{\"time\":1,\"ball\":{\"x\":0},\"players\":[{\"side\":\"l\",\"unum\":1}]}}\n]".to_vec();
        j = mutate(std::str::from_utf8(&j).unwrap(), &edits);
        check(&j);
        check(&mutate(RCL[k % RCL.len()], &edits));
    }
}
