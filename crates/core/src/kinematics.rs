//! Closed forms of free ball and player motion (rcss-physics.md sections 4, 5, 12).
//! Noise-free: what a player or an analysis expects on average.

/// Distance a ball covers in `n` cycles from speed `v0` with `decay`:
/// v0 (1 - decay^n) / (1 - decay).
pub fn ball_travel(v0: f64, decay: f64, n: f64) -> f64 {
    v0 * (1.0 - decay.powf(n)) / (1.0 - decay)
}

/// Cycles a ball from speed `v0` needs to cover `dist`; None if it never does.
pub fn ball_cycles_to(dist: f64, v0: f64, decay: f64) -> Option<f64> {
    let r = 1.0 - dist * (1.0 - decay) / v0;
    (v0 > 0.0 && r > 0.0).then(|| r.ln() / decay.ln())
}

/// Speed a ball has after `n` cycles from `v0`.
pub fn ball_speed_after(v0: f64, decay: f64, n: f64) -> f64 {
    v0 * decay.powf(n)
}

/// Farthest a ball from `v0` ever travels.
pub fn ball_max_travel(v0: f64, decay: f64) -> f64 {
    v0 / (1.0 - decay)
}

/// Distance a player covers in `n` full dashes from rest with acceleration
/// `accel` per cycle and `decay`, ignoring the speed cap.
pub fn dash_travel(accel: f64, decay: f64, n: u32) -> f64 {
    let mut v = 0.0;
    let mut d = 0.0;
    for _ in 0..n {
        v += accel;
        d += v;
        v *= decay;
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spec_12_2_distances_and_cycles() {
        for (n, want) in [(1.0, 2.70), (5.0, 11.97), (10.0, 20.76), (20.0, 31.95), (50.0, 42.96)] {
            assert!((ball_travel(2.7, 0.94, n) - want).abs() < 0.006, "n={n}");
        }
        for (d, want) in [(10.0, 4.06), (20.0, 9.50), (30.0, 17.76), (40.0, 35.5)] {
            assert!((ball_cycles_to(d, 2.7, 0.94).unwrap() - want).abs() < 0.015, "d={d}");
        }
        assert!((ball_cycles_to(20.0, 3.0, 0.94).unwrap() - 8.26).abs() < 0.01);
        assert!(ball_cycles_to(46.0, 2.7, 0.94).is_none());
        assert!((ball_max_travel(2.7, 0.94) - 45.0).abs() < 1e-9);
    }

    #[test]
    fn spec_12_8_dash_from_rest() {
        assert!((dash_travel(0.6, 0.4, 10) - 9.3333).abs() < 1e-3);
        assert!((dash_travel(0.6, 0.4, 2) - 1.44).abs() < 1e-12);
    }
}
