//! Values as the explorer shows them: compact numbers, and what an unset option stands for.

use super::app::App;
use tumble_core::preset::fields::{self, Field, Kind, Step};

/// The value as the pane shows it: compact numbers, and what an unset option stands for.
pub fn value_text(app: &App, field: &Field) -> String {
    match field.kind {
        Kind::Number { .. } | Kind::OptionalNumber { .. } => {
            match fields::number(&app.inputs, field.key) {
                Some(v) => compact(v),
                None => match app.derived(field) {
                    Some(v) => format!("auto {}", compact(v)),
                    None => "default".into(),
                },
            }
        }
        _ => fields::display(&app.inputs, field.key).unwrap_or_default(),
    }
}

/// At most about ten characters: `1e-8` rather than `0.00000001`, `2.843e6` for millions.
pub fn compact(v: f64) -> String {
    let plain = format!("{v}");
    if v != 0.0 && (v.abs() < 1e-3 || v.abs() >= 1e6 || plain.len() > 10) {
        let e = format!("{v:.3e}");
        // Trailing zeros of the mantissa say nothing: `1e-8`, not `1.000e-8`.
        match e.split_once('e') {
            Some((m, x)) if m.contains('.') => {
                format!("{}e{x}", m.trim_end_matches('0').trim_end_matches('.'))
            }
            _ => e,
        }
    } else {
        plain
    }
}

/// A nudged value without the float dust of repeated steps (0.05 − 5 × 0.01 is 0, not
/// −3e-18, which a `≥ 0` rule would refuse).
pub fn tidy(field: &Field, v: f64) -> f64 {
    match field.kind {
        Kind::Number {
            step: Step::Add(d), ..
        }
        | Kind::OptionalNumber {
            step: Step::Add(d), ..
        } => {
            let grain = d * 1e-9;
            (v / grain).round() * grain
        }
        _ => v,
    }
}
