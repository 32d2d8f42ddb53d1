//! Byte-level number parsing for the hot show-line path: no allocation, exact
//! for the short decimals rcssserver prints (falls back to `str::parse` otherwise).

const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
    1e20, 1e21, 1e22,
];

/// A leading `-` or `+`: (negative, bytes it takes).
#[inline]
fn leading_sign(s: &[u8]) -> (bool, usize) {
    match s.first() {
        Some(b'-') => (true, 1),
        Some(b'+') => (false, 1),
        _ => (false, 0),
    }
}

/// Parses a decimal float (`-0`, `12.5`, `1e+06`, `.5`). Correctly rounded:
/// when the digits fit in 2^53 and the decimal exponent in ±22 the result is
/// one exact IEEE operation; anything else goes through `str::parse`.
pub fn parse_f64(s: &[u8]) -> Option<f64> {
    let (neg, mut i) = leading_sign(s);
    let mut mant: u64 = 0;
    let mut digits = 0u32;
    let mut exp: i32 = 0;
    let mut any = false;
    let mut point = false;
    // Integer and fraction digits in one loop; each fraction digit lowers the exponent.
    while i < s.len() {
        let c = s[i];
        if c.is_ascii_digit() {
            any = true;
            if digits >= 19 {
                return slow(s);
            }
            mant = mant * 10 + (c - b'0') as u64;
            if mant != 0 {
                digits += 1;
            }
            if point {
                exp -= 1;
            }
        } else if c == b'.' && !point {
            point = true;
        } else {
            break;
        }
        i += 1;
    }
    if !any {
        return slow(s);
    }
    if i < s.len() {
        if s[i] == b'e' || s[i] == b'E' {
            let (e, used) = parse_exp(&s[i + 1..])?;
            if i + 1 + used != s.len() {
                return None;
            }
            exp = exp.checked_add(e)?;
        } else {
            return None;
        }
    }
    let v = if mant == 0 {
        0.0
    } else if mant < (1u64 << 53) && (-22..=22).contains(&exp) {
        let m = mant as f64;
        if exp >= 0 {
            m * POW10[exp as usize]
        } else {
            m / POW10[(-exp) as usize]
        }
    } else {
        return slow(s);
    };
    Some(if neg { -v } else { v })
}

fn parse_exp(s: &[u8]) -> Option<(i32, usize)> {
    let (neg, mut i) = leading_sign(s);
    let start = i;
    let mut e: i32 = 0;
    while i < s.len() && s[i].is_ascii_digit() {
        e = e.saturating_mul(10).saturating_add((s[i] - b'0') as i32).min(100_000);
        i += 1;
    }
    if i == start {
        return None;
    }
    Some((if neg { -e } else { e }, i))
}

#[cold]
fn slow(s: &[u8]) -> Option<f64> {
    std::str::from_utf8(s).ok()?.parse().ok()
}

/// Parses a non-negative decimal integer that fits in u32.
#[inline]
pub fn parse_u32(s: &[u8]) -> Option<u32> {
    if s.is_empty() || s.len() > 10 {
        return None;
    }
    let mut v: u64 = 0;
    for &c in s {
        if !c.is_ascii_digit() {
            return None;
        }
        v = v * 10 + (c - b'0') as u64;
    }
    u32::try_from(v).ok()
}

/// Parses a state field: plain `0` or `0x` + hex digits.
#[inline]
pub fn parse_state(s: &[u8]) -> Option<u32> {
    if s == b"0" {
        return Some(0);
    }
    let h = s.strip_prefix(b"0x").or_else(|| s.strip_prefix(b"0X"))?;
    if h.is_empty() || h.len() > 8 {
        return parse_u32(s);
    }
    let mut v: u32 = 0;
    for &c in h {
        let d = match c {
            b'0'..=b'9' => c - b'0',
            b'a'..=b'f' => c - b'a' + 10,
            b'A'..=b'F' => c - b'A' + 10,
            _ => return None,
        };
        v = (v << 4) | d as u32;
    }
    Some(v)
}

/// Appends `v` rounded to `decimals` places without trailing zeros (`-0`
/// stays `-0` only if the rounded value is negative zero; rcssserver prints
/// `-0` for tiny negatives and so do we).
pub fn push_fixed(out: &mut Vec<u8>, v: f64, decimals: usize) {
    use std::io::Write;
    if !v.is_finite() {
        let _ = write!(out, "{v}");
        return;
    }
    let start = out.len();
    let _ = write!(out, "{:.*}", decimals, v);
    if decimals > 0 {
        while out.last() == Some(&b'0') {
            out.pop();
        }
        if out.last() == Some(&b'.') {
            out.pop();
        }
    }
    let _ = start;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_match_std() {
        for t in ["0", "-0", "1", "-49.3418", "0.0009", "130555", "1e+06", "2.5e-3", ".5", "7750.22", "-0.0016"] {
            let want: f64 = t.parse().unwrap();
            let got = parse_f64(t.as_bytes()).unwrap();
            assert_eq!(got.to_bits(), want.to_bits(), "{t}");
        }
        for t in ["", "-", "abc", "1.2.3", "1e", "0x9"] {
            assert!(parse_f64(t.as_bytes()).is_none(), "{t}");
        }
        assert!(parse_f64(b"-0").unwrap().is_sign_negative());
    }

    proptest::proptest! {
        #[test]
        fn random_decimals_match_std(t in "-?[0-9]{0,12}(\\.[0-9]{0,8})?(e[+-]?[0-9]{1,2})?") {
            let want: Option<f64> = t.parse().ok();
            let got = parse_f64(t.as_bytes());
            proptest::prop_assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits), "{}", t);
        }
    }

    #[test]
    fn states() {
        assert_eq!(parse_state(b"0"), Some(0));
        assert_eq!(parse_state(b"0x9"), Some(9));
        assert_eq!(parse_state(b"0x20001"), Some(0x20001));
        assert_eq!(parse_state(b"0xzz"), None);
    }

    #[test]
    fn fixed() {
        let mut v = Vec::new();
        push_fixed(&mut v, -49.34180001, 4);
        v.push(b' ');
        push_fixed(&mut v, 8000.0, 4);
        v.push(b' ');
        push_fixed(&mut v, -0.00001, 4);
        assert_eq!(String::from_utf8(v).unwrap(), "-49.3418 8000 -0");
    }
}
