//! The help overlay: every key, and what the numbers mean.

use super::look::Look;
use crate::tui::app::App;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Wrap};

/// (keys, what they do); an entry with no keys is a heading.
pub const KEYS: &[(&str, &str)] = &[
    ("", "Parameters"),
    ("↑ ↓  j k", "move between fields"),
    ("Tab S-Tab", "next / previous pane"),
    ("Enter", "edit; Enter/Esc ends it"),
    ("+ -", "nudge; choices cycle"),
    ("PgUp PgDn", "ten steps (Shift, _)"),
    ("u", "undo the last change"),
    ("", "Runs"),
    ("r", "root of α‴: plus/minus"),
    ("m", "model: reduced/direct"),
    ("b", "both roots (minus *)"),
    ("c", "both models"),
    ("o", "pin this run to compare"),
    ("w", "sweep the field around it"),
    ("", "Files"),
    ("p", "open a preset"),
    ("s", "save as a preset file"),
    ("e", "export time series CSV"),
    ("", "Animation"),
    ("Space", "play / pause the whole run"),
    ("[ ]", "slower / faster (1× to 100×)"),
    ("← →", "step a sample (Shift: 10)"),
    ("Esc", "stop animation or sweep"),
    ("", "Other"),
    ("↑↓ Enter", "in a sweep: pick, set it"),
    ("?", "this help"),
    ("q  Ctrl-C", "quit"),
];

pub const NOTES: &[&str] = &[
    "Inertia: the default I = mR²/2 is the source's choice. For a realistic pitch inertia \
     set rocket.inertia_kg_m2, e.g. m(R²/4 + l²/12) ≈ 1.67e8 kg·m² for Ariane 5 \
     (oscillations about 7.6× slower).",
    "p lists ./presets/*.toml too; s saves there. Files are replaced whole, never half-written.",
    "V is the model's speed in the free-falling frame, not the ground speed.",
    "OM: oscillating. FRM: tumbling. ε̄: the small-angle regime at release.",
];

fn key_lines(look: Look, keys: &[(&str, &str)]) -> Vec<Line<'static>> {
    let width = keys
        .iter()
        .map(|(k, _)| look.t(k).chars().count())
        .max()
        .unwrap_or(0)
        + 2;
    keys.iter()
        .map(|(k, what)| {
            if k.is_empty() {
                return Line::from(Span::styled(what.to_string(), look.title().fg(Color::Cyan)));
            }
            let k = look.t(k);
            let pad = width.saturating_sub(k.chars().count());
            Line::from(vec![
                Span::styled(
                    format!(" {k}{}", " ".repeat(pad)),
                    Style::default().fg(Color::Yellow),
                ),
                Span::raw(look.t(what).into_owned()),
            ])
        })
        .collect()
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, look: Look) {
    let width = area.width.saturating_sub(2).min(96);
    let two_columns = width >= 72;
    let split = KEYS
        .iter()
        .position(|(k, w)| k.is_empty() && *w == "Files")
        .unwrap_or(0);
    let columns: Vec<&[(&str, &str)]> = if two_columns {
        vec![&KEYS[..split], &KEYS[split..]]
    } else {
        vec![KEYS]
    };
    let key_rows = columns.iter().map(|c| c.len()).max().unwrap_or(0) as u16;
    // A failed run's reason, whole: the summary pane has room for its start only.
    let failure = app
        .failure
        .as_ref()
        .map(|why| format!("{} {why}", look.t("✗ The last run failed:")));
    let texts: Vec<String> = failure
        .into_iter()
        .chain(NOTES.iter().map(|n| look.t(n).into_owned()))
        .collect();
    let notes: Vec<Line> = texts
        .iter()
        .enumerate()
        .map(|(i, n)| {
            let line = Line::from(n.clone());
            if i == 0 && app.failure.is_some() {
                line.style(Style::default().fg(Color::Red))
            } else {
                line
            }
        })
        .collect();
    let note_width = width.saturating_sub(2).max(1);
    let note_rows = texts
        .iter()
        .map(|n| (n.chars().count() as u16).div_ceil(note_width))
        .sum::<u16>()
        // Words wrap before the edge: a line of slack.
        + 1;
    let height = (key_rows + note_rows + 3).min(area.height);
    let title = (Color::Cyan, " Help · Esc closes ".to_string());
    let (popup, block) = super::popup::open_box(frame, area, (width, height), 2, title, look);
    let inner = block.inner(popup);
    frame.render_widget(block, popup);
    let [keys_area, _, notes_area] = Layout::vertical([
        Constraint::Length(key_rows),
        Constraint::Length(1),
        Constraint::Fill(1),
    ])
    .areas(inner);
    let column_areas =
        Layout::horizontal(vec![Constraint::Fill(1); columns.len()]).split(keys_area);
    for (keys, rect) in columns.iter().zip(column_areas.iter()) {
        frame.render_widget(Paragraph::new(key_lines(look, keys)), *rect);
    }
    frame.render_widget(Paragraph::new(notes).wrap(Wrap { trim: true }), notes_area);
}
