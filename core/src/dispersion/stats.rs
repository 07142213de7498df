//! The statistics of one outcome over one group of samples: moments, type-7 quantiles with
//! their order-statistic confidence intervals, and Wilks tolerance bounds.

use super::binomial::{quantile_needs, quantile_ranks, wilks_needs, wilks_rank};
use super::ordered::Ordered;
use serde::Serialize;

/// Φ⁻¹(0.975), the z of a 95 % Wilson interval.
pub const Z95: f64 = 1.959964;
/// The quantiles every summary lists.
pub const QUANTILES: [(&str, f64); 7] = [
    ("0.001", 0.001),
    ("0.01", 0.01),
    ("0.05", 0.05),
    ("0.5", 0.5),
    ("0.95", 0.95),
    ("0.99", 0.99),
    ("0.999", 0.999),
];
/// The coverages of the tolerance bounds.
pub const COVERAGES: [(&str, f64); 3] = [("0.95", 0.95), ("0.99", 0.99), ("0.999", 0.999)];

/// The 95 % Wilson score interval of a proportion k/n (no continuity correction).
pub fn wilson(k: u64, n: u64) -> Option<[f64; 2]> {
    if n == 0 {
        return None;
    }
    let (k, n) = (k as f64, n as f64);
    let p = k / n;
    let z2 = Z95 * Z95;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = Z95 / denom * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    Some([(centre - half).max(0.0), (centre + half).min(1.0)])
}

/// numpy's linear interpolation between a and b, exact at both ends.
fn lerp(a: f64, b: f64, t: f64) -> f64 {
    let d = b - a;
    if t >= 0.5 {
        b - d * (1.0 - t)
    } else {
        a + d * t
    }
}

/// The p-quantile of sorted values by type-7 interpolation (numpy's default); `None` if empty.
pub fn quantile(sorted: &[f64], p: f64) -> Option<f64> {
    let n = sorted.len();
    if n == 0 {
        return None;
    }
    let h = (n - 1) as f64 * p;
    let lo = (h.floor() as usize).min(n - 1);
    let hi = (lo + 1).min(n - 1);
    Some(lerp(sorted[lo], sorted[hi], h - lo as f64))
}

/// An interval, or how many samples it would take.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Interval {
    Bounds([f64; 2]),
    Needs { needs_samples: u64 },
}

/// A one-sided tolerance bound pair, or how many samples it would take.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Tolerance {
    Bounds { lower: f64, upper: f64, k: u64 },
    Needs { needs_samples: u64 },
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MetricStats {
    pub n: u64,
    pub mean: Option<f64>,
    pub std: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub quantiles: Ordered<Option<f64>>,
    pub quantile_ci95: Ordered<Interval>,
    pub tolerance_95conf: Ordered<Tolerance>,
}

impl MetricStats {
    /// From the values in sample order (non-finite ones are left out).
    pub fn new(values: impl Iterator<Item = f64>) -> Self {
        let kept: Vec<f64> = values.filter(|v| v.is_finite()).collect();
        let n = kept.len() as u64;
        let mean = (n > 0).then(|| kept.iter().sum::<f64>() / n as f64);
        let std = mean
            .filter(|_| n >= 2)
            .map(|m| (kept.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (n - 1) as f64).sqrt());
        let mut sorted = kept;
        sorted.sort_by(f64::total_cmp);
        let at = |rank: u64| sorted[rank as usize - 1];
        Self {
            n,
            mean,
            std,
            min: sorted.first().copied(),
            max: sorted.last().copied(),
            quantiles: Ordered::map(&QUANTILES, |p| quantile(&sorted, p)),
            quantile_ci95: Ordered::map(&QUANTILES, |p| match quantile_ranks(n, p) {
                Some((l, u)) => Interval::Bounds([at(l), at(u)]),
                None => Interval::Needs {
                    needs_samples: quantile_needs(p),
                },
            }),
            tolerance_95conf: Ordered::map(&COVERAGES, |p| match wilks_rank(n, p) {
                Some(k) => Tolerance::Bounds {
                    lower: at(k),
                    upper: at(n - k + 1),
                    k,
                },
                None => Tolerance::Needs {
                    needs_samples: wilks_needs(p),
                },
            }),
        }
    }
}
