//! Collects the solution on the uniform output grid plus every event (docs/model.md, "Numerics"):
//! each point feeds the run's [`Digest`], and the points asked for are kept as samples.

use super::digest::Digest;
use crate::model::formulation::{EventKind, Formulation, Sample, State6};
use crate::solver::{DenseOutput, Observer};

/// Why a point is in the time series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointKind {
    Grid,
    MomentZero,
    Impact,
    TurningPoint,
    End,
}

/// Which points a run keeps as its time series. Its summary sees every point either way.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Keep {
    /// The whole output grid and every event.
    All,
    /// Every k-th grid point, with k chosen to keep at most this many, and every event and
    /// the last point: a figure's worth, in memory that does not grow with the grid.
    AtMost(usize),
    /// The events and the last point only: for runs read through their summary.
    Events,
}

pub struct Recorder<F> {
    /// A copy of the system, to turn states into samples (which depend on (t, y) only).
    sampler: F,
    step: f64,
    next: u64,
    last: u64,
    /// Grid points kept: those whose index is a multiple of this.
    every: Option<u64>,
    /// What each of the system's events means, by index.
    kinds: Vec<Option<EventKind>>,
    /// The first point is the impact (a body that starts on the ground, moving down).
    lands_at_start: bool,
    previous: Option<Previous>,
    pub digest: Digest,
    pub samples: Vec<Sample>,
    pub point_kinds: Vec<PointKind>,
}

/// The last point recorded.
#[derive(Debug, Clone, Copy)]
struct Previous {
    /// Only its attitude (`Formulation::attitude_after`) where it was not kept.
    sample: Sample,
    y: State6,
    kind: PointKind,
    kept: bool,
}

impl<F: Formulation> Recorder<F> {
    pub fn new(sampler: F, step: f64, duration: f64, keep: Keep, lands_at_start: bool) -> Self {
        // The small allowance keeps t = duration on the grid despite rounding in duration/step.
        let last = (duration / step * (1.0 + 1e-12)).floor() as u64;
        let every = match keep {
            Keep::All => Some(1),
            Keep::AtMost(n) => Some((last + 1).div_ceil(n.max(1) as u64).max(1)),
            Keep::Events => None,
        };
        let kept = every.map_or(0, |e| last / e + 1) as usize;
        Self {
            kinds: (0..sampler.events().len())
                .map(|i| sampler.event_kind(i))
                .collect(),
            sampler,
            step,
            next: 0,
            last,
            every,
            lands_at_start,
            previous: None,
            digest: Digest::default(),
            samples: Vec::with_capacity(kept + 64),
            point_kinds: Vec::with_capacity(kept + 64),
        }
    }

    /// Events are kept whatever `keep` says.
    fn record(&mut self, t: f64, y: &State6, kind: PointKind, keep: bool) {
        let previous = self.previous.map(|p| p.sample);
        let kind = if previous.is_none() && self.lands_at_start {
            PointKind::Impact
        } else {
            kind
        };
        let keep = keep || kind != PointKind::Grid;
        // A grid point that is not kept only widens the digest's ranges; the first point is
        // also the digest's start.
        let s = if keep || previous.is_none() {
            self.sampler.sample_after(t, y, previous.as_ref())
        } else {
            self.sampler.attitude_after(t, y, previous.as_ref())
        };
        self.digest.push(&s, kind);
        if keep {
            self.samples.push(s);
            self.point_kinds.push(kind);
        }
        self.previous = Some(Previous {
            sample: s,
            y: *y,
            kind,
            kept: keep,
        });
    }

    /// Adds the final state if the grid did not end exactly there, and keeps the last point
    /// whatever was asked. The driver reports in time order, so the points are sorted.
    pub fn finish(&mut self, t: f64, y: State6) {
        match self.previous {
            Some(p) if p.sample.t >= t => {
                if !p.kept {
                    // Its own γ is the branch to sample it on.
                    let whole = self.sampler.sample_after(p.sample.t, &p.y, Some(&p.sample));
                    self.digest.last = Some(whole);
                    self.samples.push(whole);
                    self.point_kinds.push(p.kind);
                }
            }
            _ => self.record(t, &y, PointKind::End, true),
        }
    }
}

impl<F: Formulation> Observer<6> for Recorder<F> {
    fn step<D: DenseOutput<6>>(&mut self, dense: &D, t_end: f64) {
        while self.next <= self.last {
            let t = self.next as f64 * self.step;
            if t > t_end {
                break;
            }
            let keep = self.every.is_some_and(|e| self.next % e == 0);
            self.record(t, &dense.eval(t), PointKind::Grid, keep);
            self.next += 1;
        }
    }

    fn event(&mut self, index: usize, t: f64, y: &State6) {
        let kind = match self.kinds.get(index).copied().flatten() {
            Some(EventKind::MomentZero) => PointKind::MomentZero,
            Some(EventKind::Ground) => PointKind::Impact,
            Some(EventKind::TurningPoint) => PointKind::TurningPoint,
            // An event the formulation does not name is not part of the time series.
            None => return,
        };
        self.record(t, y, kind, true);
    }
}
