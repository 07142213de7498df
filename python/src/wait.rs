//! Work off the GIL, interruptible by Ctrl-C: the work runs on rayon's pool with a cancel
//! flag while the calling thread sleeps without the GIL and, every few milliseconds, lets
//! Python run its signal handlers. A KeyboardInterrupt sets the flag, which the solver checks
//! at every step, and is raised once the work has stopped.

use pyo3::prelude::*;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

/// How often the waiting thread looks for a signal.
const POLL: Duration = Duration::from_millis(5);

pub fn off_gil<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send + 'static,
    F: FnOnce(&AtomicBool) -> T + Send + 'static,
{
    let cancel = Arc::new(AtomicBool::new(false));
    let (tx, mut rx) = mpsc::sync_channel(1);
    let flag = Arc::clone(&cancel);
    rayon::spawn(move || {
        let _ = tx.send(work(&flag));
    });
    loop {
        // The receiver is not Sync, so it moves into the GIL-free closure and back.
        let (received, back) = py.detach(move || (rx.recv_timeout(POLL), rx));
        rx = back;
        match received {
            Ok(result) => return Ok(result),
            Err(mpsc::RecvTimeoutError::Timeout) => {
                if let Err(interrupt) = py.check_signals() {
                    cancel.store(true, Ordering::Relaxed);
                    // The work sees the flag within one step; wait for it to let go.
                    let _ = py.detach(move || rx.recv());
                    return Err(interrupt);
                }
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                return Err(pyo3::exceptions::PyRuntimeError::new_err(
                    "tumble: the worker thread panicked",
                ));
            }
        }
    }
}
