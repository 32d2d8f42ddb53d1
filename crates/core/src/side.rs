//! Teams' sides.

use serde::{Deserialize, Serialize};

/// The side a team plays on. The left team defends x = -52.5 for the whole
/// match (teams never change ends).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Side {
    Left,
    Right,
}

impl Side {
    /// `l` or `r`, as in logs.
    pub fn letter(self) -> char {
        match self {
            Side::Left => 'l',
            Side::Right => 'r',
        }
    }

    pub fn from_letter(c: char) -> Option<Side> {
        match c {
            'l' | 'L' => Some(Side::Left),
            'r' | 'R' => Some(Side::Right),
            _ => None,
        }
    }

    pub fn opponent(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        }
    }

    /// +1 for the left team (attacks +x), -1 for the right team.
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }

    /// 0 for left, 1 for right.
    pub fn index(self) -> usize {
        match self {
            Side::Left => 0,
            Side::Right => 1,
        }
    }
}

/// A player: side and shirt number 1..=11.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct PlayerId {
    pub side: Side,
    pub unum: u8,
}

impl PlayerId {
    pub fn new(side: Side, unum: u8) -> Self {
        debug_assert!((1..=11).contains(&unum));
        PlayerId { side, unum }
    }

    /// Index into a frame's 22 players: l1..l11 then r1..r11.
    pub fn index(self) -> usize {
        self.side.index() * 11 + (self.unum as usize - 1)
    }

    pub fn from_index(i: usize) -> Self {
        let side = if i < 11 { Side::Left } else { Side::Right };
        PlayerId { side, unum: (i % 11 + 1) as u8 }
    }
}

impl std::fmt::Display for PlayerId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {}", self.side.letter(), self.unum)
    }
}
