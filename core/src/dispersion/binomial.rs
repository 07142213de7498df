//! The binomial distribution Bin(n, p) by its probabilities around the mode, and the ranks the
//! summary takes from it: order-statistic confidence intervals and Wilks tolerance bounds.

/// Probabilities below this fraction of the mode's are left out: their sum is far below the
/// 0.025 and 0.05 levels the ranks are decided at.
const NEGLIGIBLE: f64 = 1e-40;

/// Bin(n, p) as its probabilities over [first, first + len), normalised to sum to 1, with
/// cumulative sums from below and from above.
pub struct Binomial {
    first: u64,
    /// below[j] = P(B ≤ first + j)
    below: Vec<f64>,
    /// above[j] = P(B ≥ first + j)
    above: Vec<f64>,
}

impl Binomial {
    /// `p` strictly between 0 and 1.
    pub fn new(n: u64, p: f64) -> Self {
        let q = 1.0 - p;
        let mode = (((n + 1) as f64 * p).floor() as u64).min(n);
        // Weights relative to the mode, by the ratio of consecutive probabilities.
        let mut down = Vec::new();
        let (mut k, mut w) = (mode, 1.0);
        while k > 0 {
            w *= k as f64 / (n - k + 1) as f64 * (q / p);
            if w < NEGLIGIBLE {
                break;
            }
            down.push(w);
            k -= 1;
        }
        let first = mode - down.len() as u64;
        let mut weights: Vec<f64> = down.into_iter().rev().collect();
        weights.push(1.0);
        let (mut k, mut w) = (mode, 1.0);
        while k < n {
            w *= (n - k) as f64 / (k + 1) as f64 * (p / q);
            if w < NEGLIGIBLE {
                break;
            }
            weights.push(w);
            k += 1;
        }
        let total: f64 = weights.iter().sum();
        let mut below = Vec::with_capacity(weights.len());
        let mut acc = 0.0;
        for w in &weights {
            acc += w / total;
            below.push(acc);
        }
        let mut above = vec![0.0; weights.len()];
        let mut acc = 0.0;
        for (j, w) in weights.iter().enumerate().rev() {
            acc += w / total;
            above[j] = acc;
        }
        Self {
            first,
            below,
            above,
        }
    }

    /// The lowest and highest k whose probability is kept; every other k has none.
    pub fn support(&self) -> (u64, u64) {
        (self.first, self.first + self.below.len() as u64 - 1)
    }

    /// P(B ≤ k).
    pub fn cdf(&self, k: i64) -> f64 {
        if k < self.first as i64 {
            return 0.0;
        }
        let j = (k - self.first as i64) as usize;
        self.below.get(j).copied().unwrap_or(1.0)
    }

    /// P(B ≥ k).
    pub fn sf(&self, k: i64) -> f64 {
        if k <= self.first as i64 {
            return 1.0;
        }
        let j = (k - self.first as i64) as usize;
        self.above.get(j).copied().unwrap_or(0.0)
    }
}

/// Each tail's share of a 95 % equal-tailed interval.
const TAIL: f64 = 0.025;
/// Confidence of the tolerance bounds.
const CONFIDENCE: f64 = 0.95;

/// The ranks (1-based) [l, u] of the distribution-free 95 % confidence interval of the
/// p-quantile from n values: l the largest rank with P(B ≤ l − 1) ≤ 0.025 and u the smallest
/// with P(B ≥ u) ≤ 0.025, B ~ Bin(n, p); `None` where l < 1 or u > n.
pub fn quantile_ranks(n: u64, p: f64) -> Option<(u64, u64)> {
    if n == 0 {
        return None;
    }
    let b = Binomial::new(n, p);
    if b.cdf(0) > TAIL || b.sf(n as i64) > TAIL {
        return None;
    }
    // P(B ≤ l − 1) grows with l: walk up from the lowest rank with any probability below it
    // (P(B ≤ first − 1) = 0), and down from the highest with any above it.
    let (first, last) = b.support();
    let mut l = first.max(1);
    while l < n && b.cdf(l as i64) <= TAIL {
        l += 1;
    }
    let mut u = (last + 1).min(n);
    while u > 1 && b.sf(u as i64 - 1) <= TAIL {
        u -= 1;
    }
    Some((l, u))
}

/// The Wilks rank k of one-sided 95 %-confidence tolerance bounds for coverage p from n values:
/// the largest k with P(Bin(n, 1 − p) ≥ k) ≥ 0.95; `None` where no k ≥ 1 exists.
pub fn wilks_rank(n: u64, p: f64) -> Option<u64> {
    if n == 0 {
        return None;
    }
    let b = Binomial::new(n, 1.0 - p);
    if b.sf(1) < CONFIDENCE {
        return None;
    }
    // P(B ≥ k) = 1 up to the lowest k with any probability.
    let mut k = b.support().0.max(1);
    while k < n && b.sf(k as i64 + 1) >= CONFIDENCE {
        k += 1;
    }
    Some(k)
}

/// The least n ≥ 1 with qⁿ ≤ level, for 0 < q < 1: from the closed form ln(level)/ln(q),
/// then checked on qⁿ itself so that rounding cannot move it by one.
fn least_power_below(q: f64, level: f64) -> u64 {
    let mut n = ((level.ln() / q.ln()).ceil() as u64).max(1);
    while n > 1 && q.powi(n as i32 - 1) <= level {
        n -= 1;
    }
    while q.powi(n as i32) > level {
        n += 1;
    }
    n
}

/// Samples needed before the p-quantile has a confidence interval: both P(B ≤ 0) = (1 − p)ⁿ
/// and P(B ≥ n) = pⁿ must be ≤ 0.025.
pub fn quantile_needs(p: f64) -> u64 {
    least_power_below(p.max(1.0 - p), TAIL)
}

/// Samples needed before coverage p has a Wilks bound: P(Bin(n, 1 − p) ≥ 1) = 1 − pⁿ ≥ 0.95.
pub fn wilks_needs(p: f64) -> u64 {
    least_power_below(p, 1.0 - CONFIDENCE)
}
