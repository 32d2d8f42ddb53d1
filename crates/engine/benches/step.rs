//! Engine step throughput: 22 players sending scripted commands (dash, turn,
//! kick, catch, move mixes), no logging. The commands are recorded first (a
//! tape), so only `step` is timed.
//!
//! Run: `cargo bench -p goalmine-engine --bench step`

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use goalmine_core::{ClientCommand, PlayMode, Profile};
use goalmine_engine::{scripted::scripted_commands, step, trainer, World};

const STEPS: usize = 2000;

fn tape(profile: Profile) -> (World, Vec<[ClientCommand; 22]>) {
    let mut world = World::new(profile, 42).unwrap();
    world.connect_all();
    trainer::start(&mut world, &mut ());
    let start = world.clone();
    let mut cmds = [ClientCommand::NONE; 22];
    let mut tape = Vec::with_capacity(STEPS);
    for _ in 0..STEPS {
        if world.play_mode == PlayMode::BeforeKickOff {
            trainer::start(&mut world, &mut ());
        }
        scripted_commands(&world, &mut cmds);
        tape.push(cmds);
        step(&mut world, &cmds, &mut ());
    }
    (start, tape)
}

fn bench_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("engine_step");
    group.throughput(Throughput::Elements(STEPS as u64));
    for (name, profile) in [("v19", Profile::v19()), ("v11", Profile::v11())] {
        let (start, tape) = tape(profile);
        group.bench_function(format!("{name}_22_scripted_players"), |b| {
            b.iter_batched(
                || start.clone(),
                |mut world| {
                    for cmds in &tape {
                        step(&mut world, cmds, &mut ());
                    }
                    world
                },
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, bench_step);
criterion_main!(benches);
