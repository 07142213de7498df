//! What the summary and the fall-mode analysis read from a run's points, gathered as the
//! points are recorded: a run that keeps few of its points (a sweep's curves, a dispersion's
//! samples) still gets the summary of all of them, with memory that does not grow with its
//! output grid.

use super::record::PointKind;
use crate::model::formulation::Sample;
use std::f64::consts::PI;

/// Smallest and largest of a quantity, empty (lo > hi) before the first value. Every point
/// of a run passes through here, so a comparison, not `f64::min`'s care for NaN (a run's
/// states are finite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    lo: f64,
    hi: f64,
}

impl Default for Span {
    fn default() -> Self {
        Span {
            lo: f64::INFINITY,
            hi: f64::NEG_INFINITY,
        }
    }
}

impl Span {
    #[inline]
    fn include(&mut self, v: f64) {
        if v < self.lo {
            self.lo = v;
        }
        if v > self.hi {
            self.hi = v;
        }
    }

    fn join(self, other: Span) -> Span {
        Span {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }

    pub fn get(self) -> Option<(f64, f64)> {
        (self.lo <= self.hi).then_some((self.lo, self.hi))
    }
}

/// Ranges of α and α̇ over a stretch of points.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stretch {
    pub alpha: Span,
    pub alpha_rate: Span,
}

impl Stretch {
    fn of(s: &Sample) -> Self {
        let mut stretch = Self::default();
        stretch.include(s);
        stretch
    }

    fn include(&mut self, s: &Sample) {
        self.alpha.include(s.alpha);
        self.alpha_rate.include(s.alpha_rate);
    }

    fn join(self, other: Stretch) -> Stretch {
        Stretch {
            alpha: self.alpha.join(other.alpha),
            alpha_rate: self.alpha_rate.join(other.alpha_rate),
        }
    }
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Digest {
    pub first: Option<Sample>,
    pub last: Option<Sample>,
    /// The first point marked as the impact.
    pub impact: Option<Sample>,
    /// The turning points (zeros of α̇ after t = 0), in time order.
    pub turning: Vec<Sample>,
    /// How many turning points came before the impact.
    turning_before_impact: usize,
    /// `stretches[k]` spans the points from mark k to mark k + 1, both included, where mark 0
    /// is the first point, mark k ≥ 1 is turning point k − 1, and the last stretch runs on to
    /// the last point.
    stretches: Vec<Stretch>,
    pub gamma: Span,
    pub pitch: Span,
    pub alpha_acc_max: f64,
}

impl Digest {
    pub fn push(&mut self, s: &Sample, kind: PointKind) {
        match self.stretches.last_mut() {
            None => {
                self.first = Some(*s);
                self.stretches.push(Stretch::of(s));
            }
            Some(current) => current.include(s),
        }
        match kind {
            PointKind::TurningPoint => {
                self.turning.push(*s);
                self.stretches.push(Stretch::of(s));
            }
            PointKind::Impact if self.impact.is_none() => {
                self.impact = Some(*s);
                self.turning_before_impact = self.turning.len();
            }
            _ => {}
        }
        self.gamma.include(s.gamma);
        self.pitch.include(s.pitch());
        if s.alpha_acc.abs() > self.alpha_acc_max {
            self.alpha_acc_max = s.alpha_acc.abs();
        }
        self.last = Some(*s);
    }

    /// The ranges over the points from mark `from` to mark `to` (see `stretches`), both
    /// included; `to` past the last mark means the last point.
    pub fn between(&self, from: usize, to: usize) -> Stretch {
        let end = to.min(self.stretches.len());
        self.stretches[from.min(end)..end]
            .iter()
            .fold(Stretch::default(), |acc, s| acc.join(*s))
    }

    /// Whether α swept 180° or more between consecutive turning points, or between the start
    /// and the first, or the last and the impact. `None` when the run never reached the ground.
    pub fn tumbled_before_impact(&self) -> Option<bool> {
        let impact = self.impact?;
        let first = self.first?;
        let marks: Vec<f64> = std::iter::once(first.alpha)
            .chain(
                self.turning[..self.turning_before_impact]
                    .iter()
                    .map(|s| s.alpha),
            )
            .chain(std::iter::once(impact.alpha))
            .collect();
        Some(marks.windows(2).any(|w| (w[1] - w[0]).abs() >= PI))
    }

    /// The digest of a whole series, with the indices in it of the turning points.
    #[cfg(test)]
    pub fn of_series(samples: &[Sample], turning: &[usize]) -> Self {
        let mut digest = Self::default();
        for (i, s) in samples.iter().enumerate() {
            let kind = if turning.contains(&i) {
                PointKind::TurningPoint
            } else {
                PointKind::Grid
            };
            digest.push(s, kind);
        }
        digest
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brute(samples: &[Sample], value: impl Fn(&Sample) -> f64) -> Option<(f64, f64)> {
        let lo = samples.iter().map(&value).fold(f64::INFINITY, f64::min);
        let hi = samples.iter().map(&value).fold(f64::NEG_INFINITY, f64::max);
        (!samples.is_empty()).then_some((lo, hi))
    }

    /// `between(a, b)` is the range over the points from mark a to mark b, both included,
    /// for every pair of marks of an irregular series.
    #[test]
    fn between_two_marks_is_the_range_of_the_points_between_them() {
        let samples: Vec<Sample> = (0..300)
            .map(|i| {
                let t = i as f64;
                Sample {
                    t,
                    alpha: (0.37 * t).sin() * (1.0 + 0.01 * t) + 0.003 * t,
                    alpha_rate: (0.37 * t).cos() + 0.1 * (1.3 * t).sin(),
                    ..Sample::default()
                }
            })
            .collect();
        let turning = [0, 17, 18, 60, 133, 134, 250, 299];
        let digest = Digest::of_series(&samples, &turning);
        // Mark 0 is the first point, mark k the (k − 1)th turning point, then the last point.
        let marks: Vec<usize> = std::iter::once(0)
            .chain(turning)
            .chain(std::iter::once(samples.len() - 1))
            .collect();
        for a in 0..marks.len() {
            for b in a + 1..marks.len() {
                let part = &samples[marks[a]..=marks[b]];
                let got = digest.between(a, b);
                assert_eq!(got.alpha.get(), brute(part, |s| s.alpha), "{a}..{b}");
                assert_eq!(
                    got.alpha_rate.get(),
                    brute(part, |s| s.alpha_rate),
                    "{a}..{b}"
                );
            }
        }
    }
}
