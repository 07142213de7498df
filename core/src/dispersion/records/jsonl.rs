//! Records as JSON lines: one object per sample, keys in column order, `null` where a value
//! does not apply.

use super::{Cell, RecordWriter, cells, column_names};
use crate::dispersion::outcome::Outcome;
use std::io::Write;

pub struct Writer<W: Write> {
    out: W,
    /// Each column name as a JSON string followed by a colon.
    names: Vec<String>,
    line: String,
}

impl<W: Write> Writer<W> {
    pub fn new(out: W, keys: &[String]) -> Self {
        let names = column_names(keys)
            .iter()
            .map(|n| format!("{}:", serde_json::Value::String(n.clone())))
            .collect();
        Self {
            out,
            names,
            line: String::new(),
        }
    }
}

impl<W: Write> RecordWriter for Writer<W> {
    fn write(&mut self, batch: &[Outcome]) -> std::io::Result<()> {
        for o in batch {
            self.line.clear();
            self.line.push('{');
            for (i, (cell, name)) in cells(o).into_iter().zip(&self.names).enumerate() {
                if i > 0 {
                    self.line.push(',');
                }
                self.line.push_str(name);
                let value = match cell {
                    Cell::Index(v) => serde_json::Value::from(v),
                    Cell::Number(v) => v.into(),
                    Cell::Text(v) => v.into(),
                    Cell::Flag(v) => v.into(),
                };
                self.line.push_str(&value.to_string());
            }
            self.line.push_str("}\n");
            self.out.write_all(self.line.as_bytes())?;
        }
        Ok(())
    }

    fn finish(mut self: Box<Self>) -> std::io::Result<()> {
        self.out.flush()
    }
}
