//! `d`: a dispersion of the current inputs in the background, its histogram and statistics
//! filling in as batches finish, cleared by the next change of inputs (it would be stale).

use super::app::{App, short_source};
use super::disperser::{DispersionJob, Progress, Update};
use std::collections::BTreeMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;
use tumble_core::dispersion::spec::{self, RawDist};
use tumble_core::dispersion::summary::RunStats;
use tumble_core::dispersion::{Accumulator, DispersionError, Header, Plan, Spec, Summary};
use tumble_core::model::Inputs;
use tumble_core::preset;

/// Samples of an explorer's dispersion: enough for the 5/95 % quantiles' intervals and the
/// 0.95 and 0.99 Wilks bounds, few enough to take about a second. A preset's `samples`
/// above it is cut to it (`tumble mc` runs them all).
pub const MAX_SAMPLES: u64 = 2000;

/// What is dispersed when the preset has no `[dispersion]` table: (key, σ, whether σ is
/// relative, how the help states it). Normal, centred on the current value.
pub const DEFAULT_SPREAD: [(&str, f64, bool, &str); 4] = [
    ("initial.alpha_deg", 2.0, false, "sigma 2 deg"),
    ("initial.alpha_rate_deg_s", 0.5, false, "sigma 0.5 deg/s"),
    ("initial.speed_m_s", 0.05, true, "sigma 5 %"),
    ("rocket.mass_kg", 0.05, true, "sigma 5 %"),
];

/// [`DEFAULT_SPREAD`] as distributions.
pub fn default_spread() -> BTreeMap<String, RawDist> {
    DEFAULT_SPREAD
        .iter()
        .map(|&(key, sigma, relative, _)| {
            let dist = RawDist {
                dist: "normal".into(),
                sigma: (!relative).then_some(sigma),
                sigma_rel: relative.then_some(sigma),
                ..RawDist::default()
            };
            (key.to_string(), dist)
        })
        .collect()
}

/// The plan `d` runs: the source preset's `[dispersion]` table, else [`DEFAULT_SPREAD`],
/// resolved against `inputs` (the current values, after edits). True when from the table.
pub fn plan(source: &str, inputs: &Inputs, cap: u64) -> Result<(Plan, u64, bool), String> {
    let text = preset::load_text(source).map_err(|e| e.to_string())?;
    let table = tumble_core::dispersion::table_in(&text, source).map_err(|e| e.to_string())?;
    let from_table = !table.inputs.is_empty();
    let raw = if from_table {
        table.inputs
    } else {
        default_spread()
    };
    let spec = Spec::resolve(&raw, inputs).map_err(|e: DispersionError| e.to_string())?;
    let samples = table.samples.unwrap_or(cap).clamp(1, cap.max(1));
    let seed = table.seed.unwrap_or(spec::DEFAULT_SEED);
    let plan = Plan {
        base: inputs.clone(),
        spec,
        seed,
    };
    Ok((plan, samples, from_table))
}

#[derive(Debug, Clone, PartialEq)]
pub enum State {
    Running,
    Finished(Duration),
    /// The whole run failed (the solver panicked).
    Failed(String),
    /// An edit, undo or preset load changed the inputs: the result is gone.
    Cleared {
        was_running: bool,
    },
}

/// The dispersion pane, from `d` until `d` or Esc.
#[derive(Debug)]
pub struct DispersionView {
    pub generation: u64,
    pub header: Header,
    /// The inputs it disperses around.
    pub base: Inputs,
    pub from_table: bool,
    pub keys: Vec<String>,
    pub samples: u64,
    pub accumulator: Accumulator,
    /// Recomputed after every batch.
    pub summary: Option<Summary>,
    pub state: State,
    cancel: Arc<AtomicBool>,
}

impl Drop for DispersionView {
    /// A closed or replaced view stops its work at the samples' next step.
    fn drop(&mut self) {
        self.cancel.store(true, Ordering::SeqCst);
    }
}

impl DispersionView {
    pub fn running(&self) -> bool {
        self.state == State::Running
    }

    pub fn done(&self) -> u64 {
        self.accumulator.samples
    }

    fn clear(&mut self) {
        self.cancel.store(true, Ordering::SeqCst);
        let was_running = self.running();
        self.accumulator = Accumulator::default();
        self.summary = None;
        self.state = State::Cleared { was_running };
    }
}

/// The pane and the job it waits for; generations keep superseded batches out.
#[derive(Debug)]
pub struct Dispersions {
    generation: u64,
    pub view: Option<DispersionView>,
    job: Option<DispersionJob>,
    /// Most samples a run takes ([`MAX_SAMPLES`]; tests make it small).
    pub cap: u64,
}

impl Default for Dispersions {
    fn default() -> Self {
        Self {
            generation: 0,
            view: None,
            job: None,
            cap: MAX_SAMPLES,
        }
    }
}

impl Dispersions {
    /// The newest dispersion not yet handed to the background.
    pub fn take_job(&mut self) -> Option<DispersionJob> {
        self.job.take()
    }

    /// Clears the pane's result, cancelling its work, when the inputs no longer match it.
    pub fn follow(&mut self, inputs: &Inputs) {
        if let Some(v) = &mut self.view
            && !matches!(v.state, State::Cleared { .. })
            && v.base != *inputs
        {
            self.job = None;
            v.clear();
        }
    }

    pub fn close(&mut self) {
        self.job = None;
        self.view = None;
    }

    /// Takes one update of the run shown; false for any other generation or a cleared run.
    pub fn update(&mut self, update: Update) -> bool {
        let Some(v) = self
            .view
            .as_mut()
            .filter(|v| v.generation == update.generation && v.running())
        else {
            return false;
        };
        match update.progress {
            Progress::Batch(outcomes) => {
                outcomes.iter().for_each(|o| v.accumulator.add(o));
                v.summary = Some(v.accumulator.summary(v.header.clone(), RunStats::default()));
            }
            Progress::Finished(elapsed) => v.state = State::Finished(elapsed),
            Progress::Failed(why) => v.state = State::Failed(why),
        }
        true
    }
}

/// `d`: closes the pane when it shows a run; otherwise runs the current inputs' dispersion.
pub fn toggle(app: &mut App) {
    let cleared = app
        .dispersion
        .view
        .as_ref()
        .map(|v| matches!(v.state, State::Cleared { .. }));
    match cleared {
        Some(false) => close(app),
        _ => start(app),
    }
}

fn start(app: &mut App) {
    let (plan, samples, from_table) = match plan(&app.source, &app.inputs, app.dispersion.cap) {
        Ok(p) => p,
        Err(e) => return app.complain(format!("d: no dispersion: {e}")),
    };
    let d = &mut app.dispersion;
    d.generation += 1;
    let cancel = Arc::new(AtomicBool::new(false));
    let header = Header::new(&short_source(&app.source), plan.seed, None, &plan.spec);
    let keys = plan.spec.names();
    d.job = Some(DispersionJob {
        generation: d.generation,
        plan,
        samples,
        cancel: Arc::clone(&cancel),
    });
    // The view it replaces, if any, cancels its own work as it drops.
    d.view = Some(DispersionView {
        generation: d.generation,
        header,
        base: app.inputs.clone(),
        from_table,
        keys,
        samples,
        accumulator: Accumulator::default(),
        summary: None,
        state: State::Running,
        cancel,
    });
    app.say("dispersion running: an edit cancels it, d or Esc closes");
}

/// `d` or Esc on a pane: closes it; a run still going is cancelled.
pub fn close(app: &mut App) {
    let running = app.dispersion.view.as_ref().is_some_and(|v| v.running());
    app.dispersion.close();
    app.say(if running {
        "dispersion cancelled"
    } else {
        "dispersion closed"
    });
}
