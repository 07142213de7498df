//! Viscous-crossflow coefficients of a slender circular cylinder with Ariane 5's proportions
//! (Allen & Perkins, NACA Report 1048, 1951), shared by `examples/coefficient_table.rs`, which
//! prints them as `presets/tables/slender-cylinder-ariane5.csv`, and by `tests/tables.rs`,
//! which checks that file against them.
//!
//! Body axes, referred to S = πR² and l like the built-in model, C_M about the centre of mass:
//!
//!   C_N(α) = C_Nα sin α cos α + η C_dc (A_p/S) sin α |sin α|     (A_p = 2Rl, the planform)
//!   C_A(α) = C_A0 cos α
//!   C_M(α) = [a · C_Nα sin α cos α + c · η C_dc (A_p/S) sin α |sin α|] / l
//!
//! The first term of C_N is the potential (slender-body, Munk) normal force, acting at the
//! centre of pressure a metres ahead of the centre of mass; the second is the crossflow drag
//! of the body's sections, acting at the planform centroid c metres ahead of it.
//! `sin α |sin α|` rather than sin²α keeps C_N odd in α (the crossflow force reverses with the
//! crossflow), C_A is even, and all three are 2π-periodic, so the table holds on −180°…180°.
//!
//! The numbers and where they come from:
//! - R = 2.7 m, l = 50.5 m: the Ariane 5 presets (`rocket.radius_m`, `rocket.height_m`);
//!   fineness ratio l/d = 9.35, A_p/S = 2l/(πR) = 11.9.
//! - C_Nα = 0.0955 /rad and a = −1.5 m: the presets' `rocket.lift_slope_per_rad` and
//!   `rocket.cp_cm_offset_m`, the built-in model's convention (C_Mα = a C_Lα / l). Slender-body
//!   theory would give 2 /rad for a pointed nose, but its force sits on the nose, ahead of the
//!   centre of mass, and would make the body statically unstable where the preset is stable;
//!   with the preset's slope and centre of pressure the table has the built-in C_Mα exactly,
//!   so the small-angle motion is the built-in one and only the broadside forces differ.
//! - c = 0: the presets describe a uniform cylinder (the inertia alternative they quote,
//!   m(R²/4 + l²/12), is about its middle), so the centre of mass is at mid-length, which is
//!   the planform centroid: the crossflow force has no arm.
//! - η = 0.65: crossflow proportionality factor of a finite cylinder, read at l/d ≈ 9.35 from
//!   the η-versus-fineness-ratio curve of Jorgensen, NASA TR R-474 (1977) (after Allen &
//!   Perkins and Hoerner; 0.65–0.68 there, 1 for an infinite cylinder).
//! - C_dc = 1.2: drag of a circular cylinder in subcritical crossflow (Hoerner, Fluid-Dynamic
//!   Drag, 1965). A full-scale stage at 150 m/s has a crossflow Reynolds number near 5×10⁷,
//!   where the cylinder is supercritical (C_dc ≈ 0.35–0.7): 1.2 is the upper bound.
//! - C_A0 = 0.05: the presets' `rocket.friction_drag`, so C_D(0) is the built-in C_D0.
//!
//! Then C_D(90°) = η C_dc · 2Rl/S = 9.29, against 0.05 + 2π/(4 + π) = 0.93 built in.
#![allow(dead_code)]

use std::f64::consts::PI;

/// Radius R, m.
pub const RADIUS_M: f64 = 2.7;
/// Length l, m.
pub const LENGTH_M: f64 = 50.5;
/// Potential normal-force slope C_Nα, 1/rad.
pub const NORMAL_SLOPE_PER_RAD: f64 = 0.0955;
/// Centre of pressure of the potential force ahead of the centre of mass, a, m.
pub const CP_CM_OFFSET_M: f64 = -1.5;
/// Planform centroid ahead of the centre of mass, c, m.
pub const CENTROID_CM_OFFSET_M: f64 = 0.0;
/// Crossflow proportionality factor η.
pub const ETA: f64 = 0.65;
/// Crossflow drag coefficient of the circular section, C_dc.
pub const CROSSFLOW_DRAG: f64 = 1.2;
/// Axial force coefficient at α = 0, C_A0.
pub const AXIAL_DRAG: f64 = 0.05;

/// Reference area S = πR², m².
pub fn reference_area() -> f64 {
    PI * RADIUS_M * RADIUS_M
}

/// Planform area A_p = 2Rl, m².
pub fn planform_area() -> f64 {
    2.0 * RADIUS_M * LENGTH_M
}

/// η C_dc A_p / S: the crossflow normal force, hence C_D, at α = 90°.
pub fn broadside_drag() -> f64 {
    ETA * CROSSFLOW_DRAG * planform_area() / reference_area()
}

/// (C_N, C_A, C_M) at `deg` degrees, with sin and cos exact at multiples of 90°.
pub fn coefficients(deg: i32) -> (f64, f64, f64) {
    let (s, c) = match deg.rem_euclid(360) {
        0 => (0.0, 1.0),
        90 => (1.0, 0.0),
        180 => (0.0, -1.0),
        270 => (-1.0, 0.0),
        _ => f64::from(deg).to_radians().sin_cos(),
    };
    let potential = NORMAL_SLOPE_PER_RAD * s * c;
    let crossflow = broadside_drag() * s * s.abs();
    let cn = potential + crossflow;
    let ca = AXIAL_DRAG * c;
    let cm = (CP_CM_OFFSET_M * potential + CENTROID_CM_OFFSET_M * crossflow) / LENGTH_M;
    (cn, ca, cm)
}
