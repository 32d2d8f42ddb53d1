//! The S-expressions rcssserver sends, read into a small tree. Never panics:
//! any byte string gives a tree or a [`SexpError`] with the byte offset and
//! what was expected there.

use std::fmt;

/// Deeper nesting than any server message has (fullstate nests 3 levels).
pub const MAX_DEPTH: usize = 32;

/// One node: a bare word (`kick_off_l`, `-0.5`), a quoted string without its
/// quotes, or a list.
#[derive(Debug, Clone, PartialEq)]
pub enum Sexp<'a> {
    Atom(&'a str),
    Quoted(&'a str),
    List(Vec<Sexp<'a>>),
}

/// Where a message stopped making sense.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SexpError {
    /// Byte offset in the datagram.
    pub offset: usize,
    pub expected: &'static str,
}

impl fmt::Display for SexpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at byte {}: expected {}", self.offset, self.expected)
    }
}

impl<'a> Sexp<'a> {
    pub fn atom(&self) -> Option<&'a str> {
        match self {
            Sexp::Atom(s) => Some(s),
            _ => None,
        }
    }

    pub fn list(&self) -> Option<&[Sexp<'a>]> {
        match self {
            Sexp::List(v) => Some(v),
            _ => None,
        }
    }

    /// A number atom (`-0`, `1e-05`, `125.096`); `nan`/`inf` are no numbers here.
    pub fn num(&self) -> Option<f64> {
        let v: f64 = self.atom()?.parse().ok()?;
        v.is_finite().then_some(v)
    }

    /// The list's head word: `fullstate` of `(fullstate 2 ...)`.
    pub fn head(&self) -> Option<&'a str> {
        self.list()?.first()?.atom()
    }
}

/// The text of a datagram: up to the first NUL (the server ends every
/// message with one), trailing blanks and newlines dropped.
pub fn datagram_text(bytes: &[u8]) -> &[u8] {
    let end = bytes.iter().position(|&b| b == 0).unwrap_or(bytes.len());
    let mut s = &bytes[..end];
    while let [rest @ .., last] = s {
        if last.is_ascii_whitespace() {
            s = rest;
        } else {
            break;
        }
    }
    s
}

/// Parses one message: a single list, nothing after it but blanks.
pub fn parse(bytes: &[u8]) -> Result<Sexp<'_>, SexpError> {
    let text = datagram_text(bytes);
    let text = std::str::from_utf8(text).map_err(|e| SexpError { offset: e.valid_up_to(), expected: "ASCII text" })?;
    let mut p = Parser { s: text, b: text.as_bytes(), i: 0 };
    p.blanks();
    if p.peek() != Some(b'(') {
        return Err(p.err("`(` starting a message"));
    }
    let tree = p.node(0)?;
    p.blanks();
    if p.i != p.b.len() {
        return Err(p.err("the end of the message"));
    }
    Ok(tree)
}

struct Parser<'a> {
    s: &'a str,
    b: &'a [u8],
    i: usize,
}

impl<'a> Parser<'a> {
    fn peek(&self) -> Option<u8> {
        self.b.get(self.i).copied()
    }

    fn err(&self, expected: &'static str) -> SexpError {
        SexpError { offset: self.i, expected }
    }

    fn blanks(&mut self) {
        while self.peek().is_some_and(|c| c.is_ascii_whitespace()) {
            self.i += 1;
        }
    }

    fn node(&mut self, depth: usize) -> Result<Sexp<'a>, SexpError> {
        match self.peek() {
            Some(b'(') => {
                if depth >= MAX_DEPTH {
                    return Err(self.err("less deeply nested lists"));
                }
                self.i += 1;
                let mut items = Vec::new();
                loop {
                    self.blanks();
                    match self.peek() {
                        Some(b')') => {
                            self.i += 1;
                            return Ok(Sexp::List(items));
                        }
                        None => return Err(self.err("`)` closing a list")),
                        _ => items.push(self.node(depth + 1)?),
                    }
                }
            }
            Some(b'"') => {
                let start = self.i + 1;
                match self.b[start..].iter().position(|&c| c == b'"') {
                    Some(n) => {
                        self.i = start + n + 1;
                        Ok(Sexp::Quoted(self.s.get(start..start + n).unwrap_or("")))
                    }
                    None => Err(self.err("a closing `\"`")),
                }
            }
            Some(b')') => Err(self.err("a word, a string or a list")),
            None => Err(self.err("a word, a string or a list")),
            Some(_) => {
                let start = self.i;
                while self.peek().is_some_and(|c| !c.is_ascii_whitespace() && c != b'(' && c != b')' && c != b'"') {
                    self.i += 1;
                }
                Ok(Sexp::Atom(self.s.get(start..self.i).unwrap_or("")))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nested_lists_words_and_strings() {
        let t = parse(b"(hear 12 -30 our 4 \"pass me\")\0").unwrap();
        let v = t.list().unwrap();
        assert_eq!(t.head(), Some("hear"));
        assert_eq!(v[1].num(), Some(12.0));
        assert_eq!(v[5], Sexp::Quoted("pass me"));
        let t = parse(b"((b) -0 1e-05)").unwrap();
        assert_eq!(t.list().unwrap()[0].head(), Some("b"));
        assert_eq!(t.list().unwrap()[1].num(), Some(-0.0));
        assert_eq!(t.list().unwrap()[2].num(), Some(1e-5));
    }

    #[test]
    fn errors_name_the_byte_and_what_was_expected() {
        assert_eq!(parse(b"(init l 1").unwrap_err(), SexpError { offset: 9, expected: "`)` closing a list" });
        assert_eq!(parse(b"(a) (b)").unwrap_err().expected, "the end of the message");
        assert_eq!(parse(b"think").unwrap_err().offset, 0);
        assert_eq!(parse(b"(say \"x)").unwrap_err().expected, "a closing `\"`");
        let deep = "(".repeat(100);
        assert_eq!(parse(deep.as_bytes()).unwrap_err().expected, "less deeply nested lists");
        assert!(parse(b"(nan inf)").unwrap().list().unwrap()[0].num().is_none());
    }
}
