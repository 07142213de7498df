//! Everything that can be wrong with a run's inputs: each message names the key or file.
//! What the user typed is quoted through [`quote`]: escaped and cut, so a message stays one
//! readable line.

use crate::report::quote;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InputError {
    #[error("{key} = {}: {rule}", quote(.value))]
    OutOfRange {
        key: String,
        value: String,
        rule: String,
    },
    #[error("{key} = {}: not a number", quote(.value))]
    NotANumber { key: String, value: String },
    #[error("{key} = {}: must be one of {allowed}", quote(.value))]
    UnknownChoice {
        key: String,
        value: String,
        allowed: String,
    },
    #[error("unknown key `{}`; known keys: {known}", quote(.key))]
    UnknownKey { key: String, known: String },
    #[error("--set {}: expected KEY=VALUE, e.g. --set rocket.mass_kg=5000", quote(.arg))]
    BadAssignment { arg: String },
    #[error("{}:{line}: {message}", quote(.source_name))]
    Toml {
        source_name: String,
        line: usize,
        message: String,
    },
    #[error("{key}: {message}")]
    Table { key: String, message: String },
    #[error("cannot read {}: {reason}", quote(.path))]
    Unreadable { path: String, reason: String },
    #[error("no preset named `{}` (embedded: {available}; or give a path to a .toml file)", quote(.name))]
    UnknownPreset { name: String, available: String },
}
