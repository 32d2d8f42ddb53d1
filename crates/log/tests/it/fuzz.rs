//! No panic on random input.
