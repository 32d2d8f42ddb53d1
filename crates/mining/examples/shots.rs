//! Prints the shots and blocked kicks the detector finds in game logs, with the
//! goals and catches of each log: `cargo run --release -p goalmine-mining --example shots -- LOG...`.
use goalmine_core::PlayMode;
use goalmine_log::{RcgReader, ReadOptions, Record};
use goalmine_mining::{DetectorOptions, ShotDetector};

fn main() {
    for path in std::env::args().skip(1) {
        let mut reader = RcgReader::open(&path, ReadOptions::default()).unwrap();
        let mut det: Option<ShotDetector> = None;
        let mut goals = vec![];
        let mut catches = vec![];
        let mut last_mode = PlayMode::BeforeKickOff;
        let mut held_kick = 0;
        let mut prev_kick = [false; 22];
        while let Some(r) = reader.next() {
            let Record::Show(f) = r.unwrap() else { continue };
            if det.is_none() {
                let h = reader.header();
                let profile = h.profile();
                det = Some(ShotDetector::new(&profile, DetectorOptions::default()).with_player_types(h.player_types.clone()));
            }
            for (i, p) in f.players.iter().enumerate() {
                if p.kicked() && prev_kick[i] { held_kick += 1; }
                prev_kick[i] = p.kicked();
                if p.caught() { catches.push((f.time, p.id())); }
            }
            if f.play_mode != last_mode && f.play_mode.is_goal() { goals.push((f.time, f.play_mode)); }
            last_mode = f.play_mode;
            det.as_mut().unwrap().push(&f);
        }
        let d = det.unwrap().finish();
        println!("{path}: goals {:?}\n catches {:?}\n held kicks {held_kick}", goals, catches);
        for s in &d.shots {
            println!("  SHOT c{} {} {:?} out_c{} sp={} pen={} target_y={:.2} speed={:.2} x={:.1}", s.cycle, s.shooter, s.outcome, s.outcome_cycle, s.set_play, s.penalty_shootout, s.features[8], s.features[6], s.features[0]);
        }
        for s in &d.blocked {
            println!("  BLK  c{} {} {:?} {:?} {:?} then_goal={} x={:.1} ty={:.2}", s.cycle, s.shooter, s.outcome, s.touch, s.end_mode, s.then_goal, s.features[0], s.features[8]);
        }
    }
}
