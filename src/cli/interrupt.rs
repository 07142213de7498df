//! Ctrl-C, `kill` and a closed terminal (SIGINT, SIGTERM, SIGHUP) end a command at once:
//! a sweep or map stops between steps, and a file being written keeps its old contents, its
//! temporary file removed.

use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
use signal_hook::iterator::Signals;
use std::io::Write;

/// Starts a thread that waits for the signals; a signal then ends the process with the
/// shell's code for it (128 + its number). Not for the explorer, which reads Ctrl-C as a key.
pub fn install() {
    let Ok(mut signals) = Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
        // Without the handler a signal still ends the process, only a temporary file may stay.
        return;
    };
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            tumble_core::report::file::remove_unfinished();
            let name = match signal {
                SIGINT => "SIGINT",
                SIGTERM => "SIGTERM",
                _ => "SIGHUP",
            };
            let _ = writeln!(
                std::io::stderr(),
                "tumble: stopped by {name}; a file being written keeps its old contents"
            );
            std::process::exit(128 + signal);
        }
    });
}
