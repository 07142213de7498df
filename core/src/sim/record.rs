//! Collects the solution on the uniform output grid plus every event (docs/model.md, "Numerics").

use crate::model::formulation::{EventKind, State6};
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

pub struct Recorder {
    step: f64,
    next: u64,
    last: u64,
    /// What each of the system's events means, by index.
    kinds: Vec<Option<EventKind>>,
    pub points: Vec<(f64, State6, PointKind)>,
}

impl Recorder {
    pub fn new(step: f64, duration: f64, kinds: Vec<Option<EventKind>>) -> Self {
        // The small allowance keeps t = duration on the grid despite rounding in duration/step.
        let last = (duration / step * (1.0 + 1e-12)).floor() as u64;
        Self {
            step,
            next: 0,
            last,
            kinds,
            points: Vec::with_capacity(last as usize + 64),
        }
    }

    /// Adds the final state if the grid did not end exactly there. The driver reports in
    /// time order, so the points are already sorted.
    pub fn finish(mut self, t: f64, y: State6) -> Vec<(f64, State6, PointKind)> {
        if self.points.last().is_none_or(|p| p.0 < t) {
            self.points.push((t, y, PointKind::End));
        }
        self.points
    }
}

impl Observer<6> for Recorder {
    fn step<D: DenseOutput<6>>(&mut self, dense: &D, t_end: f64) {
        while self.next <= self.last {
            let t = self.next as f64 * self.step;
            if t > t_end {
                break;
            }
            self.points.push((t, dense.eval(t), PointKind::Grid));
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
        self.points.push((t, *y, kind));
    }
}
