//! Every preset key in one table: its unit, its rule and the step a nudge takes. Validation,
//! `--set`, sweeps and the TUI's panes all read this table, so a key is described once.

use super::error::InputError;
use crate::model::atmosphere::MAX_ALTITUDE_M;
use crate::model::{Inputs, ModelKind, Valid};

/// What values a number may take.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rule {
    Finite,
    Positive { max: f64 },
    NonNegative { max: f64 },
    Between { min: f64, max: f64 },
}

impl Rule {
    pub fn allows(self, v: f64) -> bool {
        match self {
            Rule::Finite => v.is_finite(),
            Rule::Positive { max } => v > 0.0 && v <= max,
            Rule::NonNegative { max } => (0.0..=max).contains(&v),
            Rule::Between { min, max } => (min..=max).contains(&v),
        }
    }

    pub fn describe(self, unit: &str) -> String {
        let u = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        match self {
            Rule::Finite => "must be a finite number".into(),
            Rule::Positive { max } => format!("must be > 0 and ≤ {}{u}", format_number(max)),
            Rule::NonNegative { max } => format!("must be ≥ 0 and ≤ {}{u}", format_number(max)),
            Rule::Between { min, max } => format!(
                "must be between {} and {}{u}",
                format_number(min),
                format_number(max)
            ),
        }
    }
}

/// How `+`/`-` change a number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Step {
    Add(f64),
    Times(f64),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    Number {
        rule: Rule,
        step: Step,
    },
    /// A number that may be left unset (`default` restores the derived value).
    OptionalNumber {
        rule: Rule,
        step: Step,
    },
    Choice(&'static [&'static str]),
    Flag,
    Text,
    /// Rows of numbers, written as a TOML array of arrays (`[[0, 5], [10000, 30]]`).
    Rows,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Section {
    Rocket,
    Initial,
    Run,
    Wind,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    pub key: &'static str,
    pub label: &'static str,
    pub unit: &'static str,
    pub section: Section,
    pub kind: Kind,
}

/// Most output points a run may produce (about 100 MB of samples).
pub const MAX_SAMPLES: f64 = 1e6;
const HUGE: f64 = 1e12;
/// Ten turns either way: any attitude, with room for a count of turns, and no number so large
/// that a table or chart cannot show it.
const ANGLE: Rule = Rule::Between {
    min: -3600.0,
    max: 3600.0,
};

macro_rules! fields {
    ($( $key:literal => $($path:ident).+ : $kind:ident $(($($arg:tt)*))?, $section:ident, $unit:literal, $label:literal; )*) => {
        pub const FIELDS: &[Field] = &[$(
            Field { key: $key, label: $label, unit: $unit, section: Section::$section,
                    kind: fields!(@kind $kind $(($($arg)*))?) },
        )*];

        /// The value of a number key (for sweeps); `None` for other keys or an unset option.
        pub fn number(inputs: &Inputs, key: &str) -> Option<f64> {
            match key {
                $( $key => fields!(@get inputs.$($path).+, $kind), )*
                _ => None,
            }
        }

        /// The value of any key as the user would type it.
        pub fn display(inputs: &Inputs, key: &str) -> Option<String> {
            match key {
                $( $key => Some(fields!(@show inputs.$($path).+, $kind)), )*
                _ => None,
            }
        }

        /// Sets `key` from `text` if it parses and obeys the key's rule; else leaves `inputs`
        /// as it was.
        pub fn set(inputs: &mut Inputs, key: &str, text: &str) -> Result<(), InputError> {
            let field = find(key)?;
            let text = text.trim();
            match key {
                $( $key => fields!(@set inputs.$($path).+, $kind, field, text), )*
                _ => unreachable!("find() accepted only keys of this table"),
            }
            Ok(())
        }

        /// Sets number `key` to `v` if it obeys the key's rule, as [`set`] would from the
        /// shortest text of `v`, without the text: sweeps and dispersions set thousands.
        pub fn set_number(inputs: &mut Inputs, key: &str, v: f64) -> Result<(), InputError> {
            let field = find(key)?;
            check(field, v)?;
            match key {
                $( $key => fields!(@set_number inputs.$($path).+, $kind, field, v), )*
                _ => unreachable!("find() accepted only keys of this table"),
            }
            Ok(())
        }
    };
    (@set_number $place:expr, Number, $field:expr, $v:expr) => { $place = $v };
    (@set_number $place:expr, OptionalNumber, $field:expr, $v:expr) => { $place = Some($v) };
    (@set_number $place:expr, $other:ident, $field:expr, $v:expr) => {
        return Err(InputError::NotANumber { key: $field.key.into(), value: format_number($v) })
    };
    (@kind Number($rule:expr, $step:expr)) => { Kind::Number { rule: $rule, step: $step } };
    (@kind OptionalNumber($rule:expr, $step:expr)) => { Kind::OptionalNumber { rule: $rule, step: $step } };
    (@kind Choice($choices:expr)) => { Kind::Choice($choices) };
    (@kind Flag) => { Kind::Flag };
    (@kind Text) => { Kind::Text };
    (@kind Rows) => { Kind::Rows };
    (@get $place:expr, Number) => { Some($place) };
    (@get $place:expr, OptionalNumber) => { $place };
    (@get $place:expr, $other:ident) => { None };
    (@show $place:expr, Number) => { format_number($place) };
    (@show $place:expr, OptionalNumber) => { $place.map_or_else(|| "default".to_string(), format_number) };
    (@show $place:expr, Choice) => { choice_name(&$place) };
    (@show $place:expr, Flag) => { $place.to_string() };
    (@show $place:expr, Text) => { $place.clone() };
    (@show $place:expr, Rows) => { show_rows(&$place) };
    (@set $place:expr, Number, $field:expr, $text:expr) => { $place = parse_number($field, $text)? };
    (@set $place:expr, OptionalNumber, $field:expr, $text:expr) => {
        $place = if $text == "default" { None } else { Some(parse_number($field, $text)?) }
    };
    (@set $place:expr, Choice, $field:expr, $text:expr) => { $place = parse_choice($field, $text)? };
    (@set $place:expr, Flag, $field:expr, $text:expr) => {
        $place = match $text {
            "true" => true,
            "false" => false,
            _ => return Err(unknown_choice($field, $text, "true, false")),
        }
    };
    (@set $place:expr, Text, $field:expr, $text:expr) => { $place = $text.to_string() };
    (@set $place:expr, Rows, $field:expr, $text:expr) => { $place = parse_rows($field, $text)? };
}

fields! {
    "rocket.mass_kg" => rocket.mass_kg: Number(Rule::Positive { max: HUGE }, Step::Times(1.1)), Rocket, "kg", "mass m";
    "rocket.radius_m" => rocket.radius_m: Number(Rule::Positive { max: 1e4 }, Step::Add(0.1)), Rocket, "m", "radius R";
    "rocket.height_m" => rocket.height_m: Number(Rule::Positive { max: 1e5 }, Step::Add(1.0)), Rocket, "m", "height l";
    "rocket.cp_cm_offset_m" => rocket.cp_cm_offset_m: Number(Rule::Between { min: -1e5, max: 1e5 }, Step::Add(0.1)), Rocket, "m", "CP–CM offset a";
    "rocket.lift_slope_per_rad" => rocket.lift_slope_per_rad: Number(Rule::Positive { max: 1e3 }, Step::Add(0.005)), Rocket, "1/rad", "lift slope C_Lα";
    "rocket.friction_drag" => rocket.friction_drag: Number(Rule::NonNegative { max: 1e3 }, Step::Add(0.01)), Rocket, "", "friction drag C_D0";
    "rocket.induced_drag_factor" => rocket.induced_drag_factor: Number(Rule::NonNegative { max: 1e3 }, Step::Add(0.05)), Rocket, "", "induced drag K";
    "rocket.inertia_kg_m2" => rocket.inertia_kg_m2: OptionalNumber(Rule::Positive { max: 1e30 }, Step::Times(1.2)), Rocket, "kg·m²", "inertia I";
    "rocket.pitch_damping" => rocket.pitch_damping: Number(Rule::Between { min: -1e6, max: 1e6 }, Step::Add(0.5)), Rocket, "1/rad", "pitch damping C_mq";
    "initial.alpha_deg" => initial.alpha_deg: Number(ANGLE, Step::Add(1.0)), Initial, "deg", "angle of attack α₀";
    "initial.alpha_rate_deg_s" => initial.alpha_rate_deg_s: Number(Rule::Finite, Step::Add(0.1)), Initial, "deg/s", "pitch rate α̇₀";
    "initial.speed_m_s" => initial.speed_m_s: Number(Rule::Positive { max: 1e5 }, Step::Add(5.0)), Initial, "m/s", "speed V₀";
    "initial.flight_path_deg" => initial.flight_path_deg: Number(ANGLE, Step::Add(1.0)), Initial, "deg", "flight path γ₀";
    "initial.x_m" => initial.x_m: Number(Rule::Between { min: -1e8, max: 1e8 }, Step::Add(100.0)), Initial, "m", "downrange X₀";
    "initial.altitude_m" => initial.altitude_m: Number(Rule::NonNegative { max: MAX_ALTITUDE_M }, Step::Add(100.0)), Initial, "m", "altitude Z₀";
    "run.model" => run.model: Choice(&ModelKind::NAMES), Run, "", "formulation";
    "run.root" => run.root: Choice(&["plus", "minus"]), Run, "", "root of α‴";
    "run.solver" => run.solver: Choice(&["dopri5", "rosenbrock23"]), Run, "", "integrator";
    "run.duration_s" => run.duration_s: Number(Rule::Positive { max: 1e5 }, Step::Add(10.0)), Run, "s", "duration";
    "run.output_step_s" => run.output_step_s: Number(Rule::Positive { max: 1e5 }, Step::Times(2.0)), Run, "s", "output step";
    "run.rtol" => run.rtol: Number(Rule::Between { min: 1e-13, max: 0.1 }, Step::Times(10.0)), Run, "", "relative tolerance";
    "run.atol" => run.atol: Number(Rule::Between { min: 1e-20, max: 1.0 }, Step::Times(10.0)), Run, "", "absolute tolerance";
    "run.stop_at_ground" => run.stop_at_ground: Flag, Run, "", "stop at ground";
    "aero.model" => aero.model: Choice(&["full-circle", "small-angle", "table"]), Run, "", "coefficients";
    "aero.table" => aero.table: Text, Run, "", "coefficient table";
    "atmosphere.model" => atmosphere.model: Choice(&["ussa76", "constant"]), Run, "", "atmosphere";
    "atmosphere.density_kg_m3" => atmosphere.density_kg_m3: Number(Rule::Positive { max: 1e4 }, Step::Add(0.05)), Run, "kg/m³", "constant density";
    "atmosphere.density_scale" => atmosphere.density_scale: Number(Rule::Positive { max: 100.0 }, Step::Times(1.1)), Run, "", "density factor";
    "wind.speed_m_s" => wind.speed_m_s: Number(Rule::Between { min: -1e4, max: 1e4 }, Step::Add(1.0)), Wind, "m/s", "wind W";
    "wind.profile" => wind.profile: Rows, Wind, "[[m, m/s], …]", "wind profile W(Z)";
    "name" => name: Text, Run, "", "name";
    "description" => description: Text, Run, "", "description";
}

pub fn find(key: &str) -> Result<&'static Field, InputError> {
    FIELDS
        .iter()
        .find(|f| f.key == key)
        .ok_or_else(|| InputError::UnknownKey {
            key: key.to_string(),
            known: FIELDS.iter().map(|f| f.key).collect::<Vec<_>>().join(", "),
        })
}

/// Shortest text that reads back as the same number, in exponent form when it is very large
/// or very small.
pub fn format_number(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// The name serde gives an enum value: the word a preset uses for it.
pub fn choice_name<T: serde::Serialize>(value: &T) -> String {
    match serde_json::to_value(value) {
        Ok(serde_json::Value::String(s)) => s,
        _ => String::new(),
    }
}

fn unknown_choice(field: &Field, text: &str, allowed: &str) -> InputError {
    InputError::UnknownChoice {
        key: field.key.into(),
        value: text.into(),
        allowed: allowed.into(),
    }
}

fn parse_choice<T: serde::de::DeserializeOwned>(
    field: &Field,
    text: &str,
) -> Result<T, InputError> {
    let Kind::Choice(choices) = field.kind else {
        unreachable!("parse_choice on a choice field")
    };
    serde_json::from_value(serde_json::Value::String(text.into()))
        .map_err(|_| unknown_choice(field, text, &choices.join(", ")))
}

fn parse_number(field: &Field, text: &str) -> Result<f64, InputError> {
    let v: f64 = text.parse().map_err(|_| InputError::NotANumber {
        key: field.key.into(),
        value: text.into(),
    })?;
    check(field, v)?;
    Ok(v)
}

/// Checks one value against its field's rule.
pub fn check(field: &Field, v: f64) -> Result<(), InputError> {
    let (Kind::Number { rule, .. } | Kind::OptionalNumber { rule, .. }) = field.kind else {
        return Ok(());
    };
    if rule.allows(v) {
        Ok(())
    } else {
        Err(InputError::OutOfRange {
            key: field.key.into(),
            value: format_number(v),
            rule: rule.describe(field.unit),
        })
    }
}

/// A wind profile as a preset writes it; `none` when there is none.
pub(super) fn show_rows(rows: &Option<Vec<[f64; 2]>>) -> String {
    match rows {
        None => "none".into(),
        Some(rows) => {
            let cells: Vec<String> = rows
                .iter()
                .map(|[a, b]| format!("[{}, {}]", format_number(*a), format_number(*b)))
                .collect();
            format!("[{}]", cells.join(", "))
        }
    }
}

/// Reads a `--set` value of rows as TOML; `none` or `[]` clears it.
fn parse_rows(field: &Field, text: &str) -> Result<Option<Vec<[f64; 2]>>, InputError> {
    #[derive(serde::Deserialize)]
    struct Value {
        v: Vec<[f64; 2]>,
    }
    if text == "none" {
        return Ok(None);
    }
    let bad = |why: String| InputError::OutOfRange {
        key: field.key.into(),
        value: text.into(),
        rule: format!(
            "must be rows of [altitude m, speed m/s], e.g. [[0, 5], [10000, 30]] ({why})"
        ),
    };
    let parsed: Value = toml::from_str(&format!("v = {text}"))
        .map_err(|e| bad(e.message().trim_end().to_string()))?;
    Ok((!parsed.v.is_empty()).then_some(parsed.v))
}

/// Every rule of the table, then the rules that join two keys.
pub fn validate(inputs: &Inputs) -> Result<Valid<'_>, InputError> {
    for field in FIELDS {
        if let Some(v) = number(inputs, field.key) {
            check(field, v)?;
        }
    }
    super::rules::check_joint(inputs)?;
    let run = &inputs.run;
    let samples = run.duration_s / run.output_step_s;
    if samples > MAX_SAMPLES {
        return Err(InputError::OutOfRange {
            key: "run.output_step_s".into(),
            value: format_number(run.output_step_s),
            rule: format!(
                "gives {samples:.3e} output points over run.duration_s = {}; at most {MAX_SAMPLES:e} fit, so use a step ≥ {} s",
                format_number(run.duration_s),
                format_number(run.duration_s / MAX_SAMPLES)
            ),
        });
    }
    Ok(Valid::new_unchecked(inputs))
}

/// The value after one nudge up (`dir` = 1) or down (−1), `times` steps at once.
pub fn nudge(field: &Field, v: f64, dir: f64, times: i32) -> f64 {
    let (Kind::Number { step, .. } | Kind::OptionalNumber { step, .. }) = field.kind else {
        return v;
    };
    match step {
        Step::Add(d) => v + dir * d * times as f64,
        Step::Times(f) => v * f.powf(dir * times as f64),
    }
}
