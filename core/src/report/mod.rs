//! What people and scripts read of a run: names of choices, the summary table and its cells,
//! JSON, the time series as CSV, and files written whole or not at all. Both front ends print
//! through here, so the CLI and the explorer say the same thing in the same words.

pub mod cells;
mod csv;
mod extreme;
pub mod file;
pub mod map;
mod quote;
mod table;

pub use crate::preset::fields::choice_name as name;
pub use csv::{CSV_HEADER, time_series_csv};
pub use extreme::{extreme_inputs, run_failure};
pub use file::{WriteError, write_atomically};
pub use quote::{MAX_QUOTED, one_line, quote};
pub use table::{display_width, model_label, summary_table};

/// `value` as pretty JSON with a final newline.
pub fn json<T: serde::Serialize>(value: &T) -> String {
    let mut s = serde_json::to_string_pretty(value).unwrap_or_default();
    s.push('\n');
    s
}
