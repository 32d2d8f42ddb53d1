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
/// (`3`, `0.94`, `130600`, `125.096`).
pub fn format_float(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let exp = crate::math::log10(v.abs()).floor() as i32;
    if !(-5..6).contains(&exp) {
        let s = format!("{:.5e}", v);
        return s;
    }
    let decimals = (5 - exp).max(0) as usize;
    let s = format!("{:.*}", decimals, v);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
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

    #[test]
    fn floats_print_like_rcssserver() {
        assert_eq!(format_float(3.0), "3");
        assert_eq!(format_float(0.94), "0.94");
        assert_eq!(format_float(130600.0), "130600");
        assert_eq!(format_float(125.0959627), "125.096");
        assert_eq!(format_float(-0.004), "-0.004");
        assert_eq!(format_float(0.00125), "0.00125");
    }
}
