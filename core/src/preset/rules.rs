//! The rules that join keys or look inside one: the wind profile's rows, the keys a model
//! has no place for (docs/model.md, "planar"), and a table model's data.

use super::error::InputError;
use super::fields::{format_number, show_rows};
use crate::model::Inputs;
use crate::model::aero::AeroKind;
use crate::model::atmosphere::MAX_ALTITUDE_M;

/// Every joint rule, in the order a user would fix them.
pub fn check_joint(inputs: &Inputs) -> Result<(), InputError> {
    if let Some(rows) = &inputs.wind.profile {
        check_profile(rows)?;
    }
    check_model_takes(inputs)?;
    check_name(&inputs.name)?;
    if inputs.aero.model == AeroKind::Table && inputs.aero.table_data.is_none() {
        return Err(InputError::OutOfRange {
            key: "aero.table".into(),
            value: format!("\"{}\"", inputs.aero.table),
            rule: "must name a readable CSV of alpha_deg and cl, cd, cm (or cn, ca, cm) when \
                   aero.model = table"
                .into(),
        });
    }
    Ok(())
}

/// The name titles tables and figures: a control character in it would break a table's
/// line, move a terminal's cursor or make an SVG figure unreadable XML.
fn check_name(name: &str) -> Result<(), InputError> {
    if !name.chars().any(char::is_control) {
        return Ok(());
    }
    Err(InputError::OutOfRange {
        key: "name".into(),
        // The message quotes it (escaped and cut) once more: only the marks go here.
        value: format!("\"{name}\""),
        rule: "must be one line of printable text (no control characters)".into(),
    })
}

/// A wind profile's rules: finite numbers, altitudes ≥ 0 and rising strictly.
fn check_profile(rows: &[[f64; 2]]) -> Result<(), InputError> {
    let refuse = |k: usize, rule: &str| InputError::OutOfRange {
        key: "wind.profile".into(),
        value: show_rows(&Some(rows.to_vec())),
        rule: format!("row {} {rule}", k + 1),
    };
    for (k, &[z, w]) in rows.iter().enumerate() {
        if !z.is_finite() || !w.is_finite() {
            return Err(refuse(k, "must hold finite numbers"));
        }
        if !(0.0..=MAX_ALTITUDE_M).contains(&z) {
            return Err(refuse(
                k,
                &format!(
                    "altitude must be ≥ 0 and ≤ {} m",
                    format_number(MAX_ALTITUDE_M)
                ),
            ));
        }
        if k > 0 && z <= rows[k - 1][0] {
            return Err(refuse(
                k,
                "altitude must be above the row before (rising strictly)",
            ));
        }
        if w.abs() > MAX_WIND_M_S {
            return Err(refuse(
                k,
                &format!("speed must be between -{MAX_WIND_M_S} and {MAX_WIND_M_S} m/s"),
            ));
        }
    }
    Ok(())
}

/// Largest wind speed a profile may hold, as for `wind.speed_m_s`.
const MAX_WIND_M_S: f64 = 1e4;

/// Refuses a key the chosen formulation has no place for (docs/model.md, "planar").
fn check_model_takes(inputs: &Inputs) -> Result<(), InputError> {
    let model = inputs.run.model;
    let refuse = |key: &str, value: String, needs: &str| InputError::OutOfRange {
        key: key.into(),
        value,
        rule: format!(
            "must be 0 with run.model = {}, which has no place for it ({needs})",
            model.name()
        ),
    };
    let damping = inputs.rocket.pitch_damping;
    if damping != 0.0 && !model.has_damping() {
        return Err(refuse(
            "rocket.pitch_damping",
            format_number(damping),
            "use run.model = direct or planar",
        ));
    }
    let wind = &inputs.wind;
    if !wind.is_calm() && !model.has_wind() {
        let (key, value) = match &wind.profile {
            Some(_) => ("wind.profile", show_rows(&wind.profile)),
            None => ("wind.speed_m_s", format_number(wind.speed_m_s)),
        };
        return Err(refuse(key, value, "use run.model = planar"));
    }
    Ok(())
}
