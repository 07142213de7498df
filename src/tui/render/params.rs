//! The three parameter panes: rocket, initial conditions, run settings.

use super::look::Look;
use crate::tui::app::{App, Mode, SECTIONS, pane_fields, section_title};
use crate::tui::line_edit::LineEdit;
use crate::tui::values::value_text;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph};
use tumble_core::preset::fields::Field;

/// Wide enough for the longest label (`angle of attack α₀`).
const LABEL_WIDTH: usize = 19;

pub fn render(frame: &mut Frame, area: Rect, app: &App, look: Look, pane: usize) {
    let section = SECTIONS[pane];
    let focused = app.pane == pane;
    let count = pane_fields(section).count();
    if area.height < 3 {
        let line = Line::from(vec![
            Span::raw(look.t("▸ ").into_owned()),
            Span::styled(section_title(section), look.title()),
            Span::styled(format!(" ({count}, Tab)"), look.dim()),
        ]);
        frame.render_widget(Paragraph::new(line), area);
        return;
    }
    let border = if focused {
        Style::default().fg(Color::Cyan)
    } else {
        look.dim()
    };
    let block = Block::bordered().border_style(border).title(Span::styled(
        format!(" {} ", section_title(section)),
        look.title(),
    ));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let visible = inner.height as usize;
    let cursor = app.cursor[pane];
    // Scroll just enough to keep the selected field in view.
    let offset = (cursor + 1).saturating_sub(visible);
    let label_width = (inner.width as usize * 11 / 20).clamp(8, LABEL_WIDTH);
    let lines: Vec<Line> = pane_fields(section)
        .enumerate()
        .skip(offset)
        .take(visible)
        .map(|(i, field)| {
            let selected = focused && i == cursor;
            let editing = match &app.mode {
                Mode::Edit { key, line } if selected && *key == field.key => Some(line),
                _ => None,
            };
            let room = (inner.width as usize).saturating_sub(label_width + 1);
            row(app, look, field, (label_width, room), selected, editing)
        })
        .collect();
    frame.render_widget(Paragraph::new(lines), inner);
}

/// A field's label on screen, and the shorter one a narrow pane shows instead of cutting
/// it. `model` and `solver` are named as their keys are (`run.model`, `run.solver`), as the
/// keys `m` and the CLI name them.
pub fn labels(field: &Field) -> (&'static str, &'static str) {
    let short = match field.key {
        "run.model" => return ("model", "model"),
        "run.solver" => return ("solver", "solver"),
        "rocket.cp_cm_offset_m" => "offset a",
        "rocket.lift_slope_per_rad" => "lift C_Lα",
        "rocket.friction_drag" => "drag C_D0",
        "rocket.induced_drag_factor" => "induced K",
        "rocket.pitch_damping" => "damping C_mq",
        "aero.table" => "table",
        "initial.alpha_deg" => "attack α₀",
        "initial.alpha_rate_deg_s" => "rate α̇₀",
        "initial.flight_path_deg" => "path γ₀",
        "initial.x_m" => "X₀",
        "initial.altitude_m" => "Z₀",
        "run.output_step_s" => "out step",
        "run.rtol" => "rtol",
        "run.atol" => "atol",
        "run.stop_at_ground" => "stop at 0",
        "aero.model" => "coeffs",
        "atmosphere.model" => "atmos",
        "atmosphere.density_kg_m3" => "density",
        "description" => "about",
        _ => field.label,
    };
    (field.label, short)
}

fn row<'a>(
    app: &App,
    look: Look,
    field: &Field,
    (label_width, room): (usize, usize),
    selected: bool,
    editing: Option<&LineEdit>,
) -> Line<'a> {
    let (full, short) = labels(field);
    let full = look.t(full);
    let label = if full.chars().count() <= label_width {
        full.into_owned()
    } else {
        fit(&look.t(short), label_width)
    };
    let mut spans = vec![Span::raw(format!("{label:<label_width$} "))];
    match editing {
        Some(line) => spans.extend(edit_spans(line, room)),
        None => {
            let value = look.t(&value_text(app, field)).into_owned();
            let unit = look.t(field.unit);
            // The unit goes first when both do not fit: the value is never cut short.
            let with_unit = value.chars().count() + 1 + unit.chars().count() <= room;
            let value = if value.chars().count() > room {
                fit(&value, room)
            } else {
                value
            };
            spans.push(Span::raw(value));
            if !unit.is_empty() && with_unit {
                spans.push(Span::styled(format!(" {unit}"), look.dim()));
            }
        }
    }
    let line = Line::from(spans);
    if selected && editing.is_none() {
        line.style(Style::default().add_modifier(Modifier::REVERSED))
    } else {
        line
    }
}

fn fit(text: &str, width: usize) -> String {
    if text.chars().count() <= width {
        text.to_string()
    } else {
        text.chars()
            .take(width.saturating_sub(1))
            .chain(['~'])
            .collect()
    }
}

/// The text being edited, scrolled so that the cursor stays inside `room` cells.
fn edit_spans<'a>(line: &LineEdit, room: usize) -> Vec<Span<'a>> {
    let (before, under, after) = line.window(room);
    let box_style = Style::default().fg(Color::Black).bg(Color::Yellow);
    vec![
        Span::styled(before, box_style),
        Span::styled(under, box_style.add_modifier(Modifier::REVERSED)),
        Span::styled(after, box_style),
    ]
}
