//! Dispersion (Monte Carlo) runs: N input sets drawn around a preset, each run with whatever
//! model its inputs name, and the distribution of the outcomes (docs/footprint.md).
//!
//! [`spec`] reads and resolves the distributions, [`stream`] draws sample i from a stream
//! that depends on (seed, i) only, [`runner`] runs a block of samples in parallel and hands
//! them on in sample order, [`summary`] computes the statistics of [`stats`] from them,
//! [`records`] writes and reads the per-sample records and [`merge`] checks and combines the
//! blocks of a sharded run.

pub mod binomial;
pub mod dist;
mod error;
pub mod histogram;
mod job;
pub mod merge;
pub mod ordered;
pub mod outcome;
pub mod records;
pub mod runner;
pub mod shard;
pub mod spec;
pub mod stats;
pub mod stream;
pub mod summary;

pub use error::DispersionError;
pub use job::Job;
pub use outcome::Outcome;
pub use runner::{Plan, run_block};
pub use shard::Shard;
pub use spec::{RawDist, RawTable, Spec};
pub use summary::{Accumulator, Header, Summary};

use crate::model::Inputs;
use crate::preset;
use std::collections::BTreeMap;

/// A preset with its dispersion, as `tumble mc` starts from it.
#[derive(Debug, Clone)]
pub struct Setup {
    pub plan: Plan,
    pub samples: u64,
}

/// Loads a preset and its `[dispersion]` table, applies `--set`, then the `--disperse`
/// entries (each adds or replaces one key) and the `--samples`/`--seed` overrides.
pub fn setup(
    preset_name: &str,
    set: &[String],
    disperse: &[String],
    samples: Option<u64>,
    seed: Option<u64>,
) -> Result<Setup, DispersionError> {
    let text = preset::load_text(preset_name)?;
    let mut base: Inputs = preset::parse(&text, preset_name)?;
    preset::apply_overrides(&mut base, set)?;
    let table = table_in(&text, preset_name)?;
    let mut raw: BTreeMap<String, RawDist> = table.inputs;
    for arg in disperse {
        let (key, dist) = spec::parse_disperse(arg)?;
        raw.insert(key, dist);
    }
    let spec = Spec::resolve(&raw, &base)?;
    let samples = samples.or(table.samples).unwrap_or(spec::DEFAULT_SAMPLES);
    if samples == 0 {
        return Err(DispersionError::Usage(
            "--samples 0: a dispersion run needs at least one sample".into(),
        ));
    }
    Ok(Setup {
        plan: Plan {
            base,
            spec,
            seed: seed.or(table.seed).unwrap_or(spec::DEFAULT_SEED),
        },
        samples,
    })
}

/// The `[dispersion]` table of a preset's text (empty where it has none); `name` names the
/// preset in messages.
pub fn table_in(text: &str, name: &str) -> Result<RawTable, DispersionError> {
    let (_, table_text) = preset::sections::split_dispersion(text);
    Ok(spec::parse_table(&table_text, name)?.unwrap_or_default())
}
