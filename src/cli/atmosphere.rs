//! `tumble atmosphere`: the density (and, where defined, temperature and pressure) at
//! given altitudes.

use super::{CliError, Format, emit};
use serde::Serialize;
use tumble_core::model::atmosphere::{MAX_ALTITUDE_M, ussa76_density, ussa76_temperature_pressure};
use tumble_core::preset::{self, Field};
use tumble_core::report;

fn rule(field: &Field) -> String {
    match field.kind {
        preset::fields::Kind::Number { rule, .. } => rule.describe(field.unit),
        _ => String::new(),
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Model {
    Ussa76,
    Constant,
}

#[derive(Debug, Clone, clap::Args)]
pub struct AtmosphereArgs {
    /// Geometric altitudes, m, from 0 to 1000000.
    #[arg(
        long = "altitudes-m",
        value_delimiter = ',',
        required = true,
        allow_negative_numbers = true
    )]
    pub altitudes_m: Vec<String>,
    #[arg(long, value_enum, default_value = "ussa76")]
    pub model: Model,
    /// Density of the constant model, kg/m³.
    #[arg(long = "density-kg-m3", default_value_t = 1.225)]
    pub density_kg_m3: f64,
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

#[derive(Serialize)]
struct Row {
    altitude_m: f64,
    density_kg_m3: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    temperature_k: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pressure_pa: Option<f64>,
}

fn parse_altitude(text: &str) -> Result<f64, CliError> {
    let z: f64 = text.trim().parse().map_err(|_| {
        CliError::Usage(format!(
            "--altitudes-m: `{}` is not a number",
            report::quote(text)
        ))
    })?;
    if !(0.0..=MAX_ALTITUDE_M).contains(&z) {
        return Err(CliError::Usage(format!(
            "--altitudes-m: {} is outside 0 to {MAX_ALTITUDE_M} m",
            report::quote(text)
        )));
    }
    Ok(z)
}

pub fn print(args: AtmosphereArgs) -> Result<(), CliError> {
    // The same rule as the preset key the value stands for.
    let field = preset::fields::find("atmosphere.density_kg_m3")?;
    preset::fields::check(field, args.density_kg_m3).map_err(|_| {
        CliError::Usage(format!(
            "--density-kg-m3 = {}: {}",
            preset::fields::format_number(args.density_kg_m3),
            rule(field)
        ))
    })?;
    let rows = args
        .altitudes_m
        .iter()
        .map(|t| {
            let z = parse_altitude(t)?;
            Ok(match args.model {
                Model::Ussa76 => {
                    let tp = ussa76_temperature_pressure(z);
                    Row {
                        altitude_m: z,
                        density_kg_m3: ussa76_density(z),
                        temperature_k: tp.map(|p| p.0),
                        pressure_pa: tp.map(|p| p.1),
                    }
                }
                Model::Constant => Row {
                    altitude_m: z,
                    density_kg_m3: args.density_kg_m3,
                    temperature_k: None,
                    pressure_pa: None,
                },
            })
        })
        .collect::<Result<Vec<_>, CliError>>()?;
    let text = match args.format {
        Format::Json => report::json(&rows),
        Format::Csv => {
            let mut s = String::from("altitude_m,density_kg_m3\n");
            for r in &rows {
                s.push_str(&format!("{},{:e}\n", r.altitude_m, r.density_kg_m3));
            }
            s
        }
        Format::Table => {
            let mut s = format!(
                "{:>12}  {:>13}  {:>9}  {:>12}\n",
                "altitude m", "density kg/m³", "T K", "p Pa"
            );
            for r in &rows {
                let t = r.temperature_k.map_or("–".into(), |t| format!("{t:.2}"));
                let p = r.pressure_pa.map_or("–".into(), |p| format!("{p:.5e}"));
                s.push_str(&format!(
                    "{:>12}  {:>13.5e}  {t:>9}  {p:>12}\n",
                    r.altitude_m, r.density_kg_m3
                ));
            }
            s
        }
    };
    emit(&text, None, false)
}
