//! Sweeps (docs/model.md, "Sensitivity"): one input of a base preset over many values, for one or more roots and
//! formulations, run in parallel and returned in the order of the values whatever the
//! scheduling. `tumble sweep`, `tumble map` and the explorer all go through [`run_all`].

pub mod map;
pub mod work;

use crate::RunError;
use crate::model::{Inputs, ModelKind, Root};
use crate::preset::fields::{self, Kind};
use crate::preset::{Field, InputError, validate};
use crate::sim::{Keep, Run};
use crate::solver::SolveError;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// Most runs one sweep or map may ask for (a 316 × 316 map of plain runs took 83 s on two
/// cores); the work they ask for is bounded apart, by [`work`].
pub const MAX_RUNS: usize = 100_000;

/// Why a sweep cannot start; each message names the key or the text and the rule.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error("{key}: not a numeric key, so it cannot be swept (numeric keys: {numeric})")]
    NotNumeric { key: String, numeric: String },
    #[error("{}: {rule}", crate::report::quote(.text))]
    BadValues { text: String, rule: String },
    #[error("{what} gives {count} runs; at most {MAX_RUNS} fit in one sweep")]
    TooMany { what: String, count: usize },
}

/// The sweep was cancelled through its flag before every run had finished.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("the sweep was cancelled")]
pub struct Cancelled;

/// How a caller follows and stops a sweep: `on_done` is called once per finished run, from
/// whichever worker thread ran it, with the number of runs finished so far.
pub struct Control<'a> {
    pub cancel: &'a AtomicBool,
    pub on_done: &'a (dyn Fn(usize) + Sync),
}

impl Control<'_> {
    /// No cancelling, no progress.
    pub fn none() -> Control<'static> {
        static NEVER: AtomicBool = AtomicBool::new(false);
        Control {
            cancel: &NEVER,
            on_done: &|_| {},
        }
    }
}

/// One run of a sweep: the swept value, the settings it ran with and its full inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub value: f64,
    pub model: ModelKind,
    pub root: Root,
    pub inputs: Inputs,
}

impl Case {
    /// The root as rows report it: `None` for a model without one, as in the summary.
    pub fn reported_root(&self) -> Option<Root> {
        self.model.has_root().then_some(self.root)
    }
}

/// The key's table entry if it holds a number.
pub fn numeric_field(key: &str) -> Result<&'static Field, SweepError> {
    let field = fields::find(key)?;
    match field.kind {
        Kind::Number { .. } | Kind::OptionalNumber { .. } => Ok(field),
        _ => Err(SweepError::NotNumeric {
            key: key.into(),
            numeric: fields::FIELDS
                .iter()
                .filter(|f| matches!(f.kind, Kind::Number { .. } | Kind::OptionalNumber { .. }))
                .map(|f| f.key)
                .collect::<Vec<_>>()
                .join(", "),
        }),
    }
}

/// `base` with `key` set to `value`, validated as `--set` would be.
pub fn with_value(base: &Inputs, key: &str, value: f64) -> Result<Inputs, SweepError> {
    numeric_field(key)?;
    let mut inputs = base.clone();
    fields::set_number(&mut inputs, key, value)?;
    validate(&inputs)?;
    Ok(inputs)
}

/// Every case of a sweep, value-major then model then root, each validated before any runs.
/// Empty `models` or `roots` mean the base's own; `direct`, which has no root, runs once.
pub fn cases(
    base: &Inputs,
    key: &str,
    values: &[f64],
    models: &[ModelKind],
    roots: &[Root],
) -> Result<Vec<Case>, SweepError> {
    let models = if models.is_empty() {
        &[base.run.model][..]
    } else {
        models
    };
    let roots = if roots.is_empty() {
        &[base.run.root][..]
    } else {
        roots
    };
    // The root only matters to a model that has one; the others run once per value, under
    // the first root.
    let roots_of = |model: ModelKind| {
        if model.has_root() { roots } else { &roots[..1] }
    };
    let per_value: usize = models.iter().map(|&m| roots_of(m).len()).sum();
    let count = values.len() * per_value;
    if count > MAX_RUNS {
        return Err(SweepError::TooMany {
            what: format!(
                "{} values × {} models × {} roots",
                values.len(),
                models.len(),
                roots.len()
            ),
            count,
        });
    }
    let mut out = Vec::with_capacity(count);
    for &value in values {
        let swept = with_value(base, key, value)?;
        for &model in models {
            for &root in roots_of(model) {
                let mut inputs = swept.clone();
                inputs.run.model = model;
                inputs.run.root = root;
                out.push(Case {
                    value,
                    model,
                    root,
                    inputs,
                });
            }
        }
    }
    Ok(out)
}

/// Runs every job on rayon's current pool, recording the points `points` asks for, and
/// returns `keep(run)` (or the run's error) for each, in the order of `jobs`.
pub fn run_all<T, F>(
    jobs: &[Inputs],
    control: &Control,
    points: Keep,
    keep: F,
) -> Result<Vec<Result<T, RunError>>, Cancelled>
where
    T: Send,
    F: Fn(Run) -> T + Sync,
{
    let done = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<Result<T, RunError>> = jobs
        .par_iter()
        .map(|inputs| {
            // Once cancelled, the runs not yet started end as a started one would at its
            // first check, without building their bodies: 10⁵ of those took a third of a second.
            let result = if control.cancel.load(Ordering::Relaxed) {
                Err(RunError::Solve(SolveError::Cancelled { t: 0.0 }))
            } else {
                crate::run_keeping(inputs, control.cancel, points).map(&keep)
            };
            (control.on_done)(done.fetch_add(1, Ordering::Relaxed) + 1);
            result
        })
        .collect();
    if control.cancel.load(Ordering::Relaxed) {
        return Err(Cancelled);
    }
    Ok(results)
}

/// The values `START:STOP:STEP` names: START + k·STEP for k = 0, 1, … up to STOP included
/// (within a rounding error), each computed as such rather than accumulated, and not rounded:
/// 0:1:0.1 gives 3 × 0.1 = 0.30000000000000004, which prints as itself, so that a value
/// read back from the output is the value that ran.
pub fn parse_range(text: &str) -> Result<Vec<f64>, SweepError> {
    let bad = |rule: &str| SweepError::BadValues {
        text: text.into(),
        rule: rule.into(),
    };
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let [start, stop, step] = parts[..] else {
        return Err(bad("expected START:STOP:STEP, e.g. 0:90:5"));
    };
    let number = |s: &str, what: &str| -> Result<f64, SweepError> {
        s.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                bad(&format!(
                    "{what} `{}` is not a finite number",
                    crate::report::quote(s)
                ))
            })
    };
    let (start, stop, step) = (
        number(start, "START")?,
        number(stop, "STOP")?,
        number(step, "STEP")?,
    );
    if step == 0.0 {
        return Err(bad("STEP must not be zero"));
    }
    if (stop - start) * step < 0.0 {
        return Err(bad("STEP must have the sign of STOP − START"));
    }
    // A thousandth of a step absorbs the rounding of (STOP − START) / STEP.
    let intervals = ((stop - start) / step + 1e-3).floor();
    if intervals.is_nan() || intervals >= MAX_RUNS as f64 {
        let count = if intervals < 1e15 {
            format!("{}", intervals as u64 + 1)
        } else {
            format!("more than {MAX_RUNS}")
        };
        return Err(bad(&format!(
            "gives {count} values; at most {MAX_RUNS} fit in one sweep"
        )));
    }
    Ok((0..=intervals as usize)
        .map(|k| start + k as f64 * step)
        .collect())
}

/// A comma-separated list of numbers, e.g. `5,45,-115`.
pub fn parse_list(text: &str) -> Result<Vec<f64>, SweepError> {
    let values = text
        .split(',')
        .map(|s| {
            let s = s.trim();
            s.parse::<f64>().map_err(|_| SweepError::BadValues {
                text: text.into(),
                rule: format!(
                    "`{}` is not a number (expected V1,V2,…, e.g. 5,45,85)",
                    crate::report::quote(s)
                ),
            })
        })
        .collect::<Result<Vec<f64>, _>>()?;
    if values.len() > MAX_RUNS {
        return Err(SweepError::TooMany {
            what: format!("{} values", values.len()),
            count: values.len(),
        });
    }
    Ok(values)
}

/// A list, or a range when the text has a colon.
pub fn parse_values(text: &str) -> Result<Vec<f64>, SweepError> {
    if text.contains(':') {
        parse_range(text)
    } else {
        parse_list(text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_values_are_exactly_start_plus_k_steps_and_include_the_end() {
        let tenths = parse_range("0:1:0.1").unwrap();
        assert_eq!(tenths.len(), 11);
        for (k, v) in tenths.iter().enumerate() {
            assert_eq!(*v, k as f64 * 0.1);
        }
        let big = parse_range("1000000000000:1000000000010:1").unwrap();
        assert_eq!(big.len(), 11);
        for (k, v) in big.iter().enumerate() {
            assert_eq!(*v, 1e12 + k as f64);
        }
        let fine = parse_range("1:1.0000000001:0.00000000001").unwrap();
        assert_eq!(fine.len(), 11);
        assert!(fine.windows(2).all(|w| w[0] < w[1]), "{fine:?}");
        assert_eq!(
            parse_range("10:-10:-5").unwrap(),
            [10.0, 5.0, 0.0, -5.0, -10.0]
        );
        assert_eq!(parse_range("0:10:3").unwrap(), [0.0, 3.0, 6.0, 9.0]);
        assert_eq!(parse_range("4:4:1").unwrap(), [4.0]);
    }

    #[test]
    fn bad_ranges_say_what_is_wrong() {
        for (text, words) in [
            ("0:10", "START:STOP:STEP"),
            ("0:10:0", "must not be zero"),
            ("0:10:-1", "sign"),
            ("0:x:1", "STOP `x`"),
            ("0:1e9:1", "gives 1000000001 values; at most 100000"),
            ("0:100000:1", "gives 100001 values; at most 100000"),
            ("0:1e300:1e-300", "gives more than 100000 values"),
            ("0:inf:1", "finite"),
        ] {
            let e = parse_range(text).unwrap_err().to_string();
            assert!(e.starts_with(text) && e.contains(words), "{text}: {e}");
        }
    }

    #[test]
    fn only_numeric_keys_sweep() {
        assert!(numeric_field("initial.alpha_deg").is_ok());
        let e = numeric_field("run.model").unwrap_err().to_string();
        assert!(
            e.contains("not a numeric key") && e.contains("rocket.mass_kg"),
            "{e}"
        );
        assert!(matches!(
            numeric_field("rocket.colour"),
            Err(SweepError::Input(InputError::UnknownKey { .. }))
        ));
    }

    #[test]
    fn a_value_out_of_range_names_the_key() {
        let base = Inputs::default();
        let e = cases(&base, "rocket.mass_kg", &[1.0, -5.0], &[], &[])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("rocket.mass_kg = -5") && e.contains("> 0"),
            "{e}"
        );
    }

    #[test]
    fn a_case_runs_exactly_its_value() {
        for v in [0.1 + 0.2, 1.234_567_890_123_45e-7, 7.8e5 * 3.0, 1e11 + 0.5] {
            let inputs = with_value(&Inputs::default(), "rocket.mass_kg", v).unwrap();
            assert_eq!(inputs.rocket.mass_kg, v);
        }
    }

    #[test]
    fn cases_are_value_major_then_model_then_root() {
        let base = Inputs::default();
        let c = cases(
            &base,
            "initial.alpha_deg",
            &[1.0, 2.0],
            &[ModelKind::Reduced, ModelKind::Direct],
            &[Root::Plus, Root::Minus],
        )
        .unwrap();
        let order: Vec<_> = c.iter().map(|c| (c.value, c.model, c.root)).collect();
        // `direct` has no root: it runs once per value, under the first root.
        assert_eq!(
            order,
            [
                (1.0, ModelKind::Reduced, Root::Plus),
                (1.0, ModelKind::Reduced, Root::Minus),
                (1.0, ModelKind::Direct, Root::Plus),
                (2.0, ModelKind::Reduced, Root::Plus),
                (2.0, ModelKind::Reduced, Root::Minus),
                (2.0, ModelKind::Direct, Root::Plus),
            ]
        );
        assert_eq!(c[4].inputs.initial.alpha_deg, 2.0);
        assert_eq!(c[4].inputs.run.root, Root::Minus);
    }
}
