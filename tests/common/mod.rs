//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::sync::atomic::AtomicBool;
use tumble::model::Inputs;
use tumble::preset::fields;
use tumble::sim::Run;

/// A shipped preset with `KEY=VALUE` overrides, each checked like `--set`.
pub fn preset_with(name: &str, sets: &[(&str, &str)]) -> Inputs {
    let mut inputs = tumble::preset::load(name).expect("shipped preset loads");
    for (key, value) in sets {
        fields::set(&mut inputs, key, value).unwrap_or_else(|e| panic!("{e}"));
    }
    inputs
}

pub fn run(inputs: &Inputs) -> Run {
    tumble::sim::run(inputs, &AtomicBool::new(false)).unwrap_or_else(|e| panic!("{e}"))
}

pub fn relative_error(actual: f64, expected: f64) -> f64 {
    (actual - expected).abs() / expected.abs()
}
