//! The server side's per-cycle cost in synch mode next to the engine's step.
//!
//! `cargo bench -p goalmine-net --bench serve_overhead [-- CYCLES]`
//!
//! 1. In process: the engine's step with 22 players dashing, no protocol.
//! 2. Served: `goalmine serve --synch --auto --fullstate-l --fullstate-r` on
//!    loopback with 22 minimal clients (threads that answer every `(think)`
//!    with `(dash 50)(done)`); the server's own timers split each cycle into
//!    the engine step, the sensors (sense_body, fullstate, see, hear: built
//!    and sent) and reading + executing the commands.

use goalmine_core::{BodyCommand, ClientCommand, Profile};
use goalmine_engine::{trainer, World};
use goalmine_net::server::{ServeConfig, Server};
use std::net::UdpSocket;
use std::time::{Duration, Instant};

fn in_process(cycles: u32) -> Duration {
    let mut world = World::new(Profile::v19(), 7).unwrap();
    world.connect_all();
    trainer::start(&mut world, &mut ());
    let commands = [ClientCommand::body(BodyCommand::Dash { power: 50.0, dir: 0.0 }); 22];
    let start = Instant::now();
    for _ in 0..cycles {
        goalmine_engine::step(&mut world, &commands, &mut ());
    }
    start.elapsed()
}

fn served(cycles: u32) -> goalmine_net::server::ServeReport {
    let config = ServeConfig {
        synch: true,
        auto: true,
        kick_off_wait: Some(1),
        half_time: Some(i64::from(cycles) / 20),
        fullstate: [true, true],
        // Over after normal time, whatever the score.
        profile: Profile::v19(),
        ..ServeConfig::loopback()
    };
    let server = Server::bind(config).unwrap();
    let port = server.ports().player;
    let handle = std::thread::spawn(move || server.run().unwrap());
    let mut clients = Vec::new();
    for k in 0..22 {
        let s = UdpSocket::bind("127.0.0.1:0").unwrap();
        s.set_read_timeout(Some(Duration::from_secs(2))).unwrap();
        let team = if k < 11 { "Bench1" } else { "Bench2" };
        s.send_to(format!("(init {team} (version 19))\0").as_bytes(), port).unwrap();
        let mut buf = vec![0u8; 16384];
        let (_, own) = s.recv_from(&mut buf).unwrap();
        clients.push(std::thread::spawn(move || {
            while let Ok(n) = s.recv(&mut buf) {
                if &buf[..n] == b"(think)\0" {
                    let _ = s.send_to(b"(dash 50)(done)\0", own);
                }
            }
        }));
    }
    let report = handle.join().unwrap();
    for c in clients {
        c.join().unwrap();
    }
    report
}

/// Building (not sending) one cycle's messages for 22 v19 players.
fn build_only(rounds: u32) -> (Duration, Duration, Duration) {
    use goalmine_core::{PlayerId, Rng, Vec2};
    use goalmine_net::server::{body, player::Slot, see, ObservationLengths};
    let mut world = World::new(Profile::v19(), 7).unwrap();
    world.connect_all();
    world.team_names = ["Bench1".into(), "Bench2".into()];
    for (i, p) in world.players.iter_mut().enumerate() {
        p.pos = Vec2::new(-45.0 + 4.1 * i as f64, -30.0 + 2.7 * i as f64);
        p.vel = Vec2::new(0.3, -0.1);
    }
    let slots: Vec<Slot> = (0..22)
        .map(|i| {
            let mut s = Slot::new(PlayerId::from_index(i));
            s.version = 19;
            s.synch_see = true;
            s
        })
        .collect();
    let marks = see::landmarks(&world.profile.server);
    let obs = ObservationLengths::v19();
    let mut rng = Rng::new(1);
    let (mut out, mut players) = (Vec::new(), Vec::new());
    let mut t = [Duration::ZERO; 3];
    for _ in 0..rounds {
        let s = Instant::now();
        for slot in &slots {
            body::sense_body(&mut out, &world, slot);
        }
        t[0] += s.elapsed();
        let s = Instant::now();
        body::fullstate_players(&mut players, &world, &slots, true);
        for i in 0..22 {
            body::fullstate_with(&mut out, &world, &slots, i, &players);
        }
        t[1] += s.elapsed();
        let s = Instant::now();
        for i in 0..22 {
            see::see(&mut out, &world, &slots, i, &marks, &obs, &mut rng);
        }
        t[2] += s.elapsed();
    }
    (t[0] / rounds, t[1] / rounds, t[2] / rounds)
}

fn per_cycle(d: Duration, n: u64) -> f64 {
    d.as_secs_f64() * 1e6 / n.max(1) as f64
}

fn main() {
    if cfg!(debug_assertions) {
        eprintln!("serve_overhead: build with --release (cargo bench) for meaningful numbers");
    }
    let cycles: u32 = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(2000);
    let (sb, fs, see) = build_only(500);
    println!(
        "building for 22 v19 players (no sending): sense_body {:.1} us, fullstate {:.1} us, see {:.1} us (every player sees)",
        sb.as_secs_f64() * 1e6,
        fs.as_secs_f64() * 1e6,
        see.as_secs_f64() * 1e6
    );
    let engine = in_process(cycles);
    println!("in-process engine step (22 players dashing): {:.1} us/cycle over {cycles} cycles", per_cycle(engine, cycles.into()));
    let r = served(cycles);
    let t = r.timing;
    println!(
        "served, synch, fullstate both sides, 22 loopback clients: {} cycles, {} steps, {} missed",
        r.cycles, t.cycles, r.missed_cycles
    );
    println!("  engine step        {:8.1} us/cycle", per_cycle(t.step, t.cycles));
    println!("  sensors (build+send) {:6.1} us/cycle", per_cycle(t.sense, t.cycles));
    println!("  receive + execute  {:8.1} us/cycle", per_cycle(t.receive, t.cycles));
    let overhead = t.sense + t.receive;
    println!("  protocol overhead  {:8.1} us/cycle (sensors + receive)", per_cycle(overhead, t.cycles));
    println!("  wall               {:8.1} us/cycle (clients and waiting included)", per_cycle(t.wall, t.cycles));
}
