//! The dispersion pane (`d`): starting, clearing on edits, closing, its screens.

use super::app::App;
use super::disperser::{Progress, Update, disperse_job};
use super::dispersion::{DEFAULT_SPREAD, State, plan};
use super::keys::handle;
use super::tests::{SOLVE_TIME, edit, key, press, screen, solved};
use crossterm::event::KeyCode;
use std::sync::atomic::Ordering;

/// Samples of the screens' runs: past the 72 that the 5/95 % intervals need, short of the 299
/// of the 0.99 Wilks bound, so that both kinds of answer are drawn.
const SMALL: u64 = 200;

fn started(preset: &str) -> App {
    let mut app = solved(preset);
    app.dispersion.cap = SMALL;
    press(&mut app, "d");
    app
}

/// Runs the pending dispersion here, as the pool would, handing over `blocks` blocks at
/// most (all of them and the end when `None`); a fixed elapsed time keeps screens stable.
fn run(app: &mut App, blocks: Option<usize>) {
    let job = app.dispersion.take_job().expect("a dispersion is pending");
    let mut updates = Vec::new();
    disperse_job(&job, &mut |u| updates.push(u));
    let n = blocks.unwrap_or(updates.len());
    for mut u in updates.into_iter().take(n) {
        if let Progress::Finished(_) = u.progress {
            u.progress = Progress::Finished(SOLVE_TIME * 100);
        }
        assert!(app.dispersion.update(u));
    }
}

fn finished(preset: &str) -> App {
    let mut app = started(preset);
    run(&mut app, None);
    app
}

fn state(app: &App) -> State {
    app.dispersion
        .view
        .as_ref()
        .expect("the pane is open")
        .state
        .clone()
}

#[test]
fn d_starts_a_dispersion_of_the_current_inputs_with_the_preset_table() {
    let mut app = solved("ariane5-om");
    edit(&mut app, "initial.speed_m_s", "160");
    press(&mut app, "d");
    let job = app.dispersion.take_job().expect("d queued a run");
    assert_eq!(job.plan.base, app.inputs, "the inputs after the edit");
    assert_eq!(job.plan.base.initial.speed_m_s, 160.0);
    assert_eq!(job.plan.seed, 1);
    // The table's 1000 samples, under the explorer's cap.
    assert_eq!(job.samples, 1000);
    let speed = job
        .plan
        .spec
        .keys
        .iter()
        .find(|d| d.key == "initial.speed_m_s");
    let mean = speed.map(|d| serde_json::to_value(d.dist).unwrap()["mean"].clone());
    assert_eq!(mean, Some(serde_json::json!(160.0)), "resolved on the edit");
    let view = app.dispersion.view.as_ref().unwrap();
    assert!(view.from_table && view.running());
    assert_eq!(view.keys.len(), 5);
}

#[test]
fn a_preset_without_a_table_gets_the_stated_spreads() {
    let dir = std::env::temp_dir().join(format!("tumble-disp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("plain.toml");
    let inputs = tumble_core::preset::load("ariane5-om").unwrap();
    std::fs::write(&path, tumble_core::preset::to_toml(&inputs)).unwrap();
    let (plan, samples, from_table) = plan(path.to_str().unwrap(), &inputs, 2000).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(!from_table);
    assert_eq!(samples, 2000);
    let mut keys: Vec<&str> = DEFAULT_SPREAD.iter().map(|d| d.0).collect();
    keys.sort_unstable();
    assert_eq!(plan.spec.names(), keys);
    // σ 5 % of the mass.
    let mass = plan.spec.keys.iter().find(|d| d.key == "rocket.mass_kg");
    let sigma = mass.map(|d| serde_json::to_value(d.dist).unwrap()["sigma"].clone());
    assert_eq!(sigma, Some(serde_json::json!(0.05 * 780000.0)));
}

#[test]
fn an_edit_cancels_a_running_dispersion_and_says_so() {
    let mut app = started("ariane5-frm");
    let job = app.dispersion.take_job().unwrap();
    press(&mut app, "+");
    assert!(
        job.cancel.load(Ordering::SeqCst),
        "the run was told to stop"
    );
    assert_eq!(state(&app), State::Cleared { was_running: true });
    // A block the cancelled run still sends is dropped.
    let late = Update {
        generation: job.generation,
        progress: Progress::Batch(Vec::new()),
    };
    assert!(!app.dispersion.update(late));
    let text = screen(&app, 100, 30);
    assert!(text.contains("Cancelled: the inputs changed"), "{text}");
    // d runs the new inputs.
    press(&mut app, "d");
    assert_eq!(state(&app), State::Running);
    assert_eq!(app.dispersion.take_job().unwrap().plan.base, app.inputs);
}

#[test]
fn a_finished_result_is_cleared_by_an_edit_an_undo_or_a_preset_load() {
    let mut app = finished("ariane5-frm");
    assert!(matches!(state(&app), State::Finished(_)));
    press(&mut app, "-");
    assert_eq!(state(&app), State::Cleared { was_running: false });
    assert!(screen(&app, 80, 24).contains("would be stale"));
    let mut app = finished("ariane5-frm");
    super::keys::open_preset(&mut app, "ariane5-om");
    assert_eq!(state(&app), State::Cleared { was_running: false });
    press(&mut app, "d");
    run(&mut app, None);
    press(&mut app, "u");
    assert_eq!(state(&app), State::Cleared { was_running: false });
    assert!(app.dispersion.take_job().is_none());
}

#[test]
fn d_again_or_esc_closes_the_pane_and_cancels_its_run() {
    let mut app = finished("ariane5-frm");
    press(&mut app, "d");
    assert!(app.dispersion.view.is_none());
    assert_eq!(app.status.as_ref().unwrap().text, "dispersion closed");
    let mut app = started("ariane5-frm");
    let job = app.dispersion.take_job().unwrap();
    handle(&mut app, key(KeyCode::Esc));
    assert!(app.dispersion.view.is_none());
    assert!(job.cancel.load(Ordering::SeqCst));
    assert_eq!(app.status.as_ref().unwrap().text, "dispersion cancelled");
}

#[test]
fn an_edit_typed_under_a_pane_that_covers_the_body_shows_the_field() {
    let mut app = finished("ariane5-frm");
    handle(&mut app, key(KeyCode::Enter));
    let typing = screen(&app, 80, 24);
    assert!(!typing.contains("Dispersion of"), "{typing}");
    assert!(screen(&app, 120, 40).contains("Dispersion of"));
    handle(&mut app, key(KeyCode::Esc));
    assert!(screen(&app, 80, 24).contains("Dispersion of"));
}

#[test]
fn the_pane_counts_every_sample_once() {
    let app = finished("ariane5-frm");
    let view = app.dispersion.view.as_ref().unwrap();
    assert_eq!(view.done(), SMALL);
    let s = view.summary.as_ref().unwrap();
    let counted: u64 = s.modes.0.iter().map(|(_, m)| m.count).sum();
    assert_eq!(counted + s.failed, SMALL);
    assert_eq!(s.impact.x_m.n + s.not_landed + s.failed, SMALL);
}

#[test]
fn screen_dispersion_80x24() {
    insta::assert_snapshot!(screen(&finished("ariane5-frm"), 80, 24));
}

#[test]
fn screen_dispersion_100x30() {
    insta::assert_snapshot!(screen(&finished("ariane5-frm"), 100, 30));
}

#[test]
fn screen_dispersion_in_progress() {
    let mut app = started("ariane5-frm");
    run(&mut app, Some(1));
    let text = screen(&app, 120, 40);
    assert!(text.contains("100/200 samples"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn the_ascii_pane_draws_no_byte_above_0x7e() {
    let mut app = finished("ariane5-frm");
    app.ascii = true;
    for (w, h) in [(80, 24), (100, 30), (160, 50)] {
        let text = screen(&app, w, h);
        let stray: Vec<char> = text.chars().filter(|&c| c > '~').collect();
        assert!(stray.is_empty(), "{w}x{h}: {stray:?}\n{text}");
        // The modes are told apart by their marks, in the legend and in the bars.
        assert!(text.contains("o OM") && text.contains("# FRM"), "{text}");
        let bar = |l: &&str| l.contains(" |#") || l.contains(" |o");
        assert!(text.lines().filter(bar).count() > 3, "{text}");
    }
}
