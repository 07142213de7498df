//! Everything a run needs, in the shape of a preset file (`docs/cli.md` lists every key).
//! Defaults are the Ariane 5 case of docs/model.md, "Inputs" with α₀ = 85°.

use super::aero::AeroKind;
use super::atmosphere::AtmosphereKind;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Inputs {
    pub name: String,
    pub description: String,
    pub rocket: Rocket,
    pub initial: Initial,
    pub run: RunSettings,
    pub aero: AeroSettings,
    pub atmosphere: AtmosphereSettings,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Rocket {
    pub mass_kg: f64,
    pub radius_m: f64,
    pub height_m: f64,
    pub cp_cm_offset_m: f64,
    pub lift_slope_per_rad: f64,
    pub friction_drag: f64,
    pub induced_drag_factor: f64,
    /// Pitch inertia; `None` means m R²/2, the source's choice (docs/model.md, "Inputs", note on I).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inertia_kg_m2: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Initial {
    pub alpha_deg: f64,
    pub alpha_rate_deg_s: f64,
    pub speed_m_s: f64,
    pub flight_path_deg: f64,
    pub x_m: f64,
    pub altitude_m: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum ModelKind {
    #[default]
    Reduced,
    Direct,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Root {
    #[default]
    Plus,
    Minus,
}

impl Root {
    pub fn sign(self) -> f64 {
        match self {
            Root::Plus => 1.0,
            Root::Minus => -1.0,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum SolverKind {
    #[default]
    Dopri5,
    Rosenbrock23,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RunSettings {
    pub duration_s: f64,
    pub output_step_s: f64,
    pub model: ModelKind,
    pub root: Root,
    pub solver: SolverKind,
    pub rtol: f64,
    pub atol: f64,
    pub stop_at_ground: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct AeroSettings {
    pub model: AeroKind,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AtmosphereSettings {
    pub model: AtmosphereKind,
    /// Used by the `constant` model only.
    pub density_kg_m3: f64,
    /// A factor on the density of either model (1 = the model as it is).
    pub density_scale: f64,
}

impl Default for Inputs {
    fn default() -> Self {
        Self {
            name: "ariane5-frm".into(),
            description: String::new(),
            rocket: Rocket::default(),
            initial: Initial::default(),
            run: RunSettings::default(),
            aero: AeroSettings::default(),
            atmosphere: AtmosphereSettings::default(),
        }
    }
}

impl Default for Rocket {
    fn default() -> Self {
        Self {
            mass_kg: 780_000.0,
            radius_m: 2.7,
            height_m: 50.5,
            cp_cm_offset_m: -1.5,
            lift_slope_per_rad: 0.0955,
            friction_drag: 0.05,
            induced_drag_factor: 1.24,
            inertia_kg_m2: None,
        }
    }
}

impl Default for Initial {
    fn default() -> Self {
        Self {
            alpha_deg: 85.0,
            alpha_rate_deg_s: 1.0,
            speed_m_s: 150.0,
            flight_path_deg: 80.0,
            x_m: 0.0,
            altitude_m: 2000.0,
        }
    }
}

impl Default for RunSettings {
    fn default() -> Self {
        Self {
            duration_s: 200.0,
            output_step_s: 1.0,
            model: ModelKind::Reduced,
            root: Root::Plus,
            solver: SolverKind::Dopri5,
            rtol: 1e-8,
            atol: 1e-10,
            stop_at_ground: true,
        }
    }
}

impl Default for AtmosphereSettings {
    fn default() -> Self {
        Self {
            model: AtmosphereKind::Ussa76,
            density_kg_m3: 1.225,
            density_scale: 1.0,
        }
    }
}

impl Rocket {
    /// Reference area S = πR².
    pub fn area_m2(&self) -> f64 {
        std::f64::consts::PI * self.radius_m * self.radius_m
    }

    pub fn inertia(&self) -> f64 {
        self.inertia_kg_m2
            .unwrap_or(0.5 * self.mass_kg * self.radius_m * self.radius_m)
    }

    /// C_Mα = a·C_Lα/l.
    pub fn moment_slope(&self) -> f64 {
        self.cp_cm_offset_m * self.lift_slope_per_rad / self.height_m
    }
}
