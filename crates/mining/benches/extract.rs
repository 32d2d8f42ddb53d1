//! What shot extraction adds to reading a log: the decompressed 23 MB ULG6
//! log read alone vs read + ShotDetector (the same frames); and the cost of
//! one `shot_features` call (a player weighs ~15 targets per decision).
//! Skips when shared/data/real-logs is absent.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use goalmine_core::{Frame, PlayerId, Profile, Side, Vec2};
use goalmine_log::{RcgReader, ReadOptions, Record};
use goalmine_mining::{extract_log, shot_features_for_kicks, shot_features_into, DetectorOptions, ExtractOptions, ShotContext, ShotDetector, N_FEATURES};
use std::io::Read;
use std::path::{Path, PathBuf};

fn gz_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/real-logs/rcssserver-19/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz")
}

fn read_only(path: &Path) -> usize {
    RcgReader::open(path, ReadOptions::default()).unwrap().filter(|r| matches!(r, Ok(Record::Show(_)))).count()
}

fn read_and_detect(path: &Path) -> (u64, usize) {
    let found = extract_log(&path.display().to_string(), &ExtractOptions::default()).unwrap();
    (found.frames, found.shots.len())
}

fn bench(c: &mut Criterion) {
    let gz = gz_path();
    if !gz.exists() {
        eprintln!("SKIPPED: {} not found", gz.display());
        return;
    }
    let mut text = Vec::new();
    flate2::read::MultiGzDecoder::new(std::fs::File::open(&gz).unwrap()).read_to_end(&mut text).unwrap();
    let tmp = std::env::temp_dir().join("goalmine-mining-bench-v6.rcg");
    std::fs::write(&tmp, &text).unwrap();
    let mut g = c.benchmark_group("extract");
    g.sample_size(10);
    g.bench_function("read_v6_23MB", |b| b.iter(|| assert_eq!(read_only(&tmp), 6749)));
    g.bench_function("read_and_detect_v6_23MB", |b| b.iter(|| assert_eq!(read_and_detect(&tmp), (6749, 10))));
    g.finish();

    // One feature evaluation on a real frame (the kick before a goal).
    let frames: Vec<Frame> = RcgReader::open(&tmp, ReadOptions::default())
        .unwrap()
        .filter_map(|r| match r {
            Ok(Record::Show(f)) => Some(*f),
            _ => None,
        })
        .collect();
    // The detector alone over the frames in memory (push by reference: one copy per frame, as a live match does).
    let profile_log = {
        let r = RcgReader::open(&tmp, ReadOptions::default()).unwrap();
        let mut r = r;
        let _ = r.by_ref().find(|x| matches!(x, Ok(Record::Show(_))));
        let h = r.header();
        h.profile()
    };
    c.bench_function("detect_only_6749_frames", |b| {
        b.iter(|| {
            let mut d = ShotDetector::new(&profile_log, DetectorOptions::default());
            for f in &frames {
                d.push(f);
            }
            assert_eq!(d.finish().shots.len(), 10)
        })
    });
    let f = frames.iter().find(|f| f.time == 3595).unwrap().clone();
    let profile = Profile::v19();
    let ctx = ShotContext::new(&f, PlayerId::new(Side::Left, 11), f.ball.pos, Vec2::new(1.95, -0.28), &profile);
    let mut out = [0.0; N_FEATURES];
    c.bench_function("shot_features", |b| {
        b.iter(|| {
            shot_features_into(black_box(&ctx), &mut out);
            black_box(out[0])
        })
    });
    // A decision: 15 targets across the goal mouth from the same world.
    let vels: Vec<Vec2> = (0..15).map(|i| Vec2::new(2.0, -0.35 + 0.05 * f64::from(i))).collect();
    let mut many = vec![[0.0; N_FEATURES]; 15];
    c.bench_function("shot_features_15_targets", |b| {
        b.iter(|| {
            shot_features_for_kicks(black_box(&ctx), &vels, &mut many);
            black_box(many[14][0])
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
