//! Runs a block of samples on rayon's current pool, in batches handed to a sink in sample
//! order whatever the scheduling, so records stream out while memory stays flat.

use super::error::DispersionError;
use super::outcome::{Outcome, run_sample};
use super::spec::Spec;
use crate::model::Inputs;
use crate::sweep::Control;
use rayon::prelude::*;
use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Samples per batch: enough to keep every core busy, few enough to keep memory small.
const BATCH: u64 = 4096;

/// A run's fixed parts: the preset's inputs, what is dispersed, and the seed.
#[derive(Debug, Clone)]
pub struct Plan {
    pub base: Inputs,
    pub spec: Spec,
    pub seed: u64,
}

/// Runs the samples of `range`; `sink` sees every outcome once, in sample order. Stops with
/// `Cancelled` at the first batch after `control.cancel` is set, before that batch is sunk.
pub fn run_block<E: From<DispersionError>>(
    plan: &Plan,
    range: Range<u64>,
    control: &Control,
    sink: &mut dyn FnMut(Vec<Outcome>) -> Result<(), E>,
) -> Result<(), E> {
    let done = AtomicUsize::new(0);
    let mut start = range.start;
    while start < range.end {
        let end = (start + BATCH).min(range.end);
        let batch: Vec<Outcome> = (start..end)
            .into_par_iter()
            .map(|i| {
                let o = run_sample(&plan.spec, &plan.base, plan.seed, i, control.cancel);
                (control.on_done)(done.fetch_add(1, Ordering::Relaxed) + 1);
                o
            })
            .collect();
        if control.cancel.load(Ordering::Relaxed) {
            return Err(DispersionError::Cancelled.into());
        }
        sink(batch)?;
        start = end;
    }
    Ok(())
}
