//! Integrators for `y' = f(t, y)` with dense output and event location (docs/model.md, "Numerics").
//!
//! One driver ([`integrate`]) does step-size control, events, cancellation and the step
//! budget; each method ([`Dopri5`], [`Rosenbrock23`]) only knows how to attempt one step.

mod dopri5;
mod driver;
mod events;
mod roots;
mod rosenbrock23;

pub use dopri5::Dopri5;
pub use driver::{Control, Observer, Options, Outcome, integrate, sign};
pub use rosenbrock23::Rosenbrock23;

use nalgebra::SVector;
use std::fmt;

pub type State<const N: usize> = SVector<f64, N>;

/// What the driver does when an event function changes sign.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventAction {
    /// Report it to the observer and carry on.
    Record,
    /// Report it and end the run there.
    Stop,
    /// End the step there, let the system change its discrete state, and restart: the
    /// right-hand side is not smooth across this point.
    Switch,
}

/// Which sign changes count.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    Both,
    Rising,
    Falling,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EventSpec {
    pub action: EventAction,
    pub direction: Direction,
}

/// A system of ODEs, possibly with a discrete state that changes at `Switch` events.
pub trait OdeSystem<const N: usize> {
    fn rhs(&self, t: f64, y: &State<N>) -> State<N>;

    /// The events this system watches; `event(i, ..)` is the function for `events()[i]`.
    fn events(&self) -> &[EventSpec] {
        &[]
    }

    fn event(&self, _index: usize, _t: f64, _y: &State<N>) -> f64 {
        0.0
    }

    /// Called at a located `Switch` event, with the sign the event function takes after it.
    fn switch(&mut self, _index: usize, _t: f64, _y: &State<N>, _sign_after: f64) {}

    /// Called after every accepted step, before `check`: a system may move a reference that
    /// its right-hand side measures from (planar's branch of γ), provided the right-hand side
    /// does not change where it is continuous.
    fn accepted(&mut self, _t: f64, _y: &State<N>) {}

    /// Checked after every accepted step: an error ends the run as diverged.
    fn check(&self, _t: f64, _y: &State<N>) -> Result<(), String> {
        Ok(())
    }
}

/// The solution between the two ends of the last accepted step.
pub trait DenseOutput<const N: usize> {
    fn t0(&self) -> f64;
    fn eval(&self, t: f64) -> State<N>;
}

/// What a method reports about one attempted step.
pub struct Attempt<const N: usize, D> {
    pub y1: State<N>,
    /// Error estimate scaled by the tolerances: the step is accepted when it is ≤ 1.
    pub error: f64,
    pub dense: D,
}

/// One integration method: it attempts steps; the driver decides what to keep.
pub trait Method<const N: usize> {
    type Dense: DenseOutput<N>;
    /// Order of the solution that is propagated.
    const ORDER: u32;
    /// The local error estimate behaves like h^(ERROR_EXPONENT).
    const ERROR_EXPONENT: u32;

    /// Start (or restart after a discontinuity) at `(t, y)`.
    fn reset<S: OdeSystem<N>>(&mut self, sys: &S, t: f64, y: &State<N>, evals: &mut u64);

    /// Derivative at the current point, as `reset` or the last `accept` left it.
    fn derivative(&self) -> &State<N>;

    fn attempt<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &State<N>,
        h: f64,
        tol: &Tolerance,
        evals: &mut u64,
    ) -> Attempt<N, Self::Dense>;

    /// The last attempt was accepted in full: move to its end.
    fn accept(&mut self);
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    pub rtol: f64,
    pub atol: f64,
}

impl Tolerance {
    /// Root-mean-square of `err` scaled by `atol + rtol·max(|y0|, |y1|)` (Hairer–Nørsett–Wanner
    /// I, eq. II.4.11).
    pub fn norm<const N: usize>(&self, err: &State<N>, y0: &State<N>, y1: &State<N>) -> f64 {
        let mut sum = 0.0;
        for i in 0..N {
            let scale = self.atol + self.rtol * y0[i].abs().max(y1[i].abs());
            let e = err[i] / scale;
            sum += e * e;
        }
        (sum / N as f64).sqrt()
    }
}

/// Cost of one run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct Stats {
    pub steps_accepted: u64,
    pub steps_rejected: u64,
    pub rhs_evals: u64,
}

/// Why a run ended before its end time.
#[derive(Debug, Clone, PartialEq)]
pub enum SolveError {
    Cancelled { t: f64 },
    StepBudget { t: f64, steps: u64 },
    StepSizeUnderflow { t: f64, h: f64 },
    NonFinite { t: f64 },
    Diverged { t: f64, reason: String },
}

impl SolveError {
    pub fn time(&self) -> f64 {
        match *self {
            SolveError::Cancelled { t }
            | SolveError::StepBudget { t, .. }
            | SolveError::StepSizeUnderflow { t, .. }
            | SolveError::NonFinite { t }
            | SolveError::Diverged { t, .. } => t,
        }
    }
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::Cancelled { t } => write!(f, "cancelled at t = {t:.3} s"),
            SolveError::StepBudget { t, steps } => {
                write!(
                    f,
                    "gave up at t = {t:.3} s after {steps} steps (step budget)"
                )
            }
            SolveError::StepSizeUnderflow { t, h } => {
                write!(f, "its step size fell to {h:e} s at t = {t:.6} s")
            }
            SolveError::NonFinite { t } => write!(f, "its state became non-finite at t = {t:.3} s"),
            SolveError::Diverged { t, reason } => write!(f, "diverged at t = {t:.3} s: {reason}"),
        }
    }
}

impl std::error::Error for SolveError {}
