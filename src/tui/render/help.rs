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
    ("< >", "scroll the summary"),
    ("", "Runs"),
    ("r", "root of α‴: plus/minus"),
    ("m", "next model"),
    ("b", "both roots (minus *)"),
    ("c", "all models"),
    ("o", "pin this run to compare"),
    ("w", "sweep a typed list/range"),
    ("d", "dispersion of these inputs"),
    ("", "Files"),
    ("p", "open a preset"),
    ("s", "save as a preset file"),
    ("e", "export time series CSV"),
    ("", "Animation"),
    ("Space", "play / pause the whole run"),
    ("[ ]", "slower / faster (1×–100×)"),
    ("← →", "step a sample (Shift: 10)"),
    ("Esc", "close pane; stop animation"),
    ("", "Other"),
    ("↑↓ Enter", "in a sweep: pick, set it"),
    ("?", "this help"),
    ("q  Ctrl-C", "quit"),
];

pub const NOTES: &[&str] = &[
    "Fall modes. OM, oscillatory mode: the body rocks about a centre angle, with a period \
     and an amplitude (centre±ampl). FRM, full-revolution mode: the body tumbles, α keeps \
     growing, and the summary gives the range of α̇ instead. FRM->OM 41s: tumbling until \
     41 s, then rocking; OM->FRM the other way round.",
    "Wrapped centre. α is never wrapped: α(t) is drawn unwrapped. The centre of an \
     oscillation is wrapped to -180..180 deg, so a body rocking between 85 and 258 deg, \
     nose backwards, has centre -177.5 (= 182.5) with amplitude 75.3.",
    "Two frames. The model solves in a frame that falls freely from the release point: \
     V(t), γ and the dial's velocity are that frame's, not the ground's. Values marked _w \
     (impact V_w, impact γ_w) are world values, what the ground sees; X and Z are world \
     positions. The body's axis is at θ = α + γ.",
    "ε̄ = -ε C_D0² / C_Mα, at release: 0 < ε̄ < 8 oscillates (every real rocket, about \
     1.9e-6 for Ariane 5), ε̄ ≥ 8 turns without oscillating, ε̄ < 0 is statically unstable; \
     small-angle case names which.",
    "α' and α'' are the pitch rate dα/dt and d²α/dt², written with dots over the α in the \
     CLI (terminals disagree on the width of a dot over a letter): deg/s and deg/s² \
     on screen and in the CLI's tables; the exported CSV names its own units \
     (alpha_acc_rad_s2). model is run.model: reduced (the source's closed form, with a root of α‴ \
     to choose: plus, or minus *) or direct (no root).",
    "Inertia: the default I = mR²/2 is the source's choice (auto). For a realistic pitch \
     inertia set rocket.inertia_kg_m2, e.g. m(R²/4 + l²/12) ≈ 1.67e8 kg·m² for Ariane 5 \
     (oscillations about 7.6× slower); type auto or nothing to go back.",
    "Sweep: w asks for the values, a list (80,82.5,85) or a range START:STOP:STEP (STOP \
     included), as tumble sweep's --values and --range take them; it starts with 11 values \
     around the field's own, which Enter runs. Rows fill in as their runs finish.",
    "Compare: o pins the run on screen; it stays, dimmed, through edits and preset loads, \
     its summary in the last column. o again clears it.",
    "Dispersion: d runs the current inputs' dispersion in the background, at most 2000 \
     samples (tumble mc runs more), drawn from the preset's [dispersion] table; a preset \
     without one gets normal spreads around the current values: initial.alpha_deg sigma \
     2 deg, initial.alpha_rate_deg_s sigma 0.5 deg/s, initial.speed_m_s sigma 5 %, \
     rocket.mass_kg sigma 5 %. The pane gives each fall mode's probability with its 95 % \
     Wilson interval, the 5/50/95 % quantiles of impact X with their 95 % intervals, the \
     one-sided Wilks bounds (95 % confidence) and the histogram by mode. An edit, undo or \
     preset load cancels it or clears its result; then d runs the new inputs. d or Esc closes it.",
    "p lists ./presets/*.toml too; s saves there. Files are replaced whole, never half-written.",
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
        .map(|n| wrapped_rows(n, note_width))
        .sum::<u16>();
    let height = (key_rows + note_rows + 3).min(area.height);
    let title = (
        Color::Cyan,
        look.t(" Help · ↑ ↓ scroll · Esc closes ").into_owned(),
    );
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
    // Scrolled by ↑↓, never past the end of the notes.
    let hidden = note_rows.saturating_sub(notes_area.height);
    let scroll = app.help_scroll.min(hidden);
    frame.render_widget(
        Paragraph::new(notes)
            .wrap(Wrap { trim: true })
            .scroll((scroll, 0)),
        notes_area,
    );
    if scroll < hidden {
        let more = Line::from(Span::styled(
            look.t(" ↓ more ").into_owned(),
            Style::default().fg(Color::Yellow),
        ))
        .right_aligned();
        let bottom = Rect {
            y: popup.y + popup.height - 1,
            height: 1,
            ..popup
        };
        frame.render_widget(more, bottom);
    }
}

/// Rows `text` takes when wrapped at words into `width` columns, as the paragraph does.
pub(super) fn wrapped_rows(text: &str, width: u16) -> u16 {
    let width = usize::from(width.max(1));
    let mut rows = 1;
    let mut used = 0;
    for word in text.split_whitespace() {
        let w = word.chars().count();
        let need = if used == 0 { w } else { used + 1 + w };
        if need <= width {
            used = need;
        } else {
            rows += 1 + (w.saturating_sub(1) / width) as u16;
            used = if w > width { w % width } else { w };
        }
    }
    rows
}
