//! Where every pane goes, in one place.

use crate::tui::app::{App, SECTIONS, pane_fields};
use ratatui::layout::{Constraint, Layout, Rect};

/// Below this the explorer says the window is too small instead of drawing.
pub const MIN_WIDTH: u16 = 60;
pub const MIN_HEIGHT: u16 = 16;

pub struct Areas {
    pub title: Rect,
    /// Everything between the bars; the sweep view takes it whole.
    pub body: Rect,
    pub params: [Rect; 3],
    pub summary: Rect,
    pub trajectory: Rect,
    pub alpha: Rect,
    pub speed: Rect,
    pub status: Rect,
}

pub fn fits(area: Rect) -> bool {
    area.width >= MIN_WIDTH && area.height >= MIN_HEIGHT
}

/// From this width of the chart side on, the summary sits beside the trajectory.
const WIDE_RIGHT: u16 = 76;

/// `summary_lines` and `summary_columns` are the room the summary would like inside its
/// border.
pub fn areas(area: Rect, app: &App, summary_lines: u16, summary_columns: u16) -> Areas {
    let [title, body, status] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Fill(1),
        Constraint::Length(1),
    ])
    .areas(area);
    let params_width = match area.width {
        110.. => 40,
        90.. => 34,
        _ => 30,
    };
    let [left, right] =
        Layout::horizontal([Constraint::Length(params_width), Constraint::Fill(1)]).areas(body);
    let (summary, trajectory, alpha, speed) = if right.width >= WIDE_RIGHT {
        wide(right, summary_lines, summary_columns)
    } else {
        stacked(right, summary_lines)
    };
    Areas {
        title,
        body,
        params: param_panes(left, app),
        summary,
        trajectory,
        alpha,
        speed,
        status,
    }
}

/// Summary beside the trajectory on top, α(t) and V(t) side by side below.
fn wide(right: Rect, lines: u16, columns: u16) -> (Rect, Rect, Rect, Rect) {
    let top_height = (right.height * 11 / 20).max(lines + 2);
    let [top, bottom] =
        Layout::vertical([Constraint::Length(top_height), Constraint::Fill(1)]).areas(right);
    let [trajectory, summary] =
        Layout::horizontal([Constraint::Fill(1), Constraint::Length(columns + 2)]).areas(top);
    let [alpha, speed] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(bottom);
    (summary, trajectory, alpha, speed)
}

/// Summary across the top (as many rows as fit), trajectory beside α(t) over V(t) below.
fn stacked(right: Rect, lines: u16) -> (Rect, Rect, Rect, Rect) {
    let summary_height = (lines + 2).min((right.height / 3).max(5));
    let [summary, charts] =
        Layout::vertical([Constraint::Length(summary_height), Constraint::Fill(1)]).areas(right);
    let [trajectory, series] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(charts);
    let [alpha, speed] =
        Layout::vertical([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(series);
    (summary, trajectory, alpha, speed)
}

/// Every pane whole when they fit; otherwise the focused pane takes the room and the
/// others shrink to their title line.
fn param_panes(left: Rect, app: &App) -> [Rect; 3] {
    let needs = SECTIONS.map(|s| pane_fields(s).count() as u16 + 2);
    let constraints: Vec<Constraint> = if needs.iter().sum::<u16>() <= left.height {
        needs.iter().map(|&n| Constraint::Length(n)).collect()
    } else {
        (0..3)
            .map(|i| {
                if i == app.pane {
                    Constraint::Fill(1)
                } else {
                    Constraint::Length(1)
                }
            })
            .collect()
    };
    let rects = Layout::vertical(constraints).split(left);
    [rects[0], rects[1], rects[2]]
}

/// The sweep view: its table on top, the overlaid curves below.
pub struct SweepAreas {
    pub table: Rect,
    pub alpha: Rect,
    /// Beside α(t) when the body is wide enough.
    pub trajectory: Option<Rect>,
}

/// The charts under the sweep table keep at least this many rows (six of plot); the table
/// scrolls to its selected row when that leaves it short.
const SWEEP_CHART_MIN_HEIGHT: u16 = 10;
/// From this width on, the trajectory sits beside α(t) under the sweep table.
const SWEEP_TRAJECTORY_WIDTH: u16 = 100;

/// `table_lines` is the room the table would like inside its border.
pub fn sweep(body: Rect, table_lines: u16) -> SweepAreas {
    let room = body
        .height
        .saturating_sub(SWEEP_CHART_MIN_HEIGHT)
        .max(body.height * 2 / 5);
    let [table, charts] = Layout::vertical([
        Constraint::Length((table_lines + 2).min(room)),
        Constraint::Fill(1),
    ])
    .areas(body);
    if charts.width < SWEEP_TRAJECTORY_WIDTH {
        return SweepAreas {
            table,
            alpha: charts,
            trajectory: None,
        };
    }
    let [alpha, trajectory] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(charts);
    SweepAreas {
        table,
        alpha,
        trajectory: Some(trajectory),
    }
}
