//! Presets: TOML ⇄ [`Inputs`], the shipped presets, `--set` overrides and validation.

mod error;
pub mod fields;
mod read;
mod rules;
pub mod sections;

pub use error::InputError;
pub use fields::{FIELDS, Field, validate};
pub use read::{MAX_PRESET_BYTES, read_preset};

use crate::model::Inputs;
use crate::model::table::Table;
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
    (
        "ariane5-frm-planar",
        include_str!("../../../presets/ariane5-frm-planar.toml"),
    ),
    (
        "light-debris-65km",
        include_str!("../../../presets/light-debris-65km.toml"),
    ),
];

pub const DEFAULT_PRESET: &str = "ariane5-frm";

/// Parses and validates a preset; `source_name` names it in error messages. A coefficient
/// table is read relative to the working folder.
pub fn parse(text: &str, source_name: &str) -> Result<Inputs, InputError> {
    parse_in(text, source_name, Path::new("."))
}

/// [`parse`], with a coefficient table read relative to `dir` (the preset file's folder). Its
/// `[dispersion]` tables, which only dispersion runs read, are left aside.
pub fn parse_in(text: &str, source_name: &str, dir: &Path) -> Result<Inputs, InputError> {
    let (text, _) = sections::split_dispersion(text);
    let text = text.as_str();
    let mut inputs: Inputs = toml::from_str(text).map_err(|e| {
        let line = e.span().map_or(1, |s| line_of(text, s.start));
        let source = text
            .lines()
            .nth(line - 1)
            .map(str::trim)
            .unwrap_or_default();
        InputError::Toml {
            source_name: source_name.to_string(),
            line,
            message: format!(
                "{} (in `{}`)",
                e.message().trim_end(),
                crate::report::quote(source)
            ),
        }
    })?;
    attach_table(&mut inputs, dir)?;
    validate(&inputs)?;
    Ok(inputs)
}

/// Reads `aero.table` (relative to `dir`) into the inputs when the model uses it; a bad file
/// is refused with its file, line and rule.
pub fn attach_table(inputs: &mut Inputs, dir: &Path) -> Result<(), InputError> {
    let aero = &mut inputs.aero;
    if aero.model != crate::model::aero::AeroKind::Table || aero.table.is_empty() {
        aero.table_data = None;
        return Ok(());
    }
    let path = dir.join(&aero.table);
    let shown = path.display().to_string();
    let text = std::fs::read_to_string(&path).map_err(|e| InputError::Unreadable {
        path: shown.clone(),
        reason: e.to_string(),
    })?;
    let table = Table::parse(&text, &shown).map_err(|e| InputError::Table {
        key: "aero.table".into(),
        message: e.to_string(),
    })?;
    aero.table_data = Some(std::sync::Arc::new(table));
    Ok(())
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
    let text = load_text(name_or_path)?;
    if EMBEDDED.iter().any(|(name, _)| *name == name_or_path) {
        return parse(&text, name_or_path);
    }
    let dir = Path::new(name_or_path).parent().unwrap_or(Path::new("."));
    parse_in(&text, name_or_path, dir)
}

/// The text of an embedded preset by name, or of a preset file by path.
pub fn load_text(name_or_path: &str) -> Result<String, InputError> {
    if let Some((_, text)) = EMBEDDED.iter().find(|(name, _)| *name == name_or_path) {
        return Ok(text.to_string());
    }
    let path = Path::new(name_or_path);
    if path.exists() || name_or_path.ends_with(".toml") || name_or_path.contains('/') {
        return read_preset(path, name_or_path);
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
    // A table named on the command line is read relative to the working folder.
    let (was, now) = (&inputs.aero, &next.aero);
    if (was.table.as_str(), was.model) != (now.table.as_str(), now.model) {
        attach_table(&mut next, Path::new("."))?;
    }
    validate(&next)?;
    *inputs = next;
    Ok(())
}

pub fn to_toml(inputs: &Inputs) -> String {
    toml::to_string(inputs).unwrap_or_default()
}
