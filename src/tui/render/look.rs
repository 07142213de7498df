//! Glyphs and colours, with a plain-ASCII fallback for terminals without Unicode (`--ascii`).

use ratatui::buffer::Buffer;
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;
use std::borrow::Cow;

/// The colour of each overlaid variant, in the order the overlay lists them.
const SERIES: [Color; 2] = [Color::Cyan, Color::Magenta];

/// The sweep's curves, one colour per row, from low values to high ones (cycling past
/// eleven). The selected row is drawn in [`SELECTED`] on top of the others.
const SWEEP: [Color; 11] = [
    Color::Blue,
    Color::LightBlue,
    Color::Cyan,
    Color::LightCyan,
    Color::Green,
    Color::LightGreen,
    Color::Yellow,
    Color::LightYellow,
    Color::LightRed,
    Color::Magenta,
    Color::LightMagenta,
];
pub const SELECTED: Color = Color::White;

pub const IMPACT: Color = Color::Red;
pub const CURSOR: Color = Color::Yellow;

/// Combining marks, replaced even in Unicode mode: terminals and multiplexers disagree on
/// their width, which shifts the rest of the line.
const COMBINING: &[(&str, &str)] = &[("α̈", "α''"), ("α̇", "α'"), ("ε̄", "ε-bar")];

/// ASCII words for the rest, applied after [`COMBINING`].
const WORDS: &[(&str, &str)] = &[
    ("‴", "'''"),
    ("ε", "eps"),
    ("α", "alpha"),
    ("γ", "gamma"),
    ("ν", "nu"),
    ("₀", "0"),
    ("·", "."),
    ("²", "^2"),
    ("³", "^3"),
    ("–", "-"),
    ("—", "-"),
    ("−", "-"),
    ("…", "..."),
    ("±", "+/-"),
    ("°", " deg"),
    ("×", "x"),
    ("←", "<-"),
    ("→", "->"),
    ("↑", "up"),
    ("↓", "down"),
    ("≤", "<="),
    ("≥", ">="),
    ("≈", "~"),
    ("⟳", "~"),
    ("▸", ">"),
    ("●", "O"),
    ("✕", "X"),
    ("✗", "x"),
    ("┊", ":"),
    ("│", "|"),
];

#[derive(Debug, Clone, Copy)]
pub struct Look {
    pub ascii: bool,
}

impl Look {
    /// `text` as this terminal can show it.
    pub fn t<'a>(&self, text: &'a str) -> Cow<'a, str> {
        if text.is_ascii() {
            return Cow::Borrowed(text);
        }
        let table: &[&[(&str, &str)]] = if self.ascii {
            &[COMBINING, WORDS]
        } else {
            &[COMBINING]
        };
        let mut out = Cow::Borrowed(text);
        for (from, to) in table.iter().flat_map(|t| t.iter()) {
            if out.contains(from) {
                out = Cow::Owned(out.replace(from, to));
            }
        }
        out
    }

    pub fn series(&self, i: usize) -> Style {
        Style::default().fg(SERIES[i % SERIES.len()])
    }

    pub fn sweep_row(&self, i: usize) -> Style {
        Style::default().fg(SWEEP[i % SWEEP.len()])
    }

    pub fn dim(&self) -> Style {
        Style::default().fg(Color::DarkGray)
    }

    pub fn title(&self) -> Style {
        Style::default().add_modifier(Modifier::BOLD)
    }

    /// Curves: braille by default; in ASCII the first series is drawn with `.`, the second
    /// with `*` (the source marked the minus root with `*`).
    pub fn line_marker(&self, i: usize) -> Marker {
        match (self.ascii, i) {
            (false, _) => Marker::Braille,
            (true, 0) => Marker::Custom('.'),
            (true, _) => Marker::Custom('*'),
        }
    }

    /// The pinned run: braille like the others (it is told apart by its dim colour), `,`
    /// in ASCII.
    pub fn pinned_marker(&self) -> Marker {
        if self.ascii {
            Marker::Custom(',')
        } else {
            Marker::Braille
        }
    }

    pub fn point(&self, unicode: char, ascii: char) -> Marker {
        Marker::Custom(if self.ascii { ascii } else { unicode })
    }

    /// Replaces what is left of Unicode (borders, axes drawn by widgets) with ASCII.
    pub fn finish(&self, buf: &mut Buffer) {
        if !self.ascii {
            return;
        }
        for cell in &mut buf.content {
            let sym = cell.symbol();
            if sym.is_ascii() {
                continue;
            }
            let plain = match sym.chars().next().unwrap_or(' ') {
                '─' | '━' | '═' | '╌' => "-",
                '│' | '┃' | '║' | '╎' => "|",
                '┌' | '┐' | '└' | '┘' | '├' | '┤' | '┬' | '┴' | '┼' | '╭' | '╮' | '╰' | '╯' => {
                    "+"
                }
                '\u{2800}'..='\u{28ff}' => ".",
                '•' | '●' => "o",
                _ => "?",
            };
            cell.set_symbol(plain);
        }
    }
}
