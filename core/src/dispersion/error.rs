//! Why a dispersion run cannot start, or a merge cannot combine its blocks: each message names
//! the key, the flag or the file.

use crate::preset::InputError;
use crate::sweep::SweepError;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DispersionError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error("{0}")]
    NotNumeric(String),
    #[error("{key}: {message}")]
    Bad { key: String, message: String },
    #[error("{what}: {message}")]
    Syntax { what: String, message: String },
    #[error(
        "{key}: a draw is kept with probability {acceptance:.3e}, below 1e-3, inside its \
         min/max and the key's rule ({rule}); widen the distribution or the truncation"
    )]
    Refused {
        key: String,
        acceptance: f64,
        rule: String,
    },
    #[error(
        "nothing to disperse: add a [dispersion.inputs] table to the preset or, e.g., \
         --disperse 'initial.speed_m_s={{ dist = \"normal\", sigma = 10 }}'"
    )]
    Nothing,
    #[error("{0}")]
    Usage(String),
    #[error("{path}: {message}")]
    File { path: String, message: String },
    #[error("the dispersion run was cancelled")]
    Cancelled,
}

impl DispersionError {
    pub fn from_sweep(e: SweepError) -> Self {
        match e {
            SweepError::Input(e) => DispersionError::Input(e),
            other => DispersionError::NotNumeric(other.to_string()),
        }
    }
}
