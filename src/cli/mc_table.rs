//! `tumble mc --format table`: the summary as text, with a terminal histogram of impact X by
//! fall mode.

use std::fmt::Write;
use tumble_core::dispersion::Accumulator;
use tumble_core::dispersion::histogram::{Histogram, MARKS};
use tumble_core::dispersion::stats::{Interval, MetricStats, Tolerance};
use tumble_core::dispersion::summary::{KINDS, Share, Summary};

/// Bins of the terminal histogram.
const BINS: usize = 16;
/// Widest bar, in characters.
const BAR: usize = 48;

fn num(v: Option<f64>) -> String {
    match v {
        None => "–".into(),
        Some(v) if v != 0.0 && !(1e-3..1e7).contains(&v.abs()) => format!("{v:.4e}"),
        Some(v) => format!("{v:.2}"),
    }
}

fn share(s: &Share) -> String {
    match (s.probability, s.ci95) {
        (Some(p), Some([lo, hi])) => format!("{p:>8.4}   {lo:.4} – {hi:.4}"),
        _ => "       –".into(),
    }
}

fn metric(out: &mut String, name: &str, m: &MetricStats) {
    let _ = writeln!(
        out,
        "  {name:<10} n {:<8} mean {}  std {}  min {}  max {}",
        m.n,
        num(m.mean),
        num(m.std),
        num(m.min),
        num(m.max)
    );
    for ((p, q), (_, ci)) in m.quantiles.0.iter().zip(&m.quantile_ci95.0) {
        let ci = match ci {
            Interval::Bounds([lo, hi]) => {
                format!("95 % CI {} – {}", num(Some(*lo)), num(Some(*hi)))
            }
            Interval::Needs { needs_samples } => format!("CI needs {needs_samples} samples"),
        };
        let _ = writeln!(out, "    q{p:<6} {:>14}   {ci}", num(*q));
    }
    for (p, t) in &m.tolerance_95conf.0 {
        let text = match t {
            Tolerance::Bounds { lower, upper, k } => format!(
                "≥ {} and ≤ {} (each one-sided, rank k = {k})",
                num(Some(*lower)),
                num(Some(*upper))
            ),
            Tolerance::Needs { needs_samples } => format!("needs {needs_samples} samples"),
        };
        let _ = writeln!(out, "    {p} of values, 95 % confidence: {text}");
    }
}

/// Impact X in [`BINS`] bins, each bar split by mode.
fn histogram(out: &mut String, acc: &Accumulator) {
    let Some(h) = Histogram::impact_x(acc, BINS) else {
        return;
    };
    let legend: Vec<String> = KINDS
        .iter()
        .zip(MARKS)
        .map(|(k, c)| format!("{c} {}", k.label()))
        .collect();
    let _ = writeln!(out, "\nimpact x_m histogram ({})", legend.join(", "));
    for (b, c) in h.counts.iter().enumerate() {
        let total: u64 = c.iter().sum();
        let mut bar = String::new();
        for (m, len) in h.bar(b, BAR).into_iter().enumerate() {
            bar.extend(std::iter::repeat_n(MARKS[m], len));
        }
        let _ = writeln!(out, "  {:>12} │{bar} {total}", num(Some(h.start(b))));
    }
}

pub fn table(s: &Summary, acc: &Accumulator) -> String {
    let mut out = String::new();
    let _ = write!(out, "{}: {} samples, seed {}", s.preset, s.samples, s.seed);
    if let Some(shard) = &s.shard {
        let _ = write!(
            out,
            ", block {} (samples from {} of {})",
            shard.block, shard.first_sample, shard.run_samples
        );
    }
    let _ = writeln!(
        out,
        "\nfailed {}, never reached the ground {}",
        s.failed, s.not_landed
    );
    let _ = writeln!(out, "\ndispersed");
    if let Some(map) = s.dispersed.as_object() {
        for (k, v) in map {
            let _ = writeln!(out, "  {k:<28} {v}");
        }
    }
    let _ = writeln!(
        out,
        "\nfall mode          count  probability  95 % interval"
    );
    for (name, m) in &s.modes.0 {
        let _ = writeln!(out, "  {name:<14} {:>8} {}", m.count, share(m));
    }
    let _ = writeln!(
        out,
        "  tumbled before impact {} of the landed: {}",
        s.tumbled_before_impact.count,
        share(&s.tumbled_before_impact).trim()
    );
    let _ = writeln!(out, "\nimpact, every landed sample");
    metric(&mut out, "x_m", &s.impact.x_m);
    metric(&mut out, "speed_m_s", &s.impact.speed_m_s);
    metric(&mut out, "time_s", &s.impact.time_s);
    metric(&mut out, "energy_j", &s.impact.energy_j);
    let _ = writeln!(out, "\nimpact x_m by fall mode");
    for (name, m) in &s.by_mode.0 {
        if m.x_m.n > 0 {
            let q = |p: &str| num(m.x_m.quantiles.get(p).copied().flatten());
            let _ = writeln!(
                out,
                "  {name:<14} n {:<8} median {}  q0.05 {}  q0.95 {}",
                m.x_m.n,
                q("0.5"),
                q("0.05"),
                q("0.95")
            );
        }
    }
    histogram(&mut out, acc);
    let _ = writeln!(
        out,
        "\n{:.0} samples/s, {:.2} s",
        s.stats.runs_per_s, s.stats.wall_s
    );
    out
}
