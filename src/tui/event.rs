//! The one event enum of the explorer and the thread that feeds terminal input into it.
//! The solver worker and the sweep pool send on the same channel.
//! The main loop blocks on the receiving end, so an idle explorer uses no CPU.

use super::sweeper::Swept;
use super::worker::Solved;
use crossterm::event::{self as term, KeyEvent, KeyEventKind};
use std::sync::mpsc::Sender;

pub enum Event {
    Key(KeyEvent),
    /// The terminal changed size; the next draw lays the screen out again.
    Resize,
    Solved(Solved),
    /// Runs of the sweep of this generation finished so far.
    SweepProgress {
        generation: u64,
        done: usize,
    },
    Swept(Swept),
}

/// Forwards key presses and resizes until the terminal or the receiver goes away.
pub fn spawn_input_thread(events: Sender<Event>) {
    std::thread::Builder::new()
        .name("tumble-input".into())
        .spawn(move || {
            while let Ok(event) = term::read() {
                let forwarded = match event {
                    // Release and repeat reports (kitty protocol) would double every key.
                    term::Event::Key(k) if k.kind == KeyEventKind::Press => Event::Key(k),
                    term::Event::Resize(..) => Event::Resize,
                    _ => continue,
                };
                if events.send(forwarded).is_err() {
                    break;
                }
            }
        })
        .expect("spawn the input thread");
}
