//! Shared helpers: the real-log folder and a per-binary parse cache.

use goalmine_log::{read_rcg, read_rcl, Rcg, Rcl};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

/// /work/shared/data/real-logs (the repo's `../shared/data/real-logs`), if present.
pub fn real_logs() -> Option<PathBuf> {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let p = here.join("../../../shared/data/real-logs");
    if p.is_dir() {
        Some(p)
    } else {
        eprintln!("SKIPPED: real logs not found at {} (shared/data/real-logs is absent)", p.display());
        None
    }
}

type Cache<T> = Mutex<HashMap<String, Arc<OnceLock<T>>>>;

fn cached<T: Clone + Send + Sync + 'static>(cache: &'static OnceLock<Cache<T>>, key: &str, f: impl FnOnce() -> T) -> T {
    let slot = {
        let mut m = cache.get_or_init(Default::default).lock().unwrap();
        m.entry(key.to_string()).or_default().clone()
    };
    slot.get_or_init(f).clone()
}

/// A real rcg, parsed once per test binary.
pub fn rcg(rel: &str) -> Option<Arc<Rcg>> {
    static C: OnceLock<Cache<Arc<Rcg>>> = OnceLock::new();
    let dir = real_logs()?;
    Some(cached(&C, rel, || Arc::new(read_rcg(dir.join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}")))))
}

/// A real rcl, parsed once per test binary.
pub fn rcl(rel: &str) -> Option<Arc<Rcl>> {
    static C: OnceLock<Cache<Arc<Rcl>>> = OnceLock::new();
    let dir = real_logs()?;
    Some(cached(&C, rel, || Arc::new(read_rcl(dir.join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}")))))
}

/// Every real rcg with its expected show count and final score.
pub const RCGS: &[(&str, usize, [u32; 2])] = &[
    ("rcssserver-19/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz", 6749, [3, 3]),
    ("rcssserver-19/20261213192515-HELIOS_A_4-vs-HELIOS_B_3.rcg.gz", 6859, [4, 3]),
    ("rcssserver-19/20261213193329-HELIOS_A_1_2-vs-HELIOS_B_1_4.rcg.gz", 3838, [1, 1]),
    ("rcssserver-19/20261213193640-HELIOS_A_1-vs-HELIOS_B_4.rcg.gz", 6789, [1, 4]),
    ("rcssserver-19/20261213193738-HELIOS_A_7-vs-HELIOS_B_1.rcg.gz", 6789, [7, 1]),
    ("librcsc-converted/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.v3.rcg.gz", 6749, [3, 3]),
    ("librcsc-converted/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.v4.rcg.gz", 6749, [3, 3]),
    ("robocup-2018/20180611163218-HELIOS2017_0-vs-HillStone_0.rcg.gz", 1227, [0, 0]),
    ("robocup-2018/20180626110758-Alice_0-vs-HELIOS2017_0.rcg.gz", 252, [0, 0]),
    ("robocup-2018/20180629131934-Alice_0-vs-HELIOS2017_0.rcg.gz", 351, [0, 0]),
    ("robocup-2018/20180710133049-Ri-one2017_0-vs-Oxsy_0.rcg.gz", 167, [0, 0]),
    ("robocup-2018/20180720152819-Oxsy_0-vs-HELIOS2017_0.rcg.gz", 68, [0, 0]),
    ("robocup-2018/20220510175848-insiraNome_0-vs-insiraOutroNome_0.rcg", 61, [0, 0]),
    ("robocup-2018/incomplete-nul-padded.rcg", 332, [0, 0]),
    ("robocup-2018/20220504163825-std_base_0-vs-time_0.header-only.rcg", 0, [0, 0]),
];
