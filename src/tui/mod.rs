//! The terminal explorer: tune a falling body's parameters and watch it fall.
//!
//! One event channel feeds the loop: keys and resizes from the input thread, results from
//! the solver thread, progress and results of a sweep (`w`) from the sweep pool, blocks of a
//! dispersion (`d`) from its own pool. The loop blocks on it, so an idle explorer uses no CPU; it wakes on a
//! timer only while an animation plays.

pub mod anim;
pub mod app;
pub mod disperser;
pub mod dispersion;
pub mod event;
mod files;
pub mod keys;
mod line_edit;
pub mod render;
pub mod sweep;
pub mod sweeper;
mod terminal;
mod values;
pub mod variant;
pub mod worker;

#[cfg(test)]
mod dispersion_tests;
#[cfg(test)]
mod sweep_tests;
#[cfg(test)]
mod tests;

use app::App;
use disperser::Disperser;
use event::Event;
use ratatui::Terminal;
use ratatui::backend::Backend;
use std::io::IsTerminal;
use std::sync::Arc;
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};
use sweeper::Sweeper;
use worker::Worker;

/// Animation frames, about 30 per second.
const FRAME: Duration = Duration::from_millis(33);

/// What the explorer opens on.
#[derive(Debug, Clone)]
pub struct Options {
    /// An embedded preset name or a path to a preset file.
    pub preset: String,
    /// Draw with plain ASCII, whatever the terminal seems to support; without it the
    /// explorer still chooses ASCII when the locale or `TERM` says Unicode cannot be drawn.
    pub ascii: bool,
}

/// Why the explorer could not open or had to stop.
#[derive(Debug, thiserror::Error)]
pub enum TuiError {
    #[error(transparent)]
    Input(#[from] tumble_core::preset::InputError),
    #[error("the explorer needs a terminal; for scripts use `tumble run` (see tumble --help)")]
    NoTerminal,
    #[error("terminal error: {0}")]
    Terminal(#[from] std::io::Error),
}

impl TuiError {
    /// 2 for what the user can fix (a bad preset, no terminal), 1 for a terminal that failed.
    pub fn exit_code(&self) -> u8 {
        match self {
            TuiError::Input(_) | TuiError::NoTerminal => 2,
            TuiError::Terminal(_) => 1,
        }
    }
}

pub fn open(options: Options) -> Result<(), TuiError> {
    // A bad preset is reported like any command's bad input, before the screen changes.
    let inputs = tumble_core::preset::load(&options.preset)?;
    if !(std::io::stdin().is_terminal() && std::io::stdout().is_terminal()) {
        return Err(TuiError::NoTerminal);
    }
    let caps = render::look::detect(|k| std::env::var(k).ok());
    let mut app = App::new(inputs, &options.preset, options.ascii || caps.ascii);
    app.mono = caps.mono;
    let (events, inbox) = mpsc::channel();
    let mut worker = Worker::spawn(Arc::new(tumble_core::run), events.clone());
    let sweeper = Sweeper::new(events.clone());
    let disperser = Disperser::new(events.clone());
    let mut session = terminal::Session::enter()?;
    event::spawn_input_thread(events);
    run_loop(
        &mut session.terminal,
        &mut app,
        &inbox,
        &mut worker,
        &sweeper,
        &disperser,
    )
    .map_err(TuiError::Terminal)
}

/// The explorer's loop on any ratatui backend: the real terminal, or a `TestBackend` in tests
/// and the benchmark. It returns when `app.quit` is set or every sender has gone.
pub fn run_loop<B: Backend>(
    terminal: &mut Terminal<B>,
    app: &mut App,
    inbox: &Receiver<Event>,
    worker: &mut Worker,
    sweeper: &Sweeper,
    disperser: &Disperser,
) -> Result<(), B::Error> {
    let mut last_tick = Instant::now();
    while !app.quit {
        if let Some(job) = app.take_job() {
            worker.submit(job);
        }
        if let Some(job) = app.sweep.take_job() {
            sweeper.submit(job);
        }
        if let Some(job) = app.dispersion.take_job() {
            disperser.submit(job);
        }
        terminal.draw(|frame| render::draw(frame, app))?;
        let playing = app.anim.is_some_and(|a| a.playing);
        let event = if playing {
            match inbox.recv_timeout(FRAME) {
                Ok(e) => Some(e),
                Err(RecvTimeoutError::Timeout) => None,
                Err(RecvTimeoutError::Disconnected) => break,
            }
        } else {
            match inbox.recv() {
                Ok(e) => Some(e),
                Err(_) => break,
            }
        };
        let now = Instant::now();
        if let Some(anim) = &mut app.anim {
            let run = app.shown.as_ref().and_then(app::Shown::primary);
            anim.tick(now - last_tick, run);
        }
        last_tick = now;
        match event {
            Some(Event::Key(key)) => keys::handle(app, key),
            Some(Event::Solved(solved)) => {
                app.accept(solved);
            }
            Some(Event::SweepRow {
                generation,
                row,
                outcome,
            }) => {
                app.sweep.row(generation, row, *outcome);
            }
            Some(Event::Swept(swept)) => {
                app.sweep.accept(swept);
            }
            Some(Event::Dispersion(update)) => {
                app.dispersion.update(update);
            }
            Some(Event::Resize) | None => {}
        }
    }
    Ok(())
}
