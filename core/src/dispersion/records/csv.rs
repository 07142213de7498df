//! Records as CSV: a header of column names, an empty field where a value does not apply.

use super::{Cell, RecordWriter, cells, column_names};
use crate::dispersion::outcome::Outcome;
use std::io::Write;

pub struct Writer<W: Write> {
    out: W,
    line: String,
}

/// A text field, quoted where it holds a comma, a quote or a line break.
fn text(s: &str, line: &mut String) {
    if s.contains([',', '"', '\n', '\r']) {
        line.push('"');
        line.push_str(&s.replace('"', "\"\""));
        line.push('"');
    } else {
        line.push_str(s);
    }
}

impl<W: Write> Writer<W> {
    pub fn new(mut out: W, keys: &[String]) -> std::io::Result<Self> {
        let mut line = String::new();
        for (i, name) in column_names(keys).iter().enumerate() {
            if i > 0 {
                line.push(',');
            }
            text(name, &mut line);
        }
        line.push('\n');
        out.write_all(line.as_bytes())?;
        Ok(Self { out, line })
    }
}

impl<W: Write> RecordWriter for Writer<W> {
    fn write(&mut self, batch: &[Outcome]) -> std::io::Result<()> {
        use std::fmt::Write as _;
        for o in batch {
            self.line.clear();
            for (i, cell) in cells(o).into_iter().enumerate() {
                if i > 0 {
                    self.line.push(',');
                }
                match cell {
                    Cell::Index(v) => {
                        let _ = write!(self.line, "{v}");
                    }
                    Cell::Number(Some(v)) if v.is_finite() => {
                        let _ = write!(self.line, "{v}");
                    }
                    Cell::Text(Some(s)) => text(s, &mut self.line),
                    Cell::Flag(Some(b)) => {
                        let _ = write!(self.line, "{b}");
                    }
                    _ => {}
                }
            }
            self.line.push('\n');
            self.out.write_all(self.line.as_bytes())?;
        }
        Ok(())
    }

    fn finish(mut self: Box<Self>) -> std::io::Result<()> {
        self.out.flush()
    }
}
