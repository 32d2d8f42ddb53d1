//! write -> read round trips.
