//! Where a recorded value falls in the engine's draws: the randomized
//! probability integral transform (PIT) on the log's printed grid, and the
//! Kolmogorov-Smirnov test of uniformity.

/// The PIT of the real value among `draws`, all on the printed grid (in
/// units of the last printed place): (#draws below + u (#ties + 1)) / (N + 1)
/// with `u` uniform in [0, 1). If the real value is exchangeable with the
/// draws (the engine is the server), the PIT is exactly uniform on [0, 1],
/// ties (deterministic quantities, rounding) included.
pub fn randomized_pit(real: i64, draws: &[i64], u: f64) -> f64 {
    let below = draws.iter().filter(|&&d| d < real).count();
    let ties = draws.iter().filter(|&&d| d == real).count();
    (below as f64 + u * (ties as f64 + 1.0)) / (draws.len() as f64 + 1.0)
}

/// The PIT is outside the central 99 % of the predictive distribution.
pub fn outside_99(pit: f64) -> bool {
    !(0.005..=0.995).contains(&pit)
}

/// Kolmogorov-Smirnov distance of `sorted` (ascending) from the uniform
/// distribution on [0, 1], and its asymptotic p-value.
pub fn ks_uniform(sorted: &[f32]) -> (f64, f64) {
    let n = sorted.len();
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    let nf = n as f64;
    let mut d: f64 = 0.0;
    for (i, &x) in sorted.iter().enumerate() {
        let x = x as f64;
        d = d.max((i as f64 + 1.0) / nf - x).max(x - i as f64 / nf);
    }
    let sq = nf.sqrt();
    (d, kolmogorov_q((sq + 0.12 + 0.11 / sq) * d))
}

/// P(K > lambda) of the Kolmogorov distribution.
fn kolmogorov_q(lambda: f64) -> f64 {
    if lambda < 0.2 {
        return 1.0;
    }
    let mut sum = 0.0;
    for j in 1..=100 {
        let j = j as f64;
        let term = goalmine_core::math::exp(-2.0 * j * j * lambda * lambda);
        sum += if j as i64 % 2 == 1 { term } else { -term };
        if term < 1e-12 {
            break;
        }
    }
    (2.0 * sum).clamp(0.0, 1.0)
}

/// Counts of `pits` in `bins` equal bins of [0, 1].
pub fn histogram(pits: &[f32], bins: usize) -> Vec<u64> {
    let mut h = vec![0u64; bins];
    for &p in pits {
        let b = ((p as f64 * bins as f64) as usize).min(bins - 1);
        h[b] += 1;
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ties_spread_over_their_share() {
        // Real equals all 9 draws: the PIT is u itself.
        assert!((randomized_pit(5, &[5; 9], 0.3) - 0.3).abs() < 1e-12);
        // Real below every draw: within the first 1/(N+1).
        assert!(randomized_pit(1, &[5; 9], 0.99) < 0.1);
        assert!(outside_99(randomized_pit(1, &[5; 199], 0.5)));
    }

    #[test]
    fn ks_of_a_uniform_grid_is_small_and_of_a_shifted_one_large() {
        let even: Vec<f32> = (0..1000).map(|i| (i as f32 + 0.5) / 1000.0).collect();
        let (d, p) = ks_uniform(&even);
        assert!(d <= 0.0006 && p > 0.99, "{d} {p}");
        let low: Vec<f32> = even.iter().map(|x| x * 0.8).collect();
        let (d, p) = ks_uniform(&low);
        assert!((d - 0.2).abs() < 0.002 && p < 1e-10, "{d} {p}");
    }

    #[test]
    fn kolmogorov_tail_known_values() {
        // P(K > 1.36) ~ 0.049, P(K > 1.63) ~ 0.010.
        assert!((kolmogorov_q(1.36) - 0.0494).abs() < 1e-3);
        assert!((kolmogorov_q(1.63) - 0.0098).abs() < 1e-3);
    }
}
