//! Glyphs and colours, with a plain-ASCII fallback for terminals without Unicode (`--ascii`).

use ratatui::buffer::Buffer;
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;
use std::borrow::Cow;

/// The colour of each overlaid variant, in the order the overlay lists them.
const SERIES: [Color; 3] = [Color::Cyan, Color::Magenta, Color::LightGreen];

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
    ("θ", "th"),
    ("∞", "inf"),
    ("§", "S"),
    ("✓", "ok"),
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

#[derive(Debug, Clone, Copy, Default)]
pub struct Look {
    pub ascii: bool,
    /// No colours at all (a vt100 or a dumb terminal): emphasis by bold and reverse only.
    pub mono: bool,
}

/// What the terminal can draw, from the environment the explorer starts in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Caps {
    /// Only ASCII: the locale is not UTF-8, or the terminal cannot draw Unicode.
    pub ascii: bool,
    /// No colours.
    pub mono: bool,
}

/// Terminals that draw no Unicode, whatever the locale says.
const PLAIN_TERMS: [&str; 3] = ["vt100", "linux", "dumb"];
/// Terminals without colour.
const MONO_TERMS: [&str; 2] = ["vt100", "dumb"];

/// Reads `LC_ALL`, `LC_CTYPE`, `LANG` (the first one set decides, as in C's setlocale) and
/// `TERM` through `var`. An unset locale is the C locale, which is ASCII.
pub fn detect(var: impl Fn(&str) -> Option<String>) -> Caps {
    let locale = ["LC_ALL", "LC_CTYPE", "LANG"]
        .iter()
        .find_map(|k| var(k).filter(|v| !v.is_empty()))
        .unwrap_or_default()
        .to_ascii_lowercase();
    let utf8 = locale.contains("utf-8") || locale.contains("utf8");
    let term = var("TERM").unwrap_or_default();
    let base = term.split('-').next().unwrap_or_default();
    Caps {
        ascii: !utf8 || PLAIN_TERMS.contains(&base),
        mono: MONO_TERMS.contains(&base),
    }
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
        if self.mono {
            for cell in &mut buf.content {
                cell.fg = Color::Reset;
                cell.bg = Color::Reset;
                cell.modifier.remove(Modifier::DIM);
            }
        }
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
                // Anything that slipped past [`Look::t`]: a mark, never a `?` that reads
                // like part of the text.
                '·' => ".",
                '…' => ".",
                '–' | '—' | '−' => "-",
                _ => "#",
            };
            cell.set_symbol(plain);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn caps(vars: &[(&str, &str)]) -> Caps {
        detect(|k| {
            vars.iter()
                .find(|(name, _)| *name == k)
                .map(|(_, v)| v.to_string())
        })
    }

    #[test]
    fn the_locale_and_term_choose_ascii_and_colour() {
        let utf8 = [("LANG", "en_GB.UTF-8"), ("TERM", "xterm-256color")];
        assert_eq!(caps(&utf8), Caps::default());
        assert!(caps(&[("LANG", "C"), ("TERM", "xterm")]).ascii);
        assert!(
            caps(&[("TERM", "xterm")]).ascii,
            "no locale is the C locale"
        );
        // LC_ALL wins over LANG, LC_CTYPE over LANG.
        assert!(caps(&[("LC_ALL", "POSIX"), ("LANG", "en_US.UTF-8")]).ascii);
        assert!(!caps(&[("LC_CTYPE", "C.utf8"), ("LANG", "C")]).ascii);
        for term in ["vt100", "linux", "dumb"] {
            let c = caps(&[("LANG", "C.UTF-8"), ("TERM", term)]);
            assert!(c.ascii, "{term}");
            assert_eq!(c.mono, term != "linux", "{term}");
        }
    }
}
