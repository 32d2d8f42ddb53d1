//! Closed forms of free ball and player motion (rcss-physics.md sections 4, 5, 12).
//! Noise-free: what a player or an analysis expects on average.

use crate::math;

/// Distance a ball covers in `n` cycles from speed `v0` with `decay`:
/// v0 (1 - decay^n) / (1 - decay).
pub fn ball_travel(v0: f64, decay: f64, n: f64) -> f64 {
    v0 * (1.0 - math::powf(decay, n)) / (1.0 - decay)
}

/// Cycles a ball from speed `v0` needs to cover `dist`; None if it never does.
pub fn ball_cycles_to(dist: f64, v0: f64, decay: f64) -> Option<f64> {
    let r = 1.0 - dist * (1.0 - decay) / v0;
    (v0 > 0.0 && r > 0.0).then(|| math::ln(r) / math::ln(decay))
}

/// Speed a ball has after `n` cycles from `v0`.
pub fn ball_speed_after(v0: f64, decay: f64, n: f64) -> f64 {
    v0 * math::powf(decay, n)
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

/// Kok et al.'s lateral spread of a kicked ball after `d` metres:
/// sigma(d) = -a ln(1 - d / d_max). Their fit (the paper's eq. 6) is a = 1.88,
/// d_max = 45; it grows without bound towards d_max. None at or past d_max.
pub fn kok_sigma(d: f64, a: f64, d_max: f64) -> Option<f64> {
    (d < d_max && d_max > 0.0).then(|| -a * math::ln(1.0 - d / d_max))
}

/// Kok et al.'s constants for [`kok_sigma`].
pub const KOK_A: f64 = 1.88;
pub const KOK_D_MAX: f64 = 45.0;

/// Least-squares `a` of `std ~ -a ln(1 - d / d_max)` through the origin.
pub fn fit_kok_a(distances: &[f64], stds: &[f64], d_max: f64) -> Option<f64> {
    let (mut sg, mut gg) = (0.0, 0.0);
    for (&d, &s) in distances.iter().zip(stds) {
        if let (Some(g), true) = (kok_sigma(d, 1.0, d_max), s.is_finite()) {
            sg += s * g;
            gg += g * g;
        }
    }
    (gg > 0.0).then(|| sg / gg)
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
    fn kok_sigma_matches_the_spec_table() {
        for (d, want) in [(5.0, 0.221), (10.0, 0.472), (20.0, 1.105), (30.0, 2.065), (40.0, 4.131)] {
            assert!((kok_sigma(d, KOK_A, KOK_D_MAX).unwrap() - want).abs() < 1e-3, "d={d}");
        }
        assert!(kok_sigma(45.0, KOK_A, KOK_D_MAX).is_none());
        let d = [5.0, 10.0, 20.0];
        let s: Vec<f64> = d.iter().map(|&x| kok_sigma(x, 1.5, 45.0).unwrap()).collect();
        assert!((fit_kok_a(&d, &s, 45.0).unwrap() - 1.5).abs() < 1e-12);
    }

    #[test]
    fn spec_12_8_dash_from_rest() {
        assert!((dash_travel(0.6, 0.4, 10) - 9.3333).abs() < 1e-3);
        assert!((dash_travel(0.6, 0.4, 2) - 1.44).abs() < 1e-12);
    }
}
