//! The seven-layer density as a cubic Hermite table in geopotential altitude: the equations of
//! motion ask for the density at every right-hand-side evaluation, and the layers' power law
//! (`powf`) was a quarter of a dispersion run's time. Knots every 50 m include every layer
//! base (all multiples of 50 m), so each interval lies in one layer, where ρ(h) is smooth;
//! with the exact value and slope at both ends the table is within 2e-11 of the formula
//! (`atmosphere::tests`), far inside any solver tolerance.

/// Knot spacing in geopotential altitude, m.
const SPACING: f64 = 50.0;

/// Coefficients of ρ on one interval, as a cubic in u = (h − knot)/SPACING ∈ [0, 1].
pub(super) struct Table {
    cubics: Vec<[f64; 4]>,
}

impl Table {
    /// `density_and_slope(h_knot, h_mid)` gives ρ and dρ/dh at geopotential altitude `h_knot`
    /// from the formula of the layer that holds `h_mid`, so a kink at a layer base stays one.
    pub(super) fn new(top_h: f64, density_and_slope: impl Fn(f64, f64) -> (f64, f64)) -> Self {
        let intervals = (top_h / SPACING).ceil() as usize;
        let cubics = (0..intervals)
            .map(|i| {
                let (h0, h1) = (i as f64 * SPACING, (i + 1) as f64 * SPACING);
                let mid = 0.5 * (h0 + h1);
                let (r0, s0) = density_and_slope(h0, mid);
                let (r1, s1) = density_and_slope(h1, mid);
                let (d0, d1) = (s0 * SPACING, s1 * SPACING);
                [
                    r0,
                    d0,
                    3.0 * (r1 - r0) - 2.0 * d0 - d1,
                    2.0 * (r0 - r1) + d0 + d1,
                ]
            })
            .collect();
        Self { cubics }
    }

    /// ρ at geopotential altitude `h`, 0 ≤ h ≤ the `top_h` the table was built to.
    #[inline]
    pub(super) fn density(&self, h: f64) -> f64 {
        let x = h * (1.0 / SPACING);
        // 0 ≤ x ≤ the number of intervals, so u32 holds it (and converts in fewer
        // instructions than usize, which x86 has no conversion for).
        let i = (x as u32 as usize).min(self.cubics.len() - 1);
        let u = x - i as f64;
        let [c0, c1, c2, c3] = self.cubics[i];
        ((c3 * u + c2) * u + c1) * u + c0
    }
}
