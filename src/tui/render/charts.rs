//! The trajectory, α(t) and V(t) charts, with the impact and the animation cursor.

use super::look::{CURSOR, IMPACT, Look};
use super::plot::{self, Axes, Series};
use crate::tui::anim::sample_at;
use crate::tui::app::App;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::widgets::{Block, Paragraph};
use tumble_core::model::formulation::Sample;
use tumble_core::sim::{PointKind, Run};

/// How many `*` marks the second curve carries in Unicode mode.
const MARKS_PER_CURVE: usize = 12;
/// The attitude segment, in cell widths.
const ATTITUDE_LENGTH_CELLS: f64 = 4.0;

/// The samples drawn on the trajectory: down to the impact, not below the ground.
pub(super) fn above_ground(run: &Run) -> &[Sample] {
    let end = match run.kinds.iter().position(|&k| k == PointKind::Impact) {
        Some(i) => i + 1,
        None => run
            .samples
            .iter()
            .position(|s| s.altitude < 0.0)
            .unwrap_or(run.samples.len()),
    };
    &run.samples[..end]
}

fn runs(app: &App) -> Vec<&Run> {
    app.shown
        .iter()
        .flat_map(|s| s.runs.iter().map(|(_, r)| r))
        .collect()
}

fn curve_style(app: &App, look: Look, i: usize) -> Style {
    if app.failure.is_some() {
        look.dim()
    } else {
        look.series(i)
    }
}

/// The overlaid runs' names in their colours, for the chart titles.
fn legend(app: &App, look: Look) -> Vec<(String, Style)> {
    match &app.shown {
        Some(shown) if shown.runs.len() > 1 => shown
            .runs
            .iter()
            .enumerate()
            .map(|(i, (v, _))| (shown.overlay.label(*v), curve_style(app, look, i)))
            .collect(),
        _ => Vec::new(),
    }
}

/// One curve per run: coloured, the second marked with `*`, dimmed after a failed run.
fn curves(app: &App, look: Look, value: impl Fn(&Run) -> Vec<(f64, f64)>) -> Vec<Series> {
    let Some(shown) = &app.shown else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (i, (_, run)) in shown.runs.iter().enumerate() {
        let style = curve_style(app, look, i);
        let points = value(run);
        if i > 0 && !look.ascii {
            let every = (points.len() / MARKS_PER_CURVE).max(1);
            let marks = points.iter().step_by(every).copied().collect();
            out.push(Series::scatter(marks, style, look.point('*', '*')));
        }
        out.push(Series::line(points, style, look.line_marker(i)));
    }
    out
}

fn waiting(frame: &mut Frame, area: Rect, title: &str, look: Look, app: &App) {
    let text = if app.solving {
        "solving…"
    } else {
        "no result"
    };
    let block = Block::bordered().title(format!(" {} ", look.t(title)));
    frame.render_widget(Paragraph::new(look.t(text).into_owned()).block(block), area);
}

pub fn trajectory(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    let runs = runs(app);
    if runs.is_empty() {
        return waiting(frame, area, "Trajectory", look, app);
    }
    let mut series = curves(app, look, |r| {
        plot::thin(above_ground(r))
            .map(|s| (s.x, s.altitude))
            .collect()
    });
    let drawn = runs.iter().flat_map(|r| above_ground(r));
    let x = plot::bounds(drawn.clone().map(|s| s.x), 0.05);
    let y = [0.0, plot::bounds(drawn.map(|s| s.altitude), 0.0)[1] * 1.05];
    let impacts: Vec<(f64, f64)> = runs
        .iter()
        .filter_map(|r| r.impact().map(|s| (s.x, 0.0)))
        .collect();
    let mut legend = legend(app, look);
    if !impacts.is_empty() {
        let style = Style::default().fg(IMPACT);
        series.push(Series::scatter(impacts, style, look.point('✕', 'X')));
        legend.push(("✕ impact".into(), style));
    }
    if let Some(now) = animated(app) {
        // The body's axis is at θ = γ + α; cells are about twice as tall as wide.
        let theta = now.gamma + now.alpha;
        let cols = f64::from(area.width.saturating_sub(10).max(1));
        let rows = f64::from(area.height.saturating_sub(4).max(1));
        let dx = ATTITUDE_LENGTH_CELLS / 2.0 * theta.cos() * (x[1] - x[0]) / cols;
        let dz = ATTITUDE_LENGTH_CELLS / 4.0 * theta.sin() * (y[1] - y[0]) / rows;
        let cursor = Style::default().fg(CURSOR);
        let body = vec![
            (now.x - dx, now.altitude - dz),
            (now.x + dx, now.altitude + dz),
        ];
        series.push(Series::line(body, cursor, look.line_marker(0)));
        let centre = vec![(now.x, now.altitude)];
        series.push(Series::scatter(centre, cursor, look.point('●', 'O')));
    }
    let axes = Axes {
        title: "Trajectory",
        x_title: "X (m)",
        y_title: "Z (m)",
        x,
        y,
        legend,
    };
    plot::draw(frame, area, look, &axes, &series);
}

pub fn alpha(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    time_chart(
        frame,
        area,
        app,
        look,
        ("α(t), unwrapped", "α (deg)"),
        |s| s.alpha.to_degrees(),
    );
}

pub fn speed(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    let title = speed_title(app);
    time_chart(frame, area, app, look, (&title, "V (m/s)"), |s| {
        s.frame_speed
    });
}

/// V is each model's own speed: the title names its frame, or each frame when the overlaid
/// models differ.
fn speed_title(app: &App) -> String {
    let models: Vec<_> = match &app.shown {
        Some(shown) => shown.runs.iter().map(|(v, _)| v.model).collect(),
        None => vec![app.inputs.run.model],
    };
    let mut frames: Vec<&str> = Vec::new();
    for model in models {
        if !frames.contains(&model.speed_frame()) {
            frames.push(model.speed_frame());
        }
    }
    format!("V(t), {}", frames.join(" | "))
}

fn time_chart(
    frame: &mut Frame,
    area: Rect,
    app: &App,
    look: Look,
    (title, y_title): (&str, &str),
    value: fn(&Sample) -> f64,
) {
    let runs = runs(app);
    if runs.is_empty() {
        return waiting(frame, area, title, look, app);
    }
    let mut series = curves(app, look, |r| {
        plot::thin(&r.samples).map(|s| (s.t, value(s))).collect()
    });
    let all = || runs.iter().flat_map(|r| r.samples.iter());
    let x = plot::bounds(all().map(|s| s.t), 0.0);
    let y = plot::bounds(all().map(value), 0.05);
    let vertical = |t: f64| vec![(t, y[0]), (t, y[1])];
    let mut legend = legend(app, look);
    if let Some(impact) = runs[0].impact() {
        series.push(Series::line(
            vertical(impact.t),
            look.dim(),
            look.point('┊', ':'),
        ));
        legend.push(("┊ impact".into(), look.dim()));
    }
    if let Some(now) = animated(app) {
        let cursor = Style::default().fg(CURSOR);
        series.push(Series::line(vertical(now.t), cursor, look.point('│', '|')));
        let point = vec![(now.t, value(&now))];
        series.push(Series::scatter(point, cursor, look.point('●', 'O')));
    }
    let axes = Axes {
        title,
        x_title: "t (s)",
        y_title,
        x,
        y,
        legend,
    };
    plot::draw(frame, area, look, &axes, &series);
}

/// The state under the animation clock, on the first run shown.
fn animated(app: &App) -> Option<Sample> {
    let anim = app.anim?;
    let run = app.shown.as_ref()?.primary()?;
    sample_at(&run.samples, anim.t)
}
