//! The title bar (what is being solved, and whether it is) and the status bar.

use super::look::Look;
use crate::tui::app::App;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;
use tumble_core::preset::fields;

/// The title bar drops its least useful words until it fits: the solver first, then the
/// overlay's and the root's names (the summary's header names them too).
pub fn title(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    for detail in (0..=3).rev() {
        let line = title_line(app, look, detail);
        if detail == 0 || line.width() <= usize::from(area.width) {
            frame.render_widget(Paragraph::new(line), area);
            return;
        }
    }
}

fn title_line(app: &App, look: Look, detail: u8) -> Line<'static> {
    let show = |key| fields::display(&app.inputs, key).unwrap_or_default();
    let overlay = match app.overlay {
        crate::tui::variant::Overlay::Single => String::new(),
        crate::tui::variant::Overlay::Roots => " · both roots".into(),
        crate::tui::variant::Overlay::Models => " · all models".into(),
    };
    let overlay = if detail >= 2 { overlay } else { String::new() };
    let root = if app.has_root() && detail >= 1 {
        format!(" · root {}", show("run.root"))
    } else {
        String::new()
    };
    let solver = if detail >= 3 {
        format!(" · {}", show("run.solver"))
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
            " {} · {}{root}{solver}{overlay} ",
            app.source,
            show("run.model"),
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
        let run = app.shown.as_ref().and_then(|s| s.primary());
        let after = if anim.after_impact(run) {
            " after impact"
        } else {
            ""
        };
        spans.push(Span::styled(
            format!(
                " {state} t = {:.1} s ×{}{after} ",
                anim.t,
                anim.speed_factor()
            ),
            Style::default().fg(Color::Yellow),
        ));
    }
    if let Some(p) = &app.pinned {
        spans.push(Span::styled(format!(" pin {} ", p.label), look.dim()));
    }
    Line::from(
        spans
            .into_iter()
            .map(|s| Span::styled(look.t(&s.content).into_owned(), s.style))
            .collect::<Vec<_>>(),
    )
}

/// Always at the right end of the status bar, whatever else it says.
const ALWAYS: &str = " ? help · q quit ";

pub fn status(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    let always = look.t(ALWAYS).into_owned();
    let room = usize::from(area.width).saturating_sub(always.chars().count());
    let left = match &app.status {
        Some(s) => {
            let style = if s.error {
                Style::default().fg(Color::Red).add_modifier(Modifier::BOLD)
            } else {
                Style::default().fg(Color::Green)
            };
            Span::styled(fit(&format!(" {}", look.t(&s.text)), room), style)
        }
        None => Span::styled(key_bar(app, look, room), look.dim()),
    };
    let pad = room.saturating_sub(left.content.chars().count());
    let line = Line::from(vec![
        left,
        Span::raw(" ".repeat(pad)),
        Span::styled(always, look.dim()),
    ]);
    frame.render_widget(Paragraph::new(line), area);
}

/// `text` in `room` characters, its end replaced by `…` when cut.
fn fit(text: &str, room: usize) -> String {
    if text.chars().count() <= room {
        text.to_string()
    } else {
        let mut s: String = text.chars().take(room.saturating_sub(1)).collect();
        s.push('~');
        s
    }
}

/// The keys that matter now, most used first, as many as fit in `room`.
fn key_bar(app: &App, look: Look, room: usize) -> String {
    let keys: &[&str] = if app.sweep.view.is_some() {
        &[
            "↑↓ pick a row",
            "Enter set the value",
            "Esc close",
            "u undo",
            "w sweep again",
        ]
    } else {
        &[
            "↑↓ move",
            "Enter edit",
            "+/- nudge",
            "Space play",
            "o pin",
            "w sweep",
            "d disperse",
            "u undo",
            "r root",
            "m model",
            "b c overlay",
        ]
    };
    let mut out = String::new();
    for k in keys {
        let k = look.t(k);
        if out.chars().count() + k.chars().count() + 3 > room {
            break;
        }
        out.push(' ');
        out.push_str(&k);
        out.push_str(&look.t(" ·"));
    }
    out
}
