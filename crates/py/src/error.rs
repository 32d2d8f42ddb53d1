//! One map from Rust errors to the Python classes declared once in
//! `goalmine.errors` (root `GoalmineError`, each with a stable `.kind`).

use goalmine_core::ParamError;
use goalmine_engine::EngineError;
use goalmine_log::LogError;
use goalmine_net::client::ClientError;
use goalmine_net::server::ServeError;
use goalmine_play::MatchError;
use goalmine_replay::ReplayError;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyType};

/// Everything the bindings can refuse.
#[derive(Debug)]
pub enum Error {
    Param(ParamError),
    Engine(EngineError),
    /// Boxed: a log error carries its whole location.
    Log(Box<LogError>),
    /// A string argument that is not one of the allowed values.
    Choice { arg: &'static str, found: String, expected: &'static [&'static str] },
    /// A name that is not one of a list known only at run time (`what`: "preset").
    UnknownName { arg: &'static str, what: &'static str, found: String, expected: Vec<String> },
    /// A match or tournament that could not run.
    Match(MatchError),
    /// A replay whose logs do not belong together, or that was stopped.
    Replay(ReplayError),
    /// goalmine's team as a client of a server that failed or refused it.
    Client(ClientError),
    /// `goalmine serve` could not listen or write its logs.
    Serve(ServeError),
}

impl From<ClientError> for Error {
    fn from(e: ClientError) -> Self {
        Error::Client(e)
    }
}

impl From<ServeError> for Error {
    fn from(e: ServeError) -> Self {
        match e {
            ServeError::Param(p) => Error::Param(p),
            other => Error::Serve(other),
        }
    }
}

impl From<ReplayError> for Error {
    fn from(e: ReplayError) -> Self {
        match e {
            ReplayError::Log(l) => Error::Log(Box::new(l)),
            ReplayError::Engine(x) => x.into(),
            ReplayError::Param(p) => Error::Param(p),
            other => Error::Replay(other),
        }
    }
}

impl From<MatchError> for Error {
    fn from(e: MatchError) -> Self {
        match e {
            MatchError::Param(p) => Error::Param(p),
            other => Error::Match(other),
        }
    }
}

impl From<ParamError> for Error {
    fn from(e: ParamError) -> Self {
        Error::Param(e)
    }
}

impl From<EngineError> for Error {
    fn from(e: EngineError) -> Self {
        match e {
            EngineError::Param(p) => Error::Param(p),
            other => Error::Engine(other),
        }
    }
}

impl From<LogError> for Error {
    fn from(e: LogError) -> Self {
        Error::Log(Box::new(e))
    }
}

impl Error {
    /// Where the problem is: (path, line, column, byte offset), as far as known.
    fn loc(&self) -> Vec<(String, u64)> {
        match self {
            Error::Log(e) => {
                let l = e.location();
                let mut v = vec![];
                if let Some(line) = l.line {
                    v.push(("line".to_string(), line));
                }
                if let Some(c) = l.column {
                    v.push(("column".to_string(), c));
                }
                if let Some(o) = l.offset {
                    v.push(("offset".to_string(), o));
                }
                v
            }
            _ => vec![],
        }
    }

    /// The `goalmine.errors` class, the stable kind slug and the message.
    fn parts(&self) -> (&'static str, &'static str, String) {
        match self {
            Error::Param(e) => ("ParamError", e.kind(), e.to_string()),
            Error::Engine(e) => ("EngineError", e.kind(), e.to_string()),
            Error::Log(e) if e.kind() == "io" => ("LogFileError", e.kind(), e.to_string()),
            Error::Log(e) => ("LogError", e.kind(), e.to_string()),
            Error::Choice { arg, found, expected } => (
                "ParamError",
                "invalid_choice",
                format!("{arg}: `{found}` is not one of {}", expected.join(", ")),
            ),
            Error::UnknownName { arg, what, found, expected } => (
                "ParamError",
                "invalid_choice",
                format!("{arg}: unknown {what} `{found}`; expected one of {}", expected.join(", ")),
            ),
            Error::Match(e @ MatchError::Log { .. }) => ("LogFileError", e.kind(), e.to_string()),
            Error::Match(e @ (MatchError::Panicked { .. } | MatchError::Cancelled { .. })) => ("EngineError", e.kind(), e.to_string()),
            Error::Match(e) => ("ParamError", e.kind(), e.to_string()),
            Error::Replay(e @ ReplayError::UnknownParameter { .. }) => ("ParamError", e.kind(), e.to_string()),
            Error::Replay(e @ ReplayError::Cancelled) => ("EngineError", e.kind(), e.to_string()),
            Error::Replay(e) => ("LogError", e.kind(), e.to_string()),
            Error::Client(e @ ClientError::Options(_)) => ("ParamError", e.kind(), e.to_string()),
            Error::Client(e) => ("NetError", e.kind(), e.to_string()),
            Error::Serve(e @ ServeError::Log { .. }) => ("LogFileError", e.kind(), e.to_string()),
            Error::Serve(e) => ("EngineError", e.kind(), e.to_string()),
        }
    }
}

static PARAM_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static ENGINE_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static LOG_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static LOG_FILE_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static NET_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();

fn class<'py>(py: Python<'py>, name: &'static str) -> PyResult<&'py Bound<'py, PyType>> {
    let cell = match name {
        "ParamError" => &PARAM_ERROR,
        "LogError" => &LOG_ERROR,
        "LogFileError" => &LOG_FILE_ERROR,
        "NetError" => &NET_ERROR,
        _ => &ENGINE_ERROR,
    };
    cell.import(py, "goalmine.errors", name)
}

impl From<Error> for PyErr {
    fn from(err: Error) -> PyErr {
        let (name, kind, message) = err.parts();
        let loc = err.loc();
        Python::attach(|py| {
            let build = || -> PyResult<PyErr> {
                let kwargs = PyDict::new(py);
                kwargs.set_item("kind", kind)?;
                let path = match &err {
                    Error::Log(e) => e.location().path.clone(),
                    _ => None,
                };
                let mut items: Vec<Bound<'_, PyAny>> = vec![];
                if let Some(p) = path {
                    items.push(p.into_pyobject(py)?.into_any());
                }
                for (_, v) in &loc {
                    items.push(v.into_pyobject(py)?.into_any());
                }
                kwargs.set_item("loc", pyo3::types::PyTuple::new(py, items)?)?;
                let value = class(py, name)?.call((message.as_str(),), Some(&kwargs))?;
                Ok(PyErr::from_value(value))
            };
            build().unwrap_or_else(|e| PyRuntimeError::new_err(format!("{kind}: {message} (goalmine.errors: {e})")))
        })
    }
}
