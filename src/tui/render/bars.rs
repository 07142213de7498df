//! The title bar (what is being solved, and whether it is) and the status bar.

use super::look::Look;
use crate::tui::app::App;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;
use tumble::preset::fields;

pub fn title(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    let show = |key| fields::display(&app.inputs, key).unwrap_or_default();
    let overlay = match app.overlay {
        crate::tui::variant::Overlay::Single => String::new(),
        crate::tui::variant::Overlay::Roots => " · both roots".into(),
        crate::tui::variant::Overlay::Models => " · both models".into(),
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
            " {} · {} · root {} · {}{overlay} ",
            app.source,
            show("run.model"),
            show("run.root"),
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
        Some(s) => Line::from(Span::styled(format!(" {}", look.t(&s.text)), Style::default().fg(Color::Green))),
        None => Line::from(Span::styled(
            look.t(" ? help · ↑↓ move · Enter edit · +/- nudge · u undo · r root · b both roots · m model · c compare · Space play · q quit")
                .into_owned(),
            look.dim(),
        )),
    };
    frame.render_widget(Paragraph::new(line), area);
}
