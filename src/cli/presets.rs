//! `tumble presets`: the embedded presets and what they are.

use super::{CliError, emit};
use tumble_core::preset::{EMBEDDED, parse};

pub fn list() -> Result<(), CliError> {
    let mut out = String::new();
    for (name, text) in EMBEDDED {
        let description = parse(text, name).map(|p| p.description).unwrap_or_default();
        out.push_str(&format!("{name:<14}{description}\n"));
    }
    emit(&out, None, false)
}
