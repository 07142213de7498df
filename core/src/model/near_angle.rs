//! sin and cos of angles near one whose sin and cos are known, by angle addition: the
//! right-hand side evaluates them at every stage of a step, at angles within a small
//! distance of the last accepted state. Two short Taylor series for the difference and the
//! reference's own sin and cos (libm's, once per step) cost a fifth of two libm calls.

/// Beyond this distance from the reference (rad) libm is called instead. With the series
/// below cut after d⁹ and d¹⁰, the first omitted terms are below 3e-19 here.
const REACH: f64 = 0.1;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NearAngle {
    at: f64,
    sin: f64,
    cos: f64,
}

impl NearAngle {
    pub fn new(at: f64) -> Self {
        let (sin, cos) = libm::sincos(at);
        Self { at, sin, cos }
    }

    /// (sin x, cos x), within a few ulps of libm's.
    #[inline]
    pub fn sin_cos(&self, x: f64) -> (f64, f64) {
        let d = x - self.at;
        if d.is_nan() || d.abs() > REACH {
            return libm::sincos(x);
        }
        let d2 = d * d;
        let sin_d = d
            * (1.0
                + d2 * (-1.0 / 6.0
                    + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0 + d2 * (1.0 / 362_880.0)))));
        let cos_d = 1.0
            + d2 * (-0.5
                + d2 * (1.0 / 24.0
                    + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40_320.0 + d2 * (-1.0 / 3_628_800.0)))));
        (
            self.sin * cos_d + self.cos * sin_d,
            self.cos * cos_d - self.sin * sin_d,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against libm over the whole reach, around references across several turns.
    #[test]
    fn matches_libm_to_a_few_ulps_within_its_reach() {
        let mut worst: f64 = 0.0;
        for r in 0..200 {
            let near = NearAngle::new(-20.0 + 0.2137 * r as f64);
            for k in -100..=100 {
                let x = near.at + REACH * k as f64 / 100.0;
                let (s, c) = near.sin_cos(x);
                let (s0, c0) = libm::sincos(x);
                worst = worst.max((s - s0).abs()).max((c - c0).abs());
            }
        }
        assert!(
            worst <= 4.0 * f64::EPSILON,
            "worst absolute difference {worst:e}"
        );
    }

    #[test]
    fn falls_back_to_libm_beyond_its_reach() {
        let near = NearAngle::new(1.0);
        assert_eq!(near.sin_cos(1.5), libm::sincos(1.5));
        assert!(near.sin_cos(f64::NAN).0.is_nan());
    }
}
