//! Why a solve may have failed, in the user's terms: the inputs whose values are far from
//! those of a shipped preset, which set the time and length scales the solver must resolve.

use crate::RunError;
use crate::model::Inputs;
use crate::preset::fields::{self, FIELDS, format_number};

/// A value this many times larger or smaller than the shipped preset's is named.
const FAR: f64 = 1e3;

/// The numeric inputs of `inputs` far from the default preset's, as `key = value`.
pub fn extreme_inputs(inputs: &Inputs) -> Vec<String> {
    let reference = Inputs::default();
    FIELDS
        .iter()
        .filter_map(|f| {
            let v = fields::number(inputs, f.key)?;
            let r = fields::number(&reference, f.key).unwrap_or(0.0);
            let far = if r == 0.0 {
                v.abs() > FAR
            } else {
                v != 0.0 && !(1.0 / FAR..=FAR).contains(&(v / r).abs())
            };
            far.then(|| format!("{} = {}", f.key, format_number(v)))
        })
        .collect()
}

/// `error` as a message, naming the extreme inputs when the solve (not the inputs) failed.
pub fn run_failure(error: &RunError, inputs: &Inputs) -> String {
    let extreme = extreme_inputs(inputs);
    match error {
        RunError::Solve(_) if !extreme.is_empty() => format!(
            "{error}; these inputs are far from a shipped preset's and set extreme scales: {}",
            extreme.join(", ")
        ),
        _ => error.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_the_inputs_far_from_the_shipped_preset() {
        let mut inputs = Inputs::default();
        assert!(extreme_inputs(&inputs).is_empty());
        inputs.initial.alpha_rate_deg_s = 1e6;
        inputs.rocket.radius_m = 1e-4;
        assert_eq!(
            extreme_inputs(&inputs),
            ["rocket.radius_m = 0.0001", "initial.alpha_rate_deg_s = 1e6"]
        );
    }
}
