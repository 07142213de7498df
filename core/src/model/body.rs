//! The falling body's constants, derived once from the inputs so the right-hand sides only
//! multiply.

use super::aero::Aero;
use super::atmosphere::{Atmosphere, AtmosphereKind};
use super::free_fall::FreeFall;
use super::inputs::Inputs;

#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    pub mass: f64,
    pub area: f64,
    pub length: f64,
    pub inertia: f64,
    /// C_mq, per rad (≤ 0 damps).
    pub pitch_damping: f64,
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
        // A table brings its own slopes at α = 0 (the small-angle analysis uses them).
        let slopes = match (&inputs.aero.model, &inputs.aero.table_data) {
            (super::aero::AeroKind::Table, Some(t)) => t.slopes_at_zero(),
            _ => (r.lift_slope_per_rad, r.moment_slope()),
        };
        Self {
            mass: r.mass_kg,
            area: r.area_m2(),
            length: r.height_m,
            inertia: r.inertia(),
            pitch_damping: r.pitch_damping,
            aero: Aero {
                kind: inputs.aero.model,
                table: inputs.aero.table_data.clone(),
                lift_slope: slopes.0,
                moment_slope: slopes.1,
                friction_drag: r.friction_drag,
                induced_drag_factor: r.induced_drag_factor,
            },
            atmosphere: match inputs.atmosphere.model {
                AtmosphereKind::Ussa76 if inputs.run.stop_at_ground => {
                    Atmosphere::Ussa76ContinuedBelowGround
                }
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

    /// The free-fall frame that starts at the initial point.
    pub fn free_fall(&self) -> FreeFall {
        FreeFall {
            x0: self.x0,
            z0: self.z0,
        }
    }

    /// Air density at world altitude `z`.
    #[inline]
    pub fn density(&self, z: f64) -> f64 {
        self.density_scale * self.atmosphere.density(z)
    }

    pub fn initial_density(&self) -> f64 {
        self.density(self.z0)
    }

    /// S l² C_mq / (4I): the damping part of the pitch acceleration is this · ρ V · rate.
    pub fn damping_per_inertia(&self) -> f64 {
        self.area * self.length * self.length * self.pitch_damping / (4.0 * self.inertia)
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
