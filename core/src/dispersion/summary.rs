//! The summary of a dispersion run, always computed from every sample-ordered value with the
//! same definitions, so that a merge of shards reproduces a single run's summary.

use super::dist::Dist;
use super::ordered::Ordered;
use super::outcome::Outcome;
use super::spec::Spec;
use super::stats::{MetricStats, wilson};
use crate::sim::mode::ModeKind;
use serde::Serialize;

/// The five fall modes in the order the summary lists them.
pub const KINDS: [ModeKind; 5] = [
    ModeKind::Oscillatory,
    ModeKind::FullRevolution,
    ModeKind::FrmToOm,
    ModeKind::OmToFrm,
    ModeKind::Undetermined,
];

pub(super) fn kind_index(kind: ModeKind) -> usize {
    KINDS
        .iter()
        .position(|&k| k == kind)
        .unwrap_or(KINDS.len() - 1)
}

/// The few numbers per landed sample that the statistics need.
#[derive(Debug, Clone, Copy)]
struct Landed {
    mode: u8,
    x: f64,
    speed: f64,
    time: f64,
    energy: f64,
}

/// Collects outcomes in sample order.
#[derive(Debug, Default)]
pub struct Accumulator {
    pub samples: u64,
    pub failed: u64,
    pub not_landed: u64,
    pub rhs_evals: u64,
    modes: [u64; 5],
    tumbled: u64,
    landed: Vec<Landed>,
}

impl Accumulator {
    pub fn add(&mut self, o: &Outcome) {
        self.samples += 1;
        self.rhs_evals += o.rhs_evals;
        if o.error.is_some() {
            self.failed += 1;
            return;
        }
        let mode = o.mode.map_or(KINDS.len() - 1, kind_index);
        self.modes[mode] += 1;
        let (Some(x), Some(speed), Some(time), Some(energy)) = (
            o.impact_x_m,
            o.impact_speed_m_s,
            o.impact_time_s,
            o.impact_energy_j,
        ) else {
            self.not_landed += 1;
            return;
        };
        self.tumbled += u64::from(o.tumbled_before_impact == Some(true));
        self.landed.push(Landed {
            mode: mode as u8,
            x,
            speed,
            time,
            energy,
        });
    }

    /// The run's cost for the summary, from its wall-clock seconds.
    pub fn run_stats(&self, wall_s: f64) -> RunStats {
        RunStats {
            runs_per_s: self.samples as f64 / wall_s.max(1e-9),
            rhs_evals: self.rhs_evals,
            wall_s,
        }
    }

    pub fn summary(&self, header: Header, stats: RunStats) -> Summary {
        let succeeded = self.samples - self.failed;
        let share = |count: u64, of: u64| Share {
            count,
            probability: (of > 0).then(|| count as f64 / of as f64),
            ci95: wilson(count, of),
        };
        let impact = |mode: Option<u8>| {
            let group = || {
                self.landed
                    .iter()
                    .filter(move |l| mode.is_none_or(|m| l.mode == m))
            };
            ImpactStats {
                x_m: MetricStats::new(group().map(|l| l.x)),
                speed_m_s: MetricStats::new(group().map(|l| l.speed)),
                time_s: MetricStats::new(group().map(|l| l.time)),
                energy_j: MetricStats::new(group().map(|l| l.energy)),
            }
        };
        let by_kind = |f: &dyn Fn(usize) -> _| {
            Ordered(
                KINDS
                    .iter()
                    .enumerate()
                    .map(|(i, k)| (k.label().to_string(), f(i)))
                    .collect(),
            )
        };
        Summary {
            preset: header.preset,
            samples: self.samples,
            seed: header.seed,
            shard: header.shard,
            failed: self.failed,
            not_landed: self.not_landed,
            dispersed: header.dispersed,
            modes: by_kind(&|i| share(self.modes[i], succeeded)),
            tumbled_before_impact: share(self.tumbled, self.landed.len() as u64),
            impact: impact(None),
            by_mode: Ordered(
                KINDS
                    .iter()
                    .enumerate()
                    .map(|(i, k)| (k.label().to_string(), impact(Some(i as u8))))
                    .collect(),
            ),
            stats,
        }
    }

    /// Impact X of every landed sample with its mode, in sample order (for histograms).
    pub fn impact_x(&self) -> impl Iterator<Item = (ModeKind, f64)> + '_ {
        self.landed.iter().map(|l| (KINDS[l.mode as usize], l.x))
    }
}

/// What names the run in its summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Header {
    pub preset: String,
    pub seed: u64,
    pub shard: Option<ShardInfo>,
    /// The dispersed keys and their distributions, as the summary shows them.
    pub dispersed: serde_json::Value,
}

impl Header {
    pub fn new(preset: &str, seed: u64, shard: Option<ShardInfo>, spec: &Spec) -> Self {
        Self {
            preset: preset.to_string(),
            seed,
            shard,
            dispersed: serde_json::to_value(Ordered(
                spec.keys
                    .iter()
                    .map(|d| {
                        (
                            d.key.clone(),
                            DispersedInfo {
                                dist: d.dist,
                                acceptance: d.acceptance,
                            },
                        )
                    })
                    .collect(),
            ))
            .unwrap_or_default(),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShardInfo {
    /// "K/N"
    pub block: String,
    pub first_sample: u64,
    pub run_samples: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DispersedInfo {
    #[serde(flatten)]
    pub dist: Dist,
    /// The probability that one draw falls inside the truncation and the key's rule.
    pub acceptance: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Share {
    pub count: u64,
    pub probability: Option<f64>,
    pub ci95: Option<[f64; 2]>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ImpactStats {
    pub x_m: MetricStats,
    pub speed_m_s: MetricStats,
    pub time_s: MetricStats,
    pub energy_j: MetricStats,
}

/// The one part of a summary that may differ between a run and a merge of its shards.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Default)]
pub struct RunStats {
    pub runs_per_s: f64,
    pub rhs_evals: u64,
    pub wall_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub preset: String,
    pub samples: u64,
    pub seed: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shard: Option<ShardInfo>,
    pub failed: u64,
    pub not_landed: u64,
    pub dispersed: serde_json::Value,
    pub modes: Ordered<Share>,
    pub tumbled_before_impact: Share,
    pub impact: ImpactStats,
    pub by_mode: Ordered<ImpactStats>,
    pub stats: RunStats,
}
