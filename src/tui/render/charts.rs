//! The trajectory, α(t) and V(t) charts, with the impact and the animation cursor.

use super::look::{CURSOR, IMPACT, Look};
use super::plot::{self, Axes, Series};
use crate::tui::anim::sample_at;
use crate::tui::app::App;
use crate::tui::values::compact;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::canvas::{Canvas, Line as CanvasLine};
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

/// The legend of all three charts: the overlaid runs' names in their colours, the pinned
/// run, and the impact's marks (✕ where, ┊ when). One entry is one group of spans.
fn legend_entries(app: &App, look: Look) -> Vec<Vec<Span<'static>>> {
    let entry = |text: String, style: Style| vec![Span::styled(look.t(&text).into_owned(), style)];
    let mut out = Vec::new();
    if let Some(shown) = app.shown.as_ref().filter(|s| s.runs.len() > 1) {
        for (i, (v, _)) in shown.runs.iter().enumerate() {
            out.push(entry(shown.overlay.label(*v), curve_style(app, look, i)));
        }
    }
    if let Some(p) = &app.pinned {
        out.push(entry(format!("pinned {}", p.label), look.dim()));
    }
    if runs(app).iter().any(|r| r.impact().is_some()) {
        out.push(vec![
            Span::styled(look.t("✕").into_owned(), Style::default().fg(IMPACT)),
            Span::styled(look.t(" ┊ impact").into_owned(), look.dim()),
        ]);
    }
    out
}

/// The legend's entries packed into rows of `width` columns, whole, two spaces apart.
fn legend_lines(app: &App, look: Look, width: u16) -> Vec<Line<'static>> {
    let width = usize::from(width);
    let mut lines: Vec<Vec<Span<'static>>> = Vec::new();
    let mut used = 0;
    for entry in legend_entries(app, look) {
        let w: usize = entry.iter().map(|s| s.content.chars().count()).sum();
        match lines.last_mut() {
            Some(line) if used + 2 + w <= width => {
                line.push(Span::raw("  "));
                line.extend(entry);
                used += 2 + w;
            }
            _ => {
                let mut line = vec![Span::raw(" ")];
                line.extend(entry);
                lines.push(line);
                used = 1 + w;
            }
        }
    }
    lines.into_iter().map(Line::from).collect()
}

/// Rows the legend takes at `width`: none when there is nothing to name.
pub fn legend_rows(app: &App, look: Look, width: u16) -> u16 {
    legend_lines(app, look, width).len() as u16
}

pub fn legend(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    frame.render_widget(Paragraph::new(legend_lines(app, look, area.width)), area);
}

/// The pinned run (`o`), dimmed under the current ones.
fn pinned_curve(app: &App, look: Look, value: impl Fn(&Run) -> Vec<(f64, f64)>) -> Vec<Series> {
    app.pinned
        .iter()
        .map(|p| Series::line(value(&p.run), look.dim(), look.pinned_marker()))
        .collect()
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
    let now = animated(app);
    let mut series = pinned_curve(app, look, |r| {
        plot::thin(above_ground(r))
            .map(|s| (s.x, s.altitude))
            .collect()
    });
    series.extend(curves(app, look, |r| {
        plot::thin(above_ground(r))
            .map(|s| (s.x, s.altitude))
            .collect()
    }));
    let pinned = app.pinned.as_ref().map(|p| &p.run);
    let drawn = runs.iter().copied().chain(pinned).flat_map(above_ground);
    let x = plot::bounds(drawn.clone().map(|s| s.x), 0.05);
    let y = [0.0, plot::bounds(drawn.map(|s| s.altitude), 0.0)[1] * 1.05];
    let impacts: Vec<(f64, f64)> = runs
        .iter()
        .filter_map(|r| r.impact().map(|s| (s.x, 0.0)))
        .collect();
    if !impacts.is_empty() {
        let style = Style::default().fg(IMPACT);
        series.push(Series::scatter(impacts, style, look.point('✕', 'X')));
    }
    if let Some(now) = now {
        // After the impact the body stays where it hit, still turning as the run goes on.
        let (bx, bz) = match runs[0].impact() {
            Some(i) if now.t > i.t => (i.x, 0.0),
            _ => (now.x, now.altitude),
        };
        // The body's axis is at θ = γ + α; cells are about twice as tall as wide.
        let theta = now.gamma + now.alpha;
        let cols = f64::from(area.width.saturating_sub(10).max(1));
        let rows = f64::from(area.height.saturating_sub(4).max(1));
        let dx = ATTITUDE_LENGTH_CELLS / 2.0 * theta.cos() * (x[1] - x[0]) / cols;
        let dz = ATTITUDE_LENGTH_CELLS / 4.0 * theta.sin() * (y[1] - y[0]) / rows;
        let cursor = Style::default().fg(CURSOR);
        let body = vec![(bx - dx, bz - dz), (bx + dx, bz + dz)];
        series.push(Series::line(body, cursor, look.line_marker(0)));
        let nose = vec![(bx + dx, bz + dz)];
        series.push(Series::scatter(nose, cursor, look.point('●', 'O')));
    }
    let axes = Axes {
        title: "Trajectory",
        x_title: "X (m)",
        y_title: "Z (m)",
        x,
        y,
        legend: Vec::new(),
    };
    plot::draw(frame, area, look, &axes, &series);
}

/// A small dial of the attitude under the clock: the body's axis (θ = α + γ, its nose
/// marked) and the velocity (γ), both in the model's frame, so that the angle between them
/// is α; then the three angles as numbers, as many as fit under at least three rows of dial.
pub fn attitude_dial(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    let Some(now) = animated(app) else {
        return;
    };
    let theta = now.gamma + now.alpha;
    let body = Style::default().fg(CURSOR);
    let velocity = Style::default().fg(Color::Green);
    let title = Line::from(vec![
        Span::styled(" body", body),
        Span::styled(look.t(" · ").into_owned(), look.dim()),
        Span::styled("V ", velocity),
    ]);
    let block = Block::bordered()
        .title(title)
        .title_bottom(Line::styled(" deg ", look.dim()).right_aligned());
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let after = app
        .anim
        .is_some_and(|a| a.after_impact(app.shown.as_ref().and_then(|s| s.primary())));
    // The unit once, on the bottom border: `alpha -177.5 deg` would not fit in ASCII.
    let deg = |v: f64| compact(wrap_deg(v.to_degrees()));
    let mut lines = vec![
        Line::from(vec![Span::styled("θ ", body), Span::raw(deg(theta))]),
        Line::from(vec![
            Span::styled("γ ", velocity),
            Span::raw(deg(now.gamma)),
        ]),
        Line::from(vec![Span::raw("α "), Span::raw(deg(now.alpha))]),
    ];
    if after {
        lines.push(Line::from(Span::styled(
            "after impact",
            Style::default().fg(IMPACT),
        )));
    }
    // A short dial drops the note (the title bar says it too), then θ, which it draws.
    if inner.height < DIAL_MIN_ROWS + lines.len() as u16 && after {
        lines.pop();
    }
    if inner.height < DIAL_MIN_ROWS + lines.len() as u16 {
        lines.remove(0);
    }
    let dial_rows = inner.height.saturating_sub(lines.len() as u16).min(7);
    let [dial, readings] =
        Layout::vertical([Constraint::Length(dial_rows), Constraint::Fill(1)]).areas(inner);
    // One unit per cell across and two per cell down keeps the dial round.
    let half_x = f64::from(dial.width) / 2.0;
    let half_y = f64::from(dial.height);
    let r = half_x.min(half_y) * 0.9;
    let marker = look.line_marker(0);
    let canvas = Canvas::default()
        .marker(marker)
        .x_bounds([-half_x, half_x])
        .y_bounds([-half_y, half_y])
        .paint(move |ctx| {
            let (c, s) = (theta.cos() * r, theta.sin() * r);
            ctx.draw(&CanvasLine::new(-c, -s, c, s, body.fg.unwrap_or_default()));
            ctx.layer();
            let (vc, vs) = (now.gamma.cos() * r * 0.8, now.gamma.sin() * r * 0.8);
            ctx.draw(&CanvasLine::new(
                0.0,
                0.0,
                vc,
                vs,
                velocity.fg.unwrap_or_default(),
            ));
            ctx.layer();
            ctx.print(c, s, Span::styled(look.t("●").into_owned(), body));
        });
    frame.render_widget(canvas, dial);
    let lines: Vec<Line> = lines
        .into_iter()
        .map(|l| {
            Line::from(
                l.spans
                    .into_iter()
                    .map(|s| Span::styled(look.t(&s.content).into_owned(), s.style))
                    .collect::<Vec<_>>(),
            )
        })
        .collect();
    frame.render_widget(Paragraph::new(lines), readings);
}

/// Rows of drawing the dial keeps before its readings.
const DIAL_MIN_ROWS: u16 = 3;

/// An angle in (−180°, 180°].
fn wrap_deg(d: f64) -> f64 {
    let w = (d + 180.0).rem_euclid(360.0) - 180.0;
    if w == -180.0 { 180.0 } else { w }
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
    let points = |r: &Run| plot::thin(&r.samples).map(|s| (s.t, value(s))).collect();
    let mut series = pinned_curve(app, look, points);
    series.extend(curves(app, look, points));
    let pinned = app.pinned.as_ref().map(|p| &p.run);
    let all = || {
        runs.iter()
            .copied()
            .chain(pinned)
            .flat_map(|r| r.samples.iter())
    };
    let x = plot::bounds(all().map(|s| s.t), 0.0);
    let y = plot::bounds(all().map(value), 0.05);
    let vertical = |t: f64| vec![(t, y[0]), (t, y[1])];
    if let Some(impact) = runs[0].impact() {
        series.push(Series::line(
            vertical(impact.t),
            look.dim(),
            look.point('┊', ':'),
        ));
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
        legend: Vec::new(),
    };
    plot::draw(frame, area, look, &axes, &series);
}

/// The state under the animation clock, on the first run shown.
pub fn animated(app: &App) -> Option<Sample> {
    let anim = app.anim?;
    let run = app.shown.as_ref()?.primary()?;
    sample_at(&run.samples, anim.t)
}
