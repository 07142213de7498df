//! The dispersion's background side: the samples run on their own pool of solver threads in
//! small blocks, each handed to the explorer as it finishes (so the histogram fills in), and
//! stop at the flag the pane owns. A cancelled run sends nothing more.

use super::event::Event;
use super::worker::{self, panic_text};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::Sender;
use std::time::{Duration, Instant};
use tumble_core::dispersion::{DispersionError, Outcome, Plan, run_block};
use tumble_core::sweep::Control;

/// Samples per block handed over: a few dozen redraws for a run of [`super::dispersion::MAX_SAMPLES`].
pub const BLOCK: u64 = 100;

#[derive(Debug, Clone)]
pub struct DispersionJob {
    pub generation: u64,
    pub plan: Plan,
    pub samples: u64,
    /// Raised when the pane closes, its inputs change, or a newer run replaces it.
    pub cancel: Arc<AtomicBool>,
}

#[derive(Debug, Clone)]
pub enum Progress {
    /// The outcomes of the next samples, in sample order.
    Batch(Vec<Outcome>),
    /// Every sample has been handed over.
    Finished(Duration),
    Failed(String),
}

#[derive(Debug, Clone)]
pub struct Update {
    pub generation: u64,
    pub progress: Progress,
}

/// Runs `job` on the current pool, block by block, handing each to `send`; stops without
/// a word once cancelled. A panic in a sample fails the whole run, with its message.
pub fn disperse_job(job: &DispersionJob, send: &mut dyn FnMut(Update)) {
    let start = Instant::now();
    let control = Control {
        cancel: &job.cancel,
        on_done: &|_| {},
    };
    let generation = job.generation;
    let mut first = 0;
    while first < job.samples {
        let end = (first + BLOCK).min(job.samples);
        let ran = catch_unwind(AssertUnwindSafe(|| {
            let mut batch = Vec::new();
            run_block::<DispersionError>(&job.plan, first..end, &control, &mut |b| {
                batch.extend(b);
                Ok(())
            })
            .map(|()| batch)
        }));
        if job.cancel.load(Ordering::SeqCst) {
            return;
        }
        let progress = match ran {
            Ok(Ok(batch)) => Progress::Batch(batch),
            Ok(Err(e)) => Progress::Failed(e.to_string()),
            Err(payload) => {
                Progress::Failed(format!("the solver panicked: {}", panic_text(&*payload)))
            }
        };
        let failed = matches!(progress, Progress::Failed(_));
        send(Update {
            generation,
            progress,
        });
        if failed {
            return;
        }
        first = end;
    }
    send(Update {
        generation,
        progress: Progress::Finished(start.elapsed()),
    });
}

/// Hands dispersions to their own thread pool, so that runs and sweeps stay free.
pub struct Disperser {
    pool: rayon::ThreadPool,
    events: Sender<Event>,
}

impl Disperser {
    pub fn new(events: Sender<Event>) -> Self {
        Self {
            pool: worker::solver_pool("dispersion"),
            events,
        }
    }

    pub fn submit(&self, job: DispersionJob) {
        let events = self.events.clone();
        self.pool.spawn(move || {
            disperse_job(&job, &mut |u| {
                let _ = events.send(Event::Dispersion(u));
            });
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job(samples: u64) -> DispersionJob {
        let inputs = tumble_core::preset::load("ariane5-om").unwrap();
        let (plan, _, _) = super::super::dispersion::plan("ariane5-om", &inputs, 2000).unwrap();
        DispersionJob {
            generation: 3,
            plan,
            samples,
            cancel: Arc::default(),
        }
    }

    #[test]
    fn blocks_come_in_sample_order_then_the_end() {
        let mut seen = Vec::new();
        let mut finished = 0;
        disperse_job(&job(BLOCK + 7), &mut |u| {
            assert_eq!(u.generation, 3);
            match u.progress {
                Progress::Batch(b) => seen.extend(b.iter().map(|o| o.sample)),
                Progress::Finished(_) => finished += 1,
                Progress::Failed(e) => panic!("{e}"),
            }
        });
        assert_eq!(seen, (0..BLOCK + 7).collect::<Vec<_>>());
        assert_eq!(finished, 1);
    }

    #[test]
    fn a_raised_flag_sends_nothing() {
        let job = job(10);
        job.cancel.store(true, Ordering::SeqCst);
        disperse_job(&job, &mut |u| panic!("sent {u:?}"));
    }
}
