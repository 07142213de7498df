//! The falling body's constants, derived once from the inputs so the right-hand sides only
//! multiply.

use super::aero::Aero;
use super::atmosphere::{Atmosphere, AtmosphereKind, G0};
use super::inputs::Inputs;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    pub mass: f64,
    pub area: f64,
    pub length: f64,
    pub inertia: f64,
    pub aero: Aero,
    pub atmosphere: Atmosphere,
    /// `atmosphere.density_scale`, a factor on ρ.
    pub density_scale: f64,
    pub x0: f64,
    pub z0: f64,
}

impl Body {
    pub fn new(inputs: &Inputs) -> Self {
        let r = &inputs.rocket;
        Self {
            mass: r.mass_kg,
            area: r.area_m2(),
            length: r.height_m,
            inertia: r.inertia(),
            aero: Aero {
                kind: inputs.aero.model,
                lift_slope: r.lift_slope_per_rad,
                moment_slope: r.moment_slope(),
                friction_drag: r.friction_drag,
                induced_drag_factor: r.induced_drag_factor,
            },
            atmosphere: match inputs.atmosphere.model {
                AtmosphereKind::Ussa76 => Atmosphere::Ussa76,
                AtmosphereKind::Constant => Atmosphere::Constant {
                    density: inputs.atmosphere.density_kg_m3,
                },
            },
            density_scale: inputs.atmosphere.density_scale,
            x0: inputs.initial.x_m,
            z0: inputs.initial.altitude_m,
        }
    }

    /// World altitude Z(t) = Z₀ − ½gt² + z of the free-fall frame (docs/model.md, "Equations of motion").
    #[inline]
    pub fn altitude(&self, t: f64, z: f64) -> f64 {
        self.z0 - 0.5 * G0 * t * t + z
    }

    #[inline]
    pub fn density(&self, t: f64, z: f64) -> f64 {
        self.density_scale * self.atmosphere.density(self.altitude(t, z))
    }

    /// q = ρ S l V² / (2I), which is α̈ / C_M.
    pub fn q(&self, rho: f64, speed: f64) -> f64 {
        rho * self.area * self.length * speed * speed / (2.0 * self.inertia)
    }

    /// S / (2m): lift and drag accelerations are this · ρ V² C.
    pub fn force_per_mass(&self) -> f64 {
        self.area / (2.0 * self.mass)
    }

    /// The mass ratio ε = ρ S I / (m² l).
    pub fn epsilon(&self, rho: f64) -> f64 {
        rho * self.area * self.inertia / (self.mass * self.mass * self.length)
    }
}
