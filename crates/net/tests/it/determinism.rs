//! With --synch and a seed, the same client inputs give the same match, to the log byte.

use crate::harness::{synch_config, Client, Running};
use goalmine_net::server::ServeConfig;

/// Plays a short auto match with two scripted clients in their own threads
/// (so their datagrams interleave differently run to run); returns the logs.
fn play(dir: &std::path::Path) -> (Vec<u8>, Vec<u8>) {
    let _ = std::fs::remove_dir_all(dir);
    let config = ServeConfig {
        auto: true,
        kick_off_wait: Some(2),
        players_expected: 2,
        half_time: Some(3),
        seed: 42,
        log_dir: Some(dir.to_path_buf()),
        log_start_unix_secs: Some(1_797_190_595),
        // Over after normal time whatever the score.
        profile: goalmine_core::Profile::v19(),
        ..synch_config()
    };
    let server = Running::start(config);
    type Script = fn(u32) -> String;
    let scripts: [(&str, Script); 2] = [
        ("(init Det1 (version 19))", |k| format!("(dash {} {})(turn_neck 5)", 40 + k % 60, (k * 7) % 90)),
        ("(init Det2 (version 19) (goalie))", |k| if k % 3 == 0 { "(turn 20)".into() } else { "(dash 100)(say \"hi\")".into() }),
    ];
    let mut handles = Vec::new();
    for (init, script) in scripts {
        let mut c = Client::new(server.ports.player);
        assert!(c.init(init).starts_with("(init "));
        handles.push(std::thread::spawn(move || {
            let mut k = 0;
            while let Some((m, _)) = c.recv_from() {
                if m == "(think)" {
                    c.send(&format!("{}(done)", script(k)));
                    k += 1;
                }
            }
        }));
    }
    let report = server.join();
    for h in handles {
        h.join().unwrap();
    }
    let files = report.log.unwrap();
    assert!(report.finished && report.cycles == 60);
    (std::fs::read(files.rcg).unwrap(), std::fs::read(files.rcl.unwrap()).unwrap())
}

#[test]
fn same_seed_same_inputs_same_log_bytes() {
    let base = std::env::temp_dir().join(format!("goalmine-net-det-{}", std::process::id()));
    let a = play(&base.join("a"));
    let b = play(&base.join("b"));
    assert!(a.0.len() > 10_000 && a.1.len() > 1000);
    assert!(a.0 == b.0, "the rcg bytes are the same");
    assert!(a.1 == b.1, "the rcl bytes are the same");
    let _ = std::fs::remove_dir_all(&base);
}
