//! Where every pane goes, in one place.

use super::summary::ONE_RUN_COLUMNS;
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
    /// The charts' one legend, on its own rows so that no title shortens it.
    pub legend: Rect,
    pub trajectory: Rect,
    pub alpha: Rect,
    pub speed: Rect,
    /// The attitude dial while animating, where it has room.
    pub dial: Option<Rect>,
    pub status: Rect,
}

/// What the panes would like: the summary's room inside its border, the legend's rows for a
/// width, and whether the attitude dial is drawn.
pub struct Wanted<'a> {
    pub summary_lines: u16,
    pub summary_columns: u16,
    pub legend_rows: &'a dyn Fn(u16) -> u16,
    pub dial: bool,
}

pub fn fits(area: Rect) -> bool {
    area.width >= MIN_WIDTH && area.height >= MIN_HEIGHT
}

/// From this width of the chart side on, the summary sits beside the trajectory.
const WIDE_RIGHT: u16 = 76;

/// The attitude dial's width, and the room the chart it is taken from keeps at least.
const DIAL_WIDTH: u16 = 15;
const DIAL_MIN_REST: u16 = 26;

pub fn areas(area: Rect, app: &App, wanted: &Wanted) -> Areas {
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
    let legend_rows = (wanted.legend_rows)(right.width);
    let (summary, legend, mut trajectory, alpha, mut speed) = if right.width >= WIDE_RIGHT {
        wide(right, wanted, legend_rows)
    } else {
        stacked(right, wanted.summary_lines, legend_rows)
    };
    let mut summary = summary;
    // Beside the trajectory where it is wide enough; else beside the summary in the
    // stacked layout where one run's column keeps its room (the summary counts the columns
    // it then leaves out), or beside V(t).
    let dial = if !wanted.dial {
        None
    } else if trajectory.width >= DIAL_MIN_REST + DIAL_WIDTH {
        Some(take_right(&mut trajectory))
    } else if right.width < WIDE_RIGHT && summary.width >= ONE_RUN_COLUMNS + 2 + DIAL_WIDTH {
        Some(take_right(&mut summary))
    } else if speed.width >= DIAL_MIN_REST + DIAL_WIDTH {
        Some(take_right(&mut speed))
    } else {
        None
    };
    Areas {
        title,
        body,
        params: param_panes(left, app),
        summary,
        legend,
        trajectory,
        alpha,
        speed,
        dial,
        status,
    }
}

/// Takes [`DIAL_WIDTH`] columns from the right of `rect` and returns them.
fn take_right(rect: &mut Rect) -> Rect {
    let [rest, taken] =
        Layout::horizontal([Constraint::Fill(1), Constraint::Length(DIAL_WIDTH)]).areas(*rect);
    *rect = rest;
    taken
}

/// Summary beside the trajectory on top, the legend, α(t) and V(t) side by side below.
/// Returns (summary, legend, trajectory, α, V).
fn wide(right: Rect, wanted: &Wanted, legend_rows: u16) -> (Rect, Rect, Rect, Rect, Rect) {
    let top_height = (right.height * 11 / 20).max(wanted.summary_lines + 2);
    let [top, legend, bottom] = Layout::vertical([
        Constraint::Length(top_height),
        Constraint::Length(legend_rows),
        Constraint::Fill(1),
    ])
    .areas(right);
    let [trajectory, summary] = Layout::horizontal([
        Constraint::Fill(1),
        Constraint::Length(wanted.summary_columns + 2),
    ])
    .areas(top);
    let [alpha, speed] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(bottom);
    (summary, legend, trajectory, alpha, speed)
}

/// Summary across the top (as many rows as fit), the legend, then the trajectory beside α(t)
/// over V(t). Returns (summary, legend, trajectory, α, V).
fn stacked(right: Rect, lines: u16, legend_rows: u16) -> (Rect, Rect, Rect, Rect, Rect) {
    let summary_height = (lines + 2).min((right.height / 3).max(5));
    let [summary, legend, charts] = Layout::vertical([
        Constraint::Length(summary_height),
        Constraint::Length(legend_rows),
        Constraint::Fill(1),
    ])
    .areas(right);
    let [trajectory, series] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(charts);
    let [alpha, speed] =
        Layout::vertical([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(series);
    (summary, legend, trajectory, alpha, speed)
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
