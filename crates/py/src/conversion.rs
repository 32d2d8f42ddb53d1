//! Conversions between Python values and goalmine's Rust types.

use crate::error::Error;
use goalmine_core::params::ParamValue;
use goalmine_core::Profile;
use goalmine_engine::lab::{KickNoiseReport, KickSource};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A named profile; core's error for an unknown name lists the valid ones.
pub fn profile(name: &str) -> Result<Profile, Error> {
    Ok(Profile::by_name(name)?)
}

/// The values `kick_noise`'s `source` accepts.
pub const KICK_SOURCES: &[&str] = &["kick", "trainer"];

pub fn kick_source(name: &str) -> Result<KickSource, Error> {
    match name {
        "kick" => Ok(KickSource::Kick),
        "trainer" => Ok(KickSource::TrainerVelocity),
        _ => Err(Error::Choice { arg: "source", found: name.to_string(), expected: KICK_SOURCES }),
    }
}

pub fn params_dict<'py>(py: Python<'py>, entries: &[(&'static str, ParamValue)]) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (name, value) in entries {
        match value {
            ParamValue::Float(v) => dict.set_item(name, v)?,
            ParamValue::Int(v) => dict.set_item(name, v)?,
            ParamValue::Bool(v) => dict.set_item(name, v)?,
            ParamValue::Str(v) => dict.set_item(name, v)?,
        }
    }
    Ok(dict)
}

pub fn kick_noise_dict<'py>(py: Python<'py>, r: &KickNoiseReport) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    dict.set_item("profile", &r.profile)?;
    dict.set_item("trials", r.trials)?;
    dict.set_item("distances", &r.distances)?;
    dict.set_item("std", &r.std)?;
    dict.set_item("mean", &r.mean)?;
    dict.set_item("reached", &r.reached)?;
    dict.set_item("kok", &r.kok)?;
    dict.set_item("v0", r.v0)?;
    dict.set_item("d_max", r.d_max)?;
    dict.set_item("fit_a", r.fit_a)?;
    Ok(dict)
}
