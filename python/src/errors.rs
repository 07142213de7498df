//! The two exceptions, carrying the one-line message the command line prints after `tumble: `.

use pyo3::PyErr;
use pyo3::create_exception;
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyValueError};
use tumble_core::solver::SolveError;

create_exception!(
    tumble,
    InputError,
    PyValueError,
    "Bad input: an unknown key or preset, a value that breaks its key's rule, a file that \
     does not parse. The message is the command line's, naming the key or file."
);
create_exception!(
    tumble,
    RunError,
    PyRuntimeError,
    "A run that failed: it diverged, or ran out of its step budget. The message says when and \
     why, as the command line does."
);

pub fn input(e: impl ToString) -> PyErr {
    InputError::new_err(e.to_string())
}

/// A failed run as the exception its kind calls for; a cancelled one is the Ctrl-C that
/// cancelled it.
pub fn run(e: tumble_core::RunError) -> PyErr {
    match e {
        tumble_core::RunError::Input(e) => input(e),
        tumble_core::RunError::Solve(SolveError::Cancelled { .. }) => {
            PyKeyboardInterrupt::new_err("")
        }
        e => RunError::new_err(e.to_string()),
    }
}
