//! The title bar (what is being solved, and whether it is) and the status bar.

use super::look::Look;
use crate::tui::app::App;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;
use tumble_core::preset::fields;

pub fn title(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    let show = |key| fields::display(&app.inputs, key).unwrap_or_default();
    let overlay = match app.overlay {
        crate::tui::variant::Overlay::Single => String::new(),
        crate::tui::variant::Overlay::Roots => " · both roots".into(),
        crate::tui::variant::Overlay::Models => " · both models".into(),
    };
    let root = if app.has_root() {
        format!(" · root {}", show("run.root"))
    } else {
        String::new()
    };
    let mut spans = vec![
        Span::styled(
            " tumble ",
            Style::default()
                .fg(Color::Black)
                .bg(Color::Cyan)
                .add_modifier(Modifier::BOLD),
        ),
        Span::raw(format!(
            " {} · {}{root} · {}{overlay} ",
            app.source,
            show("run.model"),
            show("run.solver"),
        )),
    ];
    if app.solving {
        spans.push(Span::styled(
            look.t(" ⟳ solving… ").into_owned(),
            Style::default()
                .fg(Color::Black)
                .bg(Color::Yellow)
                .add_modifier(Modifier::BOLD),
        ));
    } else if app.failure.is_some() {
        spans.push(Span::styled(
            " run failed ",
            Style::default()
                .fg(Color::White)
                .bg(Color::Red)
                .add_modifier(Modifier::BOLD),
        ));
    }
    if let Some(view) = app.sweep.view.as_ref().filter(|v| v.running()) {
        spans.push(Span::styled(
            format!(" ⟳ sweeping {}/{} ", view.done, view.values.len()),
            Style::default()
                .fg(Color::Black)
                .bg(Color::Yellow)
                .add_modifier(Modifier::BOLD),
        ));
    }
    if let Some(anim) = &app.anim {
        let state = if anim.playing { "playing" } else { "paused" };
        spans.push(Span::styled(
            format!(" {state} t = {:.1} s ×{} ", anim.t, anim.speed_factor()),
            Style::default().fg(Color::Yellow),
        ));
    }
    let line = Line::from(
        spans
            .into_iter()
            .map(|s| Span::styled(look.t(&s.content).into_owned(), s.style))
            .collect::<Vec<_>>(),
    );
    frame.render_widget(Paragraph::new(line), area);
}

pub fn status(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    let line = match &app.status {
        Some(s) if s.error => Line::from(Span::styled(
            format!(" {}", look.t(&s.text)),
            Style::default().fg(Color::Red).add_modifier(Modifier::BOLD),
        )),
        Some(s) => Line::from(Span::styled(
            format!(" {}", look.t(&s.text)),
            Style::default().fg(Color::Green),
        )),
        None => Line::from(Span::styled(look.t(key_bar(app)).into_owned(), look.dim())),
    };
    frame.render_widget(Paragraph::new(line), area);
}

/// The keys that matter now, most used first: a narrow window shows the start.
fn key_bar(app: &App) -> &'static str {
    if app.sweep.view.is_some() {
        " ↑↓ pick a row · Enter set the value · Esc close · u undo · w sweep again · ? help · q quit"
    } else {
        " ? help · ↑↓ move · Enter edit · +/- nudge · w sweep · u undo · r root · m model · b c overlay · Space play · q quit"
    }
}
