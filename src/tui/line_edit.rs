//! A one-line text editor for field values and file names: insert, delete, move.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct LineEdit {
    chars: Vec<char>,
    /// Cursor position, in characters.
    cursor: usize,
}

impl LineEdit {
    pub fn new(text: &str) -> Self {
        let chars: Vec<char> = text.chars().collect();
        let cursor = chars.len();
        Self { chars, cursor }
    }

    pub fn text(&self) -> String {
        self.chars.iter().collect()
    }

    pub fn cursor(&self) -> usize {
        self.cursor
    }

    /// What `width` cells show of the line, scrolled to keep the cursor in view: the text
    /// before the cursor, the character under it (a space at the end) and the text after.
    pub fn window(&self, width: usize) -> (String, String, String) {
        let width = width.max(1);
        let start = (self.cursor + 1).saturating_sub(width);
        let end = (start + width).min(self.chars.len() + 1);
        let before = self.chars[start..self.cursor].iter().collect();
        let under = self
            .chars
            .get(self.cursor)
            .map_or(" ".into(), |c| c.to_string());
        let after = self
            .chars
            .get(self.cursor + 1..end.max(self.cursor + 1).min(self.chars.len()))
            .map_or(String::new(), |s| s.iter().collect());
        (before, under, after)
    }

    /// Applies an editing key; returns false for keys it does not handle.
    pub fn handle(&mut self, key: KeyEvent) -> bool {
        let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
        match key.code {
            KeyCode::Char('u') if ctrl => {
                self.chars.drain(..self.cursor);
                self.cursor = 0;
            }
            KeyCode::Char('a') if ctrl => self.cursor = 0,
            KeyCode::Char('e') if ctrl => self.cursor = self.chars.len(),
            KeyCode::Char(c) if !ctrl => {
                self.chars.insert(self.cursor, c);
                self.cursor += 1;
            }
            KeyCode::Backspace if self.cursor > 0 => {
                self.cursor -= 1;
                self.chars.remove(self.cursor);
            }
            KeyCode::Delete if self.cursor < self.chars.len() => {
                self.chars.remove(self.cursor);
            }
            KeyCode::Left => self.cursor = self.cursor.saturating_sub(1),
            KeyCode::Right => self.cursor = (self.cursor + 1).min(self.chars.len()),
            KeyCode::Home => self.cursor = 0,
            KeyCode::End => self.cursor = self.chars.len(),
            KeyCode::Backspace | KeyCode::Delete => {}
            _ => return false,
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(code: KeyCode) -> KeyEvent {
        KeyEvent::new(code, KeyModifiers::NONE)
    }

    #[test]
    fn typing_goes_in_at_the_cursor() {
        let mut e = LineEdit::new("15");
        e.handle(key(KeyCode::Left));
        e.handle(key(KeyCode::Char('2')));
        assert_eq!((e.text().as_str(), e.cursor()), ("125", 2));
        e.handle(key(KeyCode::Backspace));
        e.handle(key(KeyCode::Home));
        e.handle(key(KeyCode::Delete));
        assert_eq!(e.text(), "5");
        assert!(!e.handle(key(KeyCode::Enter)));
    }

    #[test]
    fn a_long_line_scrolls_to_keep_the_cursor_in_view() {
        let mut e = LineEdit::new("abcdefghij");
        assert_eq!(e.window(4), ("hij".into(), " ".into(), String::new()));
        e.handle(key(KeyCode::Home));
        assert_eq!(e.window(4), (String::new(), "a".into(), "bcd".into()));
        assert_eq!(
            e.window(20),
            (String::new(), "a".into(), "bcdefghij".into())
        );
    }
}
