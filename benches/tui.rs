//! Edit → redrawn screen: a nudge of α₀ goes through the solver thread (both roots
//! overlaid, so two runs) and back, and the whole 120×40 screen is drawn with a pinned run
//! beside them. Target: within one 16 ms frame.

use criterion::{Criterion, criterion_group, criterion_main};
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::sync::Arc;
use std::sync::mpsc;
use tui::app::App;
use tui::event::Event;
use tui::worker::Worker;
use tumble::tui;

fn press(app: &mut App, c: char) {
    tui::keys::handle(app, KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
}

fn edit_to_screen(c: &mut Criterion) {
    for preset in ["ariane5-frm", "ariane5-om"] {
        let inputs = tumble_core::preset::load(preset).unwrap();
        let mut app = App::new(inputs, preset, false);
        let (events, inbox) = mpsc::channel();
        let mut worker = Worker::spawn(Arc::new(tumble_core::run), events);
        let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
        // The second pane's first field is α₀; `b` overlays both roots.
        tui::keys::handle(&mut app, KeyEvent::new(KeyCode::Tab, KeyModifiers::NONE));
        press(&mut app, 'b');
        // The run before any edit is pinned (`o`), drawn under the two roots in every chart.
        worker.submit(app.take_job().expect("the first solve"));
        while app.solving {
            if let Event::Solved(s) = inbox.recv().unwrap() {
                app.accept(s);
            }
        }
        press(&mut app, 'o');
        assert!(app.pinned.is_some());
        let mut round_trip = |app: &mut App, key: char| {
            press(app, key);
            worker.submit(app.take_job().expect("an edit asks for a solve"));
            while app.solving {
                match inbox.recv().unwrap() {
                    Event::Solved(s) => {
                        app.accept(s);
                    }
                    _ => unreachable!("only the worker sends here"),
                }
            }
            terminal
                .draw(|frame| tui::render::draw(frame, app))
                .unwrap();
        };
        let mut up = true;
        c.bench_function(
            &format!("edit to screen, both roots, pinned, {preset}"),
            |b| {
                b.iter(|| {
                    // Up and down in turn, so every iteration solves the same two states.
                    round_trip(&mut app, if up { '+' } else { '-' });
                    up = !up;
                })
            },
        );
        assert_eq!(app.shown.as_ref().unwrap().runs.len(), 2);
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(40);
    targets = edit_to_screen
}
criterion_main!(benches);
