//! The summary of one run as aligned `label  value` lines, for people.

use super::cells::opt;
use super::name;
use crate::model::{Inputs, ModelKind};
use crate::sim::summary::Summary;
use std::fmt::Write;

/// The summary as aligned `label  value` lines.
pub fn summary_table(inputs: &Inputs, s: &Summary) -> String {
    let m = &s.mode;
    let mut rows: Vec<(&str, String)> = vec![
        ("preset", inputs.name.clone()),
        ("model", model_label(s)),
        ("fall mode", m.kind.label().to_string()),
    ];
    if let Some(t) = m.transition_time_s {
        rows.push(("transition at", format!("{t:.1} s")));
    }
    if m.kind.ends_oscillating() {
        rows.push(("period", format!("{} s", opt(m.period_s, 1))));
        rows.push((
            "centre ± amplitude",
            format!("{} ± {} deg", opt(m.centre_deg, 1), opt(m.amplitude_deg, 1)),
        ));
    }
    // In degrees, as the inputs give α̇₀; the JSON keeps the radians its keys name.
    let deg = |v: Option<f64>| v.map(f64::to_degrees);
    rows.push((
        "α̇ range",
        format!(
            "{} … {} deg/s",
            opt(deg(m.alpha_rate_min_rad_s), 2),
            opt(deg(m.alpha_rate_max_rad_s), 2)
        ),
    ));
    rows.push((
        "max |α̈|",
        format!("{:.3} deg/s²", s.alpha_acc_max_rad_s2.to_degrees()),
    ));
    rows.push((
        "γ range",
        format!("{:.1} … {:.1} deg", s.gamma_min_deg, s.gamma_max_deg),
    ));
    let a = &s.analytic;
    rows.push((
        "small-angle regime",
        format!(
            "{} (ε̄ = {})",
            name(&a.case),
            a.epsilon_bar
                .map_or_else(|| "∞".into(), |e| format!("{e:.3e}"))
        ),
    ));
    rows.push(match &s.impact {
        Some(i) => (
            "impact",
            format!(
                "t = {:.2} s, X = {:.0} m, {:.1} m/s at {:.1} deg",
                i.time_s, i.x_m, i.speed_m_s, i.flight_path_deg
            ),
        ),
        None => ("impact", "none within the run".into()),
    });
    let e = &s.end;
    rows.push((
        "end",
        format!(
            "t = {:.1} s, X = {:.0} m, Z = {:.0} m, α = {:.1} deg, V = {:.1} m/s",
            e.time_s, e.x_m, e.altitude_m, e.alpha_deg, e.speed_m_s
        ),
    ));
    let st = &s.stats;
    rows.push((
        "solver cost",
        format!(
            "{} steps ({} rejected), {} RHS evaluations",
            st.steps_accepted, st.steps_rejected, st.rhs_evals
        ),
    ));
    let width = rows
        .iter()
        .map(|(l, _)| display_width(l))
        .max()
        .unwrap_or(0);
    let mut out = String::new();
    for (label, value) in rows {
        let pad = width - display_width(label);
        let _ = writeln!(out, "{label}{}  {value}", " ".repeat(pad));
    }
    out
}

/// The formulation and integrator; the root only where it applies.
pub fn model_label(s: &Summary) -> String {
    match s.model {
        ModelKind::Reduced => format!("reduced (root {}, {})", name(&s.root), name(&s.solver)),
        _ => format!("{} ({})", name(&s.model), name(&s.solver)),
    }
}

/// Columns a label takes: combining marks (the dot of α̇) take none.
pub fn display_width(s: &str) -> usize {
    s.chars()
        .filter(|c| !('\u{300}'..='\u{36f}').contains(c))
        .count()
}
