//! The background solver: latest wins. Each submission carries a generation and its own
//! cancel flag; submitting raises the previous flag, so a superseded solve stops at its next
//! step, and the UI drops any result whose generation is not the newest.

use super::event::Event;
use super::variant::Variant;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::Sender;
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};
use tumble_core::RunError;
use tumble_core::model::Inputs;
use tumble_core::sim::Run;

/// The solver threads' name (this worker's and the sweep pool's); the panic hook leaves the
/// terminal alone for panics on them, since both catch them and report a failed run.
pub const THREAD_NAME: &str = "tumble-solver";

pub type SolveFn = dyn Fn(&Inputs, &AtomicBool) -> Result<Run, RunError> + Send + Sync;

/// What to solve: one run per variant (two when roots or models are overlaid).
#[derive(Debug, Clone)]
pub struct Job {
    pub generation: u64,
    pub runs: Vec<(Variant, Inputs)>,
}

/// A finished job. A cancelled job sends nothing.
#[derive(Debug, Clone)]
pub struct Solved {
    pub generation: u64,
    pub outcomes: Vec<(Variant, Result<Run, String>)>,
    pub elapsed: Duration,
}

#[derive(Default)]
struct Slot {
    pending: Option<(Job, Arc<AtomicBool>)>,
    shutdown: bool,
}

type Shared = Arc<(Mutex<Slot>, Condvar)>;

pub struct Worker {
    shared: Shared,
    latest_cancel: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl Worker {
    pub fn spawn(solve: Arc<SolveFn>, events: Sender<Event>) -> Self {
        let shared: Shared = Arc::default();
        let theirs = Arc::clone(&shared);
        let thread = std::thread::Builder::new()
            .name(THREAD_NAME.into())
            .spawn(move || serve(&theirs, &*solve, &events))
            .expect("spawn the solver thread");
        Self {
            shared,
            latest_cancel: Arc::new(AtomicBool::new(false)),
            thread: Some(thread),
        }
    }

    /// Cancels whatever runs or waits, and queues `job` in its place.
    pub fn submit(&mut self, job: Job) {
        self.latest_cancel.store(true, Ordering::SeqCst);
        self.latest_cancel = Arc::new(AtomicBool::new(false));
        let (lock, wake) = &*self.shared;
        let mut slot = lock.lock().unwrap_or_else(|p| p.into_inner());
        slot.pending = Some((job, Arc::clone(&self.latest_cancel)));
        wake.notify_one();
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        self.latest_cancel.store(true, Ordering::SeqCst);
        {
            let (lock, wake) = &*self.shared;
            let mut slot = lock.lock().unwrap_or_else(|p| p.into_inner());
            slot.shutdown = true;
            wake.notify_one();
        }
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

fn serve(shared: &Shared, solve: &SolveFn, events: &Sender<Event>) {
    loop {
        let (job, cancel) = {
            let (lock, wake) = &**shared;
            let mut slot = lock.lock().unwrap_or_else(|p| p.into_inner());
            loop {
                if slot.shutdown {
                    return;
                }
                if let Some(next) = slot.pending.take() {
                    break next;
                }
                slot = wake.wait(slot).unwrap_or_else(|p| p.into_inner());
            }
        };
        if let Some(solved) = solve_job(&job, &cancel, solve)
            && events.send(Event::Solved(solved)).is_err()
        {
            return;
        }
    }
}

/// Solves every run of `job`, or returns `None` once `cancel` is raised.
pub fn solve_job(job: &Job, cancel: &AtomicBool, solve: &SolveFn) -> Option<Solved> {
    let start = Instant::now();
    let mut outcomes = Vec::with_capacity(job.runs.len());
    for (variant, inputs) in &job.runs {
        let outcome = catch_unwind(AssertUnwindSafe(|| solve(inputs, cancel)));
        if cancel.load(Ordering::SeqCst) {
            return None;
        }
        let outcome = match outcome {
            Ok(result) => result.map_err(|e| e.to_string()),
            Err(payload) => Err(format!("the solver panicked: {}", panic_text(&*payload))),
        };
        outcomes.push((*variant, outcome));
    }
    Some(Solved {
        generation: job.generation,
        outcomes,
        elapsed: start.elapsed(),
    })
}

/// A thread pool for background work (sweeps, dispersions) whose threads carry the solver's
/// name, so that the panic hook leaves the screen alone for them.
pub fn solver_pool(what: &str) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .thread_name(|_| THREAD_NAME.into())
        .build()
        .unwrap_or_else(|e| panic!("start the {what} threads: {e}"))
}

pub fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "no message".into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::mpsc::{self, Receiver};
    use tumble_core::model::{ModelKind, Root};

    /// Generous: only a hung worker gets near it.
    const HANG: Duration = Duration::from_secs(30);

    fn job(generation: u64) -> Job {
        let variant = Variant {
            model: ModelKind::Reduced,
            root: Root::Plus,
        };
        Job {
            generation,
            runs: vec![(variant, Inputs::default())],
        }
    }

    fn next_solved(inbox: &Receiver<Event>) -> Solved {
        match inbox.recv_timeout(HANG).expect("the worker answers") {
            Event::Solved(s) => s,
            _ => panic!("only the worker sends here"),
        }
    }

    #[test]
    fn a_superseded_job_stops_at_its_cancel_check_and_sends_nothing() {
        let (started_tx, started) = mpsc::channel::<()>();
        let (stopped_tx, stopped) = mpsc::channel::<bool>();
        let started_tx = Mutex::new(started_tx);
        let stopped_tx = Mutex::new(stopped_tx);
        // The first solve spins until cancelled, like a long run; later ones are instant.
        let first = AtomicBool::new(true);
        let solve = move |inputs: &Inputs, cancel: &AtomicBool| {
            if first.swap(false, Ordering::SeqCst) {
                started_tx.lock().unwrap().send(()).unwrap();
                while !cancel.load(Ordering::SeqCst) {
                    std::thread::yield_now();
                }
                stopped_tx.lock().unwrap().send(true).unwrap();
            }
            tumble_core::run(inputs, &AtomicBool::new(false))
        };
        let (events, inbox) = mpsc::channel();
        let mut worker = Worker::spawn(Arc::new(solve), events);
        worker.submit(job(1));
        started.recv_timeout(HANG).unwrap();
        worker.submit(job(2));
        assert!(
            stopped.recv_timeout(HANG).unwrap(),
            "job 1 saw its cancel flag"
        );
        let solved = next_solved(&inbox);
        assert_eq!(solved.generation, 2, "job 1 sent no result");
        assert!(solved.outcomes[0].1.is_ok());
    }

    #[test]
    fn a_panicking_solve_becomes_a_failed_run_and_the_worker_goes_on() {
        let solve = |inputs: &Inputs, cancel: &AtomicBool| {
            if inputs.rocket.mass_kg == 1.0 {
                panic!("boom");
            }
            tumble_core::run(inputs, cancel)
        };
        let (events, inbox) = mpsc::channel();
        let mut worker = Worker::spawn(Arc::new(solve), events);
        let mut bad = job(1);
        bad.runs[0].1.rocket.mass_kg = 1.0;
        worker.submit(bad);
        let failed = next_solved(&inbox);
        let message = failed.outcomes[0].1.as_ref().unwrap_err();
        assert!(message.contains("panicked: boom"), "{message}");
        worker.submit(job(2));
        assert!(next_solved(&inbox).outcomes[0].1.is_ok());
    }

    #[test]
    fn a_raised_flag_abandons_a_real_run() {
        let cancel = AtomicBool::new(true);
        assert!(solve_job(&job(1), &cancel, &tumble_core::run).is_none());
    }
}
