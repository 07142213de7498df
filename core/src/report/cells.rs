//! The columns of a sweep table, as the source's tables give them: the fall mode and its
//! metrics, formatted for people. `tumble sweep` aligns them; the sensitivity example writes
//! them as markdown. Rates are in degrees, as the inputs and the explorer give them; the
//! JSON and CSV outputs keep the radians their keys name.

use crate::sim::summary::{Impact, Summary};

pub const HEADERS: [&str; 9] = [
    "mode",
    "T (s)",
    "centre ± amp (deg)",
    "α̇ range (deg/s)",
    "max |α̈| (deg/s²)",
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
        (Some(lo), Some(hi)) => format!(
            "{} … {}",
            fixed(lo.to_degrees(), 2),
            fixed(hi.to_degrees(), 2)
        ),
        _ => NONE.into(),
    };
    let impact = |f: fn(&Impact) -> f64, digits: usize| opt(s.impact.as_ref().map(f), digits);
    [
        mode,
        period,
        centre,
        rate,
        format!("{:.3}", s.alpha_acc_max_rad_s2.to_degrees()),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::summary_table;
    use std::f64::consts::PI;

    #[test]
    fn tables_give_rates_in_degrees_as_the_inputs_do() {
        let inputs = crate::preset::load("ariane5-om").unwrap();
        let s = crate::run(&inputs, &Default::default()).unwrap().summary;
        let (lo, hi) = (
            s.mode.alpha_rate_min_rad_s.unwrap(),
            s.mode.alpha_rate_max_rad_s.unwrap(),
        );
        let row = cells(&s);
        let rate = format!("{:.2} … {:.2}", lo * 180.0 / PI, hi * 180.0 / PI);
        let acc = format!("{:.3}", s.alpha_acc_max_rad_s2 * 180.0 / PI);
        assert_eq!(
            (row[3].as_str(), row[4].as_str()),
            (rate.as_str(), acc.as_str())
        );
        assert_eq!(HEADERS[3], "α̇ range (deg/s)");
        assert_eq!(HEADERS[4], "max |α̈| (deg/s²)");
        let table = summary_table(&inputs, &s);
        assert!(table.contains(&format!("{rate} deg/s\n")), "{table}");
        assert!(table.contains(&format!("{acc} deg/s²\n")), "{table}");
        assert!(!table.contains("rad"), "{table}");
    }
}
