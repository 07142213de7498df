//! The sweep view (`w`): its screens, its values, picking a row, and dropping superseded work.

use super::app::{App, Mode};
use super::keys::handle;
use super::sweep::{VALUES, values_around};
use super::sweeper::{Swept, sweep_job};
use super::tests::{SOLVE_TIME, key, press, retype, screen, select, solved};
use crossterm::event::KeyCode;
use tumble_core::preset::fields;
use tumble_core::sweep::with_value;

/// Runs the pending sweep here, as the pool would; `None` if it was not the one shown.
fn run_sweep(app: &mut App) -> Swept {
    let job = app.sweep.take_job().expect("a sweep is pending");
    let mut swept = sweep_job(&job, &|_, _| {}).expect("not cancelled");
    swept.elapsed = SOLVE_TIME;
    swept
}

/// `w` and Enter: the sweep the prompt offers, around the value.
fn sweep_around(app: &mut App) {
    press(app, "w");
    assert!(matches!(app.mode, Mode::SweepValues(_)), "{:?}", app.status);
    handle(app, key(KeyCode::Enter));
    assert!(app.sweep.view.is_some(), "{:?}", app.status);
}

fn finish_sweep(app: &mut App) {
    let swept = run_sweep(app);
    assert!(app.sweep.accept(swept));
}

/// ariane5-frm swept over α₀ = 80…90°: it tumbles from about 81° on.
fn alpha_swept() -> App {
    let mut app = solved("ariane5-frm");
    select(&mut app, "initial.alpha_deg");
    sweep_around(&mut app);
    finish_sweep(&mut app);
    app
}

fn kinds(app: &App) -> Vec<String> {
    let view = app.sweep.view.as_ref().unwrap();
    view.rows
        .iter()
        .map(|r| {
            r.as_ref()
                .unwrap()
                .as_ref()
                .unwrap()
                .summary
                .mode
                .kind
                .label()
                .to_string()
        })
        .collect()
}

#[test]
fn screen_sweep_of_alpha_crosses_the_tumbling_threshold() {
    let app = alpha_swept();
    let kinds = kinds(&app);
    assert_eq!(kinds.first().map(String::as_str), Some("OM"), "{kinds:?}");
    assert_eq!(kinds.last().map(String::as_str), Some("FRM"), "{kinds:?}");
    insta::assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn screen_sweep_80x24() {
    let mut app = alpha_swept();
    handle(&mut app, key(KeyCode::Up));
    insta::assert_snapshot!(screen(&app, 80, 24));
}

#[test]
fn screen_sweep_in_progress() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "rocket.mass_kg");
    sweep_around(&mut app);
    let generation = app.sweep.view.as_ref().unwrap().generation;
    // The pool's runs, handed over one by one as they finish, out of order.
    let job = app.sweep.take_job().unwrap();
    let finished: Vec<(usize, Result<tumble_core::sim::Run, String>)> = [6, 0, 3, 1, 2, 5, 4]
        .into_iter()
        .map(|i| {
            (
                i,
                tumble_core::run(&job.runs[i], &job.cancel).map_err(|e| e.to_string()),
            )
        })
        .collect();
    for (i, outcome) in finished {
        assert!(app.sweep.row(generation, i, outcome));
    }
    let other = tumble_core::run(&job.runs[8], &job.cancel).map_err(|e| e.to_string());
    assert!(
        !app.sweep.row(generation + 1, 8, other),
        "another sweep's row"
    );
    let text = screen(&app, 80, 24);
    assert!(text.contains("sweeping rocket.mass_kg… 7/11"), "{text}");
    let view = app.sweep.view.as_ref().unwrap();
    assert!(view.outcome(4).is_some() && view.outcome(8).is_none());
    insta::assert_snapshot!(text);
}

#[test]
fn screen_sweep_ascii_is_plain_ascii() {
    let mut app = alpha_swept();
    app.ascii = true;
    for size in [(120, 40), (80, 24)] {
        let text = screen(&app, size.0, size.1);
        let stray: Vec<char> = text.chars().filter(|c| !c.is_ascii()).collect();
        assert!(stray.is_empty(), "non-ASCII {stray:?}\n{text}");
    }
    // The prompt and a refusal in it, which quotes the core's message.
    type_values(&mut app, "80:90:−1");
    assert!(matches!(app.mode, Mode::SweepValues(_)));
    let text = screen(&app, 80, 24);
    assert!(text.contains("Values of initial.alpha_deg"), "{text}");
    let stray: Vec<char> = text.chars().filter(|c| !c.is_ascii()).collect();
    assert!(stray.is_empty(), "non-ASCII {stray:?}\n{text}");
}

#[test]
fn w_on_a_field_that_is_not_a_number_refuses_and_says_why() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "run.model");
    press(&mut app, "w");
    let status = app.status.clone().unwrap();
    assert!(status.error);
    assert!(
        status.text.contains("run.model: not a number"),
        "{}",
        status.text
    );
    assert!(app.sweep.view.is_none());
    assert!(app.sweep.take_job().is_none());
}

#[test]
fn the_values_step_around_the_value_and_obey_the_rules() {
    let app = solved("ariane5-frm");
    let field = |key| fields::find(key).unwrap();
    let alpha = values_around(&app.inputs, field("initial.alpha_deg"), 85.0);
    assert_eq!(alpha, (80..=90).map(f64::from).collect::<Vec<_>>());
    // Multiplicative steps: a factor of 1.1 apart, 1.1⁵ either side.
    let mass = values_around(&app.inputs, field("rocket.mass_kg"), 780_000.0);
    assert_eq!(mass.len(), VALUES);
    assert!((mass[0] * 1.1f64.powi(5) / 780_000.0 - 1.0).abs() < 1e-12);
    assert!((mass[10] / 1.1f64.powi(5) / 780_000.0 - 1.0).abs() < 1e-12);
    // C_D0 ≥ 0: the values below 0 give way to more above, and land on 0 exactly.
    let drag = values_around(&app.inputs, field("rocket.friction_drag"), 0.02);
    assert_eq!(drag.len(), VALUES);
    assert_eq!(drag[0], 0.0);
    assert!((drag[10] - 0.10).abs() < 1e-12, "{drag:?}");
    // A rule that joins two keys: at most 1e6 output points over the run.
    let mut long = app.inputs.clone();
    long.run.duration_s = 1e5;
    long.run.output_step_s = 0.4;
    let step = values_around(&long, field("run.output_step_s"), 0.4);
    assert_eq!(step.len(), VALUES);
    for (key, values, inputs) in [
        ("rocket.friction_drag", &drag, &app.inputs),
        ("run.output_step_s", &step, &long),
    ] {
        for &v in values {
            assert!(with_value(inputs, key, v).is_ok(), "{key} = {v}");
        }
    }
    assert!(step[0] >= 0.1, "{step:?}");
}

#[test]
fn enter_sets_the_selected_value_and_u_takes_it_back() {
    let mut app = alpha_swept();
    handle(&mut app, key(KeyCode::Down));
    handle(&mut app, key(KeyCode::Down));
    let before = app.generation;
    handle(&mut app, key(KeyCode::Enter));
    assert_eq!(app.inputs.initial.alpha_deg, 87.0);
    assert_eq!(app.generation, before + 1, "the new value is solved");
    assert!(app.sweep.view.is_some(), "the table still holds");
    let status = app.status.clone().unwrap();
    assert!(
        status.text.contains("initial.alpha_deg = 87"),
        "{}",
        status.text
    );
    press(&mut app, "u");
    assert_eq!(app.inputs.initial.alpha_deg, 85.0);
    assert!(app.sweep.view.is_some());
    handle(&mut app, key(KeyCode::Esc));
    assert!(app.sweep.view.is_none());
}

#[test]
fn picking_the_unset_inertia_makes_it_explicit_and_undo_unsets_it() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "rocket.inertia_kg_m2");
    sweep_around(&mut app);
    finish_sweep(&mut app);
    handle(&mut app, key(KeyCode::End));
    handle(&mut app, key(KeyCode::Enter));
    let derived = app.inputs.rocket.inertia();
    assert!(app.inputs.rocket.inertia_kg_m2.is_some());
    assert!((app.inputs.rocket.inertia_kg_m2.unwrap() / derived - 1.0).abs() < 1e-12);
    press(&mut app, "u");
    assert_eq!(app.inputs.rocket.inertia_kg_m2, None);
}

#[test]
fn a_sweep_superseded_by_an_edit_is_dropped() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "initial.alpha_deg");
    sweep_around(&mut app);
    let job = app.sweep.take_job().unwrap();
    // Any edit of another field goes through the same path as the panes' edits.
    app.set_field("rocket.mass_kg", "5000").unwrap();
    assert!(app.sweep.view.is_none(), "the edit closed the sweep");
    assert!(
        job.cancel.load(std::sync::atomic::Ordering::SeqCst),
        "and cancelled it"
    );
    let late = sweep_job(
        &super::sweeper::SweepJob {
            cancel: Default::default(),
            ..job
        },
        &|_, _| {},
    );
    assert!(!app.sweep.accept(late.unwrap()), "its results never appear");
    assert!(app.sweep.view.is_none());
}

#[test]
fn a_newer_sweep_or_esc_drops_the_older_one() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "initial.alpha_deg");
    sweep_around(&mut app);
    let first = run_sweep(&mut app);
    sweep_around(&mut app);
    assert!(!app.sweep.accept(first), "superseded by the second w");
    let second = run_sweep(&mut app);
    handle(&mut app, key(KeyCode::Esc));
    assert!(app.status.clone().unwrap().text.contains("cancelled"));
    assert!(!app.sweep.accept(second), "closed by Esc");
}

#[test]
fn other_keys_in_the_sweep_say_how_to_leave_it() {
    let mut app = alpha_swept();
    press(&mut app, "+");
    assert_eq!(app.inputs.initial.alpha_deg, 85.0);
    assert!(app.status.clone().unwrap().text.contains("Esc closes"));
    handle(&mut app, key(KeyCode::Tab));
    assert_eq!(app.pane, 1, "no moving between panes behind the view");
    assert_eq!(app.selected_field().key, "initial.alpha_deg");
}

#[test]
fn a_failed_run_is_a_row_with_its_error() {
    let mut app = alpha_swept();
    let view = app.sweep.view.as_mut().unwrap();
    view.rows[3] = Some(Err("the run diverged at t = 12.000 s".into()));
    view.selected = 3;
    let text = screen(&app, 120, 40);
    assert!(text.contains("✗ failed"), "{text}");
    assert!(text.contains("the run diverged at t = 12.000 s"), "{text}");
}

/// The column where `word` starts on the first line that has it.
fn column_of(text: &str, word: &str) -> Option<usize> {
    text.lines()
        .find_map(|l| l.find(word).map(|i| l[..i].chars().count()))
}

#[test]
fn the_columns_stay_put_as_the_current_value_mark_moves() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "rocket.mass_kg");
    sweep_around(&mut app);
    finish_sweep(&mut app);
    let before = screen(&app, 120, 40);
    handle(&mut app, key(KeyCode::End));
    handle(&mut app, key(KeyCode::Enter));
    let after = screen(&app, 120, 40);
    assert_ne!(before, after, "the mark moved");
    for word in ["mode", "period"] {
        assert_eq!(
            column_of(&before, word),
            column_of(&after, word),
            "{word}\n{before}\n{after}"
        );
    }
}

#[test]
fn w_offers_the_values_around_as_a_range_or_a_list_and_enter_runs_them() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "initial.alpha_deg");
    press(&mut app, "w");
    let Mode::SweepValues(line) = &app.mode else {
        panic!("no prompt: {:?}", app.status);
    };
    assert_eq!(line.text(), "80:90:1");
    assert_eq!(screen(&app, 80, 24).matches("80:90:1").count(), 1);
    // Multiplicative steps make no range: the prompt lists the values.
    select_after_esc(&mut app, "rocket.mass_kg");
    press(&mut app, "w");
    let Mode::SweepValues(line) = &app.mode else {
        panic!("no prompt: {:?}", app.status);
    };
    let listed = tumble_core::sweep::parse_values(&line.text()).unwrap();
    let field = fields::find("rocket.mass_kg").unwrap();
    assert_eq!(listed, values_around(&app.inputs, field, 780_000.0));
    handle(&mut app, key(KeyCode::Enter));
    assert_eq!(app.sweep.view.as_ref().unwrap().values, listed);
}

fn select_after_esc(app: &mut App, field: &str) {
    handle(app, key(KeyCode::Esc));
    assert_eq!(app.mode, Mode::Normal);
    select(app, field);
}

/// Replaces the prompt's text with `text` and presses Enter.
fn type_values(app: &mut App, text: &str) {
    press(app, "w");
    assert!(matches!(app.mode, Mode::SweepValues(_)));
    retype(app, text);
}

#[test]
fn w_sweeps_a_typed_list_or_range() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "initial.alpha_deg");
    type_values(&mut app, "70:90:5");
    let view = app.sweep.view.as_ref().expect("a sweep");
    assert_eq!(view.values, [70.0, 75.0, 80.0, 85.0, 90.0]);
    assert_eq!(view.selected, 3, "the current value's row");
    finish_sweep(&mut app);
    let text = screen(&app, 100, 30);
    assert!(text.contains("70 … 90 deg"), "{text}");
    // Home and End reach the first and last rows of a long typed sweep.
    type_values(&mut app, "0:40:1");
    handle(&mut app, key(KeyCode::End));
    assert_eq!(app.sweep.view.as_ref().unwrap().selected, 40);
    handle(&mut app, key(KeyCode::Home));
    assert_eq!(app.sweep.view.as_ref().unwrap().selected, 0);
    // w in the sweep view asks again.
    type_values(&mut app, "80, 82.5,85");
    assert_eq!(app.sweep.view.as_ref().unwrap().values, [80.0, 82.5, 85.0]);
}

#[test]
fn a_bad_entry_keeps_the_prompt_and_its_text_and_names_the_syntax() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "initial.alpha_deg");
    for bad in ["1:x:2", "80,eighty", "90:80:1", ""] {
        type_values(&mut app, bad);
        let Mode::SweepValues(line) = &app.mode else {
            panic!("{bad}: the prompt closed: {:?}", app.status);
        };
        assert_eq!(line.text(), bad, "the text as typed");
        let status = app.status.clone().unwrap();
        assert!(status.error, "{bad}: {status:?}");
        assert!(
            status
                .text
                .contains("a list 80,82.5,85 or a range START:STOP:STEP"),
            "{bad}: {}",
            status.text
        );
        assert!(app.sweep.view.is_none() && app.sweep.take_job().is_none());
        // The whole reason shows in the prompt at 80×24, where the status bar would cut it.
        let text = screen(&app, 80, 24);
        let reason = status.text.split(';').next().unwrap().trim();
        assert!(popup_text(&text).contains(reason), "{reason}\n{text}");
        handle(&mut app, key(KeyCode::Esc));
    }
}

/// The text inside the prompt of an 80-column screen, its rows joined by spaces.
fn popup_text(text: &str) -> String {
    let rows: Vec<String> = text
        .lines()
        .map(|l| {
            let l = l.trim_matches('"');
            let inner: String = l.chars().skip(9).take(62).collect();
            inner.trim().to_string()
        })
        .collect();
    rows.join(" ")
}

#[test]
fn screen_sweep_prompt_refused_80x24() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "initial.alpha_deg");
    type_values(&mut app, "0:90:0.0001");
    insta::assert_snapshot!(screen(&app, 80, 24));
}

#[test]
fn esc_in_the_prompt_leaves_the_sweep_on_screen_running() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "initial.alpha_deg");
    sweep_around(&mut app);
    let job = app.sweep.take_job().unwrap();
    press(&mut app, "w");
    handle(&mut app, key(KeyCode::Esc));
    assert_eq!(app.mode, Mode::Normal);
    assert!(app.sweep.view.as_ref().is_some_and(|v| v.running()));
    assert!(!job.cancel.load(std::sync::atomic::Ordering::SeqCst));
    assert!(
        app.status
            .clone()
            .unwrap()
            .text
            .contains("nothing new swept")
    );
}
