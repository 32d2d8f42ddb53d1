//! The one place that releases the GIL around Rust work.

use crate::error::Error;
use pyo3::marker::Ungil;
use pyo3::prelude::*;

/// Runs `work` without the GIL and maps its error to `goalmine.errors`.
pub fn run<T, E, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    F: Ungil + FnOnce() -> Result<T, E>,
    T: Send,
    E: Send + Into<Error>,
{
    py.detach(work).map_err(|e| PyErr::from(e.into()))
}
