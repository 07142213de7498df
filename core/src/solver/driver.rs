//! The integration loop shared by every method: step-size control, events, cancellation,
//! the step budget and divergence checks.

use super::events::crossings_on_step;
use super::{DenseOutput, EventAction, Method, OdeSystem, SolveError, State, Stats, Tolerance};
use std::sync::atomic::{AtomicBool, Ordering};

/// How step sizes are chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Control {
    /// Error-controlled steps to the tolerances.
    Adaptive(Tolerance),
    /// Every step of this size (the last one shortened to land on the end): for order tests.
    Fixed(f64),
}

#[derive(Debug, Clone, Copy)]
pub struct Options {
    pub control: Control,
    /// Accepted plus rejected steps after which the run gives up.
    pub max_steps: u64,
    /// Largest step, s.
    pub max_step: f64,
    /// Events are located to this width in t, s.
    pub event_tolerance: f64,
}

impl Options {
    pub fn adaptive(rtol: f64, atol: f64) -> Self {
        Self {
            control: Control::Adaptive(Tolerance { rtol, atol }),
            max_steps: 1_000_000,
            max_step: f64::INFINITY,
            event_tolerance: 1e-10,
        }
    }

    pub fn fixed(h: f64) -> Self {
        Self {
            control: Control::Fixed(h),
            ..Self::adaptive(1.0, 1.0)
        }
    }
}

/// Receives the solution as it is computed.
pub trait Observer<const N: usize> {
    /// The solution on `[dense.t0(), t_end]`. Called once or more per step, with `t_end`
    /// growing up to the step's end, or to an event that cut the step short.
    fn step<D: DenseOutput<N>>(&mut self, dense: &D, t_end: f64);
    fn event(&mut self, index: usize, t: f64, y: &State<N>);
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome<const N: usize> {
    pub t: f64,
    pub y: State<N>,
    pub stats: Stats,
    /// The `Stop` event that ended the run, if one did.
    pub stopped_by: Option<usize>,
}

/// Step-size controller constants of Hairer's DOPRI5 (PI control, β = 0.04).
const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;
const BETA: f64 = 0.04;

/// Sign of `x`, with 0 for 0 (unlike `f64::signum`).
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Integrates from `start = (t0, y0)` to `t_end`, reporting to `observer`.
pub fn integrate<const N: usize, S, M, O>(
    sys: &mut S,
    method: &mut M,
    start: (f64, State<N>),
    t_end: f64,
    opts: &Options,
    cancel: &AtomicBool,
    observer: &mut O,
) -> Result<Outcome<N>, SolveError>
where
    S: OdeSystem<N>,
    M: Method<N>,
    O: Observer<N>,
{
    let mut stats = Stats::default();
    let (mut t, mut y) = start;
    method.reset(sys, t, &y, &mut stats.rhs_evals);
    if !method.derivative().iter().all(|v| v.is_finite()) {
        return Err(SolveError::NonFinite { t });
    }
    let n_events = sys.events().len();
    let mut last_sign: Vec<f64> = (0..n_events).map(|i| sign(sys.event(i, t, &y))).collect();

    let (tol, mut h) = match opts.control {
        Control::Adaptive(tol) => {
            let h = initial_step(sys, method, t, &y, t_end - t, &tol, &mut stats.rhs_evals);
            (tol, h.min(opts.max_step))
        }
        Control::Fixed(h) => (
            Tolerance {
                rtol: 1.0,
                atol: 1.0,
            },
            h,
        ),
    };
    let mut ln_previous_error = 1e-4f64.ln();
    let mut rejected_last = false;
    let expo = 1.0 / M::ERROR_EXPONENT as f64;

    while t < t_end {
        if cancel.load(Ordering::Relaxed) {
            return Err(SolveError::Cancelled { t });
        }
        if stats.steps_accepted + stats.steps_rejected >= opts.max_steps {
            return Err(SolveError::StepBudget {
                t,
                steps: opts.max_steps,
            });
        }
        // Relative to t, as in DOPRI5: near t = 0 a tiny first step is legitimate.
        if h.is_nan() || h <= 16.0 * f64::EPSILON * t.abs() {
            return Err(SolveError::StepSizeUnderflow { t, h });
        }
        // As in DOPRI5: stretch the step to the end rather than leave a sliver after it.
        let last = t + 1.01 * h >= t_end;
        let h_try = if last { t_end - t } else { h };
        let attempt = method.attempt(sys, t, &y, h_try, &tol, &mut stats.rhs_evals);
        let finite = attempt.y1.iter().all(|v| v.is_finite()) && attempt.error.is_finite();

        if let Control::Adaptive(_) = opts.control {
            if !finite || attempt.error > 1.0 {
                stats.steps_rejected += 1;
                let shrink = if finite {
                    (attempt.error.powf(expo) / SAFETY).min(1.0 / FAC_MIN)
                } else {
                    1.0 / FAC_MIN
                };
                h = h_try / shrink;
                rejected_last = true;
                continue;
            }
        } else if !finite {
            return Err(SolveError::NonFinite { t });
        }
        stats.steps_accepted += 1;

        let t1 = t + h_try;
        let dense = attempt.dense;
        let crossings = crossings_on_step(
            sys,
            &dense,
            (t, &y),
            (t1, &attempt.y1),
            &mut last_sign,
            opts,
        );
        let cut = crossings.last().filter(|c| c.ends_step()).map(|c| c.t);
        let t_stop = cut.unwrap_or(t1);
        let y_stop = if cut.is_some() {
            dense.eval(t_stop)
        } else {
            attempt.y1
        };

        // Grid points and events reach the observer in time order.
        let mut stopped_by = None;
        for c in crossings.iter().filter(|c| c.counted) {
            observer.step(&dense, c.t);
            let ye = if c.t == t_stop {
                y_stop
            } else {
                dense.eval(c.t)
            };
            observer.event(c.index, c.t, &ye);
            match c.action {
                EventAction::Record => {}
                EventAction::Stop => stopped_by = Some(c.index),
                EventAction::Switch => sys.switch(c.index, c.t, &ye, c.sign_after),
            }
        }
        observer.step(&dense, t_stop);

        t = t_stop;
        y = y_stop;
        sys.accepted(t, &y);
        if let Err(reason) = sys.check(t, &y) {
            return Err(SolveError::Diverged { t, reason });
        }
        if let Some(index) = stopped_by {
            return Ok(Outcome {
                t,
                y,
                stats,
                stopped_by: Some(index),
            });
        }
        if cut.is_some() {
            method.reset(sys, t, &y, &mut stats.rhs_evals);
            if !method.derivative().iter().all(|v| v.is_finite()) {
                return Err(SolveError::NonFinite { t });
            }
        } else {
            method.accept();
        }

        if let Control::Adaptive(_) = opts.control {
            // PI step-size control (Hairer–Nørsett–Wanner I, §II.4, as in DOPRI5).
            let ln_err = attempt.error.max(1e-10).ln();
            let fac = ((expo - 0.75 * BETA) * ln_err - BETA * ln_previous_error).exp() / SAFETY;
            let fac = fac.clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
            ln_previous_error = ln_err.max(1e-4f64.ln());
            if !last || cut.is_some() {
                h = (h_try / fac).min(opts.max_step);
                if rejected_last {
                    // As in DOPRI5: no growth right after a rejection.
                    h = h.min(h_try);
                }
            }
            rejected_last = false;
        }
    }
    Ok(Outcome {
        t,
        y,
        stats,
        stopped_by: None,
    })
}

/// Initial step of Hairer–Nørsett–Wanner I, §II.4 ("Starting step size").
fn initial_step<const N: usize, S: OdeSystem<N>, M: Method<N>>(
    sys: &S,
    method: &M,
    t: f64,
    y: &State<N>,
    span: f64,
    tol: &Tolerance,
    evals: &mut u64,
) -> f64 {
    let f0 = *method.derivative();
    let scale = |v: &State<N>| tol.norm(v, y, y);
    let d0 = scale(y);
    let d1 = scale(&f0);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    let h0 = h0.min(span);
    let f1 = sys.rhs(t + h0, &(y + f0 * h0));
    *evals += 1;
    let d2 = scale(&(f1 - f0)) / h0;
    let order = M::ORDER as f64;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(1.0 / (order + 1.0))
    };
    (100.0 * h0).min(h1).min(span)
}
