//! Raw mode and the alternate screen, undone on every way out: normal return, error, panic.

use super::worker;
use crossterm::cursor::{Hide, Show};
use crossterm::execute;
use crossterm::terminal::{
    EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use ratatui::Terminal;
use ratatui::backend::CrosstermBackend;
use std::io::{self, Stdout, stdout};

pub type Term = Terminal<CrosstermBackend<Stdout>>;

/// Restores the terminal when dropped, including while a panic unwinds.
pub struct Session {
    pub terminal: Term,
}

impl Session {
    pub fn enter() -> io::Result<Self> {
        install_panic_hook();
        // Restores whatever got switched on if a later step fails.
        let guard = Restore;
        enable_raw_mode()?;
        execute!(stdout(), EnterAlternateScreen, Hide)?;
        let terminal = Terminal::new(CrosstermBackend::new(stdout()))?;
        std::mem::forget(guard);
        Ok(Self { terminal })
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        leave();
    }
}

struct Restore;

impl Drop for Restore {
    fn drop(&mut self) {
        leave();
    }
}

fn leave() {
    let _ = disable_raw_mode();
    let _ = execute!(stdout(), LeaveAlternateScreen, Show);
}

/// Panics on the UI side restore the terminal before the message is printed, so it stays
/// readable. The solver threads' panics are caught and shown as a failed run instead, so
/// they leave the screen alone.
fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if std::thread::current().name() == Some(worker::THREAD_NAME) {
            return;
        }
        leave();
        previous(info);
    }));
}
