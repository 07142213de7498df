//! Air density: the U.S. Standard Atmosphere 1976 and a constant density (docs/model.md, "Atmosphere").

use serde::{Deserialize, Serialize};

/// Sea-level gravity of the 1976 standard, also used for the free-fall frame (docs/model.md, "Inputs").
pub const G0: f64 = 9.80665;
/// Highest altitude a preset may start at, and the top of the 1976 table.
pub const MAX_ALTITUDE_M: f64 = 1_000_000.0;

/// Universal gas constant as the 1976 standard defines it, J/(mol·K).
const R_STAR: f64 = 8.31432;
/// Mean molar mass of sea-level air, kg/mol.
const M0: f64 = 0.0289644;
/// Effective Earth radius for geopotential altitude, m.
const R0: f64 = 6_356_766.0;
const T0: f64 = 288.15;
const P0: f64 = 101_325.0;
/// ρ₀ = p₀M₀/(R*T₀) = 1.2250 kg/m³.
const SEA_LEVEL_DENSITY: f64 = P0 * M0 / (R_STAR * T0);
/// Geometric altitude of the top of the seventh layer (84.852 km geopotential).
const LAYERS_TOP_M: f64 = 86_000.0;

/// Base geopotential altitude (m) and lapse rate (K/m) of the seven layers below 86 km.
const LAYERS: [(f64, f64); 7] = [
    (0.0, -0.0065),
    (11_000.0, 0.0),
    (20_000.0, 0.0010),
    (32_000.0, 0.0028),
    (47_000.0, 0.0),
    (51_000.0, -0.0028),
    (71_000.0, -0.0020),
];

use super::ussa76_lower::Table;
/// Density from 86 km to 1000 km: the 1976 standard's published values at its knots, and its
/// own equations' shape between them, sampled every 0.5 km below 150 km so that linear
/// interpolation in ln ρ stays within 0.1 % (see `tools/ussa76_upper.py`, which regenerates it).
use super::ussa76_upper::UPPER_TABLE;

/// Temperature and pressure at the base of each layer, computed once from the lapse rates.
#[derive(Debug, Clone, Copy)]
struct LayerBase {
    h: f64,
    lapse: f64,
    t: f64,
    p: f64,
}

fn bases() -> &'static [LayerBase; 7] {
    static BASES: std::sync::OnceLock<[LayerBase; 7]> = std::sync::OnceLock::new();
    BASES.get_or_init(|| {
        let mut b = LAYERS.map(|(h, lapse)| LayerBase {
            h,
            lapse,
            t: T0,
            p: P0,
        });
        for i in 1..7 {
            let prev = b[i - 1];
            b[i].t = prev.t + prev.lapse * (b[i].h - prev.h);
            b[i].p = pressure_in_layer(&prev, b[i].h);
        }
        b
    })
}

fn pressure_in_layer(base: &LayerBase, h: f64) -> f64 {
    let dh = h - base.h;
    if base.lapse == 0.0 {
        base.p * (-G0 * M0 * dh / (R_STAR * base.t)).exp()
    } else {
        let t = base.t + base.lapse * dh;
        base.p * (base.t / t).powf(G0 * M0 / (R_STAR * base.lapse))
    }
}

#[inline]
fn geopotential(z: f64) -> f64 {
    R0 * z / (R0 + z)
}

/// The layer that holds geopotential altitude `h`.
fn layer_of(h: f64) -> &'static LayerBase {
    let b = bases();
    &b[b.iter().rposition(|l| h >= l.h).unwrap_or(0)]
}

/// Temperature (K) and pressure (Pa) at geopotential altitude `h` from the formula of `base`.
fn in_layer(base: &LayerBase, h: f64) -> (f64, f64) {
    (
        base.t + base.lapse * (h - base.h),
        pressure_in_layer(base, h),
    )
}

/// Temperature (K) and pressure (Pa) of the seven-layer model at geometric altitude `z` (m),
/// for 0 ≤ z ≤ 86 km.
fn layered(z: f64) -> (f64, f64) {
    let h = geopotential(z);
    in_layer(layer_of(h), h)
}

#[inline]
fn lower_table() -> &'static Table {
    static TABLE: std::sync::OnceLock<Table> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        Table::new(geopotential(LAYERS_TOP_M), |h, h_mid| {
            let base = layer_of(h_mid);
            let (t, p) = in_layer(base, h);
            let rho = p * M0 / (R_STAR * t);
            // d ln p/dh = −g₀M₀/(R*T) and d ln T/dh = L/T.
            (rho, -rho * (G0 * M0 / R_STAR + base.lapse) / t)
        })
    })
}

#[cold]
fn upper_density(z_km: f64) -> f64 {
    let i = UPPER_TABLE
        .windows(2)
        .position(|w| z_km <= w[1].0)
        .unwrap_or(UPPER_TABLE.len() - 2);
    let (z1, r1) = UPPER_TABLE[i];
    let (z2, r2) = UPPER_TABLE[i + 1];
    // Past 1000 km the last segment's scale height continues, so the density stays positive.
    let f = (z_km - z1) / (z2 - z1);
    (r1.ln() + f * (r2.ln() - r1.ln())).exp()
}

/// Density of the 1976 standard at geometric altitude `z` (m). Below 0 m it is the sea-level
/// density (docs/model.md, "Atmosphere": runs may continue past ground contact).
#[inline]
pub fn ussa76_density(z: f64) -> f64 {
    if z <= 0.0 {
        // Runs past ground contact spend most of their time here: skip the power law.
        SEA_LEVEL_DENSITY
    } else if z <= LAYERS_TOP_M {
        lower_table().density(geopotential(z))
    } else {
        upper_density(z / 1000.0)
    }
}

/// Temperature (K) and pressure (Pa) where the 1976 standard's seven layers define them
/// (0 to 86 km); `None` above.
pub fn ussa76_temperature_pressure(z: f64) -> Option<(f64, f64)> {
    (z <= LAYERS_TOP_M).then(|| layered(z.max(0.0)))
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum AtmosphereKind {
    #[default]
    Ussa76,
    Constant,
}

/// The first layer's formula continued below 0 m, where the air grows denser as it warms:
/// smooth through Z = 0, unlike the sea-level density of [`ussa76_density`] there.
#[cold]
fn first_layer_continued(z: f64) -> f64 {
    let (t, p) = in_layer(&bases()[0], geopotential(z));
    p * M0 / (R_STAR * t)
}

/// An atmosphere ready to evaluate: what the equations of motion call.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Atmosphere {
    /// The 1976 standard, with sea-level density below 0 m.
    Ussa76,
    /// The 1976 standard with its first layer continued below 0 m: for runs that stop at
    /// ground contact, which never report a state below it but whose last step's stages
    /// reach there. A kink at Z = 0 would spoil that step's error estimate and cost rejected
    /// steps; no result depends on the air below ground beyond the tolerance.
    Ussa76ContinuedBelowGround,
    Constant {
        density: f64,
    },
}

impl Atmosphere {
    #[inline(always)]
    pub fn density(&self, z: f64) -> f64 {
        match *self {
            Atmosphere::Ussa76 => ussa76_density(z),
            Atmosphere::Ussa76ContinuedBelowGround if z < 0.0 => first_layer_continued(z),
            Atmosphere::Ussa76ContinuedBelowGround => ussa76_density(z),
            Atmosphere::Constant { density } => density,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_continued_first_layer_meets_the_table_at_the_ground_and_rises_below_it() {
        let continued = Atmosphere::Ussa76ContinuedBelowGround;
        let (at_ground, just_below) = (continued.density(0.0), continued.density(-1e-9));
        assert!((just_below - at_ground).abs() / at_ground < 2e-11);
        let mut previous = at_ground;
        for k in 1..=100 {
            let rho = continued.density(-50.0 * k as f64);
            assert!(rho > previous, "{rho} at {} m", -50 * k);
            previous = rho;
        }
        // 1 km down, T = 294.65 K: ρ = ρ₀ (T/T₀)^(g₀M₀/(R*L) − 1).
        let expected =
            SEA_LEVEL_DENSITY * (294.65_f64 / T0).powf(G0 * M0 / (R_STAR * 0.0065) - 1.0);
        let rho = continued.density(-1000.0 * R0 / (R0 + 1000.0));
        assert!(
            (rho - expected).abs() / expected < 1e-12,
            "{rho} against {expected}"
        );
        assert_eq!(
            continued.density(1234.5),
            Atmosphere::Ussa76.density(1234.5)
        );
    }

    /// The table against the layers' formula every 1.7 m (so off the knots) from 0 to 86 km,
    /// through every layer base. A cubic Hermite interpolant errs by at most
    /// (spacing)⁴/384 · max|ρ⁗|, and ρ⁗ ≈ ρ/H⁴ with a scale height H ≥ 5.4 km: 1.9e-11.
    #[test]
    fn lower_table_is_the_layer_formula_to_2e_11() {
        let mut worst: f64 = 0.0;
        for k in 0..=(LAYERS_TOP_M / 1.7) as usize {
            let z = k as f64 * 1.7;
            let (t, p) = layered(z);
            let exact = p * M0 / (R_STAR * t);
            worst = worst.max((ussa76_density(z) - exact).abs() / exact);
        }
        assert!(worst < 2e-11, "worst relative error {worst:e}");
    }
}
