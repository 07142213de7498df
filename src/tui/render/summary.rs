//! The summary pane: fall mode and its metrics, impact, solver cost, one column per run.

use super::look::Look;
use crate::tui::app::{App, short_source};
use crate::tui::values::{compact, range};
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span, Text};
use ratatui::widgets::{Block, Cell, Paragraph, Row, Table, Wrap};
use std::time::Duration;
use tumble_core::report::cells::opt;
use tumble_core::sim::Run;
use tumble_core::sim::summary::Impact;

/// Most important first: a short pane shows the top rows. Units go in the labels so that
/// two runs fit side by side.
const LABELS: [&str; 13] = [
    "fall mode",
    "impact t (s)",
    "impact X (m)",
    "period (s)",
    "centre±ampl (deg)",
    "α̇ range (deg/s)",
    "max |α̈| (deg/s²)",
    "impact V_w (m/s)",
    "impact γ_w (deg)",
    "steps (rejected)",
    "RHS evaluations",
    "small-angle case",
    "ε̄ small-angle",
];
const LABEL_WIDTH: u16 = 18;
/// Room for the widest value (`0.014…0.119`, `FRM->OM 123s`).
const VALUE_WIDTH: u16 = 13;
const FAILURE_LINES: u16 = 2;

/// Lines the pane would like inside its border.
pub fn wanted_lines(app: &App) -> u16 {
    let header = match (column_count(app), app.pinned.is_some()) {
        (_, true) => 2,
        (n, false) => (n > 1) as u16,
    };
    let failure = if app.failure.is_some() {
        FAILURE_LINES
    } else {
        0
    };
    LABELS.len() as u16 + header + failure
}

/// Columns the pane needs inside its border for the labels and one run.
pub const ONE_RUN_COLUMNS: u16 = LABEL_WIDTH + VALUE_WIDTH + 1;

/// Columns the pane would like inside its border: labels plus one column per run.
pub fn wanted_columns(app: &App) -> u16 {
    LABEL_WIDTH + column_count(app).max(1) as u16 * (VALUE_WIDTH + 1)
}

/// The runs shown, and the pinned one.
fn column_count(app: &App) -> usize {
    app.shown.as_ref().map_or(0, |s| s.runs.len()) + app.pinned.is_some() as usize
}

fn values(run: &Run) -> [String; LABELS.len()] {
    let s = &run.summary;
    let m = &s.mode;
    let mode = match m.transition_time_s {
        Some(t) => format!("{} {t:.0}s", m.kind.label()),
        None => m.kind.label().to_string(),
    };
    let oscillating = m.kind.ends_oscillating();
    let impact = |f: fn(&Impact) -> String| s.impact.as_ref().map_or("–".into(), f);
    [
        mode,
        s.impact
            .as_ref()
            .map_or("none in run".into(), |i| format!("{:.2}", i.time_s)),
        impact(|i| format!("{:.0}", i.x_m)),
        if oscillating {
            opt(m.period_s, 1)
        } else {
            "–".into()
        },
        match (oscillating, m.centre_deg, m.amplitude_deg) {
            (true, Some(c), Some(a)) => format!("{c:.1}±{a:.1}"),
            _ => "–".into(),
        },
        match (m.alpha_rate_min_rad_s, m.alpha_rate_max_rad_s) {
            (Some(lo), Some(hi)) => range(lo.to_degrees(), hi.to_degrees(), "…"),
            _ => "–".into(),
        },
        compact(s.alpha_acc_max_rad_s2.to_degrees()),
        impact(|i| format!("{:.1}", i.speed_m_s)),
        impact(|i| format!("{:.1}", i.flight_path_deg)),
        format!("{} ({})", s.stats.steps_accepted, s.stats.steps_rejected),
        s.stats.rhs_evals.to_string(),
        tumble_core::report::name(&s.analytic.case),
        s.analytic.epsilon_bar.map_or_else(|| "∞".into(), compact),
    ]
}

/// A label as it fits [`LABEL_WIDTH`]: ASCII spells α̇ as `alpha'`, too long for the
/// column, so its labels say what the symbols mean instead.
fn shown_label(label: &str, look: Look) -> String {
    let ascii = match label {
        "centre±ampl (deg)" => "centre+-amp (deg)",
        "α̇ range (deg/s)" => "rate range (deg/s)",
        "max |α̈| (deg/s²)" => "max |acc| (deg/s2)",
        "impact γ_w (deg)" => "impact gam_w (deg)",
        other => other,
    };
    if look.ascii {
        look.t(ascii).into_owned()
    } else {
        look.t(label).into_owned()
    }
}

/// A value in [`VALUE_WIDTH`]: in ASCII a range's `…` is `..`, not `...`.
fn shown_value(value: &str, look: Look) -> String {
    if look.ascii {
        look.t(&value.replace('…', "..")).into_owned()
    } else {
        look.t(value).into_owned()
    }
}

fn millis(d: Duration) -> String {
    format!("{:.2} ms", d.as_secs_f64() * 1e3)
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    let title = match (&app.shown, app.solving, &app.failure) {
        (_, true, _) => Span::styled(
            format!(" Summary · {} ", look.t("⟳ solving…")),
            Style::default()
                .fg(Color::Yellow)
                .add_modifier(Modifier::BOLD),
        ),
        (_, false, Some(_)) => Span::styled(
            " Summary · last good run ",
            Style::default().fg(Color::Red).add_modifier(Modifier::BOLD),
        ),
        (Some(shown), false, None) => Span::styled(
            format!(" Summary · solved in {} ", millis(shown.elapsed)),
            look.title(),
        ),
        (None, false, None) => Span::styled(" Summary ", look.title()),
    };
    let title = Span::styled(look.t(&title.content).into_owned(), title.style);
    let block = Block::bordered().title(title);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let failure_height = if app.failure.is_some() {
        FAILURE_LINES.min(inner.height)
    } else {
        0
    };
    let [failure_area, table_area] =
        Layout::vertical([Constraint::Length(failure_height), Constraint::Fill(1)]).areas(inner);
    if let Some(message) = &app.failure {
        let text = Line::from(vec![
            Span::styled(
                look.t("✗ run failed (? shows why in full): ").into_owned(),
                Style::default().fg(Color::Red).add_modifier(Modifier::BOLD),
            ),
            Span::styled(
                look.t(message).into_owned(),
                Style::default().fg(Color::Red),
            ),
        ]);
        frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: true }), failure_area);
    }
    let Some(shown) = &app.shown else {
        return;
    };
    let dim = app.failure.is_some();
    let many = shown.runs.len() > 1;
    let value_style = |i: usize| {
        if dim {
            look.dim()
        } else if many {
            look.series(i)
        } else {
            Style::default()
        }
    };
    // (header, values, style): the runs shown, then the pinned run, dimmed.
    let mut columns: Vec<(String, [String; LABELS.len()], Style)> = shown
        .runs
        .iter()
        .enumerate()
        .map(|(i, (variant, r))| {
            let name = if many {
                shown.overlay.label(*variant)
            } else {
                short_source(&app.source)
            };
            (name, values(r), value_style(i))
        })
        .collect();
    if let Some(p) = &app.pinned {
        columns.push((p.label.clone(), values(&p.run), look.dim()));
    }
    let pinned_column = app.pinned.as_ref().map(|_| columns.len() - 1);
    // Several columns each get a header naming their run, even when some are left out.
    let named = columns.len() > 1;
    // Only whole columns: those that do not fit are left out, last first, and counted on
    // the bottom border.
    let column_width = |(i, (name, col, _)): (usize, &(String, [String; LABELS.len()], Style))| {
        let note = if Some(i) == pinned_column {
            "pinned (o)"
        } else {
            "now"
        };
        col.iter()
            .map(|v| shown_value(v, look))
            .chain([look.t(name).into_owned(), note.to_string()])
            .map(|t| t.chars().count() as u16)
            .max()
            .unwrap_or(0)
    };
    let needed: Vec<u16> = columns.iter().enumerate().map(column_width).collect();
    let room = table_area.width.saturating_sub(LABEL_WIDTH);
    let mut fitting = 0;
    let mut used = 0;
    for w in &needed {
        if used + 1 + w > room && fitting > 0 {
            break;
        }
        used += 1 + w;
        fitting += 1;
    }
    let hidden_columns = columns.len() - fitting;
    columns.truncate(fitting);
    if hidden_columns > 0 {
        let s = if hidden_columns == 1 { "" } else { "s" };
        let note = format!(" +{hidden_columns} column{s}: a wider window ");
        // On the bottom border, short of its right corner.
        let bottom = Rect {
            y: area.y + area.height.saturating_sub(1),
            height: 1,
            width: area.width.saturating_sub(1),
            ..area
        };
        let note = Line::styled(
            look.t(&note).into_owned(),
            Style::default().fg(Color::Yellow),
        );
        frame.render_widget(note.right_aligned(), bottom);
    }
    let widest = needed.iter().take(fitting).copied().max().unwrap_or(0);
    let even = fitting as u16 * (widest + 1) <= room;
    // A short pane shows the rows from where `<` `>` scrolled it and says which they are.
    let header_lines = match (named, app.pinned.is_some()) {
        (false, _) => 0,
        (true, pinned) => 1 + pinned as u16,
    };
    let room = usize::from(table_area.height.saturating_sub(header_lines));
    let shown_rows = if room < LABELS.len() {
        room.saturating_sub(1)
    } else {
        LABELS.len()
    };
    let limit = LABELS.len() - shown_rows;
    app.summary_scroll_limit.set(limit as u16);
    let first = usize::from(app.summary_scroll).min(limit);
    let rows: Vec<Row> = LABELS
        .iter()
        .enumerate()
        .skip(first)
        .take(shown_rows)
        .map(|(r, label)| {
            let mut cells = vec![Span::styled(shown_label(label, look), look.dim())];
            for (_, col, style) in &columns {
                cells.push(Span::styled(shown_value(&col[r], look), *style));
            }
            Row::new(cells)
        })
        .collect();
    let table_area = if shown_rows < LABELS.len() && room > 0 {
        let note = if shown_rows == 0 {
            format!("{} rows: a taller window", LABELS.len())
        } else {
            format!(
                "… rows {}–{} of {} · < > scroll",
                first + 1,
                first + shown_rows,
                LABELS.len()
            )
        };
        let [table, bottom] =
            Layout::vertical([Constraint::Fill(1), Constraint::Length(1)]).areas(table_area);
        frame.render_widget(
            Paragraph::new(Span::styled(
                look.t(&note).into_owned(),
                Style::default().fg(Color::Yellow),
            )),
            bottom,
        );
        table
    } else {
        table_area
    };
    // Evenly spread where the widest fits every share, else each as wide as it needs.
    let mut widths = vec![Constraint::Length(LABEL_WIDTH)];
    widths.extend(needed.iter().take(fitting).map(|&w| {
        if even {
            Constraint::Fill(1)
        } else {
            Constraint::Length(w)
        }
    }));
    let mut table = Table::new(rows, widths).column_spacing(1);
    if named {
        // With a pin, a second line says which column is which.
        let pinned = app.pinned.is_some();
        let mut header = vec![Cell::from("")];
        for (i, (name, _, style)) in columns.iter().enumerate() {
            let mut lines = vec![Line::styled(
                look.t(name).into_owned(),
                style.add_modifier(Modifier::BOLD),
            )];
            if pinned {
                let note = if Some(i) == pinned_column {
                    "pinned (o)"
                } else {
                    "now"
                };
                lines.push(Line::styled(note, *style));
            }
            header.push(Cell::from(Text::from(lines)));
        }
        table = table.header(Row::new(header).height(1 + pinned as u16));
    }
    frame.render_widget(table, table_area);
}
