//! Per-sample records: one row per sample, in sample order, as Parquet (with the run's
//! metadata), CSV or JSON lines, chosen by the file's extension. Columns: `sample`, one per
//! dispersed key, then [`OUTCOME_COLUMNS`].

mod csv;
mod jsonl;
pub mod meta;
pub mod parquet;

pub use meta::Meta;

use super::outcome::Outcome;
use crate::sim::mode::ModeKind;
use std::path::Path;

/// The columns after `sample` and the dispersed keys.
pub const OUTCOME_COLUMNS: [&str; 10] = [
    "mode",
    "transition_time_s",
    "impact_time_s",
    "impact_x_m",
    "impact_speed_m_s",
    "impact_flight_path_deg",
    "impact_energy_j",
    "tumbled_before_impact",
    "alpha_acc_max_rad_s2",
    "error",
];

/// One field of a record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cell<'a> {
    Index(u64),
    Number(Option<f64>),
    Text(Option<&'a str>),
    Flag(Option<bool>),
}

/// The fields of one record, in column order.
pub fn cells(o: &Outcome) -> Vec<Cell<'_>> {
    let mut out = Vec::with_capacity(1 + o.drawn.len() + OUTCOME_COLUMNS.len());
    out.push(Cell::Index(o.sample));
    out.extend(o.drawn.iter().map(|&v| Cell::Number(v)));
    out.extend([
        Cell::Text(o.mode.map(ModeKind::label)),
        Cell::Number(o.transition_time_s),
        Cell::Number(o.impact_time_s),
        Cell::Number(o.impact_x_m),
        Cell::Number(o.impact_speed_m_s),
        Cell::Number(o.impact_flight_path_deg),
        Cell::Number(o.impact_energy_j),
        Cell::Flag(o.tumbled_before_impact),
        Cell::Number(o.alpha_acc_max_rad_s2),
        Cell::Text(o.error.as_deref()),
    ]);
    out
}

/// Every column name for these dispersed keys.
pub fn column_names(keys: &[String]) -> Vec<String> {
    std::iter::once("sample".to_string())
        .chain(keys.iter().cloned())
        .chain(OUTCOME_COLUMNS.iter().map(|s| s.to_string()))
        .collect()
}

/// The mode named by its label.
pub fn mode_from_label(label: &str) -> Option<ModeKind> {
    super::summary::KINDS
        .into_iter()
        .find(|k| k.label() == label)
}

/// The record formats, by extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Parquet,
    Csv,
    JsonLines,
}

impl Format {
    pub fn of(path: &Path) -> Option<Self> {
        match path.extension()?.to_str()? {
            "parquet" => Some(Format::Parquet),
            "csv" => Some(Format::Csv),
            "jsonl" => Some(Format::JsonLines),
            _ => None,
        }
    }
}

/// Something records stream into, in sample order.
pub trait RecordWriter {
    fn write(&mut self, batch: &[Outcome]) -> std::io::Result<()>;
    /// Flushes everything to the file.
    fn finish(self: Box<Self>) -> std::io::Result<()>;
}

/// A writer of `format` on a new file at `path`.
pub fn create(
    path: &Path,
    format: Format,
    meta: &Meta,
) -> std::io::Result<Box<dyn RecordWriter + Send>> {
    let file = std::fs::File::create(path)?;
    let buffered = |file| std::io::BufWriter::with_capacity(1 << 20, file);
    Ok(match format {
        Format::Parquet => Box::new(parquet::Writer::new(file, meta)?),
        Format::Csv => Box::new(csv::Writer::new(buffered(file), &meta.keys)?),
        Format::JsonLines => Box::new(jsonl::Writer::new(buffered(file), &meta.keys)),
    })
}
