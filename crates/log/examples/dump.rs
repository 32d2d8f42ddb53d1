//! Prints a few frames of a log (debug aid): `cargo run --example dump FILE FROM N`.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let r = goalmine_log::read_rcg(&a[1]).unwrap();
    let from: usize = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(0);
    let n: usize = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(3);
    for f in r.frames.iter().skip(from).take(n) {
        println!("t={} s={} mode={:?} ball={:?} p0={:?}", f.time, f.stoppage, f.play_mode, f.ball, f.players[0]);
    }
}
