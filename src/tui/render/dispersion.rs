//! The dispersion pane (`d`): progress, the mode probabilities with their Wilson intervals,
//! the impact-X quantiles with their intervals and the Wilks bounds, and the histogram of
//! impact X split by mode. It covers the summary and the charts, or the whole body where
//! they are too narrow for it.

use super::layout::Areas;
use super::look::Look;
use crate::tui::app::{App, Mode};
use crate::tui::dispersion::{DispersionView, State};
use crate::tui::values::compact;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};
use tumble_core::dispersion::histogram::{Histogram, MARKS};
use tumble_core::dispersion::stats::{Interval, MetricStats, Tolerance};
use tumble_core::dispersion::summary::Summary;

/// Narrower than this, the summary and charts side leaves the pane no room: it takes the body.
const MIN_SIDE_WIDTH: u16 = 60;
/// From this inner width on, the histogram sits beside the numbers.
const TWO_COLUMNS: u16 = 76;
/// The numbers' column, when the histogram sits beside it.
const NUMBERS_WIDTH: u16 = 44;
/// Most bins of the histogram; fewer where there are fewer rows.
const MAX_BINS: usize = 24;
/// The quantiles shown of impact X.
const QUANTILES: [&str; 3] = ["0.05", "0.5", "0.95"];
/// Each mode's colour, in the order of [`KINDS`].
const COLOURS: [Color; 5] = [
    Color::Green,
    Color::Red,
    Color::Yellow,
    Color::Magenta,
    Color::Gray,
];

/// Where the pane goes: over the summary and the charts, or over the whole body where that
/// side is too narrow; nowhere while a value is typed in that case (it would hide it).
pub fn cover(areas: &Areas, app: &App) -> Option<Rect> {
    let side = areas
        .summary
        .union(areas.trajectory)
        .union(areas.alpha)
        .union(areas.speed);
    if side.width >= MIN_SIDE_WIDTH {
        Some(side)
    } else if matches!(app.mode, Mode::Edit { .. }) {
        None
    } else {
        Some(areas.body)
    }
}

pub fn render(frame: &mut Frame, area: Rect, view: &DispersionView, look: Look) {
    frame.render_widget(Clear, area);
    let block = block(view, look);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let summary = match (&view.state, &view.summary) {
        (State::Cleared { was_running }, _) => return cleared(frame, inner, *was_running, look),
        (_, Some(s)) => s,
        (_, None) => {
            let text = vec![
                state_line(view, look),
                Line::from(look.t("waiting for the first samples…").into_owned()),
            ];
            return frame.render_widget(Paragraph::new(text), inner);
        }
    };
    let numbers = numbers(view, summary, look);
    let (left, right) = if inner.width >= TWO_COLUMNS {
        let [l, _, r] = Layout::horizontal([
            Constraint::Length(NUMBERS_WIDTH),
            Constraint::Length(1),
            Constraint::Fill(1),
        ])
        .areas(inner);
        (l, r)
    } else {
        let [t, b] = Layout::vertical([
            Constraint::Length(numbers.len() as u16),
            Constraint::Fill(1),
        ])
        .areas(inner);
        (t, b)
    };
    frame.render_widget(Paragraph::new(numbers), left);
    histogram(frame, right, view, look);
}

fn block(view: &DispersionView, look: Look) -> Block<'static> {
    let title = format!(
        " Dispersion of {} · {} samples · seed {} ",
        view.header.preset, view.samples, view.header.seed
    );
    let keys = match view.state {
        State::Cleared { .. } => " d reruns · Esc closes ",
        _ => " d or Esc closes · an edit clears it ",
    };
    Block::bordered()
        .border_style(Style::default().fg(Color::Cyan))
        .title(Span::styled(look.t(&title).into_owned(), look.title()))
        .title_bottom(
            Line::from(Span::styled(look.t(keys).into_owned(), look.dim())).right_aligned(),
        )
}

fn cleared(frame: &mut Frame, area: Rect, was_running: bool, look: Look) {
    let what = if was_running {
        "Cancelled: the inputs changed before the dispersion finished."
    } else {
        "Cleared: the inputs changed, so the dispersion shown would be stale."
    };
    let text = vec![
        Line::styled(
            look.t(what).into_owned(),
            Style::default().fg(Color::Yellow),
        ),
        Line::from(""),
        Line::from(
            look.t("d runs the dispersion of the new inputs · Esc closes")
                .into_owned(),
        ),
    ];
    frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: true }), area);
}

fn state_line(view: &DispersionView, look: Look) -> Line<'static> {
    let (text, style) = match &view.state {
        State::Running => (
            format!("⟳ {}/{} samples…", view.done(), view.samples),
            Style::default()
                .fg(Color::Yellow)
                .add_modifier(Modifier::BOLD),
        ),
        State::Finished(t) => (
            format!("{} samples in {:.2} s", view.done(), t.as_secs_f64()),
            Style::default().fg(Color::Green),
        ),
        State::Failed(why) => (format!("✗ failed: {why}"), Style::default().fg(Color::Red)),
        State::Cleared { .. } => (String::new(), Style::default()),
    };
    Line::styled(look.t(&text).into_owned(), style)
}

fn interval(i: Option<&Interval>) -> String {
    match i {
        Some(Interval::Bounds([lo, hi])) => format!("{} – {}", compact(*lo), compact(*hi)),
        Some(Interval::Needs { needs_samples }) => format!("needs {needs_samples} samples"),
        None => String::new(),
    }
}

/// The numbers' lines, every label whole in [`NUMBERS_WIDTH`] columns.
fn numbers(view: &DispersionView, s: &Summary, look: Look) -> Vec<Line<'static>> {
    let heading = |t: &str| Line::styled(look.t(t).into_owned(), look.title().fg(Color::Cyan));
    let from = if view.from_table {
        "from the preset's [dispersion]"
    } else {
        "at the explorer's spreads (? help)"
    };
    let mut lines = vec![
        state_line(view, look),
        Line::from(format!(
            "failed {} · never landed {}",
            view.accumulator.failed, view.accumulator.not_landed
        )),
        Line::from(format!("{} keys {from}", view.keys.len())),
        heading(&format!("{:<16}{:>8}  95 % Wilson", "fall mode", "p")),
    ];
    for (m, (name, share)) in s.modes.0.iter().enumerate() {
        let p = share.probability.map_or("–".into(), |p| format!("{p:.4}"));
        let ci = share
            .ci95
            .map_or(String::new(), |[lo, hi]| format!("{lo:.4} – {hi:.4}"));
        let (c, style) = mark(m, look);
        lines.push(Line::from(vec![
            Span::styled(format!("{c} "), style),
            Span::styled(format!("{:<14}", look.t(name)), style),
            Span::raw(look.t(&format!("{p:>8}  {ci}")).into_owned()),
        ]));
    }
    let x: &MetricStats = &s.impact.x_m;
    lines.push(heading(&format!(
        "{:<16}{:>8}  95 % CI",
        "impact X (m)", "value"
    )));
    for q in QUANTILES {
        let value = x
            .quantiles
            .get(q)
            .copied()
            .flatten()
            .map_or("–".into(), compact);
        let ci = interval(x.quantile_ci95.get(q));
        lines.push(Line::from(
            look.t(&format!("  q{q:<13}{value:>8}  {ci}")).into_owned(),
        ));
    }
    lines.push(heading(&format!(
        "{:<16}{:>8}{:>8}{:>4}",
        "Wilks 95 % conf", "lower", "upper", "k"
    )));
    for (p, t) in &x.tolerance_95conf.0 {
        let text = match t {
            Tolerance::Bounds { lower, upper, k } => format!(
                "  {p:<14}{:>8}{:>8}{k:>4}",
                compact(*lower),
                compact(*upper)
            ),
            Tolerance::Needs { needs_samples } => {
                format!("  {p:<14}  needs {needs_samples} samples")
            }
        };
        lines.push(Line::from(text));
    }
    lines
}

/// The character a mode's share of a bar is drawn with: a block in its colour, or its mark
/// where the terminal has no Unicode or no colour.
fn mark(m: usize, look: Look) -> (char, Style) {
    let style = Style::default().fg(COLOURS[m]);
    if look.ascii || look.mono {
        (MARKS[m], style)
    } else {
        ('█', style)
    }
}

fn histogram(frame: &mut Frame, area: Rect, view: &DispersionView, look: Look) {
    let bins = MAX_BINS.min(usize::from(area.height.saturating_sub(1)));
    let Some(h) = (bins > 0)
        .then(|| Histogram::impact_x(&view.accumulator, bins))
        .flatten()
    else {
        let text = look.t("impact X: no sample has landed yet").into_owned();
        return frame.render_widget(Paragraph::new(text), area);
    };
    let legend = Span::styled(
        look.t("impact X (m), bars by mode").into_owned(),
        look.title().fg(Color::Cyan),
    );
    let labels: Vec<String> = (0..h.counts.len()).map(|b| compact(h.start(b))).collect();
    let label_width = labels.iter().map(String::len).max().unwrap_or(0);
    let count_width = h.most().to_string().len();
    let bar_room = usize::from(area.width).saturating_sub(label_width + count_width + 3);
    let mut lines = vec![Line::from(legend)];
    for (b, (c, label)) in h.counts.iter().zip(&labels).enumerate() {
        let mut spans = vec![Span::raw(format!("{label:>label_width$} ")), Span::raw("│")];
        for (m, len) in h.bar(b, bar_room).into_iter().enumerate() {
            let (ch, style) = mark(m, look);
            spans.push(Span::styled(ch.to_string().repeat(len), style));
        }
        spans.push(Span::raw(format!(" {}", c.iter().sum::<u64>())));
        lines.push(Line::from(
            spans
                .into_iter()
                .map(|s| Span::styled(look.t(&s.content).into_owned(), s.style))
                .collect::<Vec<_>>(),
        ));
    }
    frame.render_widget(Paragraph::new(lines), area);
}

#[cfg(test)]
mod tests {
    use crate::tui::dispersion::{DEFAULT_SPREAD, MAX_SAMPLES};

    #[test]
    fn the_help_states_the_default_spreads_and_the_cap() {
        let note = super::super::help::NOTES
            .iter()
            .find(|n| n.starts_with("Dispersion"))
            .expect("a note on d");
        let note = note.split_whitespace().collect::<Vec<_>>().join(" ");
        for (key, _, _, said) in DEFAULT_SPREAD {
            assert!(note.contains(&format!("{key} {said}")), "{key}: {note}");
        }
        assert!(
            note.contains(&format!("at most {MAX_SAMPLES} samples")),
            "{note}"
        );
    }
}
