//! What a record file says about the run it belongs to, so that a merge can check that its
//! inputs are the complete blocks of one run.

use crate::dispersion::Shard;

#[derive(Debug, Clone, PartialEq)]
pub struct Meta {
    pub preset: String,
    /// The preset's inputs after `--set`, as TOML.
    pub inputs: String,
    /// The summary's `dispersed` object, as JSON.
    pub dispersed: String,
    pub seed: u64,
    /// Samples of the whole run, all blocks together.
    pub samples: u64,
    pub shard: Shard,
    /// The version of the program that wrote the file.
    pub version: String,
    /// The dispersed keys, in column order.
    pub keys: Vec<String>,
}

const PREFIX: &str = "tumble.";

impl Meta {
    /// As key-value pairs.
    pub fn pairs(&self) -> Vec<(String, String)> {
        [
            ("preset", self.preset.clone()),
            ("seed", self.seed.to_string()),
            ("samples", self.samples.to_string()),
            ("shard", self.shard.label()),
            ("version", self.version.clone()),
            ("dispersed", self.dispersed.clone()),
            ("inputs", self.inputs.clone()),
            (
                "keys",
                serde_json::to_string(&self.keys).unwrap_or_default(),
            ),
        ]
        .into_iter()
        .map(|(k, v)| (format!("{PREFIX}{k}"), v))
        .collect()
    }

    /// From key-value pairs; `Err` names the first missing or unreadable one.
    pub fn from_pairs(pairs: &[(String, String)]) -> Result<Self, String> {
        let get = |k: &str| {
            pairs
                .iter()
                .find(|(key, _)| key.strip_prefix(PREFIX) == Some(k))
                .map(|(_, v)| v.clone())
                .ok_or_else(|| {
                    format!("no `{PREFIX}{k}` in its metadata: not a record file of tumble mc")
                })
        };
        let number = |k: &str| -> Result<u64, String> {
            get(k)?
                .parse()
                .map_err(|_| format!("`{PREFIX}{k}` in its metadata is not a whole number"))
        };
        Ok(Self {
            preset: get("preset")?,
            inputs: get("inputs")?,
            dispersed: get("dispersed")?,
            seed: number("seed")?,
            samples: number("samples")?,
            shard: Shard::parse(&get("shard")?).map_err(|e| e.to_string())?,
            version: get("version")?,
            keys: serde_json::from_str(&get("keys")?)
                .map_err(|_| format!("`{PREFIX}keys` in its metadata is not a list of names"))?,
        })
    }
}
