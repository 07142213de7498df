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

/// Significant digits a number keeps on screen.
pub const SHOWN_DIGITS: i32 = 4;

/// Every number on screen, one way: at most [`SHOWN_DIGITS`] significant digits, plain
/// from 0.001 to below a million (`858000`, `0.05`), `e` notation outside (`1e-8`,
/// `2.843e6`), no trailing zeros.
pub fn compact(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".into();
    }
    let magnitude = v.abs().log10().floor() as i32;
    let decimals = (SHOWN_DIGITS - 1 - magnitude).max(0) as usize;
    let rounded: f64 = if decimals == 0 {
        let grain = 10f64.powi(magnitude + 1 - SHOWN_DIGITS);
        (v / grain).round() * grain
    } else {
        format!("{v:.decimals$}").parse().unwrap_or(v)
    };
    if (1e-3..1e6).contains(&rounded.abs()) {
        trim_zeros(&format!("{rounded:.decimals$}"))
    } else {
        let e = format!("{v:.prec$e}", prec = (SHOWN_DIGITS - 1) as usize);
        match e.split_once('e') {
            Some((m, x)) => format!("{}e{x}", trim_zeros(m)),
            None => e,
        }
    }
}

/// `lo…hi` of a range, an end that is float dust beside the other shown as 0
/// (`0 … 6.77`, not `1.382e-16 … 6.77`).
pub fn range(lo: f64, hi: f64, between: &str) -> String {
    let scale = lo.abs().max(hi.abs());
    let clean = |v: f64| if v.abs() < 1e-9 * scale { 0.0 } else { v };
    format!("{}{between}{}", compact(clean(lo)), compact(clean(hi)))
}

/// `1.500` as `1.5`, `2.000` as `2`; integers stay as they are.
fn trim_zeros(text: &str) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text.to_string()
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
        // 780000 × 1.1 is 858000.0000000001 in floating point: fifteen digits make it
        // the 858000 a user means, and the preset saves it so.
        _ if v.is_finite() && v != 0.0 => format!("{v:.14e}").parse().unwrap_or(v),
        _ => v,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_show_four_significant_digits_one_way() {
        let shown: Vec<String> = [
            858000.0000000001,
            709090.909,
            2_843_000.0,
            150.0,
            0.05,
            1e-8,
            85.5,
            12.3456,
            1.67e8,
            -0.001234,
            0.0,
            100.0,
            400.0,
        ]
        .map(compact)
        .to_vec();
        assert_eq!(
            shown,
            [
                "858000",
                "709100",
                "2.843e6",
                "150",
                "0.05",
                "1e-8",
                "85.5",
                "12.35",
                "1.67e8",
                "-0.001234",
                "0",
                "100",
                "400"
            ]
        );
        assert_eq!(range(-5.837, 1.382e-16, " … "), "-5.837 … 0");
    }
}
