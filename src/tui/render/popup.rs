//! Small windows over the screen: the preset list, name prompts and the overwrite question.

use super::look::Look;
use crate::tui::app::{App, Mode};
use crate::tui::line_edit::LineEdit;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};

pub fn render(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    let (title, lines) = match &app.mode {
        Mode::Presets { items, selected } => (
            "Open a preset · Enter opens, Esc cancels",
            preset_lines(items, *selected),
        ),
        Mode::SaveAs(line) => (
            "Save preset · Enter saves, Esc cancels",
            prompt_lines(
                "Name or path (a bare name goes to ./presets/NAME.toml):",
                line,
                prompt_room(area),
            ),
        ),
        Mode::ExportAs(line) => (
            "Export CSV · Enter writes, Esc cancels",
            prompt_lines(
                "File (the time series of the first run shown):",
                line,
                prompt_room(area),
            ),
        ),
        Mode::SweepValues(line) => (
            "Sweep · Enter runs, Esc cancels",
            sweep_lines(app, line, prompt_room(area), look),
        ),
        Mode::Overwrite { path, .. } => (
            "File exists",
            vec![
                Line::from(format!("{} already exists.", path.display())),
                Line::from(vec![
                    Span::raw("Replace it? "),
                    Span::styled("y", Style::default().fg(Color::Yellow)),
                    Span::raw(" replaces, "),
                    Span::styled("n", Style::default().fg(Color::Yellow)),
                    Span::raw(" keeps it"),
                ]),
            ],
        ),
        _ => return,
    };
    let width = popup_width(area);
    let inner = width.saturating_sub(2);
    let rows: u16 = lines
        .iter()
        .map(|l| super::help::wrapped_rows(&l.to_string(), inner))
        .sum();
    let height = (rows + 2).min(area.height);
    let title = format!(" {} ", look.t(title));
    let (popup, block) = open_box(
        frame,
        area,
        (width, height),
        3,
        (Color::Yellow, title),
        look,
    );
    frame.render_widget(
        Paragraph::new(lines)
            .block(block)
            .wrap(Wrap { trim: false }),
        popup,
    );
}

/// A bordered box of `size` over `area`: centred across, `1/from_top` of the way down, with
/// what lay beneath cleared. Returns where it is and its frame, for the caller to fill.
pub fn open_box(
    frame: &mut Frame,
    area: Rect,
    (width, height): (u16, u16),
    from_top: u16,
    (colour, title): (Color, String),
    look: Look,
) -> (Rect, Block<'static>) {
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / from_top,
        width,
        height,
    };
    frame.render_widget(Clear, popup);
    let block = Block::bordered()
        .border_style(Style::default().fg(colour))
        .title(Span::styled(title, look.title()));
    (popup, block)
}

fn preset_lines(items: &[String], selected: usize) -> Vec<Line<'static>> {
    items
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let line = Line::from(format!(" {name}"));
            if i == selected {
                line.style(Style::default().add_modifier(Modifier::REVERSED))
            } else {
                line
            }
        })
        .collect()
}

fn popup_width(area: Rect) -> u16 {
    area.width.saturating_sub(4).min(64)
}

/// Cells for the typed text: the popup less its border and the `> ` before the text.
fn prompt_room(area: Rect) -> usize {
    usize::from(popup_width(area)).saturating_sub(4)
}

/// The `w` prompt: which field, the two syntaxes, the values, and why the last ones typed
/// were refused, whole (the status bar would cut a long reason).
fn sweep_lines(app: &App, line: &LineEdit, room: usize, look: Look) -> Vec<Line<'static>> {
    let key = app.selected_field().key;
    let mut lines = vec![Line::from(format!("Values of {key}: a list 80,82.5,85"))];
    lines.extend(prompt_lines(
        "or a range START:STOP:STEP (80:90:2, STOP included)",
        line,
        room,
    ));
    if let Some(status) = app.status.as_ref().filter(|s| s.error) {
        lines.push(Line::styled(
            look.t(&status.text).into_owned(),
            Style::default().fg(Color::Red),
        ));
    }
    lines
}

fn prompt_lines(question: &str, line: &LineEdit, room: usize) -> Vec<Line<'static>> {
    let (before, under, after) = line.window(room);
    vec![
        Line::from(question.to_string()),
        Line::from(vec![
            Span::raw("> "),
            Span::raw(before),
            Span::styled(under, Style::default().add_modifier(Modifier::REVERSED)),
            Span::raw(after),
        ]),
    ]
}
