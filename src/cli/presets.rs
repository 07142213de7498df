//! `tumble presets`: the embedded presets and what they are.

use super::{CliError, emit};
use tumble_core::preset::{EMBEDDED, parse};

pub fn list() -> Result<(), CliError> {
    let width = EMBEDDED
        .iter()
        .map(|(name, _)| name.len())
        .max()
        .unwrap_or(0)
        + 2;
    let mut out = String::new();
    for (name, text) in EMBEDDED {
        let description = parse(text, name).map(|p| p.description).unwrap_or_default();
        out.push_str(&format!("{name:<width$}{description}\n"));
    }
    emit(&out, None, false)
}
