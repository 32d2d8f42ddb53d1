//! Typed values of the parameters in rcssserver's `(name value)` lines.

use std::fmt;

/// One parameter value, as rcssserver prints it.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    Float(f64),
    Int(i64),
    Bool(bool),
    Str(String),
}

impl fmt::Display for ParamValue {
    /// rcssserver's text: shortest float (`3`, `0.94`), bools as 0/1, strings quoted.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamValue::Float(v) => write!(f, "{}", format_float(*v)),
            ParamValue::Int(v) => write!(f, "{v}"),
            ParamValue::Bool(v) => write!(f, "{}", u8::from(*v)),
            ParamValue::Str(s) => write!(f, "\"{s}\""),
        }
    }
}

/// Prints a float like C++'s `operator<<` with 6 significant digits
/// (`3`, `0.94`, `130600`, `125.096`, `1e-05`).
pub fn format_float(v: f64) -> String {
    let mut out = Vec::with_capacity(12);
    push_float(&mut out, v);
    String::from_utf8(out).unwrap_or_default()
}

/// [`format_float`] appended to a byte buffer, without allocating (the
/// protocol's hot path prints thousands of numbers a cycle).
pub fn push_float(out: &mut Vec<u8>, v: f64) {
    use std::io::Write;
    if v == 0.0 {
        // C++'s ostream keeps the sign of a negative zero (`-0`): rcssserver
        // prints one wherever its arithmetic leaves one, e.g. a small negative
        // change quantised by `rint(x / q) * q`, or a still velocity component
        // times a negative factor.
        if v.is_sign_negative() {
            out.push(b'-');
        }
        out.push(b'0');
        return;
    }
    if !v.is_finite() {
        let _ = write!(out, "{v}");
        return;
    }
    // Fast path, no formatting machinery: the decimal exponent by exact
    // comparison, then v scaled to six digits and rounded as an integer.
    // The scaled product is within half an ulp (< 6e-11 below 1e6) of the
    // exact one, so the rounding is the exact decimal rounding unless the
    // fraction is within 1e-9 of one half; those go the exact way below.
    const POW10: [f64; 10] = [1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5];
    const SCALE: [f64; 10] = [1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9];
    let a = v.abs();
    if (1e-4..1e6).contains(&a) {
        let k = POW10.iter().rposition(|&p| a >= p).unwrap_or(0);
        let decimals = 9 - k;
        let scaled = a * SCALE[decimals];
        let fraction = scaled - scaled.floor();
        // A carry to 1e6 with no decimals is 1e+06 in C++: the exact way.
        if (fraction - 0.5).abs() > 1e-9 && (decimals > 0 || scaled < 999_999.5) {
            let digits = scaled.round() as u64;
            if v < 0.0 {
                out.push(b'-');
            }
            let unit = SCALE[decimals] as u64;
            push_uint(out, digits / unit);
            let mut frac = digits % unit;
            if frac != 0 {
                let mut places = decimals;
                while frac.is_multiple_of(10) {
                    frac /= 10;
                    places -= 1;
                }
                out.push(b'.');
                let mut buf = [b'0'; 9];
                for slot in buf[..places].iter_mut().rev() {
                    *slot = b'0' + (frac % 10) as u8;
                    frac /= 10;
                }
                out.extend_from_slice(&buf[..places]);
            }
            return;
        }
    }
    let start = out.len();
    // Round to 6 significant digits first: the rounding may carry into the
    // next power of ten (999999.7 -> 1e+06), which fixes the notation.
    let _ = write!(out, "{:.5e}", v);
    let e_pos = out[start..].iter().position(|&c| c == b'e').map_or(out.len(), |p| start + p);
    let exp: i32 = std::str::from_utf8(&out[e_pos + 1..]).ok().and_then(|t| t.parse().ok()).unwrap_or(0);
    if (-4..6).contains(&exp) {
        out.truncate(start);
        let decimals = (5 - exp).max(0) as usize;
        let _ = write!(out, "{:.*}", decimals, v);
        trim_fraction(out, start);
    } else {
        // C++ style: trimmed mantissa, `e`, sign, at least two exponent digits.
        out.truncate(e_pos);
        trim_fraction(out, start);
        let _ = write!(out, "e{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs());
    }
}

/// The decimal digits of `n`, without the formatting machinery.
pub fn push_uint(out: &mut Vec<u8>, mut n: u64) {
    let mut digits = [0u8; 20];
    let mut k = digits.len();
    loop {
        k -= 1;
        digits[k] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    out.extend_from_slice(&digits[k..]);
}

/// The decimal digits of `v`, with `-` when negative.
pub fn push_int(out: &mut Vec<u8>, v: i64) {
    if v < 0 {
        out.push(b'-');
    }
    push_uint(out, v.unsigned_abs());
}

/// Drops trailing fractional zeros (and a bare point) after `start`.
fn trim_fraction(out: &mut Vec<u8>, start: usize) {
    if out[start..].contains(&b'.') {
        while out.last() == Some(&b'0') {
            out.pop();
        }
        if out.last() == Some(&b'.') {
            out.pop();
        }
    }
}

/// A Rust type a parameter can have: parsed from and printed to the log text.
pub trait ParamType: Sized {
    fn parse_param(text: &str) -> Option<Self>;
    fn to_value(&self) -> ParamValue;
}

impl ParamType for f64 {
    fn parse_param(text: &str) -> Option<Self> {
        match text {
            "true" => Some(1.0),
            "false" => Some(0.0),
            _ => text.parse().ok(),
        }
    }
    fn to_value(&self) -> ParamValue {
        ParamValue::Float(*self)
    }
}

impl ParamType for i64 {
    fn parse_param(text: &str) -> Option<Self> {
        match text {
            "true" => Some(1),
            "false" => Some(0),
            _ => text.parse().ok().or_else(|| {
                // rcssserver prints some integers through a double (`1e+06`).
                let f: f64 = text.parse().ok()?;
                (f.fract() == 0.0 && f.abs() < 9.0e15).then_some(f as i64)
            }),
        }
    }
    fn to_value(&self) -> ParamValue {
        ParamValue::Int(*self)
    }
}

impl ParamType for bool {
    fn parse_param(text: &str) -> Option<Self> {
        match text {
            "1" | "true" | "on" => Some(true),
            "0" | "false" | "off" => Some(false),
            _ => None,
        }
    }
    fn to_value(&self) -> ParamValue {
        ParamValue::Bool(*self)
    }
}

impl ParamType for String {
    fn parse_param(text: &str) -> Option<Self> {
        let t = text.trim();
        Some(t.strip_prefix('"').and_then(|s| s.strip_suffix('"')).unwrap_or(t).to_string())
    }
    fn to_value(&self) -> ParamValue {
        ParamValue::Str(self.clone())
    }
}

/// Declares a parameter struct from one table: each row gives the field (named
/// as rcssserver names the parameter), its type, its rcssserver-19 default and
/// its doc. From that one table come the struct, `Default`, `NAMES`,
/// `set_by_name` (the log's `(name value)` pairs), `get_by_name` and `entries`.
macro_rules! param_table {
    (
        $(#[$smeta:meta])*
        pub struct $name:ident {
            $( $(#[$fmeta:meta])* $field:ident : $ty:ty = $default:expr ),* $(,)?
        }
    ) => {
        $(#[$smeta])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        #[serde(default)]
        pub struct $name {
            $( $(#[$fmeta])* pub $field: $ty, )*
        }

        impl Default for $name {
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }

        impl $name {
            /// Every parameter name, in table order.
            pub const NAMES: &'static [&'static str] = &[ $( stringify!($field) ),* ];

            /// Sets the parameter `name` from its log text. `Ok(false)` if
            /// the name is not one of ours (rcssserver has many we ignore).
            pub fn set_by_name(&mut self, name: &str, text: &str) -> Result<bool, $crate::params::ParamError> {
                match name {
                    $( stringify!($field) => {
                        self.$field = <$ty as $crate::params::ParamType>::parse_param(text)
                            .ok_or_else(|| $crate::params::ParamError::BadValue {
                                param: stringify!($field),
                                found: text.to_string(),
                                expected: stringify!($ty),
                            })?;
                        Ok(true)
                    } )*
                    _ => Ok(false),
                }
            }

            /// The value of parameter `name`, if it is one of ours.
            pub fn get_by_name(&self, name: &str) -> Option<$crate::params::ParamValue> {
                match name {
                    $( stringify!($field) => Some($crate::params::ParamType::to_value(&self.$field)), )*
                    _ => None,
                }
            }

            /// (name, value) for every parameter, in table order.
            pub fn entries(&self) -> Vec<(&'static str, $crate::params::ParamValue)> {
                vec![ $( (stringify!($field), $crate::params::ParamType::to_value(&self.$field)) ),* ]
            }
        }
    };
}

pub(crate) use param_table;

#[cfg(test)]
mod tests {
    use super::*;

    /// The exponent-first formatting `push_float` skips in its fast path.
    fn reference(v: f64) -> String {
        use std::io::Write;
        let mut out = Vec::new();
        let _ = write!(out, "{:.5e}", v);
        let text = String::from_utf8(out).unwrap();
        let (_, e) = text.split_once('e').unwrap();
        let exp: i32 = e.parse().unwrap();
        if (-4..6).contains(&exp) {
            let s = format!("{:.*}", (5 - exp) as usize, v);
            if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
        } else {
            format_float(v)
        }
    }

    #[test]
    fn the_fast_path_prints_what_the_exponent_first_path_prints() {
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        for i in 0..200_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let mantissa = (x >> 11) as f64 / (1u64 << 53) as f64;
            let v = (mantissa * 10.0) * 10f64.powi((i % 13) - 6) * if i % 2 == 0 { 1.0 } else { -1.0 };
            assert_eq!(format_float(v), reference(v), "{v:e}");
        }
        // Halves at the sixth digit (exact and near), carries into the next
        // power of ten, the ends of the fast range.
        for v in [
            9.999995, 9.9999951, 99999.95, 0.000099999996, 999999.49, 0.1, 1e-4, 123456.5, 0.30000000000000004, 0.5, 2.5, 1.0000005,
            1.234565, 0.0001234565, 999999.5, 999999.4999999, 99999.949999999, 0.99999995, 1e6, 999999.0,
            0.000999999, 0.0009999995, 12.0, 100.0, 1e5, 99999.5,
        ] {
            assert_eq!(format_float(v), reference(v), "{v:e}");
            assert_eq!(format_float(-v), reference(-v), "{v:e}");
        }
        // Six-digit decimals printed back exactly, as the sensors' quantised values are.
        for i in 0..100_000u32 {
            let v = f64::from(i) * 0.01 - 500.0;
            assert_eq!(format_float(v), reference(v), "{v:e}");
            let v = f64::from(i) * 1e-6;
            assert_eq!(format_float(v), reference(v), "{v:e}");
        }
        for v in [9.999995, 9.9999951, 99999.95, 0.000099999996, 999999.49, 0.1, 1e-4, 123456.5, 0.30000000000000004] {
            assert_eq!(format_float(v), reference(v), "{v:e}");
        }
    }

    #[test]
    fn floats_print_like_rcssserver() {
        assert_eq!(format_float(3.0), "3");
        assert_eq!(format_float(0.94), "0.94");
        assert_eq!(format_float(130600.0), "130600");
        assert_eq!(format_float(125.0959627), "125.096");
        assert_eq!(format_float(-0.004), "-0.004");
        assert_eq!(format_float(0.00125), "0.00125");
        assert_eq!(format_float(1e-5), "1e-05");
        assert_eq!(format_float(-2.5e-7), "-2.5e-07");
        assert_eq!(format_float(999_999.7), "1e+06");
        assert_eq!(format_float(1_234_567.0), "1.23457e+06");
        assert_eq!(format_float(99.99996), "100");
        assert_eq!(format_float(0.853022), "0.853022");
    }

    /// C++'s `ostream << double` (`%g` at precision 6) keeps a zero's sign,
    /// and rcssserver's arithmetic makes negative zeros: `rint(x / q) * q`
    /// of a small negative (`Quantize`), a zero times a negative factor.
    /// The expected texts are the C library's (`printf("%g", -0.0)` is `-0`;
    /// g++'s `std::cout << std::rint(-0.03 / 0.1) * 0.1` printed `-0`).
    #[test]
    fn negative_zero_prints_as_cpp_does() {
        assert_eq!(format_float(-0.0), "-0");
        assert_eq!(format_float(0.0), "0");
        assert_eq!(format_float((-0.03f64 / 0.1).round_ties_even() * 0.1), "-0");
        assert_eq!(format_float(30.0 * (-0.004f64 / 0.02).round_ties_even()), "-0");
        assert_eq!(format_float(0.0 * -0.1), "-0");
        // Only an exact zero: a tiny negative keeps its digits.
        assert_eq!(format_float(-1e-7), "-1e-07");
        assert_eq!(ParamValue::Float(-0.0).to_string(), "-0");
    }
}
