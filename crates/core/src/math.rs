//! The transcendental functions of every simulation and decision path, bit for bit the same
//! on every machine.
//!
//! `f64::sin`, `f64::ln`, `f64::hypot` and the rest call the platform's C library. glibc
//! chooses among several implementations of them by CPU at load time (its FMA variants on
//! AVX2 machines, for one), and they are not correctly rounded, so the same binary can give a
//! different last bit on another CPU, and a match that branches on such a value then diverges.
//! These functions are the pure-Rust `libm` port instead: plain IEEE arithmetic (Rust never
//! contracts `a * b + c` into a fused multiply-add) and, where `libm` uses an instruction,
//! only exactly specified ones (`sqrtsd`, `fma`). So a seed gives the same match on any x86-64
//! or aarch64 machine. `clippy.toml` forbids the `std` methods in the workspace; see
//! `docs/DETERMINISM.md` for what is and is not bit-exact across machines.
//!
//! `sqrt`, `abs`, `floor`, `powi` with a constant exponent, `to_degrees` and `to_radians` are
//! exact or plain arithmetic and stay as `std` methods.

#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `(sin x, cos x)`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// The angle of the point `(x, y)` in radians, in (-pi, pi]. Note the argument order: y first, as in C.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// The natural logarithm.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

#[inline]
pub fn log10(x: f64) -> f64 {
    libm::log10(x)
}

/// `x` to the power `y`. A whole `y` up to 1024 in size (a number of cycles, the tackle exponent)
/// goes by [`powi`], three times as fast as `libm::pow` and as reproducible.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    if y == y.trunc() && y.abs() <= 1024.0 {
        powi(x, y as i32)
    } else {
        libm::pow(x, y)
    }
}

/// `x` to a whole power by repeated squaring, in a fixed order of IEEE products (within about `n`
/// ulps of the exact power: 4e-14 relative at 200 cycles). Written out rather than `f64::powi`,
/// whose result Rust leaves unspecified and whose code the compiler may choose per call site.
#[inline]
pub fn powi(x: f64, n: i32) -> f64 {
    let mut base = x;
    let mut e = n.unsigned_abs();
    let mut acc = 1.0;
    while e > 0 {
        if e & 1 == 1 {
            acc *= base;
        }
        base *= base;
        e >>= 1;
    }
    if n < 0 {
        1.0 / acc
    } else {
        acc
    }
}

/// `sqrt(x^2 + y^2)` without overflow or underflow on the way.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

#[inline]
pub fn tanh(x: f64) -> f64 {
    libm::tanh(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values that any correct implementation gives exactly, and the identities that tie the
    /// functions together; the bit patterns of other values are pinned in
    /// `crates/engine/tests/it/determinism.rs` through a whole match.
    #[test]
    fn exact_values_and_identities() {
        assert_eq!(sin(0.0), 0.0);
        assert_eq!(cos(0.0), 1.0);
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(ln(1.0), 0.0);
        assert_eq!(log10(1000.0), 3.0);
        assert_eq!(powf(2.0, 10.0), 1024.0);
        assert_eq!(hypot(3.0, 4.0), 5.0);
        assert_eq!((powi(2.0, 10), powi(2.0, -2), powi(0.94, 0), powf(3.0, 4.0)), (1024.0, 0.25, 1.0, 81.0));
        for n in 0..200 {
            let exact = libm::pow(0.94, f64::from(n));
            // squaring compounds rounding: at most about n ulps, 4e-14 relative at 200 cycles
            assert!((powf(0.94, f64::from(n)) - exact).abs() <= f64::from(n.max(1)) * f64::EPSILON * exact, "0.94^{n}");
        }
        assert_eq!(powf(2.0, 0.5), libm::pow(2.0, 0.5), "a fractional exponent goes to libm");
        assert_eq!(atan2(0.0, 1.0), 0.0);
        assert_eq!(atan2(1.0, 0.0), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan2(0.0, -1.0), std::f64::consts::PI);
        assert_eq!(acos(-1.0), std::f64::consts::PI);
        assert_eq!(asin(1.0), std::f64::consts::FRAC_PI_2);
        for i in -40..=40 {
            let x = f64::from(i) * 0.173;
            let (s, c) = sin_cos(x);
            assert_eq!((s, c), (sin(x), cos(x)));
            assert!((s * s + c * c - 1.0).abs() < 1e-15);
            assert!((tan(x) - s / c).abs() <= 1e-12 * (1.0 + (s / c).abs()));
            assert!((ln(exp(x)) - x).abs() < 1e-14);
            assert!((tanh(x) - (exp(2.0 * x) - 1.0) / (exp(2.0 * x) + 1.0)).abs() < 1e-14);
        }
        assert!((hypot(1e300, 1e300) / 1e300 - std::f64::consts::SQRT_2).abs() < 1e-15, "no overflow");
    }
}
