//! The "looks like soccer" check over many matches (the one acceptance run of
//! the base team). Ignored by default: 150 full matches want a release build,
//! `cargo test --release -p goalmine-play --test it -- --ignored --nocapture`
//! (scripts/test.sh runs it).

use crate::common::{strongest, weakest};
use goalmine_core::{Frame, PlayMode, Profile, Vec2};
use goalmine_play::{play_tournament_with, MatchObserver, Preset, TournamentConfig};

fn mid() -> Preset {
    goalmine_team::preset("mid").expect("the mid preset, the reference team")
}

fn workers() -> usize {
    std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
}

/// The longest play_on stretch in which the ball stayed within 1 m of one
/// spot, and how far each player got from where it first stood.
#[derive(Default)]
struct Stuck {
    anchor: Option<Vec2>,
    run: u32,
    longest_ball_run: u32,
    first: Vec<Vec2>,
    farthest: Vec<f64>,
}

impl MatchObserver for Stuck {
    fn frame(&mut self, f: &Frame) {
        if self.first.is_empty() {
            self.first = f.players.iter().map(|p| p.pos).collect();
            self.farthest = vec![0.0; 22];
        }
        for (i, p) in f.players.iter().enumerate() {
            self.farthest[i] = self.farthest[i].max(p.pos.dist(self.first[i]));
        }
        match self.anchor {
            Some(a) if f.play_mode == PlayMode::PlayOn && f.ball.pos.dist(a) < 1.0 => self.run += 1,
            _ => {
                self.anchor = (f.play_mode == PlayMode::PlayOn).then_some(f.ball.pos);
                self.run = 0;
            }
        }
        self.longest_ball_run = self.longest_ball_run.max(self.run);
    }
}

#[test]
#[ignore = "150 full matches: run in release with --ignored"]
fn mid_against_mid_looks_like_soccer() {
    let mid = mid();
    // 50 rounds of one pair on both sides: 100 matches, seeds fixed.
    let cfg = TournamentConfig::new(Profile::v19(), 50, 2026, workers());
    let played = play_tournament_with(&cfg, &[mid.clone(), mid], |_| Stuck::default(), &|_, _| true).unwrap();
    let n = played.len() as f64;
    let sum = |f: &dyn Fn(&goalmine_play::MatchResult) -> u32| played.iter().map(|(r, _)| f(&r.result) as f64).sum::<f64>();
    let goals = sum(&|r| r.score[0] + r.score[1]) / n;
    let shots = sum(&|r| r.stats[0].shots + r.stats[1].shots) / n;
    let catches = sum(&|r| r.stats[0].goalie_catches + r.stats[1].goalie_catches);
    let kick_ins = sum(&|r| r.stats[0].kick_ins + r.stats[1].kick_ins);
    let corners = sum(&|r| r.stats[0].corner_kicks + r.stats[1].corner_kicks);
    let goal_kicks = sum(&|r| r.stats[0].goal_kicks + r.stats[1].goal_kicks);
    let tackles = sum(&|r| r.stats[0].tackles + r.stats[1].tackles) / n;
    println!(
        "{n} matches: {goals:.2} goals, {shots:.2} shots, {:.2} catches, {tackles:.1} tackles per match; {kick_ins} kick-ins, {corners} corners, {goal_kicks} goal kicks",
        catches / n
    );
    // Real helios-base matches: 6.5 goals, ~17 shots, ~5 catches and ~40 tackles a match (the
    // shared real logs, `goalmine compare`). The bounds are the release's acceptance figures.
    assert!((3.0..=7.0).contains(&goals), "mean goals per match {goals}");
    assert!((10.0..=25.0).contains(&shots), "mean shots per match {shots}");
    assert!((3.0..=8.0).contains(&(catches / n)), "mean goalie catches per match {}", catches / n);
    assert!(tackles >= 15.0, "mean tackles per match {tackles}");
    assert!(kick_ins > 0.0 && goal_kicks > 0.0, "restarts happen");
    // Real corners (3.1 a match in the shared logs) follow defenders' tackles near their goal line.
    assert!(corners / n >= 1.0, "mean corners per match {}", corners / n);
    for (r, stuck) in &played {
        assert!(stuck.longest_ball_run < 300, "match {}: the ball sat still for {} play_on cycles", r.spec.index, stuck.longest_ball_run);
        for (i, d) in stuck.farthest.iter().enumerate() {
            assert!(*d > 5.0, "match {}: player {i} never moved more than {d:.1} m", r.spec.index);
        }
    }
}

#[test]
#[ignore = "150 full matches: run in release with --ignored"]
fn the_strongest_beats_the_weakest() {
    let (weak, strong) = (weakest(), strongest());
    assert_ne!(weak.name, strong.name, "needs two presets");
    let cfg = TournamentConfig::new(Profile::v19(), 25, 2027, workers());
    let played = goalmine_play::play_tournament(&cfg, &[strong, weak], &|_, _| true).unwrap();
    let wins = played.iter().filter(|m| {
        let strong_side = if m.spec.left == 0 { 0 } else { 1 };
        m.result.score[strong_side] > m.result.score[1 - strong_side]
    });
    let rate = wins.count() as f64 / played.len() as f64;
    println!("{} matches: the strongest won {:.0}%", played.len(), rate * 100.0);
    assert!(rate >= 0.8, "the strongest preset won {rate:.2} of {} matches", played.len());
}
