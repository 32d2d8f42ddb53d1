//! Plays a scripted 6000-cycle match and prints what happened.
use goalmine_core::{ClientCommand, PlayMode, Profile};
use goalmine_engine::{scripted::scripted_commands, step, trainer, Event, Recorder, World};

fn main() {
    let seed: u64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    let mut world = World::new(Profile::v19(), seed).unwrap();
    world.connect_all();
    let mut rec = Recorder::default();
    let mut cmds = [ClientCommand::NONE; 22];
    let t = std::time::Instant::now();
    let mut modes = std::collections::BTreeMap::new();
    for _ in 0..20000 {
        if world.play_mode == PlayMode::BeforeKickOff && world.referee.before_kick_off_steps > 3 {
            trainer::start(&mut world, &mut rec);
        }
        if world.play_mode == PlayMode::TimeOver {
            break;
        }
        scripted_commands(&world, &mut cmds);
        step(&mut world, &cmds, &mut rec);
        *modes.entry(world.play_mode.name()).or_insert(0) += 1;
    }
    let el = t.elapsed();
    let count = |f: &dyn Fn(&Event) -> bool| rec.events.iter().filter(|(_, _, e)| f(e)).count();
    println!("time {} steps {} score {:?} in {:?} ({:.0} steps/s)", world.time, world.stats.steps, world.score, el, world.stats.steps as f64 / el.as_secs_f64());
    println!("kicks {} faults {} catches {} tackles {} collisions {}", count(&|e| matches!(e, Event::Kick{..})), count(&|e| matches!(e, Event::KickFault{..})), count(&|e| matches!(e, Event::Catch{success: true, ..})), count(&|e| matches!(e, Event::Tackle{..})), count(&|e| matches!(e, Event::BallCollision{..})));
    println!("{:?}", modes);
    let calls: Vec<String> = rec.events.iter().filter_map(|(t, s, e)| if let Event::Referee(c) = e { Some(format!("{t},{s} {c}")) } else { None }).take(40).collect();
    println!("{}", calls.join("\n"));
}
