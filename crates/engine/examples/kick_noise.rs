use goalmine_core::Profile;
use goalmine_engine::lab::{kick_noise, KickSource};
fn main() {
    let d: Vec<f64> = (1..=8).map(|k| 5.0 * k as f64).collect();
    for (p, s) in [(Profile::v19(), KickSource::TrainerVelocity), (Profile::v19(), KickSource::Kick), (Profile::v11(), KickSource::Kick)] {
        let t = std::time::Instant::now();
        let r = kick_noise(&p, 4000, 1, &d, s).unwrap();
        println!("{} {:?} {:?} mean={:?} reached={:?} fitA={:.3} {:?}", r.profile, s, r.std.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>(), r.mean.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>(), r.reached, r.fit_a, t.elapsed());
    }
}
