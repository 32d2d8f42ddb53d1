//! Spec 2.8 pitfalls, each on real data where it occurs and on small inputs.

use crate::common::{rcg, rcl, real_logs};
use goalmine_core::{state, PlayMode};
use goalmine_log::{Rcg, Rcl, ReadOptions};

const V6: &str = "rcssserver-19/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz";

#[test]
fn state_zero_and_parked_players() {
    // No real log here has a state-0 player (checked with grep on the show
    // lines), so the small input: a disconnected player parses as state 0.
    let text = b"ULG5\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0 -3 -37 0 0 0 0 (v h 90) (s 0 0 0 0) (c 0 0 0 0 0 0 0 0 0 0 0)))\n";
    let r = Rcg::from_bytes(text, ReadOptions::default()).unwrap();
    let p = &r.frames[0].players[0];
    assert!(p.state == 0 && !p.is_enabled() && p.pos.y == -37.0);
    let Some(r6) = rcg(V6) else { return };
    assert!(r6.frames.iter().all(|f| f.players.iter().all(|p| p.state != 0 || p.pos.y <= -30.0)));
}

#[test]
fn negative_zero_pointto_focus_attention_counts() {
    let Some(r) = rcg(V6) else { return };
    assert!(r.frames.iter().any(|f| f.ball.vel.x == 0.0 && f.ball.vel.x.is_sign_negative()), "-0 parsed as -0");
    assert!(r.frames.iter().any(|f| f.players.iter().any(|p| p.attention.is_none())), "(f ..) optional");
    assert!(r.frames.iter().all(|f| f.players.iter().all(|p| p.focus.is_some() && p.capacity.is_some())), "v6 has fp and capacity");
    let Some(v4) = rcg("librcsc-converted/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.v4.rcg.gz") else { return };
    assert!(v4.frames.iter().all(|f| f.players.iter().all(|p| p.capacity.is_none())), "v4: 3 stamina numbers");
}

#[test]
fn repeated_cycles_and_frozen_goal_ball() {
    let Some(r) = rcg(V6) else { return };
    assert_eq!(r.frames[0].time, 1, "no show before kick-off, no cycle 0");
    assert!(r.frames.iter().all(|f| f.play_mode != PlayMode::BeforeKickOff));
    assert!(!r.frames.iter().any(|f| f.time == 3000), "half time 3000 has no show");
    let goal = r.frames.iter().position(|f| f.play_mode == PlayMode::GoalL).unwrap();
    let t = r.frames[goal].time;
    let reps: Vec<_> = r.frames.iter().filter(|f| f.time == t && f.play_mode == PlayMode::GoalL).collect();
    assert!(reps.len() >= 49, "goal stoppage repeated {}", reps.len());
    assert!(reps.windows(2).all(|w| w[0].ball.pos == w[1].ball.pos && w[1].stoppage == w[0].stoppage + 1));
    assert!(reps[1].ball.vel.x == 0.0 && reps[0].ball.pos.x > 52.5);
}

#[test]
fn kick_fault_and_held_tackle() {
    let Some(r) = rcg(V6) else { return };
    let faults = r.frames.iter().flat_map(|f| f.players.iter()).filter(|p| p.has(state::KICK) && p.has(state::KICK_FAULT)).count();
    assert!(faults >= 1);
    // Tackle flag held over several consecutive frames while the counter moves once.
    let mut longest = 0;
    for i in 0..22 {
        let mut run = 0;
        for f in &r.frames {
            if f.players[i].has(state::TACKLE) || f.players[i].has(state::TACKLE_FAULT) {
                run += 1;
                longest = longest.max(run);
            } else {
                run = 0;
            }
        }
    }
    assert!(longest >= 2, "tackle flags are held while the tackler is frozen: longest run {longest}");
}

#[test]
fn goalie_catch_gives_free_kick_and_own_goals_count() {
    let Some(r) = rcg(V6) else { return };
    // A successful catch: the referee gives the goalie's side a free kick in the same step...
    let mut catches = 0;
    for f in &r.frames {
        for p in f.players.iter().filter(|p| p.caught()) {
            catches += 1;
            // ... or, when the catch was of a back pass, back_pass against that side.
            let ok = match p.side {
                goalmine_core::Side::Left => [PlayMode::FreeKickL, PlayMode::BackPassL],
                goalmine_core::Side::Right => [PlayMode::FreeKickR, PlayMode::BackPassR],
            };
            assert!(ok.contains(&f.play_mode), "catch by {:?} at {}: {:?}", p.id(), f.time, f.play_mode);
        }
    }
    let Some(c6) = rcl("rcssserver-19/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcl.gz") else { return };
    assert_eq!(catches, c6.referee_calls().filter(|(_, _, m)| m.starts_with("goalie_catch_ball")).count());
    // Own goals: goal_X names the scoring side, whatever the kicker's side.
    let Some(c) = rcl("robocup-2018/20180504161434-MT2018_2-vs-YuShan2018_0.rcl.gz") else { return };
    let goals: Vec<_> = c.referee_calls().filter(|(_, _, m)| m.starts_with("goal_")).map(|(t, _, m)| (t, m.to_string())).collect();
    assert_eq!(goals, vec![(455, "goal_l_1".to_string()), (5022, "goal_l_2".to_string())]);
    let catches = c.referee_calls().filter(|(_, _, m)| m.starts_with("goalie_catch_ball")).count();
    assert_eq!(catches, 2);
}

#[test]
fn msg_with_inner_quotes_and_null_team() {
    let Some(r) = rcg("robocup-2018/20180611163218-HELIOS2017_0-vs-HillStone_0.rcg.gz") else { return };
    assert!(r.messages.iter().any(|m| m.text.starts_with("(team_graphic_") && m.text.contains('"')));
    let Some(h) = rcg("robocup-2018/20220504163825-std_base_0-vs-time_0.header-only.rcg") else { return };
    assert!(h.frames.is_empty() && h.warnings.is_empty());
    let text = b"ULG5\n(team 1 null B 0 0)\n(msg 0 1 \"(team_graphic_r (1 1 \"8 8\tx\"))\")\n";
    let r = Rcg::from_bytes(text, ReadOptions::default()).unwrap();
    assert_eq!(r.teams, [None, Some("B".into())]);
    assert!(r.messages[0].text.contains('\t'));
}

#[test]
fn truncated_nul_padded_rcg_and_rcl() {
    let Some(r) = rcg("robocup-2018/incomplete-nul-padded.rcg") else { return };
    assert_eq!(r.frames.len(), 332);
    let w = r.warnings.iter().find(|w| w.kind == "truncated").expect("a truncation warning");
    assert!(w.loc.offset.is_some() && w.message.contains("byte"), "{w}");
    let Some(c) = rcl("robocup-2018/incomplete-nul-padded.rcl") else { return };
    assert!(c.warnings.iter().any(|w| w.kind == "truncated"), "{:?}", c.warnings);
    assert!(!c.entries.is_empty());
}

#[test]
fn rcl_without_rcg_and_rcg_without_rcl() {
    let Some(c) = rcl("robocup-2018/20180504161434-MT2018_2-vs-YuShan2018_0.rcl.gz") else { return };
    let kicks = c.entries.iter().filter(|e| matches!(e.body_command(), Some((_, _, goalmine_core::BodyCommand::Kick { .. })))).count();
    assert_eq!(kicks, 1129);
    let Some(dir) = real_logs() else { return };
    assert!(!dir.join("rcssserver-19/20261213193640-HELIOS_A_1-vs-HELIOS_B_4.rcl.gz").exists());
}

#[test]
fn errors_have_location_and_kind_and_lenient_skips() {
    let bad = b"ULG5\n(playmode 1 kick_off_l)\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0q9 1 2 3 4 5 6 (v h 90) (s 1 1 1 1) (c 0 0 0 0 0 0 0 0 0 0 0)))\n(show 2 ((b) 0 0 0 0))\n";
    let e = Rcg::from_bytes(bad, ReadOptions::default()).unwrap_err();
    assert_eq!(e.kind(), "syntax");
    assert_eq!((e.location().line, e.location().column), (Some(3), Some(32)), "{e}");
    assert!(e.to_string().contains("state"), "{e}");
    let r = Rcg::from_bytes(bad, ReadOptions::lenient()).unwrap();
    assert_eq!(r.frames.len(), 1);
    assert_eq!(r.warnings[0].kind, "skipped_record");
    assert_eq!(r.warnings[0].loc.line, Some(3));
    let p = Rcg::from_bytes(b"ULG5\n(server_param (ball_decay abc)(unknown_x 1))\n", ReadOptions::default()).unwrap_err();
    assert_eq!(p.kind(), "param_bad_value");
    assert_eq!(p.location().line, Some(2));
    assert!(Rcg::from_bytes(b"ULG5\n(server_param (unknown_x 1)(ball_decay true))\n", ReadOptions::default()).is_ok());
    let e = Rcg::from_bytes(b"hello", ReadOptions::default()).unwrap_err();
    assert_eq!(e.kind(), "unknown_format");
    let e = Rcl::from_bytes(b"1,0\tRecv A_1: (kick 1)\n", ReadOptions::default()).unwrap_err();
    assert_eq!(e.kind(), "syntax");
}

#[test]
fn corrupt_gzip_names_offset() {
    let Some(dir) = real_logs() else { return };
    let mut bytes = std::fs::read(dir.join("robocup-2018/20180720152819-Oxsy_0-vs-HELIOS2017_0.rcg.gz")).unwrap();
    let n = bytes.len();
    // Break the CRC32 in the gzip trailer.
    for b in &mut bytes[n - 8..n - 4] {
        *b ^= 0x5a;
    }
    let e = Rcg::from_bytes(&bytes, ReadOptions::default()).unwrap_err();
    assert_eq!(e.kind(), "gzip_corrupt", "{e}");
    assert!(e.to_string().contains("compressed byte"), "{e}");
    // A gzip stream cut short yields the complete records and a warning.
    let whole = std::fs::read(dir.join("robocup-2018/20180720152819-Oxsy_0-vs-HELIOS2017_0.rcg.gz")).unwrap();
    let r = Rcg::from_bytes(&whole[..whole.len() / 2], ReadOptions::default()).unwrap();
    assert!(!r.frames.is_empty() && r.frames.len() < 68);
    assert!(r.warnings.iter().any(|w| w.kind == "truncated"));
}
