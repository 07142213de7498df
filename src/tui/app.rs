//! The explorer's whole state and the changes to it that are not about a particular key.
//! Rendering reads this and nothing else.

use super::anim::Anim;
use super::dispersion::Dispersions;
use super::line_edit::LineEdit;
use super::sweep::Sweeps;
use super::variant::{Overlay, Variant};
use super::worker::{Job, Solved};
use std::path::PathBuf;
use std::time::Duration;
use tumble_core::model::{Inputs, ModelKind};
use tumble_core::preset::fields::{self, Field, Kind, Section};
use tumble_core::preset::{InputError, validate};
use tumble_core::sim::Run;

/// How many changes `u` can take back.
const UNDO_DEPTH: usize = 200;

/// The panes, top to bottom. The wind keys are set in a preset or with `--set`: a fourth
/// pane would push the run settings off a 40-row screen.
pub const SECTIONS: [Section; 3] = [Section::Rocket, Section::Initial, Section::Run];

pub fn section_title(s: Section) -> &'static str {
    match s {
        Section::Rocket => "Rocket",
        Section::Initial => "Initial conditions",
        Section::Wind => "Wind (planar)",
        Section::Run => "Run settings",
    }
}

/// A preset's name, or a file's stem: what legends call a run.
pub fn short_source(source: &str) -> String {
    std::path::Path::new(source)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or(source)
        .to_string()
}

/// Only the reduced model solves for α‴ and so has two roots to choose from.
pub fn model_has_root(model: ModelKind) -> bool {
    model == ModelKind::Reduced
}

/// Words that unset an optional number, as the pane shows it (`auto …`) or left empty,
/// become the `default` the preset table takes.
fn unset_words(key: &str, text: &str) -> String {
    let optional = fields::find(key).is_ok_and(|f| matches!(f.kind, Kind::OptionalNumber { .. }));
    let t = text.trim();
    if optional && (t.is_empty() || t == "auto" || t.starts_with("auto ")) {
        "default".into()
    } else {
        text.to_string()
    }
}

pub fn pane_fields(s: Section) -> impl Iterator<Item = &'static Field> {
    fields::FIELDS.iter().filter(move |f| f.section == s)
}

#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    Normal,
    Help,
    Edit {
        key: &'static str,
        line: LineEdit,
    },
    Presets {
        items: Vec<String>,
        selected: usize,
    },
    SaveAs(LineEdit),
    /// `w`: the values to sweep the selected field over, typed as a list or a range.
    SweepValues(LineEdit),
    ExportAs(LineEdit),
    /// Waiting for y/n before replacing an existing file.
    Overwrite {
        path: PathBuf,
        contents: String,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Status {
    pub text: String,
    pub error: bool,
}

/// The last good result: what the charts draw.
#[derive(Debug, Clone)]
pub struct Shown {
    pub overlay: Overlay,
    pub runs: Vec<(Variant, Run)>,
    pub elapsed: Duration,
}

impl Shown {
    pub fn primary(&self) -> Option<&Run> {
        self.runs.first().map(|(_, r)| r)
    }
}

/// A run kept on screen for comparison (`o`), whatever is edited or loaded after.
#[derive(Debug, Clone)]
pub struct Pinned {
    /// The preset and model it came from, for legends and the summary's header.
    pub label: String,
    pub run: Run,
}

pub struct App {
    pub inputs: Inputs,
    /// The preset name or path the inputs came from.
    pub source: String,
    /// Earlier inputs with the name they came from, so that undoing a preset load also
    /// gives the header its old name back.
    undo: Vec<(Inputs, String)>,
    pub pane: usize,
    pub cursor: [usize; SECTIONS.len()],
    pub mode: Mode,
    /// How far the help's notes are scrolled (↑↓ inside help).
    pub help_scroll: u16,
    /// How many of the summary's rows a short pane scrolls past (`<` `>`).
    pub summary_scroll: u16,
    /// The most the last frame's summary could scroll: the drawing sets it, `<` `>` obey it.
    pub summary_scroll_limit: std::cell::Cell<u16>,
    pub overlay: Overlay,
    pub generation: u64,
    pub solving: bool,
    pub shown: Option<Shown>,
    /// Why the newest run failed; the charts then dim the last good curves.
    pub failure: Option<String>,
    pub status: Option<Status>,
    pub anim: Option<Anim>,
    pub pinned: Option<Pinned>,
    /// The sweep view (`w`) and its background work.
    pub sweep: Sweeps,
    /// The dispersion pane (`d`) and its background work.
    pub dispersion: Dispersions,
    pub ascii: bool,
    /// No colours: the terminal has none.
    pub mono: bool,
    pub quit: bool,
    job: Option<Job>,
}

impl App {
    pub fn new(inputs: Inputs, source: &str, ascii: bool) -> Self {
        let mut app = Self {
            inputs,
            source: source.to_string(),
            undo: Vec::new(),
            pane: 0,
            cursor: [0; SECTIONS.len()],
            mode: Mode::Normal,
            help_scroll: 0,
            summary_scroll: 0,
            summary_scroll_limit: std::cell::Cell::new(0),
            overlay: Overlay::Single,
            generation: 0,
            solving: false,
            shown: None,
            failure: None,
            status: None,
            anim: None,
            pinned: None,
            sweep: Sweeps::default(),
            dispersion: Dispersions::default(),
            ascii,
            mono: false,
            quit: false,
            job: None,
        };
        app.request_solve();
        app
    }

    pub fn section(&self) -> Section {
        SECTIONS[self.pane]
    }

    pub fn selected_field(&self) -> &'static Field {
        pane_fields(self.section())
            .nth(self.cursor[self.pane])
            .expect("the cursor stays inside its pane")
    }

    pub fn move_cursor(&mut self, delta: isize) {
        let n = pane_fields(self.section()).count() as isize;
        let c = &mut self.cursor[self.pane];
        *c = (*c as isize + delta).rem_euclid(n) as usize;
    }

    pub fn next_pane(&mut self, delta: isize) {
        self.pane = (self.pane as isize + delta).rem_euclid(SECTIONS.len() as isize) as usize;
    }

    pub fn say(&mut self, text: impl Into<String>) {
        self.status = Some(Status {
            text: text.into(),
            error: false,
        });
    }

    pub fn complain(&mut self, text: impl Into<String>) {
        self.status = Some(Status {
            text: text.into(),
            error: true,
        });
    }

    /// Sets one key from typed text, or refuses it with the rule it broke.
    pub fn set_field(&mut self, key: &str, text: &str) -> Result<(), InputError> {
        let mut candidate = self.inputs.clone();
        fields::set(&mut candidate, key, &unset_words(key, text))?;
        validate(&candidate)?;
        self.replace_inputs(candidate);
        if let Ok(field) = fields::find(key) {
            let shown = super::values::value_text(self, field);
            self.say(format!("{key} = {shown}"));
        }
        Ok(())
    }

    /// Tries `text` for `key`; a refusal keeps the old value and says why.
    pub fn commit(&mut self, key: &str, text: &str) {
        if let Err(e) = self.set_field(key, text) {
            let old = fields::find(key).map_or_else(
                |_| String::new(),
                |field| super::values::value_text(self, field),
            );
            self.complain(format!("refused {e} (kept {old})"));
        }
    }

    /// `+`/`-` on the selected field: a step for numbers, the next choice, a flag flipped.
    pub fn nudge(&mut self, dir: i32, times: i32) {
        let field = self.selected_field();
        let text = match field.kind {
            Kind::Number { .. } | Kind::OptionalNumber { .. } => {
                let Some(v) = self.value_of(field) else {
                    return self.complain(format!("{}: type a value first (Enter)", field.key));
                };
                let next = fields::nudge(field, v, dir as f64, times);
                fields::format_number(super::values::tidy(field, next))
            }
            Kind::Choice(choices) => self.choice_after(field.key, choices, dir * times),
            Kind::Flag => (!matches!(
                fields::display(&self.inputs, field.key).as_deref(),
                Some("true")
            ))
            .to_string(),
            Kind::Text | Kind::Rows => {
                return self.complain(format!("{}: press Enter to edit text", field.key));
            }
        };
        self.commit(field.key, &text);
    }

    /// A number field's value, or what it stands for when unset; `None` for other kinds.
    pub fn value_of(&self, field: &Field) -> Option<f64> {
        fields::number(&self.inputs, field.key).or(self.derived(field))
    }

    /// The value an unset optional number stands for (only the inertia has one).
    pub fn derived(&self, field: &Field) -> Option<f64> {
        (field.key == "rocket.inertia_kg_m2").then(|| self.inputs.rocket.inertia())
    }

    pub fn undo(&mut self) {
        match self.undo.pop() {
            Some((previous, source)) => {
                self.inputs = previous;
                self.source = source;
                self.request_solve();
                self.say("undone");
            }
            None => self.complain("nothing to undo"),
        }
    }

    /// Every change of inputs goes through here, so each can be undone and is solved.
    pub fn replace_inputs(&mut self, inputs: Inputs) {
        if inputs == self.inputs {
            return;
        }
        let old = std::mem::replace(&mut self.inputs, inputs);
        self.undo.push((old, self.source.clone()));
        if self.undo.len() > UNDO_DEPTH {
            self.undo.remove(0);
        }
        self.request_solve();
    }

    /// The choice `steps` places after the current one of `key`, round the table's list.
    fn choice_after(&self, key: &str, choices: &[&str], steps: i32) -> String {
        let now = fields::display(&self.inputs, key).unwrap_or_default();
        let i = choices.iter().position(|c| *c == now).unwrap_or(0) as i32;
        choices[(i + steps).rem_euclid(choices.len() as i32) as usize].to_string()
    }

    /// `o`: pins the run on screen for comparison, or clears the pin.
    pub fn toggle_pin(&mut self) {
        if self.pinned.take().is_some() {
            return self.say("pin cleared");
        }
        if self.solving || self.failure.is_some() {
            return self.complain("o pins a finished run: wait for this one, or undo (u)");
        }
        let Some(run) = self.shown.as_ref().and_then(Shown::primary) else {
            return self.complain("nothing to pin yet: no run has finished");
        };
        let label = short_source(&self.source);
        self.pinned = Some(Pinned {
            label: label.clone(),
            run: run.clone(),
        });
        self.say(format!(
            "pinned {label}: dimmed, kept through edits (o clears)"
        ));
    }

    /// Whether the current model has a root of α‴ to choose: only the reduced one does.
    pub fn has_root(&self) -> bool {
        model_has_root(self.inputs.run.model)
    }

    /// `r` and `m`: the next choice of a key, wherever the cursor is.
    pub fn cycle(&mut self, key: &str) {
        if let Ok(field) = fields::find(key)
            && let Kind::Choice(choices) = field.kind
        {
            let next = self.choice_after(key, choices, 1);
            self.commit(key, &next);
        }
    }

    pub fn toggle_overlay(&mut self, which: Overlay) {
        self.overlay = self.overlay.toggled(which);
        self.request_solve();
    }

    /// Called on every change of inputs or overlay: solves anew, and closes a sweep that no
    /// longer describes the inputs.
    pub fn request_solve(&mut self) {
        self.sweep.follow(&self.inputs);
        self.dispersion.follow(&self.inputs);
        self.generation += 1;
        self.solving = true;
        self.job = Some(Job {
            generation: self.generation,
            runs: self.overlay.runs(&self.inputs),
        });
    }

    /// The newest job not yet handed to the worker.
    pub fn take_job(&mut self) -> Option<Job> {
        self.job.take()
    }

    /// Takes a finished job; returns false and changes nothing if a newer one was asked for.
    pub fn accept(&mut self, solved: Solved) -> bool {
        if solved.generation != self.generation {
            return false;
        }
        self.solving = false;
        let failures: Vec<String> = solved
            .outcomes
            .iter()
            .filter_map(|(v, r)| r.as_ref().err().map(|e| (v, e)))
            .map(|(v, e)| match self.overlay {
                Overlay::Single => e.clone(),
                o => format!("{}: {e}", o.label(*v)),
            })
            .collect();
        if !failures.is_empty() {
            self.failure = Some(failures.join("; "));
            return true;
        }
        self.failure = None;
        self.shown = Some(Shown {
            overlay: self.overlay,
            runs: solved
                .outcomes
                .into_iter()
                .filter_map(|(v, r)| r.ok().map(|r| (v, r)))
                .collect(),
            elapsed: solved.elapsed,
        });
        if let Some(anim) = &mut self.anim {
            anim.clamp(self.shown.as_ref().and_then(Shown::primary));
        }
        true
    }
}
