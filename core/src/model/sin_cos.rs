//! sin x and cos x together, from a table of the 1024 angles kπ/512 and short series about the
//! nearest one (docs/model.md, "Numerics"): about a third of `libm::sincos`'s instructions, and
//! no state, so every caller (the right-hand side, events, samples) can use it.

use std::f64::consts::PI;

const STEPS: usize = 1024;
/// π/512 with its low 22 bits cleared, so that k·STEP_HI is exact for |k| < 2²².
const STEP_HI: f64 = f64::from_bits((PI / 512.0).to_bits() & !0x3f_ffff);
/// π − `PI`, the part of π that `PI` rounds away.
const PI_TAIL: f64 = 1.224_646_799_147_353_2e-16;
/// The rest of π/512: STEP_HI + STEP_LO is π/512 to about 2⁻⁸⁵ of itself.
const STEP_LO: f64 = (PI / 512.0 - STEP_HI) + PI_TAIL / 512.0;
const INV_STEP: f64 = 512.0 / PI;
/// Adding 1.5·2⁵² rounds to an integer and leaves it in the low bits of the mantissa.
const ROUNDER: f64 = 6_755_399_441_055_744.0;
/// libm beyond: inside the 2²² steps (about 25 700 rad) where k·STEP_HI is exact.
const REACH: f64 = 12_800.0;

/// sin and cos of kπ/512 for k = 0..1024, each within an ulp: libm's at k·STEP_HI, moved on
/// by k·STEP_LO to first order (written by `build.rs`; sin π/4 is one of them).
#[allow(clippy::approx_constant)]
static TABLE: [(f64, f64); STEPS] = include!(concat!(env!("OUT_DIR"), "/sin_cos_table.rs"));

/// (sin x, cos x), within 2⁻⁵² of libm's (absolute) for |x| < 12 800 rad; libm's own beyond
/// and for NaN or infinities.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() >= REACH {
        return libm::sincos(x);
    }
    let shifted = x * INV_STEP + ROUNDER;
    let k = shifted - ROUNDER;
    let (s, c) = TABLE[shifted.to_bits() as usize & (STEPS - 1)];
    // |d| ≤ π/1024: the first omitted terms, d⁷/7! and d⁶/6!, are below 2⁻⁵⁹.
    let d = (x - k * STEP_HI) - k * STEP_LO;
    let d2 = d * d;
    let sin_d = d + d * d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0));
    let cos_d_minus_1 = d2 * (-0.5 + d2 * (1.0 / 24.0));
    (
        s + (s * cos_d_minus_1 + c * sin_d),
        c + (c * cos_d_minus_1 - s * sin_d),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn worst_difference(xs: impl Iterator<Item = f64>) -> f64 {
        xs.map(|x| {
            let ((s, c), (s0, c0)) = (sin_cos(x), libm::sincos(x));
            (s - s0).abs().max((c - c0).abs())
        })
        .fold(0.0, f64::max)
    }

    #[test]
    fn the_built_table_is_libm_moved_on_by_the_split_of_pi_over_512() {
        for (k, &entry) in TABLE.iter().enumerate() {
            let (hi, lo) = (k as f64 * STEP_HI, k as f64 * STEP_LO);
            let (s, c) = libm::sincos(hi);
            assert_eq!(entry, (s + c * lo, c - s * lo), "k = {k}");
        }
        assert_eq!(STEP_HI.to_bits() & 0x3f_ffff, 0);
        assert!((STEP_HI + STEP_LO - PI / 512.0).abs() <= f64::EPSILON * STEP_LO.abs());
    }

    #[test]
    fn matches_libm_within_an_ulp_of_one_over_its_reach() {
        let across = (-200_000..=200_000).map(|k| k as f64 * (REACH / 200_000.0) * 0.999_999_7);
        let worst = worst_difference(across);
        assert!(worst <= f64::EPSILON, "worst absolute difference {worst:e}");
    }

    #[test]
    fn matches_libm_beside_the_table_angles_and_halfway_between() {
        let around = (0..4 * STEPS as i64).flat_map(|k| {
            let a = (k - 2 * STEPS as i64) as f64 * PI / 512.0;
            [-PI / 1024.0, -1e-13, 0.0, 1e-13, PI / 1024.0].map(|d| a + d)
        });
        let worst = worst_difference(around);
        assert!(worst <= f64::EPSILON, "worst absolute difference {worst:e}");
    }

    /// Near a zero of sin, its value keeps its relative accuracy: events locate zeros of C_M.
    #[test]
    fn small_angles_keep_their_relative_accuracy() {
        for x in [1e-300, -3e-20, 1e-9, -2.5e-5, 0.003] {
            let (s, c) = sin_cos(x);
            let (s0, c0) = libm::sincos(x);
            assert!(
                (s - s0).abs() <= s0.abs() * f64::EPSILON,
                "sin {x:e}: {s:e} against {s0:e}"
            );
            assert_eq!(c, c0, "cos {x:e}");
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    #[test]
    fn leaves_large_and_non_finite_angles_to_libm() {
        assert_eq!(sin_cos(1e6), libm::sincos(1e6));
        assert_eq!(sin_cos(-REACH), libm::sincos(-REACH));
        assert!(sin_cos(f64::NAN).0.is_nan());
        assert!(sin_cos(f64::INFINITY).1.is_nan());
    }
}
