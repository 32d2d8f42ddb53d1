//! A scripted engine match recorded with `LogRecorder` and read back: the
//! logs hold exactly what the engine did, to the writer's printed precision.

use goalmine_core::{ClientCommand, Frame, PlayMode, PlayerId, Profile};
use goalmine_engine::{scripted::scripted_commands, step, trainer, Event, EventSink, World};
use goalmine_log::rcl::Sender;
use goalmine_log::{align_kicks, read_rcg, read_rcl, Header, LogRecorder, RecordOptions, RecordedFiles, WriteVersion};
use std::path::PathBuf;

/// The adapter the play crate will have: engine events and frames to the recorder.
struct LogSink {
    recs: Vec<LogRecorder>,
    events: Vec<(usize, u32, u32, Event)>,
    frames: Vec<Frame>,
}

impl EventSink for LogSink {
    fn event(&mut self, time: u32, stoppage: u32, event: &Event) {
        if let Event::Referee(call) = event {
            for r in &mut self.recs {
                r.on_referee(time, stoppage, &call.to_string()).unwrap();
            }
        }
        // The frame this step will end with is frames[len].
        self.events.push((self.frames.len(), time, stoppage, *event));
    }

    fn frame(&mut self, world: &World) {
        let f = world.to_frame();
        for r in &mut self.recs {
            r.on_frame(&f).unwrap();
        }
        self.frames.push(f);
    }
}

struct Played {
    files: Vec<RecordedFiles>,
    world: World,
    events: Vec<(usize, u32, u32, Event)>,
    frames: Vec<Frame>,
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("goalmine-log-engine-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Plays a scripted match with one recorder per (dir, version, gzip).
fn play(seed: u64, logs: &[(PathBuf, WriteVersion, bool)], steps: usize) -> Played {
    let mut world = World::new(Profile::v19(), seed).unwrap();
    world.connect_all();
    world.team_names = ["Alpha".into(), "Beta".into()];
    let header = Header {
        server: world.profile.server.clone(),
        player: world.profile.player.clone(),
        player_types: world.player_types.clone(),
        ..Default::default()
    };
    let names = world.team_names.clone().map(|n| (!n.is_empty()).then_some(n));
    let recs = logs
        .iter()
        .map(|(dir, version, gzip)| {
            let opts = RecordOptions { dir: dir.clone(), version: *version, gzip: *gzip, rcl: true, start_unix_secs: Some(1_797_190_595) };
            let mut rec = LogRecorder::create(opts, &header).unwrap();
            rec.set_team_names(names.clone());
            rec
        })
        .collect();
    let mut sink = LogSink { recs, events: Vec::new(), frames: Vec::new() };
    let mut cmds = [ClientCommand::NONE; 22];
    for _ in 0..steps {
        if world.play_mode == PlayMode::BeforeKickOff && world.referee.before_kick_off_steps > 3 {
            for r in &mut sink.recs {
                r.on_command_text(world.time, world.stoppage, &Sender::Trainer, "(start)").unwrap();
            }
            trainer::start(&mut world, &mut sink);
        }
        if world.play_mode == PlayMode::TimeOver {
            break;
        }
        scripted_commands(&world, &mut cmds);
        for r in &mut sink.recs {
            for (i, c) in cmds.iter().enumerate() {
                r.on_player_command(world.time, world.stoppage, PlayerId::from_index(i), c).unwrap();
            }
        }
        step(&mut world, &cmds, &mut sink);
    }
    let LogSink { recs, events, frames } = sink;
    let files = recs.into_iter().map(|r| r.finish().unwrap()).collect();
    Played { files, world, events, frames }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// `format_float` keeps 6 significant digits.
fn close_sig(a: f64, b: f64) -> bool {
    (a - b).abs() <= 6e-6 * a.abs().max(1.0)
}

/// `full`: the match ran to time over.
fn check(p: &Played, files: &RecordedFiles, version: WriteVersion, full: bool) {
    let rcg = read_rcg(&files.rcg).unwrap();
    let rcl = read_rcl(files.rcl.as_ref().unwrap()).unwrap();
    assert!(rcg.warnings.is_empty() && rcl.warnings.is_empty(), "{:?} {:?}", rcg.warnings, rcl.warnings);
    assert_eq!(rcg.format.text_version(), Some(match version {
        WriteVersion::V4 => 4,
        WriteVersion::V5 => 5,
        WriteVersion::V6 => 6,
    }));
    assert_eq!(rcg.header.player_types.len(), p.world.player_types.len());
    let name = files.rcg.file_name().unwrap().to_str().unwrap();
    let s = p.world.score;
    assert!(name.starts_with("20261213193635-") && name.contains(&format!("Alpha_{}-vs-Beta_{}.rcg", s[0], s[1])), "{name}");

    // Frames: every engine frame after kick-off, in order, to printed precision.
    let engine: Vec<&Frame> = p.frames.iter().filter(|f| f.play_mode != PlayMode::BeforeKickOff).collect();
    if full {
        assert_eq!((p.world.play_mode, p.world.time), (PlayMode::TimeOver, 6000), "the match ran to its end");
        assert!(engine.len() >= 6000);
    }
    assert_eq!(rcg.frames.len(), engine.len());
    for (a, b) in engine.iter().zip(&rcg.frames) {
        let t = a.time;
        assert_eq!((a.time, a.play_mode, a.score), (b.time, b.play_mode, b.score), "cycle {t}");
        assert!(close(a.ball.pos.x, b.ball.pos.x, 1e-4) && close(a.ball.pos.y, b.ball.pos.y, 1e-4), "ball at {t}");
        assert!(close(a.ball.vel.x, b.ball.vel.x, 1e-4) && close(a.ball.vel.y, b.ball.vel.y, 1e-4), "ball vel at {t}");
        for (x, y) in a.players.iter().zip(&b.players) {
            assert_eq!((x.side, x.unum, x.player_type, x.state), (y.side, y.unum, y.player_type, y.state), "{:?} at {t}", x.id());
            assert!(close(x.pos.x, y.pos.x, 1e-4) && close(x.pos.y, y.pos.y, 1e-4), "pos {:?} at {t}", x.id());
            assert!(close(x.vel.x, y.vel.x, 1e-4) && close(x.vel.y, y.vel.y, 1e-4), "vel {:?} at {t}", x.id());
            assert!(close(x.body, y.body, 1e-3) && close(x.neck, y.neck, 1e-3), "angles {:?} at {t}", x.id());
            assert!(close_sig(x.stamina, y.stamina) && close_sig(x.effort, y.effort) && close_sig(x.recovery, y.recovery), "stamina {:?} at {t}", x.id());
            assert!(close_sig(x.view_width, y.view_width) && x.view_quality == y.view_quality, "view {:?} at {t}", x.id());
            match version {
                WriteVersion::V4 => assert_eq!(y.capacity, None),
                _ => assert!(close_sig(x.capacity.unwrap(), y.capacity.unwrap()), "capacity {:?} at {t}", x.id()),
            }
            let mut c = x.counters;
            if version != WriteVersion::V6 {
                c.change_focus = 0;
            }
            assert_eq!(c, y.counters, "counters {:?} at {t}", x.id());
        }
    }

    // Play modes: one line per change of the frames' mode.
    let mut modes: Vec<(u32, PlayMode)> = Vec::new();
    for f in &engine {
        if modes.last().map(|m| m.1) != Some(f.play_mode) {
            modes.push((f.time, f.play_mode));
        }
    }
    assert_eq!(rcg.playmodes, modes);
    if full {
        assert_eq!(rcg.playmodes.last().unwrap().1, PlayMode::TimeOver);
    }

    // Scores: team lines, goal play modes and the engine agree.
    assert_eq!(rcg.final_score(), Some(p.world.score));
    assert_eq!(rcg.teams, [Some("Alpha".to_string()), Some("Beta".to_string())]);
    let goals = p.events.iter().filter(|(_, _, _, e)| matches!(e, Event::Goal { .. })).count() as u32;
    assert_eq!(goals, s[0] + s[1]);
    assert_eq!(rcg.goals_from_playmodes(), s);
    let tail = rcg.messages.last().unwrap();
    assert_eq!(tail.text, format!("(result 202612131936 Alpha_{}-vs-Beta_{})", s[0], s[1]));

    // Kicks: KICK without KICK_FAULT in the rcg = the engine's successful kicks,
    // each matched to its rcl command.
    // A kick in the step that ends a half lands in the before_kick_off frame
    // of cycle 3000, which the log does not show (as rcssserver's).
    let kicks_in = |shown: bool| {
        p.events
            .iter()
            .filter(|(i, _, _, e)| matches!(e, Event::Kick { .. }) && (p.frames[*i].play_mode != PlayMode::BeforeKickOff) == shown)
            .count()
    };
    let engine_kicks = kicks_in(true);
    assert!(kicks_in(false) <= 2);
    let mut step_kicks: Vec<Vec<usize>> = vec![Vec::new(); p.frames.len()];
    for (j, _, _, e) in &p.events {
        if let Event::Kick { player, .. } = e {
            step_kicks[*j].push(player.index());
        }
    }
    for (f, mut events) in p.frames.iter().zip(step_kicks) {
        let kicked: Vec<usize> = (0..22).filter(|&i| f.players[i].kicked()).collect();
        events.sort_unstable();
        assert_eq!(kicked, events, "KICK flags of the frame at {} are the step's kicks", f.time);
    }
    let rcg_kicks = goalmine_log::align::rcg_kicks(&rcg).len();
    assert!(engine_kicks > if full { 100 } else { 5 }, "a scripted match kicks a lot: {engine_kicks}");
    assert_eq!(rcg_kicks, engine_kicks);
    let m = align_kicks(&rcg, &rcl);
    assert_eq!(m.len(), engine_kicks);
    for k in &m {
        assert!(k.rcl_index.is_some(), "kick by {:?} at {} has its rcl command", k.player, k.show_time);
    }

    // Referee calls: the rcl's are the engine's, with time and stoppage.
    let engine_calls: Vec<(u32, Option<u32>, String)> = p
        .events
        .iter()
        .filter_map(|(_, t, s, e)| match e {
            Event::Referee(c) => Some((*t, Some(*s), c.to_string())),
            _ => None,
        })
        .collect();
    let rcl_calls: Vec<(u32, Option<u32>, String)> = rcl.referee_calls().map(|(t, s, m)| (t, s, m.to_string())).collect();
    assert!(!full || engine_calls.iter().any(|c| c.2 == "time_up"));
    assert_eq!(rcl_calls, engine_calls);
    assert!(rcl.entries.iter().any(|e| matches!(&e.event, goalmine_log::RclEvent::Commands { sender: Sender::Trainer, .. })));
}

fn remove(files: &[RecordedFiles]) {
    for f in files {
        let _ = std::fs::remove_dir_all(f.rcg.parent().unwrap());
    }
}

/// One match recorded as v5, v6 and gzipped v4 at once; each read back.
#[test]
fn v5_v6_v4_round_trip() {
    let versions = [(WriteVersion::V5, false), (WriteVersion::V6, false), (WriteVersion::V4, false)];
    let logs: Vec<_> = versions.iter().map(|&(v, gz)| (temp_dir(&format!("{v:?}-{gz}")), v, gz)).collect();
    let p = play(7, &logs, 20_000);
    for (files, (v, _)) in p.files.iter().zip(versions) {
        check(&p, files, v, true);
    }
    remove(&p.files);
}

/// Gzipped logs of the first 600 steps (compression is slow in debug builds):
/// a recording finished before time over still gets its tail and names.
#[test]
fn gzip_round_trip_of_a_short_match() {
    let p = play(5, &[(temp_dir("gz"), WriteVersion::V6, true)], 600);
    let f = &p.files[0];
    assert!(f.rcg.to_str().unwrap().ends_with(".rcg.gz") && f.rcl.as_ref().unwrap().to_str().unwrap().ends_with(".rcl.gz"));
    assert_eq!(&std::fs::read(&f.rcg).unwrap()[..2], &[0x1f, 0x8b]);
    check(&p, f, WriteVersion::V6, false);
    remove(&p.files);
}

/// Same seed twice: byte-identical logs.
#[test]
fn same_seed_same_bytes() {
    let run = |tag: &str| play(11, &[(temp_dir(&format!("det-{tag}")), WriteVersion::V5, false)], 20_000);
    let (a, b) = (run("a"), run("b"));
    assert_eq!(a.frames, b.frames);
    assert_eq!((a.world.play_mode, a.world.time), (PlayMode::TimeOver, 6000));
    for (x, y) in a.files.iter().zip(&b.files) {
        assert_eq!(x.rcg.file_name(), y.rcg.file_name());
        assert!(std::fs::read(&x.rcg).unwrap() == std::fs::read(&y.rcg).unwrap(), "same seed, same rcg bytes: {}", x.rcg.display());
        let (xl, yl) = (x.rcl.as_ref().unwrap(), y.rcl.as_ref().unwrap());
        assert!(std::fs::read(xl).unwrap() == std::fs::read(yl).unwrap(), "same rcl bytes: {}", xl.display());
    }
    remove(&a.files);
    remove(&b.files);
}
