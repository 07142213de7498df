//! A dispersion run as a front end starts it, and what its summary and records say about it.

use super::records::Meta;
use super::summary::{Header, ShardInfo};
use super::{Plan, Shard};

/// The preset's name, the plan, the run's sample count and the block of it to run.
#[derive(Debug, Clone)]
pub struct Job {
    pub preset: String,
    pub plan: Plan,
    pub samples: u64,
    pub shard: Shard,
}

impl Job {
    /// The summary's header: the run and, for a shard, its block.
    pub fn header(&self) -> Header {
        let shard = (self.shard.count > 1).then(|| ShardInfo {
            block: self.shard.label(),
            first_sample: self.shard.block(self.samples).start,
            run_samples: self.samples,
        });
        Header::new(&self.preset, self.plan.seed, shard, &self.plan.spec)
    }

    /// What the record files carry as metadata; `version` is that of the program writing them.
    pub fn meta(&self, header: &Header, version: &str) -> Meta {
        Meta {
            preset: self.preset.clone(),
            inputs: crate::preset::to_toml(&self.plan.base),
            dispersed: header.dispersed.to_string(),
            seed: self.plan.seed,
            samples: self.samples,
            shard: self.shard,
            version: version.to_string(),
            keys: self.plan.spec.names(),
        }
    }
}
