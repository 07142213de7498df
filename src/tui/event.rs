//! The one event enum of the explorer and the thread that feeds terminal input into it.
//! The solver worker, the sweep pool and the dispersion pool send on the same channel.
//! The main loop blocks on the receiving end, so an idle explorer uses no CPU.

use super::disperser::Update;
use super::sweeper::Swept;
use super::worker::Solved;
use crossterm::event::{self as term, KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use std::sync::mpsc::Sender;
use std::time::Duration;
use tumble_core::sim::Run;

/// How long a lone Esc waits for the rest of an escape sequence. Over a slow link the
/// terminal's `Esc [ C` (→) can arrive in pieces that crossterm reads as Esc, `[`, `C`.
pub const ESC_WAIT: Duration = Duration::from_millis(80);

pub enum Event {
    Key(KeyEvent),
    /// The terminal changed size; the next draw lays the screen out again.
    Resize,
    Solved(Solved),
    /// One run of the sweep of this generation has finished.
    SweepRow {
        generation: u64,
        row: usize,
        outcome: Box<Result<Run, String>>,
    },
    Swept(Swept),
    /// A block of the dispersion (`d`) of some generation, or its end.
    Dispersion(Update),
}

/// Joins an escape sequence that arrived in pieces: Esc, then `[` and its final
/// characters, become the key the sequence names. Anything else comes out as it went in.
#[derive(Debug, Default)]
pub struct EscJoiner {
    /// Esc seen, and what followed it so far (`[` and any digits).
    pending: Option<String>,
}

impl EscJoiner {
    /// Whether a sequence has begun: the caller then waits [`ESC_WAIT`] at most for more.
    pub fn waiting(&self) -> bool {
        self.pending.is_some()
    }

    /// The keys that `key` completes.
    pub fn push(&mut self, key: KeyEvent) -> Vec<KeyEvent> {
        let plain = key.modifiers.difference(KeyModifiers::SHIFT).is_empty();
        let Some(mut seq) = self.pending.take() else {
            if key.code == KeyCode::Esc && key.modifiers.is_empty() {
                self.pending = Some(String::new());
                return Vec::new();
            }
            return vec![key];
        };
        match key.code {
            KeyCode::Char(c) if plain && seq.is_empty() && (c == '[' || c == 'O') => {
                seq.push(c);
                self.pending = Some(seq);
                Vec::new()
            }
            KeyCode::Char(c) if plain && !seq.is_empty() && (c.is_ascii_digit() || c == ';') => {
                seq.push(c);
                self.pending = Some(seq);
                Vec::new()
            }
            KeyCode::Char(c) if plain && !seq.is_empty() => match sequence_key(&seq[1..], c) {
                Some(code) => vec![KeyEvent::new(code, modifiers_of(code))],
                None => {
                    let mut out = Self::spelled(&seq);
                    out.push(key);
                    out
                }
            },
            _ => {
                let mut out = Self::spelled(&seq);
                out.extend(self.push(key));
                out
            }
        }
    }

    /// Nothing more came within [`ESC_WAIT`]: what was held back, as typed.
    pub fn flush(&mut self) -> Vec<KeyEvent> {
        self.pending
            .take()
            .map_or_else(Vec::new, |s| Self::spelled(&s))
    }

    fn spelled(seq: &str) -> Vec<KeyEvent> {
        std::iter::once(KeyEvent::new(KeyCode::Esc, KeyModifiers::NONE))
            .chain(
                seq.chars()
                    .map(|c| KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE)),
            )
            .collect()
    }
}

fn modifiers_of(code: KeyCode) -> KeyModifiers {
    if code == KeyCode::BackTab {
        KeyModifiers::SHIFT
    } else {
        KeyModifiers::NONE
    }
}

/// The key of a CSI or SS3 sequence with parameters `params` and final character `last`.
fn sequence_key(params: &str, last: char) -> Option<KeyCode> {
    Some(match (params, last) {
        ("", 'A') => KeyCode::Up,
        ("", 'B') => KeyCode::Down,
        ("", 'C') => KeyCode::Right,
        ("", 'D') => KeyCode::Left,
        ("", 'H') | ("1", '~') => KeyCode::Home,
        ("", 'F') | ("4", '~') => KeyCode::End,
        ("", 'Z') => KeyCode::BackTab,
        ("3", '~') => KeyCode::Delete,
        ("5", '~') => KeyCode::PageUp,
        ("6", '~') => KeyCode::PageDown,
        _ => return None,
    })
}

/// Forwards key presses and resizes until the terminal or the receiver goes away.
pub fn spawn_input_thread(events: Sender<Event>) {
    std::thread::Builder::new()
        .name("tumble-input".into())
        .spawn(move || {
            let mut joiner = EscJoiner::default();
            let send =
                |keys: Vec<KeyEvent>| keys.into_iter().all(|k| events.send(Event::Key(k)).is_ok());
            loop {
                // After a lone Esc, wait a little for the rest of a sequence.
                if joiner.waiting() && !term::poll(ESC_WAIT).unwrap_or(false) {
                    if !send(joiner.flush()) {
                        break;
                    }
                    continue;
                }
                let Ok(event) = term::read() else { break };
                let ok = match event {
                    // Release and repeat reports (kitty protocol) would double every key.
                    term::Event::Key(k) if k.kind == KeyEventKind::Press => send(joiner.push(k)),
                    term::Event::Resize(..) => {
                        send(joiner.flush()) && events.send(Event::Resize).is_ok()
                    }
                    _ => true,
                };
                if !ok {
                    break;
                }
            }
        })
        .expect("spawn the input thread");
}

#[cfg(test)]
mod tests {
    use super::*;

    fn k(code: KeyCode) -> KeyEvent {
        KeyEvent::new(code, KeyModifiers::NONE)
    }

    fn feed(keys: &[KeyCode]) -> (Vec<KeyCode>, bool) {
        let mut j = EscJoiner::default();
        let out = keys
            .iter()
            .flat_map(|&c| j.push(k(c)))
            .map(|e| e.code)
            .collect();
        (out, j.waiting())
    }

    #[test]
    fn an_arrow_split_after_its_esc_is_one_key() {
        let (out, waiting) = feed(&[KeyCode::Esc, KeyCode::Char('['), KeyCode::Char('C')]);
        assert_eq!((out, waiting), (vec![KeyCode::Right], false));
        let pg = [
            KeyCode::Esc,
            KeyCode::Char('['),
            KeyCode::Char('5'),
            KeyCode::Char('~'),
        ];
        assert_eq!(feed(&pg).0, vec![KeyCode::PageUp]);
    }

    #[test]
    fn a_lone_esc_and_other_keys_pass_as_typed() {
        let mut j = EscJoiner::default();
        assert!(j.push(k(KeyCode::Esc)).is_empty());
        assert!(j.waiting());
        assert_eq!(j.flush(), vec![k(KeyCode::Esc)]);
        let (out, _) = feed(&[KeyCode::Esc, KeyCode::Char('q')]);
        assert_eq!(out, vec![KeyCode::Esc, KeyCode::Char('q')]);
        let (out, _) = feed(&[KeyCode::Esc, KeyCode::Char('['), KeyCode::Char('x')]);
        assert_eq!(
            out,
            vec![KeyCode::Esc, KeyCode::Char('['), KeyCode::Char('x')]
        );
        let (out, waiting) = feed(&[KeyCode::Esc, KeyCode::Esc]);
        assert_eq!((out, waiting), (vec![KeyCode::Esc], true));
        assert_eq!(feed(&[KeyCode::Char('[')]).0, vec![KeyCode::Char('[')]);
    }
}
