//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod binary;
pub mod reference_cases;
pub mod temporaries;

use std::sync::atomic::AtomicBool;
use tumble_core::model::Inputs;
use tumble_core::preset::fields;
use tumble_core::sim::Run;

/// A shipped preset with `KEY=VALUE` overrides, each checked like `--set`.
pub fn preset_with(name: &str, sets: &[(&str, &str)]) -> Inputs {
    let mut inputs = tumble_core::preset::load(name).expect("shipped preset loads");
    for (key, value) in sets {
        fields::set(&mut inputs, key, value).unwrap_or_else(|e| panic!("{e}"));
    }
    inputs
}

pub fn run(inputs: &Inputs) -> Run {
    tumble_core::run(inputs, &AtomicBool::new(false)).unwrap_or_else(|e| panic!("{e}"))
}

pub fn relative_error(actual: f64, expected: f64) -> f64 {
    (actual - expected).abs() / expected.abs()
}

/// A test whose component is missing: ignored with `reason`, or failed under `CI=true`,
/// where `ci_must` says why it has to run there ("a skip is never a pass").
pub fn unavailable(
    reason: &str,
    ci_must: &str,
) -> Result<libtest_mimic::Completion, libtest_mimic::Failed> {
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        return Err(format!("{reason}: under CI=true {ci_must}").into());
    }
    Ok(libtest_mimic::Completion::ignored_with(reason))
}
