//! Everything that can be wrong with a run's inputs: each message names the key or file.

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InputError {
    #[error("{key} = {value}: {rule}")]
    OutOfRange {
        key: String,
        value: String,
        rule: String,
    },
    #[error("{key} = {value}: not a number")]
    NotANumber { key: String, value: String },
    #[error("{key} = {value}: must be one of {allowed}")]
    UnknownChoice {
        key: String,
        value: String,
        allowed: String,
    },
    #[error("unknown key `{key}`; known keys: {known}")]
    UnknownKey { key: String, known: String },
    #[error("--set {arg}: expected KEY=VALUE, e.g. --set rocket.mass_kg=5000")]
    BadAssignment { arg: String },
    #[error("{source_name}:{line}: {message}")]
    Toml {
        source_name: String,
        line: usize,
        message: String,
    },
    #[error("{key}: {message}")]
    Table { key: String, message: String },
    #[error("cannot read {path}: {reason}")]
    Unreadable { path: String, reason: String },
    #[error("no preset named `{name}` (embedded: {available}; or give a path to a .toml file)")]
    UnknownPreset { name: String, available: String },
}
