//! What a dispersion run draws: the preset's `[dispersion]` table and `--disperse` entries,
//! checked and resolved against the preset's values before any sample runs.

use super::dist::Dist;
use super::error::DispersionError;
use crate::model::Inputs;
use crate::preset::fields::{self, Kind, Rule};
use serde::Deserialize;
use std::collections::BTreeMap;

/// Samples of a table that does not say.
pub const DEFAULT_SAMPLES: u64 = 1000;
/// Seed of a table that does not say.
pub const DEFAULT_SEED: u64 = 1;
/// Below this probability of accepting one draw, a distribution is refused before any run.
pub const MIN_ACCEPTANCE: f64 = 1e-3;
/// Redraws after which a sample whose draw is still refused fails.
pub const MAX_REDRAWS: u32 = 1000;

/// One distribution as written in TOML.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDist {
    pub dist: String,
    pub mean: Option<f64>,
    pub sigma: Option<f64>,
    pub sigma_rel: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub half_width: Option<f64>,
    pub median: Option<f64>,
    pub sigma_ln: Option<f64>,
}

/// The `[dispersion]` table as written.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTable {
    pub samples: Option<u64>,
    pub seed: Option<u64>,
    #[serde(default)]
    pub inputs: BTreeMap<String, RawDist>,
}

/// A dispersed key, resolved: its rule and distribution, and the probability a draw is kept.
#[derive(Debug, Clone, PartialEq)]
pub struct Dispersed {
    pub key: String,
    pub rule: Rule,
    pub dist: Dist,
    pub acceptance: f64,
}

/// Every dispersed key, in the byte-wise order of their names (the order of the draws).
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    pub keys: Vec<Dispersed>,
}

fn bad(key: &str, message: impl Into<String>) -> DispersionError {
    DispersionError::Bad {
        key: key.to_string(),
        message: message.into(),
    }
}

/// The parameters each distribution takes, for messages.
fn takes(dist: &str) -> &'static str {
    match dist {
        "normal" => "mean, sigma or sigma_rel, min, max",
        "uniform" => "min and max, or half_width and mean",
        _ => "median, sigma_ln, min, max",
    }
}

fn positive(key: &str, name: &str, v: f64) -> Result<f64, DispersionError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bad(
            key,
            format!("{name} = {v}: must be a finite number > 0"),
        ))
    }
}

fn finite(key: &str, name: &str, v: Option<f64>) -> Result<Option<f64>, DispersionError> {
    match v {
        Some(x) if !x.is_finite() => Err(bad(key, format!("{name} = {x}: must be finite"))),
        _ => Ok(v),
    }
}

/// The truncation, checked: min < max where both are given.
fn truncation(key: &str, raw: &RawDist) -> Result<(Option<f64>, Option<f64>), DispersionError> {
    let (min, max) = (finite(key, "min", raw.min)?, finite(key, "max", raw.max)?);
    if let (Some(a), Some(b)) = (min, max)
        && a >= b
    {
        return Err(bad(key, format!("min = {a} must be < max = {b}")));
    }
    Ok((min, max))
}

/// Resolves one entry against the preset value of its key.
pub fn resolve(key: &str, raw: &RawDist, base: &Inputs) -> Result<Dispersed, DispersionError> {
    let field = crate::sweep::numeric_field(key).map_err(DispersionError::from_sweep)?;
    let (Kind::Number { rule, .. } | Kind::OptionalNumber { rule, .. }) = field.kind else {
        unreachable!("numeric_field returns numbers only")
    };
    let preset = fields::number(base, key);
    let extra = |allowed: &[&str]| -> Result<(), DispersionError> {
        let given = [
            ("mean", raw.mean.is_some()),
            ("sigma", raw.sigma.is_some()),
            ("sigma_rel", raw.sigma_rel.is_some()),
            ("min", raw.min.is_some()),
            ("max", raw.max.is_some()),
            ("half_width", raw.half_width.is_some()),
            ("median", raw.median.is_some()),
            ("sigma_ln", raw.sigma_ln.is_some()),
        ];
        match given.iter().find(|(n, g)| *g && !allowed.contains(n)) {
            Some((name, _)) => Err(bad(
                key,
                format!("{} takes {}, not {name}", raw.dist, takes(&raw.dist)),
            )),
            None => Ok(()),
        }
    };
    let centre = |given: Option<f64>, name: &str| -> Result<f64, DispersionError> {
        match finite(key, name, given)?.or(preset) {
            Some(v) => Ok(v),
            None => Err(bad(key, format!("the preset leaves it unset: give {name}"))),
        }
    };
    let dist = match raw.dist.as_str() {
        "normal" => {
            extra(&["mean", "sigma", "sigma_rel", "min", "max"])?;
            let mean = centre(raw.mean, "mean")?;
            let sigma = match (raw.sigma, raw.sigma_rel) {
                (Some(s), None) => positive(key, "sigma", s)?,
                (None, Some(r)) => {
                    positive(key, "sigma_rel", r)?;
                    positive(key, "sigma = sigma_rel·|mean|", r * mean.abs())?
                }
                (Some(_), Some(_)) => return Err(bad(key, "give sigma or sigma_rel, not both")),
                (None, None) => return Err(bad(key, "normal needs sigma or sigma_rel")),
            };
            let (min, max) = truncation(key, raw)?;
            Dist::Normal {
                mean,
                sigma,
                min,
                max,
            }
        }
        "uniform" => {
            extra(&["mean", "min", "max", "half_width"])?;
            let (min, max) = match (raw.min, raw.max, raw.half_width) {
                (Some(_), Some(_), None) if raw.mean.is_none() => {
                    let (a, b) = truncation(key, raw)?;
                    (a.unwrap_or_default(), b.unwrap_or_default())
                }
                (None, None, Some(h)) => {
                    let h = positive(key, "half_width", h)?;
                    let mean = centre(raw.mean, "mean")?;
                    (mean - h, mean + h)
                }
                (None, None, None) => {
                    return Err(bad(key, "uniform needs min and max, or half_width"));
                }
                (Some(_), None, None) | (None, Some(_), None) => {
                    return Err(bad(key, "uniform needs both min and max"));
                }
                _ => {
                    return Err(bad(
                        key,
                        "give min and max, or half_width around mean, not both forms",
                    ));
                }
            };
            Dist::Uniform { min, max }
        }
        "lognormal" => {
            extra(&["median", "sigma_ln", "min", "max"])?;
            let median = centre(raw.median, "median")?;
            if median <= 0.0 {
                return Err(bad(key, format!("median = {median}: must be > 0")));
            }
            let sigma_ln = match raw.sigma_ln {
                Some(s) => positive(key, "sigma_ln", s)?,
                None => return Err(bad(key, "lognormal needs sigma_ln")),
            };
            let (min, max) = truncation(key, raw)?;
            Dist::LogNormal {
                median,
                sigma_ln,
                min,
                max,
            }
        }
        other => {
            return Err(bad(
                key,
                format!("unknown distribution `{other}`; known: normal, uniform, lognormal"),
            ));
        }
    };
    let acceptance = dist.acceptance(rule);
    if acceptance.is_nan() || acceptance < MIN_ACCEPTANCE {
        return Err(DispersionError::Refused {
            key: key.to_string(),
            acceptance,
            rule: rule.describe(field.unit),
        });
    }
    Ok(Dispersed {
        key: field.key.to_string(),
        rule,
        dist,
        acceptance,
    })
}

impl Spec {
    /// Resolves every entry, in key order; an empty table is refused with an example.
    pub fn resolve(
        raw: &BTreeMap<String, RawDist>,
        base: &Inputs,
    ) -> Result<Self, DispersionError> {
        if raw.is_empty() {
            return Err(DispersionError::Nothing);
        }
        let keys = raw
            .iter()
            .map(|(k, d)| resolve(k, d, base))
            .collect::<Result<_, _>>()?;
        Ok(Self { keys })
    }

    /// The names of the dispersed keys, in draw order.
    pub fn names(&self) -> Vec<String> {
        self.keys.iter().map(|d| d.key.clone()).collect()
    }
}

/// Parses one `--disperse KEY=TOML` argument.
pub fn parse_disperse(arg: &str) -> Result<(String, RawDist), DispersionError> {
    let Some((key, text)) = arg.split_once('=') else {
        return Err(DispersionError::Syntax {
            what: format!("--disperse {arg}"),
            message: "expected KEY={ dist = \"normal\", sigma = 10 }".into(),
        });
    };
    let key = key.trim().trim_matches('"').to_string();
    let wrapped = format!("value = {}", text.trim());
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct One {
        value: RawDist,
    }
    let one: One = toml::from_str(&wrapped).map_err(|e| DispersionError::Syntax {
        what: format!("--disperse {key}"),
        message: e.message().trim_end().to_string(),
    })?;
    Ok((key, one.value))
}

/// Parses the `[dispersion]` tables of a preset's text (other lines may be blank).
pub fn parse_table(text: &str, source_name: &str) -> Result<Option<RawTable>, DispersionError> {
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct File {
        dispersion: Option<RawTable>,
    }
    let file: File = toml::from_str(text).map_err(|e| {
        let line = e.span().map_or(1, |s| {
            text[..s.start.min(text.len())].matches('\n').count() + 1
        });
        DispersionError::Syntax {
            what: format!("{source_name}:{line}"),
            message: e.message().trim_end().to_string(),
        }
    })?;
    Ok(file.dispersion)
}
