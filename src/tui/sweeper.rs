//! The sweep's background side: the runs of one sweep go to [`sweep::run_all`] on a pool of
//! solver threads, report progress as they finish, and stop at the flag the sweep view owns.
//! A cancelled sweep sends no result; the view drops results of any generation but its own.

use super::event::Event;
use super::worker::{self, panic_text};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::Sender;
use std::time::{Duration, Instant};
use tumble_core::model::Inputs;
use tumble_core::sim::{Keep, Run};

/// The runs of one sweep, one per value, in the order of the values.
#[derive(Debug, Clone)]
pub struct SweepJob {
    pub generation: u64,
    pub runs: Vec<Inputs>,
    /// Raised when the view closes or a newer sweep replaces it.
    pub cancel: Arc<AtomicBool>,
}

/// A finished sweep: one outcome per value, or why the whole sweep failed.
#[derive(Debug, Clone)]
pub struct Swept {
    pub generation: u64,
    pub rows: Result<Vec<Result<Run, String>>, String>,
    pub elapsed: Duration,
}

/// Runs `job` on the current pool, handing each row to `on_row` as it finishes (so the
/// table fills in); `None` once cancelled. A run that panics is a failed row.
pub fn sweep_job(
    job: &SweepJob,
    on_row: &(dyn Fn(usize, &Result<Run, String>) + Sync),
) -> Option<Swept> {
    use rayon::prelude::*;
    let start = Instant::now();
    let rows: Vec<Result<Run, String>> = job
        .runs
        .par_iter()
        .enumerate()
        .map(|(i, inputs)| {
            // The rows draw curves only (picking one solves again): a figure's worth each.
            let points = Keep::AtMost(super::render::CURVE_POINTS);
            let outcome = catch_unwind(AssertUnwindSafe(|| {
                tumble_core::run_keeping(inputs, &job.cancel, points)
            }));
            let row = match outcome {
                Ok(r) => r.map_err(|e| e.to_string()),
                Err(payload) => Err(format!("the solver panicked: {}", panic_text(&*payload))),
            };
            if !job.cancel.load(Ordering::Relaxed) {
                on_row(i, &row);
            }
            row
        })
        .collect();
    if job.cancel.load(Ordering::Relaxed) {
        return None;
    }
    Some(Swept {
        generation: job.generation,
        rows: Ok(rows),
        elapsed: start.elapsed(),
    })
}

/// Hands sweeps to their own thread pool, so the single-run worker stays free.
pub struct Sweeper {
    pool: rayon::ThreadPool,
    events: Sender<Event>,
}

impl Sweeper {
    pub fn new(events: Sender<Event>) -> Self {
        Self {
            pool: worker::solver_pool("sweep"),
            events,
        }
    }

    pub fn submit(&self, job: SweepJob) {
        let events = self.events.clone();
        self.pool.spawn(move || {
            let generation = job.generation;
            let on_row = |row, outcome: &Result<Run, String>| {
                let _ = events.send(Event::SweepRow {
                    generation,
                    row,
                    outcome: Box::new(outcome.clone()),
                });
            };
            if let Some(swept) = sweep_job(&job, &on_row) {
                let _ = events.send(Event::Swept(swept));
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    fn job(runs: Vec<Inputs>) -> SweepJob {
        SweepJob {
            generation: 7,
            runs,
            cancel: Arc::default(),
        }
    }

    #[test]
    fn every_run_reports_progress_and_a_failed_run_is_a_row() {
        let mut bad = Inputs::default();
        bad.rocket.mass_kg = -1.0;
        let count = AtomicUsize::new(0);
        let swept = sweep_job(&job(vec![Inputs::default(), bad]), &|_, _| {
            count.fetch_add(1, Ordering::SeqCst);
        })
        .unwrap();
        assert_eq!(count.load(Ordering::SeqCst), 2);
        assert_eq!(swept.generation, 7);
        let rows = swept.rows.unwrap();
        assert!(rows[0].is_ok());
        assert!(rows[1].as_ref().unwrap_err().contains("rocket.mass_kg"));
    }

    #[test]
    fn a_raised_flag_gives_no_result() {
        let job = job(vec![Inputs::default()]);
        job.cancel.store(true, Ordering::SeqCst);
        assert!(sweep_job(&job, &|_, _| {}).is_none());
    }
}
