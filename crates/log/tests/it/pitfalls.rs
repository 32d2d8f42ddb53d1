//! Spec 2.8 pitfalls.
