//! The columns of a sweep table, as the source's tables give them: the fall mode and its
//! metrics, formatted for people. `tumble sweep` aligns them; the sensitivity example writes
//! them as markdown.

use crate::sim::summary::{Impact, Summary};

pub const HEADERS: [&str; 9] = [
    "mode",
    "T (s)",
    "centre ± amp (deg)",
    "α̇ range (rad/s)",
    "max |α̈| (rad/s²)",
    "γ range (deg)",
    "impact t (s)",
    "impact X (m)",
    "impact V (m/s)",
];

const NONE: &str = "–";

/// `v` with `digits` decimals, or a dash where it does not apply.
pub fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| NONE.into(), |v| fixed(v, digits))
}

/// `v` with `digits` decimals, without the "-0.0" of a tiny negative number.
fn fixed(v: f64, digits: usize) -> String {
    let text = format!("{v:.digits$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
        _ => text,
    }
}

/// One row's cells, in the order of [`HEADERS`].
pub fn cells(s: &Summary) -> [String; 9] {
    let m = &s.mode;
    let mode = match m.transition_time_s {
        Some(t) => format!("{} at {t:.0} s", m.kind.label()),
        None => m.kind.label().to_string(),
    };
    let oscillating = m.kind.ends_oscillating();
    let (period, centre) = if oscillating {
        (
            opt(m.period_s, 1),
            format!("{} ± {}", opt(m.centre_deg, 1), opt(m.amplitude_deg, 1)),
        )
    } else {
        (NONE.into(), NONE.into())
    };
    let rate = match (m.alpha_rate_min_rad_s, m.alpha_rate_max_rad_s) {
        (Some(lo), Some(hi)) => format!("{} … {}", fixed(lo, 3), fixed(hi, 3)),
        _ => NONE.into(),
    };
    let impact = |f: fn(&Impact) -> f64, digits: usize| opt(s.impact.as_ref().map(f), digits);
    [
        mode,
        period,
        centre,
        rate,
        format!("{:.4}", s.alpha_acc_max_rad_s2),
        format!(
            "{} … {}",
            fixed(s.gamma_min_deg, 1),
            fixed(s.gamma_max_deg, 1)
        ),
        impact(|i| i.time_s, 2),
        impact(|i| i.x_m, 0),
        impact(|i| i.speed_m_s, 1),
    ]
}
