//! What each key does, by mode. The help overlay (render/help.rs) lists the same keys.

use super::anim::Anim;
use super::app::{App, Mode, Shown};
use super::dispersion;
use super::files;
use super::line_edit::LineEdit;
use super::sweep;
use super::variant::Overlay;
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use std::path::{Path, PathBuf};
use tumble_core::preset::fields::{self, Kind};

/// Shift, PgUp and PgDn nudge by this many steps.
const BIG_NUDGE: i32 = 10;

pub fn handle(app: &mut App, key: KeyEvent) {
    let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
    if ctrl && key.code == KeyCode::Char('c') {
        app.quit = true;
        return;
    }
    match std::mem::replace(&mut app.mode, Mode::Normal) {
        Mode::Normal => normal(app, key),
        Mode::Help => help(app, key),
        Mode::Edit {
            key: field,
            mut line,
        } => match key.code {
            KeyCode::Enter => app.commit(field, &line.text()),
            KeyCode::Esc => app.say(format!("{field}: edit cancelled")),
            _ => {
                line.handle(key);
                app.mode = Mode::Edit { key: field, line };
            }
        },
        Mode::Presets { items, selected } => presets(app, key, items, selected),
        Mode::SaveAs(line) => prompt(app, key, line, Mode::SaveAs, save),
        Mode::ExportAs(line) => prompt(app, key, line, Mode::ExportAs, export),
        Mode::SweepValues(line) => sweep_values(app, key, line),
        Mode::Overwrite { path, contents } => match key.code {
            KeyCode::Char('y' | 'Y') => write(app, &path, &contents),
            KeyCode::Char('n' | 'N') | KeyCode::Esc => {
                app.say(format!("{} left as it was", path.display()))
            }
            _ => app.mode = Mode::Overwrite { path, contents },
        },
    }
}

fn normal(app: &mut App, key: KeyEvent) {
    if app.sweep.view.is_some() {
        return sweep_view(app, key.code);
    }
    let shift = key.modifiers.contains(KeyModifiers::SHIFT);
    let times = if shift { BIG_NUDGE } else { 1 };
    match key.code {
        KeyCode::Char('q') => app.quit = true,
        KeyCode::Char('?') => {
            app.help_scroll = 0;
            app.mode = Mode::Help;
        }
        KeyCode::Up | KeyCode::Char('k') => app.move_cursor(-1),
        KeyCode::Down | KeyCode::Char('j') => app.move_cursor(1),
        KeyCode::Tab => app.next_pane(1),
        KeyCode::BackTab => app.next_pane(-1),
        KeyCode::Enter => begin_edit(app),
        KeyCode::Char('+' | '=') => app.nudge(1, times),
        KeyCode::Char('-') => app.nudge(-1, times),
        // Shift with `-` types `_` on most layouts.
        KeyCode::Char('_') => app.nudge(-1, BIG_NUDGE),
        KeyCode::PageUp => app.nudge(1, BIG_NUDGE),
        KeyCode::PageDown => app.nudge(-1, BIG_NUDGE),
        KeyCode::Char('u') => app.undo(),
        KeyCode::Char('o') => app.toggle_pin(),
        KeyCode::Char('w') => sweep::ask(app),
        KeyCode::Char('d') => dispersion::toggle(app),
        KeyCode::Char('r') if !app.has_root() => no_root(app, "r"),
        KeyCode::Char('b') if !app.has_root() && app.overlay != Overlay::Roots => no_root(app, "b"),
        KeyCode::Char('r') => app.cycle("run.root"),
        KeyCode::Char('m') => app.cycle("run.model"),
        KeyCode::Char('b') => app.toggle_overlay(Overlay::Roots),
        KeyCode::Char('c') => app.toggle_overlay(Overlay::Models),
        KeyCode::Char('p') => {
            app.mode = Mode::Presets {
                items: files::preset_choices(Path::new(files::PRESET_DIR)),
                selected: 0,
            }
        }
        KeyCode::Char('s') => app.mode = Mode::SaveAs(LineEdit::new(&app.inputs.name)),
        KeyCode::Char('e') => {
            app.mode = Mode::ExportAs(LineEdit::new(&format!("{}.csv", app.inputs.name)))
        }
        KeyCode::Char(' ') => {
            let run = app.shown.as_ref().and_then(Shown::primary);
            app.anim.get_or_insert_with(Anim::default).toggle(run);
        }
        KeyCode::Char('[') => app.anim.get_or_insert_with(Anim::default).change_speed(-1),
        KeyCode::Char(']') => app.anim.get_or_insert_with(Anim::default).change_speed(1),
        // Unshifted too: `,` and `.` are where `<` and `>` sit on most layouts.
        KeyCode::Char('<' | ',') => scroll_summary(app, -1),
        KeyCode::Char('>' | '.') => scroll_summary(app, 1),
        KeyCode::Left => scrub(app, -(times as isize)),
        KeyCode::Right => scrub(app, times as isize),
        KeyCode::Esc if app.dispersion.view.is_some() => dispersion::close(app),
        KeyCode::Esc => {
            app.anim = None;
            app.status = None;
        }
        _ => {}
    }
}

/// The sweep view covers the panes, so it takes the keys: pick a row, set its value, undo,
/// sweep again, close. An undo that changes what the table describes
/// closes it.
fn sweep_view(app: &mut App, code: KeyCode) {
    match code {
        KeyCode::Up | KeyCode::Char('k') => sweep::move_selection(app, -1),
        KeyCode::Down | KeyCode::Char('j') => sweep::move_selection(app, 1),
        // A typed sweep has up to MAX_TYPED rows, more than the VALUES `w` offers.
        KeyCode::Home => sweep::move_selection(app, -(sweep::MAX_TYPED as isize)),
        KeyCode::End => sweep::move_selection(app, sweep::MAX_TYPED as isize),
        KeyCode::Enter => sweep::pick(app),
        KeyCode::Esc => sweep::close(app),
        KeyCode::Char('u') => app.undo(),
        KeyCode::Char('w') => sweep::ask(app),
        KeyCode::Char('q') => app.quit = true,
        KeyCode::Char('?') => app.mode = Mode::Help,
        _ => app.say("in the sweep: ↑↓ pick · Enter sets the value · w sweeps again · Esc closes"),
    }
}

/// Within what the summary on screen can scroll, so that `<` acts at once after `>` went
/// to the end.
fn scroll_summary(app: &mut App, by: i32) {
    let last = i32::from(app.summary_scroll_limit.get());
    app.summary_scroll = (i32::from(app.summary_scroll) + by).clamp(0, last) as u16;
}

fn primary(app: &App) -> Option<&tumble_core::sim::Run> {
    app.shown.as_ref().and_then(Shown::primary)
}

fn scrub(app: &mut App, steps: isize) {
    let run = app.shown.as_ref().and_then(Shown::primary);
    app.anim.get_or_insert_with(Anim::default).scrub(steps, run);
}

/// `r` and `b` on a model without a root of α‴ would solve the same run twice.
fn no_root(app: &mut App, key: &str) {
    let model = fields::display(&app.inputs, "run.model").unwrap_or_default();
    app.complain(format!(
        "{key}: model {model} has no root of α‴ to choose (only reduced has one; m changes the model)"
    ));
}

/// Any of the keys that open or leave help closes it; `q` too, rather than quitting from
/// under a reader (Ctrl-C still quits).
fn help(app: &mut App, key: KeyEvent) {
    match key.code {
        KeyCode::Esc | KeyCode::Char('?' | 'q') | KeyCode::Enter => {}
        code => {
            // The notes scroll; the rendering stops at their end.
            let by: i32 = match code {
                KeyCode::Down | KeyCode::Char('j') => 1,
                KeyCode::Up | KeyCode::Char('k') => -1,
                KeyCode::PageDown | KeyCode::Char(' ') => 10,
                KeyCode::PageUp => -10,
                _ => 0,
            };
            app.help_scroll = (i32::from(app.help_scroll) + by).clamp(0, 200) as u16;
            app.mode = Mode::Help;
        }
    }
}

fn begin_edit(app: &mut App) {
    let field = app.selected_field();
    let text = match field.kind {
        Kind::OptionalNumber { .. } if fields::number(&app.inputs, field.key).is_none() => {
            "auto".to_string()
        }
        _ => fields::display(&app.inputs, field.key).unwrap_or_default(),
    };
    app.mode = Mode::Edit {
        key: field.key,
        line: LineEdit::new(&text),
    };
}

fn presets(app: &mut App, key: KeyEvent, items: Vec<String>, selected: usize) {
    let n = items.len().max(1);
    let selected = match key.code {
        KeyCode::Esc => return,
        KeyCode::Enter => {
            if let Some(name) = items.get(selected) {
                open_preset(app, name);
            }
            return;
        }
        KeyCode::Up | KeyCode::Char('k') => (selected + n - 1) % n,
        KeyCode::Down | KeyCode::Char('j') => (selected + 1) % n,
        _ => selected,
    };
    app.mode = Mode::Presets { items, selected };
}

pub fn open_preset(app: &mut App, name: &str) {
    match tumble_core::preset::load(name) {
        Ok(inputs) => {
            app.replace_inputs(inputs);
            app.source = name.to_string();
            app.say(format!("opened {name} (u goes back)"));
        }
        Err(e) => app.complain(e.to_string()),
    }
}

fn prompt(
    app: &mut App,
    key: KeyEvent,
    mut line: LineEdit,
    again: fn(LineEdit) -> Mode,
    finish: fn(&mut App, &str),
) {
    match key.code {
        KeyCode::Esc => app.say("cancelled"),
        KeyCode::Enter if line.text().trim().is_empty() => {
            app.complain("type a name first");
            app.mode = again(line);
        }
        KeyCode::Enter => finish(app, line.text().trim()),
        _ => {
            line.handle(key);
            app.mode = again(line);
        }
    }
}

/// The `w` prompt: Enter sweeps; refused values leave the prompt open with the text as typed,
/// under the message that says what is wrong with it.
fn sweep_values(app: &mut App, key: KeyEvent, mut line: LineEdit) {
    match key.code {
        KeyCode::Esc => app.say("nothing new swept (the prompt is closed)"),
        KeyCode::Enter => {
            if !sweep::start_typed(app, &line.text()) {
                app.mode = Mode::SweepValues(line);
            }
        }
        _ => {
            line.handle(key);
            app.mode = Mode::SweepValues(line);
        }
    }
}

fn save(app: &mut App, name: &str) {
    let path = files::target_path(name, Path::new(files::PRESET_DIR), "toml");
    let mut inputs = app.inputs.clone();
    if let Some(stem) = path.file_stem().and_then(|s| s.to_str()) {
        inputs.name = stem.to_string();
    }
    write_or_ask(app, path, tumble_core::preset::to_toml(&inputs));
}

fn export(app: &mut App, name: &str) {
    // The curves on screen may be an older run's: export only what matches the inputs.
    if app.solving {
        return app.complain("still solving the current inputs: export when the run is done");
    }
    if let Some(why) = &app.failure {
        return app.complain(format!("the current inputs have no run to export: {why}"));
    }
    let Some(run) = primary(app) else {
        return app.complain("nothing to export yet: no run has finished");
    };
    let csv = tumble_core::report::time_series_csv(&run.samples);
    write_or_ask(app, files::target_path(name, Path::new("."), "csv"), csv);
}

fn write_or_ask(app: &mut App, path: PathBuf, contents: String) {
    if path.exists() {
        app.mode = Mode::Overwrite { path, contents };
    } else {
        write(app, &path, &contents);
    }
}

fn write(app: &mut App, path: &Path, contents: &str) {
    match files::write(path, contents) {
        Ok(()) => app.say(format!("wrote {}", path.display())),
        Err(e) => app.complain(e),
    }
}
