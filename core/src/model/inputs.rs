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
    #[serde(skip_serializing_if = "WindSettings::is_calm")]
    pub wind: WindSettings,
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
    /// C_mq per rad (docs/model.md, "planar"); ≤ 0 damps; `direct` and `planar` only.
    #[serde(skip_serializing_if = "is_zero")]
    pub pitch_damping: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// Horizontal wind along +X (docs/model.md, "planar"): a constant speed, or a profile of
/// (altitude m, speed m/s) rows that replaces it. `planar` only.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct WindSettings {
    pub speed_m_s: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub profile: Option<Vec<[f64; 2]>>,
}

impl WindSettings {
    /// No wind at any altitude.
    pub fn is_calm(&self) -> bool {
        match &self.profile {
            Some(rows) => rows.iter().all(|r| r[1] == 0.0),
            None => self.speed_m_s == 0.0,
        }
    }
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
    Planar,
}

/// The one list of formulations: everything that offers a choice of model (the preset's
/// `run.model`, sweeps, maps, the explorer's `m` and `c`) reads it from here.
impl ModelKind {
    /// In the order the explorer cycles and overlays them.
    pub const ALL: [ModelKind; 3] = [ModelKind::Reduced, ModelKind::Direct, ModelKind::Planar];
    /// The names a preset uses, in the order of [`ModelKind::ALL`].
    pub const NAMES: [&'static str; 3] = ["reduced", "direct", "planar"];

    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    /// Whether `run.root` means anything to this formulation.
    pub fn has_root(self) -> bool {
        matches!(self, ModelKind::Reduced)
    }

    /// Whether it has a place for `rocket.pitch_damping`.
    pub fn has_damping(self) -> bool {
        !matches!(self, ModelKind::Reduced)
    }

    /// Whether it has air that moves, for `wind.*`.
    pub fn has_wind(self) -> bool {
        matches!(self, ModelKind::Planar)
    }

    /// The frame the model's speed V is measured in, for chart titles.
    pub fn speed_frame(self) -> &'static str {
        match self {
            ModelKind::Reduced | ModelKind::Direct => "free-fall frame",
            ModelKind::Planar => "air-relative",
        }
    }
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
    /// The CSV of `model = "table"`, relative to the preset file (or, from `--set`, to the
    /// working folder).
    #[serde(skip_serializing_if = "String::is_empty")]
    pub table: String,
    /// The loaded table; `preset::load` and `--set aero.table` fill it in.
    #[serde(skip)]
    pub table_data: Option<std::sync::Arc<super::table::Table>>,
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
            wind: WindSettings::default(),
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
            pitch_damping: 0.0,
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
