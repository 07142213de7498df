//! A finished sweep's rows as a table for people, JSON and CSV for scripts, and a figure.

use super::{CliError, plot};
use serde::Serialize;
use std::fmt::Write;
use tumble_core::RunError;
use tumble_core::model::Inputs;
use tumble_core::model::formulation::Sample;
use tumble_core::preset::Field;
use tumble_core::preset::fields::format_number;
use tumble_core::report::cells;
use tumble_core::report::{display_width, json, name};
use tumble_core::sim::summary::Summary;
use tumble_core::sweep::Case;

pub type Outcome = Result<(Summary, Vec<Sample>), RunError>;

pub struct Rows<'a> {
    field: &'static Field,
    base: &'a Inputs,
    cases: &'a [Case],
    results: Vec<Outcome>,
    /// Whether the sweep runs more than one model, more than one root.
    varies: (bool, bool),
}

#[derive(Serialize)]
struct JsonRow<'a> {
    param: &'a str,
    value: f64,
    model: tumble_core::model::ModelKind,
    /// `null` for a model without a root, as in the summary.
    root: Option<tumble_core::model::Root>,
    summary: Option<&'a Summary>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

pub const CSV_HEADER: &str = "param,value,model,root,mode,period_s,centre_deg,amplitude_deg,\
    alpha_rate_min_rad_s,alpha_rate_max_rad_s,transition_time_s,alpha_acc_max_rad_s2,\
    gamma_min_deg,gamma_max_deg,impact_time_s,impact_x_m,impact_speed_m_s,\
    impact_flight_path_deg,end_time_s,end_x_m,end_altitude_m,error";

/// Lines of cells with every column as wide as its widest cell; numbers line up on the right.
pub fn aligned(rows: &[Vec<String>]) -> String {
    let columns = rows.iter().map(Vec::len).max().unwrap_or(0);
    let widths: Vec<usize> = (0..columns)
        .map(|c| {
            rows.iter()
                .filter_map(|r| r.get(c))
                .map(|s| display_width(s))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for row in rows {
        let line: Vec<String> = row
            .iter()
            .zip(&widths)
            .map(|(cell, &w)| format!("{}{cell}", " ".repeat(w - display_width(cell))))
            .collect();
        let _ = writeln!(out, "{}", line.join("  ").trim_end());
    }
    out
}

fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// A number for a CSV cell; an empty cell where it does not apply.
fn cell(v: Option<f64>) -> String {
    v.map(format_number).unwrap_or_default()
}

impl<'a> Rows<'a> {
    pub fn new(
        field: &'static Field,
        base: &'a Inputs,
        cases: &'a [Case],
        results: Vec<Outcome>,
    ) -> Self {
        let varies = |f: fn(&Case) -> String| cases.windows(2).any(|w| f(&w[0]) != f(&w[1]));
        Self {
            field,
            base,
            cases,
            results,
            varies: (varies(|c| name(&c.model)), varies(|c| name(&c.root))),
        }
    }

    /// The case's model and root, where the sweep runs more than one of them.
    fn settings(&self, case: &Case) -> Vec<String> {
        let (models, roots) = self.varies;
        let mut out = Vec::new();
        if models {
            out.push(name(&case.model));
        }
        if roots {
            out.push(name(&case.root));
        }
        out
    }

    pub fn table(&self) -> String {
        let (models, roots) = self.varies;
        let r = &self.base.run;
        let count = self
            .cases
            .iter()
            .filter(|c| (c.model, c.root) == (self.cases[0].model, self.cases[0].root))
            .count();
        let mut out = format!(
            "{}: {} ({}) over {count} value{}; {}{}{}, rtol {:e}\n\n",
            self.base.name,
            self.field.label,
            self.field.key,
            if count == 1 { "" } else { "s" },
            if models {
                String::new()
            } else {
                format!("model {}, ", name(&r.model))
            },
            if roots {
                String::new()
            } else {
                format!("root {}, ", name(&r.root))
            },
            name(&r.solver),
            r.rtol,
        );
        let unit = if self.field.unit.is_empty() {
            String::new()
        } else {
            format!(" ({})", self.field.unit)
        };
        let mut header = vec![format!("{}{unit}", self.field.key)];
        if models {
            header.push("model".into());
        }
        if roots {
            header.push("root".into());
        }
        header.extend(cells::HEADERS.iter().map(|h| h.to_string()));
        let mut lines = vec![header];
        let mut failures = String::new();
        for (case, result) in self.cases.iter().zip(&self.results) {
            let mut line = vec![format_number(case.value)];
            line.extend(self.settings(case));
            match result {
                Ok((s, _)) => line.extend(cells::cells(s)),
                Err(e) => {
                    let _ = writeln!(failures, "  {}: {e}", line.join(", "));
                    line.push("failed".into());
                }
            }
            lines.push(line);
        }
        out.push_str(&aligned(&lines));
        if !failures.is_empty() {
            let _ = write!(out, "\nfailed runs ({}):\n{failures}", self.field.key);
        }
        out
    }

    pub fn json(&self) -> String {
        let rows: Vec<JsonRow> = self
            .cases
            .iter()
            .zip(&self.results)
            .map(|(case, result)| JsonRow {
                param: self.field.key,
                value: case.value,
                model: case.model,
                root: case.reported_root(),
                summary: result.as_ref().ok().map(|(s, _)| s),
                error: result.as_ref().err().map(ToString::to_string),
            })
            .collect();
        json(&rows)
    }

    pub fn csv(&self) -> String {
        let mut out = format!("{CSV_HEADER}\n");
        for (case, result) in self.cases.iter().zip(&self.results) {
            let head = format!(
                "{},{},{},{}",
                self.field.key,
                format_number(case.value),
                name(&case.model),
                case.reported_root().map(|r| name(&r)).unwrap_or_default()
            );
            let _ = match result {
                Ok((s, _)) => {
                    let m = &s.mode;
                    let i = s.impact.as_ref();
                    writeln!(
                        out,
                        "{head},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},",
                        m.kind.label(),
                        cell(m.period_s),
                        cell(m.centre_deg),
                        cell(m.amplitude_deg),
                        cell(m.alpha_rate_min_rad_s),
                        cell(m.alpha_rate_max_rad_s),
                        cell(m.transition_time_s),
                        format_number(s.alpha_acc_max_rad_s2),
                        format_number(s.gamma_min_deg),
                        format_number(s.gamma_max_deg),
                        cell(i.map(|i| i.time_s)),
                        cell(i.map(|i| i.x_m)),
                        cell(i.map(|i| i.speed_m_s)),
                        cell(i.map(|i| i.flight_path_deg)),
                        format_number(s.end.time_s),
                        format_number(s.end.x_m),
                        format_number(s.end.altitude_m),
                    )
                }
                // Seventeen empty summary fields, then the error in the last column.
                Err(e) => writeln!(out, "{head}{}{}", ",".repeat(18), csv_field(&e.to_string())),
            };
        }
        out
    }

    /// Every successful run's curves, labelled by the swept value (and root, model if they vary).
    pub fn figure(&self) -> plot::Curves<'_> {
        let symbol = self
            .field
            .label
            .rsplit(' ')
            .next()
            .unwrap_or(self.field.key);
        let curves = self
            .cases
            .iter()
            .zip(&self.results)
            .filter_map(|(case, result)| {
                let (_, samples) = result.as_ref().ok()?;
                let mut label = format!(
                    "{symbol} = {} {}",
                    format_number(case.value),
                    self.field.unit
                );
                for setting in self.settings(case) {
                    label.push_str(&format!(", {setting}"));
                }
                Some(plot::Curve { label, samples })
            })
            .collect();
        plot::Curves {
            title: format!("{}: {} swept", self.base.name, self.field.label),
            curves,
        }
    }

    /// Exit status 1 when any run failed, naming the first.
    pub fn failure(&self) -> Result<(), CliError> {
        let failed: Vec<_> = self
            .cases
            .iter()
            .zip(&self.results)
            .filter_map(|(c, r)| r.as_ref().err().map(|e| (c, e)))
            .collect();
        let Some((case, e)) = failed.first() else {
            return Ok(());
        };
        Err(CliError::Failed(format!(
            "{} of {} runs failed; the first, {} = {} (model {}, root {}): {}",
            failed.len(),
            self.cases.len(),
            self.field.key,
            format_number(case.value),
            name(&case.model),
            name(&case.root),
            tumble_core::report::run_failure(e, &case.inputs),
        )))
    }
}
