//! Finding and locating the sign changes of a system's event functions on one step.

use super::driver::{Options, sign};
use super::roots::bracket_root;
use super::{DenseOutput, Direction, EventAction, OdeSystem, State};

/// A sign change of one event function within a step.
#[derive(Debug, Clone, Copy)]
pub struct Crossing {
    pub t: f64,
    pub index: usize,
    pub sign_after: f64,
    /// Whether its direction is one the event watches.
    pub counted: bool,
    pub action: EventAction,
}

impl Crossing {
    /// A `Stop` or `Switch` event ends the step where it is.
    pub fn ends_step(&self) -> bool {
        self.counted && self.action != EventAction::Record
    }
}

fn counts(direction: Direction, sign_after: f64) -> bool {
    match direction {
        Direction::Both => true,
        Direction::Rising => sign_after > 0.0,
        Direction::Falling => sign_after < 0.0,
    }
}

/// The crossings on the step from `start` to `end`, in time order, up to and including the
/// first that ends the step; `last_sign` (each event function's sign at `start`) is moved on
/// past them.
#[inline]
pub fn crossings_on_step<const N: usize, S: OdeSystem<N>, D: DenseOutput<N>>(
    sys: &S,
    dense: &D,
    start: (f64, &State<N>),
    end: (f64, &State<N>),
    last_sign: &mut [f64],
    opts: &Options,
) -> Vec<Crossing> {
    let ((t0, y0), (t1, y1)) = (start, end);
    let mut crossings = Vec::new();
    for (i, last) in last_sign.iter().enumerate() {
        let g1 = sys.event(i, t1, y1);
        let sign_after = sign(g1);
        if sign_after == 0.0 || sign_after == *last || *last == 0.0 {
            continue;
        }
        // The value at t0 is forced to the old sign: after a located event it may sit a
        // rounding error on the wrong side of zero.
        let g0 = -sign_after * sys.event(i, t0, y0).abs().max(f64::MIN_POSITIVE);
        let g = |s: f64| sys.event(i, s, &dense.eval(s));
        let spec = sys.events()[i];
        crossings.push(Crossing {
            t: bracket_root(g, t0, g0, t1, g1, opts.event_tolerance),
            index: i,
            sign_after,
            counted: counts(spec.direction, sign_after),
            action: spec.action,
        });
    }
    crossings.sort_by(|a, b| a.t.total_cmp(&b.t));
    if let Some(k) = crossings.iter().position(Crossing::ends_step) {
        crossings.truncate(k + 1);
    }
    for (i, last) in last_sign.iter_mut().enumerate() {
        // A function that starts exactly at zero takes the sign it first shows.
        if *last == 0.0 {
            *last = sign(sys.event(i, t1, y1));
        }
    }
    for c in &crossings {
        last_sign[c.index] = c.sign_after;
    }
    crossings
}
