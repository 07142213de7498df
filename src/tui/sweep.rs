//! `w`: the selected number swept in the background over typed values (by default values
//! around its own), the table and curves of every value, and a row picked to become the
//! field's value.

use super::app::App;
use super::sweeper::{SweepJob, Swept};
use super::values::{compact, tidy, value_text};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;
use tumble_core::model::Inputs;
use tumble_core::preset::fields::{self, Field, Kind, Step};
use tumble_core::sim::Run;
use tumble_core::sweep;

/// Nudge steps on each side of the value.
pub const STEPS_EACH_SIDE: i32 = 5;
/// Values in a sweep: the value and its steps on both sides.
pub const VALUES: usize = 2 * STEPS_EACH_SIDE as usize + 1;

/// [`VALUES`] values around `v`, a nudge step apart (a step's factor apart for multiplicative
/// steps), ascending. A value that the field's rule or the inputs' joint rules refuse is
/// left out and one farther out on the other side takes its place, so every value is valid.
pub fn values_around(inputs: &Inputs, field: &Field, v: f64) -> Vec<f64> {
    let offsets = std::iter::once(0).chain((1..=2 * STEPS_EACH_SIDE).flat_map(|k| [-k, k]));
    let mut values: Vec<f64> = offsets
        .map(|k| match k {
            0 => v,
            k => tidy(field, fields::nudge(field, v, 1.0, k)),
        })
        .filter(|&x| sweep::with_value(inputs, field.key, x).is_ok())
        .take(VALUES)
        .collect();
    values.sort_by(f64::total_cmp);
    values.dedup();
    values
}

/// The sweep on screen, from `w` until Esc or an edit that changes what it describes.
#[derive(Debug)]
pub struct SweepView {
    pub generation: u64,
    pub field: &'static Field,
    /// The inputs swept around: every row is these with the field set to its value.
    pub base: Inputs,
    pub values: Vec<f64>,
    /// Runs finished so far.
    pub done: usize,
    /// One outcome per value, filled in as the runs finish.
    pub rows: Vec<Option<Result<Run, String>>>,
    /// Every run has finished (or the sweep failed as a whole).
    pub finished: bool,
    /// Why the sweep as a whole failed (the solver panicked), if it did.
    pub failure: Option<String>,
    pub elapsed: Duration,
    pub selected: usize,
    cancel: Arc<AtomicBool>,
}

impl Drop for SweepView {
    /// A closed or replaced view stops its work at the runs' next step.
    fn drop(&mut self) {
        self.cancel.store(true, Ordering::SeqCst);
    }
}

impl SweepView {
    pub fn running(&self) -> bool {
        !self.finished && self.failure.is_none()
    }

    pub fn outcome(&self, row: usize) -> Option<&Result<Run, String>> {
        self.rows.get(row)?.as_ref()
    }

    /// Whether `inputs` are the base with at most the swept field changed: then every row
    /// still shows what that value would give.
    fn describes(&self, inputs: &Inputs) -> bool {
        let mut probe = inputs.clone();
        let base = fields::display(&self.base, self.field.key).unwrap_or_default();
        fields::set(&mut probe, self.field.key, &base).is_ok() && probe == self.base
    }
}

/// The sweep view and the job it waits for; generations keep superseded results out.
#[derive(Debug, Default)]
pub struct Sweeps {
    generation: u64,
    pub view: Option<SweepView>,
    job: Option<SweepJob>,
}

impl Sweeps {
    /// The newest sweep not yet handed to the background.
    pub fn take_job(&mut self) -> Option<SweepJob> {
        self.job.take()
    }

    /// Closes the view, cancelling its work, when the inputs no longer match it.
    pub fn follow(&mut self, inputs: &Inputs) {
        if self.view.as_ref().is_some_and(|v| !v.describes(inputs)) {
            self.close();
        }
    }

    pub fn close(&mut self) {
        self.job = None;
        self.view = None;
    }

    /// Shows one finished run of the current sweep; false for any other generation.
    pub fn row(&mut self, generation: u64, row: usize, outcome: Result<Run, String>) -> bool {
        match &mut self.view {
            Some(v) if v.generation == generation && v.running() && row < v.rows.len() => {
                if v.rows[row].is_none() {
                    v.done += 1;
                }
                v.rows[row] = Some(outcome);
                true
            }
            _ => false,
        }
    }

    /// Takes a finished sweep; returns false and changes nothing if it is not the one shown.
    pub fn accept(&mut self, swept: Swept) -> bool {
        match &mut self.view {
            Some(v) if v.generation == swept.generation && v.running() => {
                match swept.rows {
                    Ok(rows) => v.rows = rows.into_iter().map(Some).collect(),
                    Err(e) => v.failure = Some(e),
                }
                v.finished = true;
                v.done = v.values.len();
                v.elapsed = swept.elapsed;
                true
            }
            _ => false,
        }
    }
}

/// Most values a typed sweep may have: each is a row of the table and a curve.
pub const MAX_TYPED: usize = 201;

/// The field `w` would sweep, or why it cannot be swept.
fn sweepable(app: &mut App) -> Option<&'static Field> {
    let field = app.selected_field();
    if sweep::numeric_field(field.key).is_err() {
        app.complain(format!(
            "{}: not a number, so w cannot sweep it (pick a numeric field)",
            field.key
        ));
        return None;
    }
    Some(field)
}

/// The syntax the prompt takes, named in its refusals.
const SYNTAX: &str = "type a list 80,82.5,85 or a range START:STOP:STEP";

/// `w`: asks for the values to sweep the selected field over, the prompt filled in with
/// [`VALUES`] values around its own (Enter runs those), in the syntax of `tumble sweep
/// --values` and `--range`.
pub fn ask(app: &mut App) {
    let Some(field) = sweepable(app) else {
        return;
    };
    let Some(v) = app.value_of(field) else {
        return app.complain(format!("{}: type a value first (Enter)", field.key));
    };
    let text = values_text(field, &values_around(&app.inputs, field, v));
    app.mode = super::app::Mode::SweepValues(super::line_edit::LineEdit::new(&text));
    app.say(format!("w sweeps {}: Enter runs these values", field.key));
}

/// `values` as the prompt shows them: the range that gives exactly these values when the
/// field steps by adding, else the list.
pub fn values_text(field: &Field, values: &[f64]) -> String {
    let step = match field.kind {
        Kind::Number {
            step: Step::Add(d), ..
        }
        | Kind::OptionalNumber {
            step: Step::Add(d), ..
        } => Some(d),
        _ => None,
    };
    if let (Some(step), [first, .., last]) = (step, values) {
        let f = fields::format_number;
        let range = format!("{}:{}:{}", f(*first), f(*last), f(step));
        if sweep::parse_range(&range).is_ok_and(|v| v == values) {
            return range;
        }
    }
    let list: Vec<String> = values.iter().map(|&v| fields::format_number(v)).collect();
    list.join(",")
}

/// Enter in the `w` prompt: sweeps over the typed values and returns true, or says what is
/// wrong with them and returns false, so that the prompt stays open with the text.
pub fn start_typed(app: &mut App, text: &str) -> bool {
    let Some(field) = sweepable(app) else {
        return false;
    };
    let values = match sweep::parse_values(text.trim()) {
        Ok(v) if v.len() > MAX_TYPED => {
            app.complain(format!(
                "{} values: the explorer shows at most {MAX_TYPED} (tumble sweep takes more)",
                v.len()
            ));
            return false;
        }
        _ if text.trim().is_empty() => {
            app.complain(format!("no values to sweep: {SYNTAX}"));
            return false;
        }
        Ok(v) => v,
        Err(e) => {
            app.complain(format!("{e}; {SYNTAX}"));
            return false;
        }
    };
    start_with(app, field, values)
}

fn start_with(app: &mut App, field: &'static Field, values: Vec<f64>) -> bool {
    let v = app.value_of(field);
    let cases = match sweep::cases(&app.inputs, field.key, &values, &[], &[]) {
        Ok(cases) => cases,
        Err(e) => {
            app.complain(e.to_string());
            return false;
        }
    };
    let sweeps = &mut app.sweep;
    sweeps.generation += 1;
    let cancel = Arc::new(AtomicBool::new(false));
    sweeps.job = Some(SweepJob {
        generation: sweeps.generation,
        runs: cases.into_iter().map(|c| c.inputs).collect(),
        cancel: Arc::clone(&cancel),
    });
    // The view it replaces, if any, cancels its own work as it drops.
    sweeps.view = Some(SweepView {
        generation: sweeps.generation,
        field,
        base: app.inputs.clone(),
        selected: values.iter().position(|&x| Some(x) == v).unwrap_or(0),
        rows: vec![None; values.len()],
        values,
        done: 0,
        finished: false,
        failure: None,
        elapsed: Duration::ZERO,
        cancel,
    });
    // The key bar then shows the sweep's keys.
    app.status = None;
    true
}

pub fn move_selection(app: &mut App, delta: isize) {
    if let Some(v) = &mut app.sweep.view {
        let n = v.values.len().max(1) as isize;
        v.selected = (v.selected as isize + delta).clamp(0, n - 1) as usize;
    }
}

/// Enter: the selected row's value becomes the field's, as an edit `u` takes back. The
/// view stays, since only the swept field changed.
pub fn pick(app: &mut App) {
    let Some(view) = &app.sweep.view else {
        return;
    };
    let (field, value) = (view.field, view.values[view.selected]);
    let failed = matches!(view.outcome(view.selected), Some(Err(_)));
    if app.value_of(field) == Some(value) {
        return app.say(format!("{} is already {}", field.key, compact(value)));
    }
    if let Err(e) = app.set_field(field.key, &fields::format_number(value)) {
        return app.complain(format!("refused {e}"));
    }
    let note = if failed { "; its run failed" } else { "" };
    let shown = value_text(app, field);
    app.say(format!(
        "{} = {shown} from the sweep (u undoes){note}",
        field.key
    ));
}

/// Esc: closes the view; a sweep still running is cancelled.
pub fn close(app: &mut App) {
    let running = app.sweep.view.as_ref().is_some_and(SweepView::running);
    app.sweep.close();
    app.say(if running {
        "sweep cancelled"
    } else {
        "sweep closed"
    });
}
