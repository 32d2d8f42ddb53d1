//! Version detection from the first bytes (log-formats.md 1.1).

/// The format of a game log.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// `ULG` 0x01/no header: raw `dispinfo_t` (not supported).
    V1,
    /// `ULG` 0x02 (not supported).
    V2,
    /// `ULG` 0x03, big-endian chunks.
    V3,
    /// `ULG4` text.
    V4,
    /// `ULG5` text.
    V5,
    /// `ULG6` text.
    V6,
    /// JSON: rcssserver 17 (`ULG6` + array), 18 (`JSON` header) or 19 (`[`).
    Json,
}

impl Format {
    /// The text version digit, for text formats.
    pub fn text_version(self) -> Option<u8> {
        match self {
            Format::V4 => Some(4),
            Format::V5 => Some(5),
            Format::V6 => Some(6),
            _ => None,
        }
    }
}

/// What the first bytes of a (decompressed) log say. `head` should hold at
/// least the first 64 bytes when available. Returns the format and how many
/// header bytes to skip, or None when nothing matches.
pub fn detect_format(head: &[u8]) -> Option<(Format, usize)> {
    let skip_ws = |mut i: usize| {
        while i < head.len() && head[i].is_ascii_whitespace() {
            i += 1;
        }
        i
    };
    if head.starts_with(b"ULG") && head.len() >= 4 {
        return match head[3] {
            3 => Some((Format::V3, 4)),
            2 => Some((Format::V2, 4)),
            1 => Some((Format::V1, 4)),
            b'4' | b'5' | b'6' => {
                let mut n = 4;
                if head.get(n) == Some(&b'\r') {
                    n += 1;
                }
                if head.get(n) == Some(&b'\n') {
                    n += 1;
                } else if n < head.len() {
                    return None;
                }
                if head[3] == b'6' && head.get(skip_ws(n)) == Some(&b'[') {
                    return Some((Format::Json, n));
                }
                Some((
                    match head[3] {
                        b'4' => Format::V4,
                        b'5' => Format::V5,
                        _ => Format::V6,
                    },
                    n,
                ))
            }
            _ => None,
        };
    }
    if head.starts_with(b"JSON") {
        return Some((Format::Json, 4));
    }
    let i = skip_ws(0);
    if head.get(i) == Some(&b'[') {
        return Some((Format::Json, 0));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detects() {
        assert_eq!(detect_format(b"ULG5\n(server_param"), Some((Format::V5, 5)));
        assert_eq!(detect_format(b"ULG6\n(server"), Some((Format::V6, 5)));
        assert_eq!(detect_format(b"ULG6\n[\n{"), Some((Format::Json, 5)));
        assert_eq!(detect_format(b"ULG4\r\n("), Some((Format::V4, 6)));
        assert_eq!(detect_format(b"ULG\x03\x00\x08"), Some((Format::V3, 4)));
        assert_eq!(detect_format(b"[\n{\"version\""), Some((Format::Json, 0)));
        assert_eq!(detect_format(b"JSON\n["), Some((Format::Json, 4)));
        assert_eq!(detect_format(b"ULG7\n"), None);
        assert_eq!(detect_format(b"hello"), None);
        assert_eq!(detect_format(b""), None);
    }
}
