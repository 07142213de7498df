//! Presets: TOML ⇄ [`Inputs`], the shipped presets, `--set` overrides and validation.

mod error;
pub mod fields;
pub mod sections;

pub use error::InputError;
pub use fields::{FIELDS, Field, validate};

use crate::model::Inputs;
use std::path::Path;

/// The shipped presets, compiled in so they work from any folder.
pub const EMBEDDED: &[(&str, &str)] = &[
    (
        "ariane5-frm",
        include_str!("../../../presets/ariane5-frm.toml"),
    ),
    (
        "ariane5-om",
        include_str!("../../../presets/ariane5-om.toml"),
    ),
];

pub const DEFAULT_PRESET: &str = "ariane5-frm";

/// Parses and validates a preset; `source_name` names it in error messages. Its
/// `[dispersion]` tables, which only dispersion runs read, are left aside.
pub fn parse(text: &str, source_name: &str) -> Result<Inputs, InputError> {
    let (text, _) = sections::split_dispersion(text);
    let text = text.as_str();
    let inputs: Inputs = toml::from_str(text).map_err(|e| {
        let line = e.span().map_or(1, |s| line_of(text, s.start));
        let source = text
            .lines()
            .nth(line - 1)
            .map(str::trim)
            .unwrap_or_default();
        InputError::Toml {
            source_name: source_name.to_string(),
            line,
            message: format!("{} (in `{source}`)", e.message().trim_end()),
        }
    })?;
    validate(&inputs)?;
    Ok(inputs)
}

fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// An embedded preset by name, or a preset file by path.
pub fn load(name_or_path: &str) -> Result<Inputs, InputError> {
    parse(&load_text(name_or_path)?, name_or_path)
}

/// The text of an embedded preset by name, or of a preset file by path.
pub fn load_text(name_or_path: &str) -> Result<String, InputError> {
    if let Some((_, text)) = EMBEDDED.iter().find(|(name, _)| *name == name_or_path) {
        return Ok(text.to_string());
    }
    let path = Path::new(name_or_path);
    if path.exists() || name_or_path.ends_with(".toml") || name_or_path.contains('/') {
        return std::fs::read_to_string(path).map_err(|e| InputError::Unreadable {
            path: name_or_path.to_string(),
            reason: e.to_string(),
        });
    }
    Err(InputError::UnknownPreset {
        name: name_or_path.to_string(),
        available: EMBEDDED
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(", "),
    })
}

/// Applies `KEY=VALUE` overrides in order, validated like the file: all of them or, on the
/// first error, none.
pub fn apply_overrides(inputs: &mut Inputs, assignments: &[String]) -> Result<(), InputError> {
    let mut next = inputs.clone();
    for arg in assignments {
        let (key, value) = arg
            .split_once('=')
            .ok_or_else(|| InputError::BadAssignment { arg: arg.clone() })?;
        fields::set(&mut next, key.trim(), value)?;
    }
    validate(&next)?;
    *inputs = next;
    Ok(())
}

pub fn to_toml(inputs: &Inputs) -> String {
    toml::to_string(inputs).unwrap_or_default()
}
