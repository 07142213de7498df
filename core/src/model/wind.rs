//! Horizontal wind W(Z) along +X (docs/model.md, "planar"): constant, or linear between the
//! rows of a profile and constant beyond its ends.

use super::inputs::WindSettings;

#[derive(Debug, Clone, PartialEq)]
pub enum Wind {
    Constant(f64),
    /// (altitude m, speed m/s), altitudes rising strictly (validation checks it).
    Profile(Vec<[f64; 2]>),
}

impl Wind {
    pub fn new(settings: &WindSettings) -> Self {
        match &settings.profile {
            Some(rows) if !rows.is_empty() => Wind::Profile(rows.clone()),
            _ => Wind::Constant(settings.speed_m_s),
        }
    }

    /// W(Z).
    #[inline]
    pub fn speed(&self, z: f64) -> f64 {
        match self {
            Wind::Constant(w) => *w,
            Wind::Profile(rows) => {
                let k = segment(rows, z);
                match k {
                    Segment::Below => rows[0][1],
                    Segment::Above => rows[rows.len() - 1][1],
                    Segment::Inside(k) => {
                        let ([z0, w0], [z1, w1]) = (rows[k], rows[k + 1]);
                        w0 + (w1 - w0) * (z - z0) / (z1 - z0)
                    }
                }
            }
        }
    }

    /// dW/dZ: at a row, the slope of the segment above it; 0 beyond the ends.
    #[inline]
    pub fn slope(&self, z: f64) -> f64 {
        match self {
            Wind::Constant(_) => 0.0,
            Wind::Profile(rows) => match segment(rows, z) {
                Segment::Inside(k) => {
                    let ([z0, w0], [z1, w1]) = (rows[k], rows[k + 1]);
                    (w1 - w0) / (z1 - z0)
                }
                _ => 0.0,
            },
        }
    }
}

enum Segment {
    Below,
    Inside(usize),
    Above,
}

/// The segment [z_k, z_{k+1}) that holds `z`.
fn segment(rows: &[[f64; 2]], z: f64) -> Segment {
    // One row is a constant: below and above give the same speed.
    if rows.len() < 2 || z < rows[0][0] {
        return Segment::Below;
    }
    // Index of the first row above z.
    let above = rows.partition_point(|r| r[0] <= z);
    if above >= rows.len() {
        Segment::Above
    } else {
        Segment::Inside(above - 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile() -> Wind {
        Wind::Profile(vec![[0.0, 5.0], [10_000.0, 30.0], [20_000.0, 10.0]])
    }

    #[test]
    fn profile_interpolates_and_clamps() {
        let w = profile();
        assert_eq!(w.speed(-100.0), 5.0);
        assert_eq!(w.speed(0.0), 5.0);
        assert_eq!(w.speed(5_000.0), 17.5);
        assert_eq!(w.speed(10_000.0), 30.0);
        assert_eq!(w.speed(15_000.0), 20.0);
        assert_eq!(w.speed(20_000.0), 10.0);
        assert_eq!(w.speed(1e6), 10.0);
    }

    #[test]
    fn slope_is_that_of_the_segment_above_and_zero_beyond_the_ends() {
        let w = profile();
        assert_eq!(w.slope(-1.0), 0.0);
        assert_eq!(w.slope(0.0), 25.0 / 10_000.0);
        assert_eq!(w.slope(10_000.0), -20.0 / 10_000.0);
        assert_eq!(w.slope(20_000.0), 0.0);
        assert_eq!(w.slope(30_000.0), 0.0);
    }

    #[test]
    fn one_row_is_a_constant() {
        let w = Wind::Profile(vec![[1000.0, 7.0]]);
        assert_eq!((w.speed(0.0), w.speed(5000.0)), (7.0, 7.0));
        assert_eq!((w.slope(0.0), w.slope(5000.0)), (0.0, 0.0));
    }
}
