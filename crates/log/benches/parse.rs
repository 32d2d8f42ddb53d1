//! Parse throughput: the decompressed 23 MB ULG6 text log (MB/s), and the
//! .gz read vs decompression alone. Decompression to a temp file happens
//! outside the timed part. Skips when shared/data/real-logs is absent.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use goalmine_log::{RcgReader, ReadOptions, Record};
use std::io::Read;
use std::path::PathBuf;

fn gz_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/real-logs/rcssserver-19/20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz")
}

fn count_shows(path: &std::path::Path) -> usize {
    RcgReader::open(path, ReadOptions::default()).unwrap().filter(|r| matches!(r, Ok(Record::Show(_)))).count()
}

fn bench(c: &mut Criterion) {
    let gz = gz_path();
    if !gz.exists() {
        eprintln!("SKIPPED: {} not found", gz.display());
        return;
    }
    let mut text = Vec::new();
    flate2::read::MultiGzDecoder::new(std::fs::File::open(&gz).unwrap()).read_to_end(&mut text).unwrap();
    let tmp = std::env::temp_dir().join("goalmine-bench-v6.rcg");
    std::fs::write(&tmp, &text).unwrap();
    let mut g = c.benchmark_group("rcg");
    g.sample_size(10);
    g.throughput(Throughput::Bytes(text.len() as u64));
    g.bench_function("text_v6_23MB", |b| b.iter(|| assert_eq!(count_shows(&tmp), 6749)));
    g.bench_function("gz_v6_read", |b| b.iter(|| assert_eq!(count_shows(&gz), 6749)));
    g.bench_function("gz_decompress_only", |b| {
        b.iter(|| {
            let mut d = flate2::read::MultiGzDecoder::new(std::fs::File::open(&gz).unwrap());
            std::io::copy(&mut d, &mut std::io::sink()).unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
