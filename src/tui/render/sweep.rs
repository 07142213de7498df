//! The sweep view (`w`): one row per value with its fall mode and metrics, and the α(t) and
//! trajectory curves of every row overlaid in the row's colour, the selected one on top.

use super::charts::above_ground;
use super::layout;
use super::look::{IMPACT, Look, SELECTED};
use super::plot::{self, Axes, Series};
use crate::tui::app::App;
use crate::tui::sweep::SweepView;
use crate::tui::values::{compact, range};
use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span, Text};
use ratatui::widgets::{Block, Cell, Paragraph, Row, Table, TableState};
use tumble_core::model::formulation::Sample;
use tumble_core::report::cells;
use tumble_core::sim::Run;

/// The columns of [`cells::HEADERS`] in the order they are given room: the mode and its
/// metrics and the impact first, the rest where the window is wide enough.
const PRIORITY: [usize; 9] = [0, 1, 2, 3, 6, 7, 4, 8, 5];
const SPACING: u16 = 1;
/// Before the selected row.
const SELECTED_MARK: &str = "▸ ";
/// After the row of the field's current value.
const CURRENT_MARK: &str = " ←";
const HEADER_LINES: u16 = 2;

/// Lines the table would like inside its border: the header and one per value.
pub fn wanted_lines(view: &SweepView) -> u16 {
    HEADER_LINES + view.values.len() as u16
}

pub fn render(frame: &mut Frame, body: Rect, app: &App, view: &SweepView, look: Look) {
    let areas = layout::sweep(body, wanted_lines(view));
    table(frame, areas.table, app, view, look);
    alpha(frame, areas.alpha, view, look);
    if let Some(rect) = areas.trajectory {
        trajectory(frame, rect, view, look);
    }
}

/// A header as two lines: the name, then the unit in brackets.
fn header(text: &str, look: Look) -> [String; 2] {
    let text = look.t(text);
    match text.split_once(" (") {
        Some((name, unit)) => [name.to_string(), format!("({unit}")],
        None => [text.into_owned(), String::new()],
    }
}

/// The swept value's header: the symbol that ends the field's label, and its unit.
fn value_header(view: &SweepView, look: Look) -> [String; 2] {
    let f = view.field;
    let name = f.label.rsplit(' ').next().unwrap_or(f.key);
    let unit = if f.unit.is_empty() {
        String::new()
    } else {
        format!("({})", f.unit)
    };
    [look.t(name).into_owned(), look.t(&unit).into_owned()]
}

/// Each row's cells in the order of [`cells::HEADERS`]; blank but for the mode column
/// while running or after a failed run.
fn row_cells(view: &SweepView, row: usize, look: Look) -> [String; 9] {
    let mut out: [String; 9] = Default::default();
    match view.outcome(row) {
        Some(Ok(run)) => {
            out = cells::cells(&run.summary);
            let (m, s) = (&run.summary.mode, &run.summary);
            // α̇ and α̈ with the explorer's four significant digits.
            out[3] = match (m.alpha_rate_min_rad_s, m.alpha_rate_max_rad_s) {
                (Some(lo), Some(hi)) => range(lo.to_degrees(), hi.to_degrees(), " … "),
                _ => out[3].clone(),
            };
            out[4] = compact(s.alpha_acc_max_rad_s2.to_degrees());
        }
        Some(Err(_)) => out[0] = "✗ failed".into(),
        None if view.failure.is_some() => out[0] = "✗ failed".into(),
        None => out[0] = "…".into(),
    }
    out.map(|c| look.t(&c).into_owned())
}

fn width(text: &str) -> u16 {
    text.chars().count() as u16
}

fn table(frame: &mut Frame, area: Rect, app: &App, view: &SweepView, look: Look) {
    let current = app.value_of(view.field);
    let values: Vec<String> = view
        .values
        .iter()
        .map(|&v| {
            let mark = if current == Some(v) { CURRENT_MARK } else { "" };
            format!("{}{}", compact(v), look.t(mark))
        })
        .collect();
    let cells: Vec<[String; 9]> = (0..view.values.len())
        .map(|r| row_cells(view, r, look))
        .collect();
    let headers = cells::HEADERS.map(|h| header(h, look));
    let value_header = value_header(view, look);
    let column_width = |c: usize| {
        let cells = cells.iter().map(|row| width(&row[c]));
        headers[c]
            .iter()
            .map(|h| width(h))
            .chain(cells)
            .max()
            .unwrap_or(0)
    };
    // Room for the mark on every row, so that the columns stay put as the mark moves.
    let mark_width = width(&look.t(CURRENT_MARK));
    let value_width = view
        .values
        .iter()
        .map(|&v| width(&compact(v)) + mark_width)
        .chain(value_header.iter().map(|s| width(s)))
        .max()
        .unwrap_or(0);
    let room = area.width.saturating_sub(2 + width(&look.t(SELECTED_MARK)));
    let shown = fitting(room.saturating_sub(value_width), column_width);

    let cell_style = |c: usize, r: usize| match view.outcome(r) {
        Some(Err(_)) => Style::default().fg(Color::Red),
        None if c == 0 && view.failure.is_some() => Style::default().fg(Color::Red),
        None => look.dim(),
        Some(Ok(_)) => Style::default(),
    };
    let rows = cells
        .iter()
        .zip(&values)
        .enumerate()
        .map(|(r, (row, value))| {
            let mut line = vec![Cell::from(Span::styled(value.clone(), look.sweep_row(r)))];
            line.extend(
                shown
                    .iter()
                    .map(|&(c, _)| Cell::from(Span::styled(row[c].clone(), cell_style(c, r)))),
            );
            Row::new(line)
        });
    let header_row = Row::new(
        std::iter::once(&value_header)
            .chain(shown.iter().map(|&(c, _)| &headers[c]))
            .map(|[a, b]| {
                Cell::from(Text::from(vec![
                    Line::from(a.clone()),
                    Line::from(b.clone()),
                ]))
            }),
    )
    .height(HEADER_LINES)
    .style(look.title());
    let widths: Vec<Constraint> = std::iter::once(value_width)
        .chain(shown.iter().map(|&(_, w)| w))
        .map(Constraint::Length)
        .collect();
    let table = Table::new(rows, widths)
        .header(header_row)
        .column_spacing(SPACING)
        .row_highlight_style(Style::default().add_modifier(Modifier::REVERSED))
        .highlight_symbol(look.t(SELECTED_MARK).into_owned())
        .block(block(view, look));
    let mut state = TableState::default().with_selected(Some(view.selected));
    frame.render_stateful_widget(table, area, &mut state);
}

/// The columns that fit in `room` beside the value, taken in [`PRIORITY`] order and
/// returned in the table's own order, each with its width.
fn fitting(room: u16, column_width: impl Fn(usize) -> u16) -> Vec<(usize, u16)> {
    let mut used = 0;
    let mut shown = Vec::new();
    for c in PRIORITY {
        let w = column_width(c);
        if used + SPACING + w <= room {
            used += SPACING + w;
            shown.push((c, w));
        }
    }
    shown.sort_unstable();
    shown
}

/// The title says what was swept and how long it took (or how far it got); the bottom
/// border holds the selected row's error, if any, and the keys.
fn block(view: &SweepView, look: Look) -> Block<'static> {
    let key = view.field.key;
    let n = view.values.len();
    let title = if view.running() {
        Span::styled(
            format!(" sweeping {key}… {}/{n} ", view.done),
            Style::default()
                .fg(Color::Yellow)
                .add_modifier(Modifier::BOLD),
        )
    } else if view.failure.is_some() {
        Span::styled(
            format!(" Sweep of {key} failed "),
            Style::default().fg(Color::Red).add_modifier(Modifier::BOLD),
        )
    } else {
        let (lo, hi) = (view.values[0], view.values[n - 1]);
        let unit = if view.field.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", view.field.unit)
        };
        Span::styled(
            format!(
                " Sweep of {key} · {} … {}{unit} · {n} runs in {:.2} ms ",
                compact(lo),
                compact(hi),
                view.elapsed.as_secs_f64() * 1e3
            ),
            look.title(),
        )
    };
    let error = match view.outcome(view.selected) {
        Some(Err(e)) => Some(format!(" {} ", e)),
        _ => view.failure.as_ref().map(|e| format!(" {e} ")),
    };
    let keys = " ↑↓ pick · Enter sets the value · Esc closes ";
    let mut block = Block::bordered()
        .border_style(Style::default().fg(Color::Cyan))
        .title(Span::styled(
            look.t(&title.content).into_owned(),
            title.style,
        ))
        .title_bottom(
            Line::from(Span::styled(look.t(keys).into_owned(), look.dim())).right_aligned(),
        );
    if let Some(e) = error {
        block = block.title_bottom(Span::styled(
            look.t(&e).into_owned(),
            Style::default().fg(Color::Red),
        ));
    }
    block
}

/// Every finished run with its row, the selected one last so that it is drawn on top.
fn runs_in_drawing_order(view: &SweepView) -> Vec<(usize, &Run)> {
    let mut runs: Vec<(usize, &Run)> = (0..view.values.len())
        .filter_map(|r| match view.outcome(r) {
            Some(Ok(run)) => Some((r, run)),
            _ => None,
        })
        .collect();
    runs.sort_by_key(|&(r, _)| r == view.selected);
    runs
}

fn curve_style(view: &SweepView, look: Look, row: usize) -> (Style, Marker) {
    if row == view.selected {
        let style = Style::default().fg(SELECTED).add_modifier(Modifier::BOLD);
        let marker = if look.ascii {
            Marker::Custom('#')
        } else {
            Marker::Braille
        };
        (style, marker)
    } else {
        (look.sweep_row(row), look.line_marker(0))
    }
}

/// Names the selected curve in the chart's title.
fn legend(view: &SweepView, look: Look) -> Vec<(String, Style)> {
    let value = compact(view.values[view.selected]);
    let unit = view.field.unit;
    let style = Style::default().fg(SELECTED).add_modifier(Modifier::BOLD);
    vec![(look.t(&format!("▸ {value} {unit}")).into_owned(), style)]
}

fn waiting(frame: &mut Frame, area: Rect, title: &str, view: &SweepView, look: Look) {
    let text = if view.running() {
        "sweeping…"
    } else {
        "no curves: every run failed"
    };
    let block = Block::bordered().title(format!(" {} ", look.t(title)));
    frame.render_widget(Paragraph::new(look.t(text).into_owned()).block(block), area);
}

fn alpha(frame: &mut Frame, area: Rect, view: &SweepView, look: Look) {
    let title = "α(t), unwrapped";
    let runs = runs_in_drawing_order(view);
    if runs.is_empty() {
        return waiting(frame, area, title, view, look);
    }
    let deg = |s: &Sample| (s.t, s.alpha.to_degrees());
    let series: Vec<Series> = runs
        .iter()
        .map(|&(r, run)| {
            let (style, marker) = curve_style(view, look, r);
            Series::line(plot::thin(&run.samples).map(deg).collect(), style, marker)
        })
        .collect();
    let all = || runs.iter().flat_map(|(_, run)| run.samples.iter());
    let axes = Axes {
        title,
        x_title: "t (s)",
        y_title: "α (deg)",
        x: plot::bounds(all().map(|s| s.t), 0.0),
        y: plot::bounds(all().map(|s| s.alpha.to_degrees()), 0.05),
        legend: legend(view, look),
    };
    plot::draw(frame, area, look, &axes, &series);
}

fn trajectory(frame: &mut Frame, area: Rect, view: &SweepView, look: Look) {
    let title = "Trajectory";
    let runs = runs_in_drawing_order(view);
    if runs.is_empty() {
        return waiting(frame, area, title, view, look);
    }
    let mut series: Vec<Series> = runs
        .iter()
        .map(|&(r, run)| {
            let (style, marker) = curve_style(view, look, r);
            let points = plot::thin(above_ground(run))
                .map(|s| (s.x, s.altitude))
                .collect();
            Series::line(points, style, marker)
        })
        .collect();
    let impacts: Vec<(f64, f64)> = runs
        .iter()
        .filter_map(|(_, run)| run.impact().map(|s| (s.x, 0.0)))
        .collect();
    let mut legend = legend(view, look);
    if !impacts.is_empty() {
        let style = Style::default().fg(IMPACT);
        series.push(Series::scatter(impacts, style, look.point('✕', 'X')));
        legend.push(("✕ impact".into(), style));
    }
    let drawn = || runs.iter().flat_map(|(_, run)| above_ground(run));
    let axes = Axes {
        title,
        x_title: "X (m)",
        y_title: "Z (m)",
        x: plot::bounds(drawn().map(|s| s.x), 0.05),
        y: [
            0.0,
            plot::bounds(drawn().map(|s| s.altitude), 0.0)[1] * 1.05,
        ],
        legend,
    };
    plot::draw(frame, area, look, &axes, &series);
}
