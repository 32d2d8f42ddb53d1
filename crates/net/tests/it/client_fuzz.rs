//! The client's parsers on any bytes: an answer or an error, never a panic.

use goalmine_net::client::{parse_message, FullstateHead, ServerMessage};
use proptest::prelude::*;

const REAL: &[&str] = &[
    "(init l 1 before_kick_off)",
    "(fullstate 2 (pmode kick_off_l) (vmode high normal) (count 0 0 0 0 1 0 0 0 0) (arm (movable 2) (expires 17) (target 5 0) (count 1)) (score 0 0) ((b) 0 0 0 0) ((p l 1 g 0) -50 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)) ((p l 2 1) -0.5 0 0 0 0 0 5 0 (focus_point 0 0) (stamina 8000 0.853022 1 130600)) ((p r 1 0) 9.2665 -1.8533 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600) t r))",
    "(sense_body 95 (view_mode high normal) (stamina 7943.3 0.853022 130557) (speed 0.27 3) (head_angle 0) (kick 1) (dash 1) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 1) (change_view 0) (change_focus 0) (arm (movable 0) (expires 15) (target 4.4 0) (count 1)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))",
    "(hear 3000 referee goal_r_2)",
    "(see 4 ((F) 0.1 -151) ((f r t) 62.8 -33) ((b) 5 1 2.1 -0.1) ((p \"TeamB\" 1) 9 -12 -0.18 -0.4 0 0) ((l r) 52.5 90))",
    "(server_param (audio_cut_dist 50)(auto_mode 0)(landmark_file \"~/.rcssserver-landmark.xml\"))",
    "(player_type (id 0)(player_speed_max 1.05))",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    #[test]
    fn any_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
        let _ = parse_message(&bytes);
        let mut fs = b"(fullstate ".to_vec();
        fs.extend_from_slice(&bytes);
        let _ = FullstateHead::read(&fs);
    }

    #[test]
    fn real_messages_cut_and_mutated(which in 0..REAL.len(), cut in 0usize..800, at in 0usize..800, byte in any::<u8>()) {
        let mut b = REAL[which].as_bytes().to_vec();
        if !b.is_empty() {
            let i = at % b.len();
            b[i] = byte;
        }
        b.truncate(cut.max(1));
        let _ = parse_message(&b);
        let _ = FullstateHead::read(&b);
        // A param line parsed here still goes through the log crate's reader.
        if let Ok(ServerMessage::ParamLine(line)) = parse_message(&b) {
            let _ = goalmine_log::read_param_line(&line, &mut goalmine_log::Header::default());
        }
    }
}
