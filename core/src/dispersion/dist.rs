//! The three distributions of a dispersed key, how one value is drawn from a sample's stream,
//! and the probability that a draw lands inside the truncation and the key's rule.

use crate::preset::fields::Rule;
use rand::RngCore;
use rand_distr::{Distribution, StandardNormal};
use serde::Serialize;

/// A distribution with its parameters resolved (defaults filled in from the preset).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "dist", rename_all = "lowercase")]
pub enum Dist {
    Normal {
        mean: f64,
        sigma: f64,
        #[serde(skip_serializing_if = "Option::is_none")]
        min: Option<f64>,
        #[serde(skip_serializing_if = "Option::is_none")]
        max: Option<f64>,
    },
    Uniform {
        min: f64,
        max: f64,
    },
    #[serde(rename = "lognormal")]
    LogNormal {
        median: f64,
        sigma_ln: f64,
        #[serde(skip_serializing_if = "Option::is_none")]
        min: Option<f64>,
        #[serde(skip_serializing_if = "Option::is_none")]
        max: Option<f64>,
    },
}

/// A uniform number in [0, 1) from the top 53 bits of the stream's next word.
fn unit(rng: &mut impl RngCore) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Φ(x), the standard normal CDF.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * libm::erfc(-x / std::f64::consts::SQRT_2)
}

/// P(a ≤ Z ≤ b) for a standard normal Z, from the tail that keeps precision.
fn normal_mass(a: f64, b: f64) -> f64 {
    if a > 0.0 {
        normal_cdf(-a) - normal_cdf(-b)
    } else {
        normal_cdf(b) - normal_cdf(a)
    }
}

/// The closed interval a rule allows (an open end at 0 counts as closed: it has no mass).
fn rule_bounds(rule: Rule) -> (f64, f64) {
    match rule {
        Rule::Finite => (f64::NEG_INFINITY, f64::INFINITY),
        Rule::Positive { max } | Rule::NonNegative { max } => (0.0, max),
        Rule::Between { min, max } => (min, max),
    }
}

impl Dist {
    /// The truncation [min, max] (infinite where not given).
    fn bounds(&self) -> (f64, f64) {
        let pair = |min: Option<f64>, max: Option<f64>| {
            (
                min.unwrap_or(f64::NEG_INFINITY),
                max.unwrap_or(f64::INFINITY),
            )
        };
        match *self {
            Dist::Normal { min, max, .. } | Dist::LogNormal { min, max, .. } => pair(min, max),
            Dist::Uniform { min, max } => (min, max),
        }
    }

    /// One draw, before truncation, from the next values of `rng`.
    pub fn draw(&self, rng: &mut impl RngCore) -> f64 {
        match *self {
            Dist::Normal { mean, sigma, .. } => {
                let z: f64 = StandardNormal.sample(rng);
                mean + sigma * z
            }
            Dist::Uniform { min, max } => min + unit(rng) * (max - min),
            Dist::LogNormal {
                median, sigma_ln, ..
            } => {
                let z: f64 = StandardNormal.sample(rng);
                median * (sigma_ln * z).exp()
            }
        }
    }

    /// Whether a drawn value is kept: inside the truncation and the key's rule.
    pub fn accepts(&self, v: f64, rule: Rule) -> bool {
        let (lo, hi) = self.bounds();
        v.is_finite() && lo <= v && v <= hi && rule.allows(v)
    }

    /// The probability that one draw is kept.
    pub fn acceptance(&self, rule: Rule) -> f64 {
        let (lo, hi) = self.bounds();
        let (rlo, rhi) = rule_bounds(rule);
        let (lo, hi) = (lo.max(rlo), hi.min(rhi));
        if lo > hi {
            return 0.0;
        }
        match *self {
            Dist::Normal { mean, sigma, .. } => {
                normal_mass((lo - mean) / sigma, (hi - mean) / sigma)
            }
            Dist::Uniform { min, max } => ((hi - lo) / (max - min)).clamp(0.0, 1.0),
            Dist::LogNormal {
                median, sigma_ln, ..
            } => {
                if hi <= 0.0 {
                    return 0.0;
                }
                let ln_lo = if lo > 0.0 { lo.ln() } else { f64::NEG_INFINITY };
                let m = median.ln();
                normal_mass((ln_lo - m) / sigma_ln, (hi.ln() - m) / sigma_ln)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_normal_cdf_matches_tabulated_values() {
        // Abramowitz & Stegun, Table 26.1.
        assert!((normal_cdf(1.959964) - 0.975).abs() < 1e-7);
        assert!((normal_cdf(-1.0) - 0.158_655_253_931_457).abs() < 1e-14);
        assert!((normal_cdf(-6.0) - 9.865_876_450_377e-10).abs() < 1e-20);
    }

    #[test]
    fn acceptance_intersects_the_truncation_with_the_rule() {
        let n = Dist::Normal {
            mean: 0.0,
            sigma: 1.0,
            min: Some(0.0),
            max: None,
        };
        assert!((n.acceptance(Rule::Finite) - 0.5).abs() < 1e-15);
        let u = Dist::Uniform {
            min: -1.0,
            max: 3.0,
        };
        assert!((u.acceptance(Rule::Positive { max: 2.0 }) - 0.5).abs() < 1e-15);
        let l = Dist::LogNormal {
            median: 2.0,
            sigma_ln: 0.5,
            min: Some(2.0),
            max: None,
        };
        assert!((l.acceptance(Rule::Finite) - 0.5).abs() < 1e-15);
        assert_eq!(u.acceptance(Rule::Between { min: 5.0, max: 6.0 }), 0.0);
    }
}
