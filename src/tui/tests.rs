//! Whole screens on ratatui's TestBackend (insta) and the key handling of the explorer.

use super::app::{App, Mode};
use super::keys::handle;
use super::variant::Overlay;
use super::worker::{Solved, solve_job};
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

/// A fixed solve time, so that snapshots do not depend on the machine.
pub(super) const SOLVE_TIME: Duration = Duration::from_micros(1234);

pub(super) fn app_on(preset: &str) -> App {
    let inputs = tumble_core::preset::load(preset).unwrap();
    App::new(inputs, preset, false)
}

/// Runs the pending job here, as the worker would, and hands the result to the app.
pub(super) fn finish_solve(app: &mut App) {
    let job = app.take_job().expect("a job is pending");
    let mut solved = solve_job(&job, &AtomicBool::new(false), &tumble_core::run).unwrap();
    solved.elapsed = SOLVE_TIME;
    assert!(app.accept(solved));
}

pub(super) fn solved(preset: &str) -> App {
    let mut app = app_on(preset);
    finish_solve(&mut app);
    app
}

pub(super) fn screen(app: &App, width: u16, height: u16) -> String {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    terminal
        .draw(|frame| super::render::draw(frame, app))
        .unwrap();
    terminal.backend().to_string()
}

pub(super) fn key(code: KeyCode) -> KeyEvent {
    KeyEvent::new(code, KeyModifiers::NONE)
}

pub(super) fn press(app: &mut App, keys: &str) {
    for c in keys.chars() {
        handle(app, key(KeyCode::Char(c)));
    }
}

/// Selects a field by key, moving the way a user would.
pub(super) fn select(app: &mut App, field: &str) {
    for _ in 0..super::app::SECTIONS.len() {
        for _ in 0..30 {
            if app.selected_field().key == field {
                return;
            }
            handle(app, key(KeyCode::Down));
        }
        handle(app, key(KeyCode::Tab));
    }
    panic!("no field {field}");
}

pub(super) fn edit(app: &mut App, field: &str, text: &str) {
    select(app, field);
    handle(app, key(KeyCode::Enter));
    retype(app, text);
}

/// Clears the line being edited (Ctrl-U), types `text` and presses Enter.
pub(super) fn retype(app: &mut App, text: &str) {
    handle(
        app,
        KeyEvent::new(KeyCode::Char('u'), KeyModifiers::CONTROL),
    );
    press(app, text);
    handle(app, key(KeyCode::Enter));
}

#[test]
fn screen_ariane5_frm() {
    insta::assert_snapshot!(screen(&solved("ariane5-frm"), 120, 40));
}

#[test]
fn screen_ariane5_om() {
    insta::assert_snapshot!(screen(&solved("ariane5-om"), 120, 40));
}

#[test]
fn screen_80x24() {
    insta::assert_snapshot!(screen(&solved("ariane5-frm"), 80, 24));
}

#[test]
fn screen_both_roots() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "b");
    finish_solve(&mut app);
    insta::assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn screen_help() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "?");
    insta::assert_snapshot!(screen(&app, 80, 24));
}

#[test]
fn screen_refused_edit() {
    let mut app = solved("ariane5-frm");
    edit(&mut app, "run.rtol", "1");
    insta::assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn screen_tiny_window() {
    insta::assert_snapshot!(screen(&solved("ariane5-frm"), 40, 10));
}

#[test]
fn screen_failed_run_keeps_last_curves_dimmed() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "+");
    let job = app.take_job().unwrap();
    app.accept(Solved {
        generation: job.generation,
        outcomes: vec![(
            job.runs[0].0,
            Err("the run diverged at t = 12.000 s".into()),
        )],
        elapsed: SOLVE_TIME,
    });
    insta::assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn screen_ascii_is_plain_ascii() {
    let mut app = solved("ariane5-frm");
    app.ascii = true;
    press(&mut app, "b");
    finish_solve(&mut app);
    let text = screen(&app, 100, 30);
    let stray: Vec<char> = text.chars().filter(|c| !c.is_ascii()).collect();
    assert!(stray.is_empty(), "non-ASCII {stray:?}");
    insta::assert_snapshot!(text);
}

#[test]
fn screen_animation_marks_the_body() {
    let mut app = solved("ariane5-om");
    for _ in 0..20 {
        handle(&mut app, key(KeyCode::Right));
    }
    insta::assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn enter_edits_and_enter_commits() {
    let mut app = solved("ariane5-frm");
    let before = app.generation;
    edit(&mut app, "rocket.mass_kg", "5000");
    assert_eq!(app.inputs.rocket.mass_kg, 5000.0);
    assert_eq!(app.mode, Mode::Normal);
    assert_eq!(app.generation, before + 1, "an edit asks for a new solve");
    assert!(app.take_job().is_some());
}

#[test]
fn an_invalid_value_is_refused_with_its_rule_and_the_old_value_stays() {
    let mut app = solved("ariane5-frm");
    let before = app.generation;
    edit(&mut app, "rocket.radius_m", "-1");
    assert_eq!(app.inputs.rocket.radius_m, 2.7);
    assert_eq!(app.generation, before, "nothing to solve");
    let status = app.status.clone().unwrap();
    assert!(status.error);
    assert!(status.text.contains("must be > 0"), "{}", status.text);
    edit(&mut app, "run.output_step_s", "1e-5");
    let status = app.status.clone().unwrap();
    assert!(
        status.text.contains("output points"),
        "cross-key rule: {}",
        status.text
    );
    assert_eq!(app.inputs.run.output_step_s, 1.0);
}

#[test]
fn esc_cancels_an_edit() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "initial.speed_m_s");
    handle(&mut app, key(KeyCode::Enter));
    press(&mut app, "99");
    handle(&mut app, key(KeyCode::Esc));
    assert_eq!(app.inputs.initial.speed_m_s, 150.0);
    assert_eq!(app.mode, Mode::Normal);
}

#[test]
fn undo_takes_back_changes_in_order() {
    let mut app = solved("ariane5-frm");
    edit(&mut app, "initial.alpha_deg", "10");
    press(&mut app, "r");
    press(&mut app, "u");
    assert_eq!(app.inputs.run.root, tumble_core::model::Root::Plus);
    assert_eq!(app.inputs.initial.alpha_deg, 10.0);
    press(&mut app, "u");
    assert_eq!(app.inputs.initial.alpha_deg, 85.0);
    press(&mut app, "u");
    assert!(app.status.unwrap().error, "nothing left to undo");
}

#[test]
fn nudges_step_numbers_cycle_choices_and_flip_flags() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "initial.alpha_deg");
    press(&mut app, "+");
    assert_eq!(app.inputs.initial.alpha_deg, 86.0);
    handle(&mut app, key(KeyCode::PageDown));
    assert_eq!(app.inputs.initial.alpha_deg, 76.0);
    handle(
        &mut app,
        KeyEvent::new(KeyCode::Char('+'), KeyModifiers::SHIFT),
    );
    assert_eq!(app.inputs.initial.alpha_deg, 86.0);
    press(&mut app, "_");
    assert_eq!(app.inputs.initial.alpha_deg, 76.0);
    select(&mut app, "rocket.mass_kg");
    press(&mut app, "-");
    assert!((app.inputs.rocket.mass_kg - 780_000.0 / 1.1).abs() < 1e-6);
    select(&mut app, "rocket.inertia_kg_m2");
    press(&mut app, "+");
    let expected = 0.5 * app.inputs.rocket.mass_kg * 2.7 * 2.7 * 1.2;
    assert!((app.inputs.rocket.inertia_kg_m2.unwrap() / expected - 1.0).abs() < 1e-12);
    select(&mut app, "run.solver");
    press(&mut app, "+");
    assert_eq!(
        app.inputs.run.solver,
        tumble_core::model::SolverKind::Rosenbrock23
    );
    select(&mut app, "run.stop_at_ground");
    press(&mut app, "-");
    assert!(app.inputs.run.stop_at_ground);
}

#[test]
fn a_nudge_past_a_rule_is_refused() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "rocket.friction_drag");
    for _ in 0..5 {
        press(&mut app, "-");
    }
    assert_eq!(
        app.inputs.rocket.friction_drag, 0.0,
        "steps land on 0 exactly"
    );
    press(&mut app, "-");
    assert!(app.status.clone().unwrap().error);
    assert!(app.inputs.rocket.friction_drag >= 0.0);
}

#[test]
fn a_stale_result_is_dropped() {
    let mut app = app_on("ariane5-frm");
    let first = app.take_job().unwrap();
    press(&mut app, "m");
    let old = solve_job(&first, &AtomicBool::new(false), &tumble_core::run).unwrap();
    assert!(!app.accept(old), "generation 1 was superseded");
    assert!(app.shown.is_none());
    assert!(app.solving, "still waiting for the newest job");
    finish_solve(&mut app);
    assert!(!app.solving);
}

#[test]
fn overlays_ask_for_every_variant_and_toggle_off() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "b");
    assert_eq!(app.take_job().unwrap().runs.len(), 2);
    press(&mut app, "c");
    assert_eq!(app.overlay, Overlay::Models);
    let models: Vec<_> = app
        .take_job()
        .unwrap()
        .runs
        .iter()
        .map(|r| r.0.model)
        .collect();
    assert_eq!(models, tumble_core::model::ModelKind::ALL);
    press(&mut app, "c");
    assert_eq!(app.overlay, Overlay::Single);
}

#[test]
fn m_cycles_every_model_and_back() {
    let mut app = solved("ariane5-frm");
    let mut seen = vec![app.inputs.run.model];
    for _ in 0..3 {
        press(&mut app, "m");
        seen.push(app.inputs.run.model);
    }
    use tumble_core::model::ModelKind::{Direct, Planar, Reduced};
    assert_eq!(seen, [Reduced, Direct, Planar, Reduced]);
}

#[test]
fn q_and_ctrl_c_quit_from_any_mode() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "q");
    assert!(app.quit);
    let mut app = solved("ariane5-frm");
    handle(&mut app, key(KeyCode::Enter));
    handle(
        &mut app,
        KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL),
    );
    assert!(app.quit);
}

#[test]
fn save_writes_a_preset_that_loads_back_and_asks_before_overwriting() {
    let dir = std::env::temp_dir().join(format!("tumble-tui-save-{}", std::process::id()));
    let path = dir.join("mine.toml");
    let mut app = solved("ariane5-frm");
    edit(&mut app, "initial.alpha_deg", "12");
    let save = |app: &mut App| {
        press(app, "s");
        retype(app, &path.display().to_string());
    };
    save(&mut app);
    let loaded = tumble_core::preset::load(&path.display().to_string()).unwrap();
    assert_eq!(loaded.initial.alpha_deg, 12.0);
    assert_eq!(loaded.name, "mine");
    edit(&mut app, "initial.alpha_deg", "13");
    save(&mut app);
    assert!(matches!(app.mode, Mode::Overwrite { .. }));
    press(&mut app, "n");
    assert_eq!(
        tumble_core::preset::load(&path.display().to_string())
            .unwrap()
            .initial
            .alpha_deg,
        12.0
    );
    save(&mut app);
    press(&mut app, "y");
    assert_eq!(
        tumble_core::preset::load(&path.display().to_string())
            .unwrap()
            .initial
            .alpha_deg,
        13.0
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Presses `e` and names a file; returns whether it was written.
fn export_to(app: &mut App, path: &std::path::Path) -> bool {
    press(app, "e");
    retype(app, &path.display().to_string());
    path.exists()
}

#[test]
fn export_writes_the_time_series_as_csv() {
    let dir = std::env::temp_dir().join(format!("tumble-tui-export-{}", std::process::id()));
    let path = dir.join("series.csv");
    let mut app = solved("ariane5-om");
    assert!(export_to(&mut app, &path));
    let csv = std::fs::read_to_string(&path).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(csv.starts_with(tumble_core::report::CSV_HEADER));
    let rows = app.shown.as_ref().unwrap().primary().unwrap().samples.len();
    assert_eq!(csv.lines().count(), rows + 1);
}

#[test]
fn export_refuses_curves_that_no_longer_match_the_inputs() {
    let path = std::env::temp_dir().join(format!("tumble-tui-stale-{}.csv", std::process::id()));
    let mut app = solved("ariane5-om");
    press(&mut app, "+");
    assert!(!export_to(&mut app, &path), "exported while solving");
    assert!(
        app.status
            .as_ref()
            .is_some_and(|s| s.error && s.text.contains("still solving"))
    );
    let job = app.take_job().unwrap();
    app.accept(Solved {
        generation: job.generation,
        outcomes: vec![(
            job.runs[0].0,
            Err("the run diverged at t = 12.000 s".into()),
        )],
        elapsed: SOLVE_TIME,
    });
    assert!(
        !export_to(&mut app, &path),
        "exported the last good run of other inputs"
    );
    assert!(
        app.status
            .as_ref()
            .is_some_and(|s| s.text.contains("diverged"))
    );
}

#[test]
fn the_preset_list_opens_the_chosen_preset() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "p");
    handle(&mut app, key(KeyCode::Down));
    handle(&mut app, key(KeyCode::Enter));
    assert_eq!(app.source, "ariane5-om");
    assert_eq!(app.inputs.initial.alpha_deg, 5.0);
}

#[test]
fn space_plays_through_the_impact_to_the_end_of_the_run() {
    let mut app = solved("ariane5-frm");
    press(&mut app, " ");
    let run = app.shown.as_ref().and_then(super::app::Shown::primary);
    let mut anim = app.anim.unwrap();
    assert!(anim.playing);
    let impact = run.unwrap().impact().unwrap().t;
    anim.tick(
        Duration::from_secs_f64(impact / anim.speed_factor() + 1.0),
        run,
    );
    assert!(anim.playing, "still playing after the impact");
    assert!(anim.after_impact(run));
    anim.tick(Duration::from_secs(3600), run);
    assert!(!anim.playing);
    assert_eq!(anim.t, app.inputs.run.duration_s);
    for _ in 0..10 {
        press(&mut app, "]");
    }
    assert_eq!(app.anim.unwrap().speed_factor(), 100.0);
    for _ in 0..10 {
        press(&mut app, "[");
    }
    assert_eq!(app.anim.unwrap().speed_factor(), 1.0, "real time");
}

#[test]
fn the_real_loop_runs_on_a_test_backend_until_q() {
    use super::event::Event;
    use std::sync::Arc;
    use std::sync::mpsc;
    let mut app = app_on("ariane5-om");
    let (events, inbox) = mpsc::channel();
    let mut worker = super::worker::Worker::spawn(Arc::new(tumble_core::run), events.clone());
    let sweeper = super::sweeper::Sweeper::new(events.clone());
    let disperser = super::disperser::Disperser::new(events.clone());
    // Keys queue up before the loop starts: the overlay key, then quit.
    for c in ['b', 'q'] {
        events.send(Event::Key(key(KeyCode::Char(c)))).unwrap();
    }
    let mut terminal = Terminal::new(TestBackend::new(100, 30)).unwrap();
    super::run_loop(
        &mut terminal,
        &mut app,
        &inbox,
        &mut worker,
        &sweeper,
        &disperser,
    )
    .unwrap();
    assert!(app.quit);
    assert_eq!(app.overlay, Overlay::Roots);
    assert!(terminal.backend().to_string().contains("ariane5-om"));
}

#[test]
fn undoing_a_preset_load_gives_the_header_its_old_name_back() {
    let mut app = solved("ariane5-frm");
    super::keys::open_preset(&mut app, "ariane5-om");
    assert_eq!(app.source, "ariane5-om");
    press(&mut app, "u");
    assert_eq!(app.source, "ariane5-frm");
    assert_eq!(app.inputs.initial.alpha_deg, 85.0);
    let header = screen(&app, 120, 40).lines().next().unwrap().to_string();
    assert!(header.contains("ariane5-frm"), "{header}");
}

#[test]
fn r_and_b_refuse_a_model_without_a_root() {
    let mut app = solved("ariane5-frm");
    app.set_field("run.model", "direct").unwrap();
    let generation = app.generation;
    press(&mut app, "r");
    assert_eq!(app.inputs.run.root, tumble_core::model::Root::Plus);
    assert!(app.status.clone().unwrap().error);
    assert!(app.status.clone().unwrap().text.contains("no root"));
    press(&mut app, "b");
    assert_eq!(app.overlay, Overlay::Single);
    assert_eq!(app.generation, generation, "nothing new to solve");
    let header = screen(&app, 120, 40).lines().next().unwrap().to_string();
    assert!(!header.contains("root"), "{header}");
}

#[test]
fn inertia_goes_back_to_auto_by_typing_auto_or_nothing() {
    let mut app = solved("ariane5-frm");
    edit(&mut app, "rocket.inertia_kg_m2", "2e8");
    assert_eq!(app.inputs.rocket.inertia_kg_m2, Some(2e8));
    edit(&mut app, "rocket.inertia_kg_m2", "auto");
    assert_eq!(app.inputs.rocket.inertia_kg_m2, None, "{:?}", app.status);
    edit(&mut app, "rocket.inertia_kg_m2", "3e8");
    edit(&mut app, "rocket.inertia_kg_m2", "");
    assert_eq!(app.inputs.rocket.inertia_kg_m2, None, "{:?}", app.status);
    // What Enter puts in the editor for an unset value is accepted back as it is.
    edit(&mut app, "rocket.inertia_kg_m2", "3e8");
    app.set_field("rocket.inertia_kg_m2", "default").unwrap();
    select(&mut app, "rocket.inertia_kg_m2");
    handle(&mut app, key(KeyCode::Enter));
    handle(&mut app, key(KeyCode::Enter));
    assert_eq!(app.inputs.rocket.inertia_kg_m2, None);
    assert!(!app.status.clone().unwrap().error);
}

/// A failed run with a reason far longer than the summary pane is wide.
fn failed_long(app: &mut App) -> String {
    let why = "the run diverged at t = 12.000 s: the step size fell below 1e-12 s while \
               alpha grew past 1e6 rad, so the integrator gave up (try a smaller rtol)";
    press(app, "+");
    let job = app.take_job().unwrap();
    app.accept(Solved {
        generation: job.generation,
        outcomes: vec![(job.runs[0].0, Err(why.into()))],
        elapsed: SOLVE_TIME,
    });
    why.to_string()
}

#[test]
fn a_failed_runs_reason_is_shown_whole_in_help() {
    let mut app = solved("ariane5-frm");
    let why = failed_long(&mut app);
    press(&mut app, "?");
    let wanted = why.split_whitespace().collect::<Vec<_>>().join(" ");
    for (w, h) in [(80, 24), (120, 40)] {
        let text = screen(&app, w, h);
        let lines: Vec<Vec<char>> = text.lines().map(|l| l.chars().collect()).collect();
        // The help's notes start at the column of the failure's first line.
        let (row, col) = lines
            .iter()
            .enumerate()
            .find_map(|(r, l)| {
                let s: String = l.iter().collect();
                s.find("✗ The last run failed")
                    .map(|i| (r, s[..i].chars().count()))
            })
            .expect("the failure is in the help");
        let inner: Vec<String> = lines[row..]
            .iter()
            .map(|l| {
                l[col..]
                    .iter()
                    .take_while(|c| **c != '│')
                    .collect::<String>()
            })
            .collect();
        let words = inner
            .join(" ")
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ");
        assert!(words.contains(&wanted), "{text}");
    }
}

#[test]
fn editing_a_long_text_field_scrolls_to_the_cursor() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "name");
    handle(&mut app, key(KeyCode::Enter));
    press(&mut app, "-a-very-long-name-for-this-run-END");
    let text = screen(&app, 80, 24);
    assert!(text.contains("run-END"), "{text}");
    handle(&mut app, key(KeyCode::Enter));
    press(&mut app, "s");
    handle(
        &mut app,
        KeyEvent::new(KeyCode::Char('u'), KeyModifiers::CONTROL),
    );
    press(&mut app, &"x/".repeat(60));
    press(&mut app, "TAIL");
    let text = screen(&app, 80, 24);
    assert!(text.contains("TAIL"), "{text}");
}

#[test]
fn nudged_numbers_stay_exact_in_a_saved_preset_and_short_on_screen() {
    let mut app = solved("ariane5-frm");
    select(&mut app, "rocket.mass_kg");
    app.set_field("rocket.mass_kg", "780000").unwrap();
    press(&mut app, "+");
    assert_eq!(app.inputs.rocket.mass_kg, 858000.0);
    let toml = tumble_core::preset::to_toml(&app.inputs);
    assert!(toml.contains("858000"), "{toml}");
    assert!(!toml.contains("858000.0000"), "{toml}");
    let text = screen(&app, 120, 40);
    assert!(text.contains("858000 kg"), "{text}");
    assert!(!text.contains("8.58e5"), "{text}");
}

#[test]
fn q_inside_help_closes_help_and_does_not_quit() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "?");
    assert_eq!(app.mode, Mode::Help);
    press(&mut app, "q");
    assert!(!app.quit);
    assert_eq!(app.mode, Mode::Normal);
    press(&mut app, "q");
    assert!(app.quit);
}

#[test]
fn screen_animation_mid_way_draws_the_attitude() {
    let mut app = solved("ariane5-om");
    press(&mut app, " ");
    let run = app.shown.as_ref().and_then(super::app::Shown::primary);
    let mut anim = app.anim.unwrap();
    anim.tick(Duration::from_secs_f64(100.0 / anim.speed_factor()), run);
    anim.playing = false;
    app.anim = Some(anim);
    let text = screen(&app, 120, 40);
    assert!(text.contains("body · V"), "{text}");
    assert!(text.contains("after impact"), "{text}");
    insta::assert_snapshot!(text);
    // Smaller windows draw the dial beside the summary, with α and γ under it.
    for (w, h) in [(80, 24), (100, 30)] {
        let text = screen(&app, w, h);
        assert!(text.contains("body · V"), "{w}x{h}\n{text}");
        assert!(
            text.contains("α ") && text.contains("γ "),
            "{w}x{h}\n{text}"
        );
        insta::assert_snapshot!(format!("animation_dial_{w}x{h}"), text);
    }
    // With a pin too the dial stays, and the summary counts the column it gives up.
    press(&mut app, "o");
    let text = screen(&app, 80, 24);
    assert!(text.contains("body · V"), "{text}");
    assert!(text.contains("+1 column: a wider window"), "{text}");
}

#[test]
fn o_pins_a_run_that_stays_through_a_preset_load_and_o_clears_it() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "o");
    assert_eq!(app.pinned.as_ref().unwrap().label, "ariane5-frm");
    super::keys::open_preset(&mut app, "ariane5-om");
    finish_solve(&mut app);
    edit(&mut app, "initial.alpha_deg", "6");
    finish_solve(&mut app);
    assert!(app.pinned.is_some(), "kept through a load and an edit");
    let text = screen(&app, 120, 40);
    assert!(text.contains("pinned (o)"), "{text}");
    let mode_row = text.lines().find(|l| l.contains("fall mode")).unwrap();
    assert!(
        mode_row.contains("OM") && mode_row.contains("FRM"),
        "{mode_row}"
    );
    press(&mut app, "o");
    assert!(app.pinned.is_none());
}

#[test]
fn screen_pinned_comparison() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "o");
    super::keys::open_preset(&mut app, "ariane5-om");
    finish_solve(&mut app);
    for (w, h) in [(80, 24), (100, 30), (160, 50)] {
        insta::assert_snapshot!(format!("pinned_{w}x{h}"), screen(&app, w, h));
    }
}

#[test]
fn an_edit_with_a_pin_and_both_roots_draws() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "o");
    press(&mut app, "b");
    finish_solve(&mut app);
    let text = screen(&app, 100, 30);
    assert!(text.contains("pin ariane5-frm"), "{text}");
}

#[test]
fn help_explains_the_screen_and_scrolls_to_its_last_note() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "?");
    let text = screen(&app, 160, 50);
    for words in [
        "OM, oscillatory mode",
        "FRM, full-revolution mode",
        "Two frames",
        "Wrapped centre",
    ] {
        assert!(text.contains(words), "{words}\n{text}");
    }
    insta::assert_snapshot!("help_160x50", text);
    let first = screen(&app, 80, 24);
    assert!(first.contains("more"), "{first}");
    for _ in 0..40 {
        handle(&mut app, key(KeyCode::Down));
    }
    assert_eq!(app.mode, Mode::Help);
    let last = screen(&app, 80, 24);
    assert!(last.contains("half-written"), "{last}");
    insta::assert_snapshot!("help_80x24_scrolled", last);
}

/// The bytes of a frame above 0x7E: none in ASCII mode.
fn high_bytes(text: &str) -> Vec<char> {
    text.chars().filter(|&c| c as u32 > 0x7e).collect()
}

#[test]
fn ascii_frames_hold_no_byte_above_0x7e() {
    let mut app = solved("ariane5-frm");
    app.ascii = true;
    press(&mut app, "o");
    super::keys::open_preset(&mut app, "ariane5-om");
    finish_solve(&mut app);
    press(&mut app, "b");
    finish_solve(&mut app);
    for _ in 0..60 {
        handle(&mut app, key(KeyCode::Right));
    }
    let mut frames = Vec::new();
    for (w, h) in [(80, 24), (100, 30), (160, 50)] {
        frames.push(screen(&app, w, h));
    }
    insta::assert_snapshot!("ascii_pinned_playing_100x30", frames[1].clone());
    press(&mut app, "?");
    frames.push(screen(&app, 80, 24));
    frames.push(screen(&app, 160, 50));
    handle(&mut app, key(KeyCode::Esc));
    failed_long(&mut app);
    frames.push(screen(&app, 100, 30));
    for text in frames {
        assert!(
            high_bytes(&text).is_empty(),
            "{:?}\n{text}",
            high_bytes(&text)
        );
        assert!(
            !text.contains('#'),
            "a character without an ASCII form\n{text}"
        );
    }
}

#[test]
fn screens_of_both_presets_at_three_sizes() {
    for preset in ["ariane5-frm", "ariane5-om"] {
        let app = solved(preset);
        for (w, h) in [(80, 24), (100, 30), (160, 50)] {
            insta::assert_snapshot!(format!("{preset}_{w}x{h}"), screen(&app, w, h));
        }
    }
}

/// The legend as an 80×24 screen draws it: the rows between the summary and the charts,
/// runs of spaces made one.
fn legend_at_80x24(app: &App) -> String {
    let text = screen(app, 80, 24);
    let right: Vec<String> = text
        .lines()
        .map(|l| l.trim_matches('"').chars().skip(30).collect())
        .collect();
    let charts = right
        .iter()
        .position(|l| l.contains("┌ Trajectory"))
        .unwrap();
    let summary_end = right[..charts]
        .iter()
        .rposition(|l| l.contains('┘'))
        .unwrap();
    let rows = right[summary_end + 1..charts].join(" ");
    rows.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[test]
fn no_legend_entry_is_shortened_or_dropped_at_80x24() {
    let mut app = solved("ariane5-frm");
    assert_eq!(legend_at_80x24(&app), "✕ ┊ impact");
    press(&mut app, "o");
    super::keys::open_preset(&mut app, "ariane5-om");
    finish_solve(&mut app);
    assert_eq!(legend_at_80x24(&app), "pinned ariane5-frm ✕ ┊ impact");
    press(&mut app, "b");
    finish_solve(&mut app);
    assert_eq!(
        legend_at_80x24(&app),
        "plus minus * pinned ariane5-frm ✕ ┊ impact"
    );
    press(&mut app, "c");
    finish_solve(&mut app);
    assert_eq!(
        legend_at_80x24(&app),
        "reduced direct planar pinned ariane5-frm ✕ ┊ impact"
    );
    // No chart title carries a legend, whole or cut.
    let text = screen(&app, 80, 24);
    for title in ["Trajectory ─", "α(t), unwrapped ─"] {
        assert!(text.contains(title), "{title}\n{text}");
    }
}

#[test]
fn a_short_summary_scrolls_and_says_which_rows_it_shows() {
    let mut app = solved("ariane5-om");
    let text = screen(&app, 80, 24);
    assert!(text.contains("… rows 1–4 of 13 · < > scroll"), "{text}");
    assert!(!text.contains("max |α''|"), "{text}");
    press(&mut app, ">>>");
    let text = screen(&app, 80, 24);
    assert!(text.contains("… rows 4–7 of 13"), "{text}");
    assert!(text.contains("max |α''| (deg/s²) 0.1285"), "{text}");
    assert!(!text.contains("fall mode"), "{text}");
    // Past the end it stops at the last rows; `,` is `<` unshifted.
    press(&mut app, &">".repeat(20));
    let text = screen(&app, 80, 24);
    assert!(text.contains("… rows 10–13 of 13"), "{text}");
    assert!(text.contains("ε-bar small-angle"), "{text}");
    // One step back from the end shows at once: the scroll never runs past what is drawn.
    press(&mut app, ",");
    let text = screen(&app, 80, 24);
    assert!(text.contains("… rows 9–12 of 13"), "{text}");
    press(&mut app, &",".repeat(20));
    assert!(screen(&app, 80, 24).contains("… rows 1–4 of 13"));
    // A window tall enough shows every row and no note.
    let text = screen(&app, 160, 50);
    assert!(
        text.contains("ε-bar small-angle") && text.contains("fall mode"),
        "{text}"
    );
    assert!(!text.contains("< > scroll"), "{text}");
}

#[test]
fn a_narrow_summary_shows_whole_columns_and_counts_the_others() {
    let mut app = solved("ariane5-frm");
    press(&mut app, "o");
    press(&mut app, "c");
    finish_solve(&mut app);
    let text = screen(&app, 80, 24);
    assert!(text.contains("reduced        direct"), "{text}");
    assert!(text.contains("+2 columns: a wider window ┘"), "{text}");
    let text = screen(&app, 100, 30);
    assert!(text.contains("+1 column: a wider window ┘"), "{text}");
    let text = screen(&app, 160, 50);
    assert!(
        text.contains("pinned (o)") && !text.contains("wider window"),
        "{text}"
    );
    // A title too long for its chart loses what follows its comma, not its end.
    let text = screen(&app, 100, 30);
    assert!(text.contains("┌ V(t) ─"), "{text}");
    let text = screen(&app, 160, 50);
    assert!(
        text.contains("V(t), free-fall frame | air-relative"),
        "{text}"
    );
    for (w, h) in [(80, 24), (100, 30)] {
        insta::assert_snapshot!(format!("all_models_pinned_{w}x{h}"), screen(&app, w, h));
    }
}
