//! Shards: N samples split into K contiguous blocks, block b = [⌊bN/K⌋, ⌊(b+1)N/K⌋).

use super::error::DispersionError;
use std::ops::Range;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

impl Shard {
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Parses `K/N` with 0 ≤ K < N.
    pub fn parse(text: &str) -> Result<Self, DispersionError> {
        let bad = |why: &str| DispersionError::Usage(format!("--shard {text}: {why}"));
        let (k, n) = text
            .split_once('/')
            .ok_or_else(|| bad("expected K/N, e.g. --shard 0/4"))?;
        let parse = |s: &str| {
            s.trim()
                .parse::<u64>()
                .map_err(|_| bad("K and N must be whole numbers, e.g. --shard 0/4"))
        };
        let (index, count) = (parse(k)?, parse(n)?);
        if count == 0 {
            return Err(bad("N must be at least 1"));
        }
        if index >= count {
            return Err(bad(&format!(
                "K must be below N: blocks are 0 to {}",
                count - 1
            )));
        }
        Ok(Self { index, count })
    }

    /// The sample indices of this block of a run of `samples`.
    pub fn block(&self, samples: u64) -> Range<u64> {
        let at = |b: u64| ((b as u128 * samples as u128) / self.count as u128) as u64;
        at(self.index)..at(self.index + 1)
    }

    pub fn label(&self) -> String {
        format!("{}/{}", self.index, self.count)
    }
}
