//! The engine's typed errors as one Python exception, `EngineError(kind,
//! parameter, message)`, which the Python package raises again as
//! `amdm.InputError`, `amdm.LimitExceeded`, `amdm.Cancelled`, ... The
//! parameter is named as the Python functions' arguments name it.

use amdm::error::{AmdmError, Parameter};
use pyo3::PyErr;
use pyo3::create_exception;
use pyo3::exceptions::PyException;

create_exception!(
    _amdm,
    EngineError,
    PyException,
    "An error of the engine: args are (kind, parameter or None, message)."
);

/// The argument of the Python functions that gives `p` (the paper's name
/// for a parameter no argument gives).
pub(crate) fn argument(p: Parameter) -> String {
    use Parameter::*;
    match p {
        Alpha => "alpha",
        Beta => "beta",
        Taper => "taper",
        ThrustModel => "model",
        LoadLaw => "load",
        ThrustStation => "thrust_at",
        Thrust => "thrust",
        ThrustLoad => "thrust_pl2",
        ThrustNewtons => "thrust_newtons",
        ThrustFrom => "thrust_from",
        ThrustTo => "thrust_to",
        MaxThrust => "max_thrust",
        Steps => "steps",
        Margins => "margins",
        EndCondition | Left => "left",
        Right => "right",
        Beam => "beam",
        Modes => "modes",
        Mode => "mode",
        Digits => "digits",
        Terms => "terms",
        MaxTerms => "max_terms",
        Samples => "samples",
        Station => "extra_stations",
        Stations => "stations",
        Normalisation => "normalise",
        other => return other.to_string(),
    }
    .to_string()
}

/// The kind of an error: what the Python package raises for it.
fn kind(e: &AmdmError) -> &'static str {
    match e {
        AmdmError::Invalid { .. }
        | AmdmError::Description {
            limit_exceeded: false, ..
        } => "input",
        AmdmError::LimitExceeded { .. }
        | AmdmError::Description {
            limit_exceeded: true, ..
        } => "limit",
        AmdmError::OrderOutOfReach { .. } | AmdmError::RootsNotFound { .. } => "limit",
        AmdmError::Cancelled | AmdmError::DeadlinePassed { .. } => "cancelled",
        AmdmError::ProofNotReached { .. } => "proof",
        _ => "engine",
    }
}

/// `e` as the Python exception, its parameter and sentence in the names of
/// the Python arguments.
pub(crate) fn to_py(e: &AmdmError) -> PyErr {
    let parameter = match e {
        AmdmError::Description { location, .. } => Some(format!("beam ({location})")),
        _ => e.parameter().map(argument),
    };
    let message = e.message().render(&argument);
    EngineError::new_err((kind(e), parameter, message))
}

/// `e` as [`to_py`] makes it, but naming the Python argument `parameter`
/// (an engine parameter that is part of one argument, as the steps of
/// `flight`'s `between`).
pub(crate) fn to_py_as(e: &AmdmError, parameter: &str) -> PyErr {
    let message = format!(
        "{}: {}",
        argument(e.parameter().unwrap_or(Parameter::Beam)),
        e.message().render(&argument)
    );
    EngineError::new_err((kind(e), Some(parameter.to_string()), message))
}

/// A bad argument the engine never sees (a word of the Python API).
pub(crate) fn input(parameter: &str, message: impl Into<String>) -> PyErr {
    EngineError::new_err(("input", Some(parameter.to_string()), message.into()))
}

/// A panic inside the engine, as an exception (never across the boundary).
pub(crate) fn panic(message: String) -> PyErr {
    EngineError::new_err((
        "internal",
        None::<String>,
        format!("internal error in the engine: {message}"),
    ))
}
