//! Locating an event on the dense output of one step.

/// Narrows a sign change of `g` on `[a, b]` (with `ga = g(a)`, `gb = g(b)` of opposite signs)
/// by the Illinois variant of regula falsi, until the bracket is shorter than `tol`. Returns
/// the bracket's end on the `b` side, so the event function there already has its new sign.
pub fn bracket_root(
    g: impl Fn(f64) -> f64,
    mut a: f64,
    mut ga: f64,
    mut b: f64,
    mut gb: f64,
    tol: f64,
) -> f64 {
    // The side that was kept twice in a row has its value halved (Illinois), which keeps
    // convergence superlinear where plain regula falsi stalls.
    let mut kept = 0i8;
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        let mut c = b - gb * (b - a) / (gb - ga);
        if !(c > a.min(b) && c < a.max(b)) {
            c = 0.5 * (a + b);
        }
        let gc = g(c);
        if gc == 0.0 {
            // `c` is exactly on the root; the new sign begins just after it.
            return c;
        }
        if (gc > 0.0) == (gb > 0.0) {
            b = c;
            gb = gc;
            if kept == -1 {
                ga *= 0.5;
            }
            kept = -1;
        } else {
            a = c;
            ga = gc;
            if kept == 1 {
                gb *= 0.5;
            }
            kept = 1;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_cosine_zero_to_tolerance() {
        let t = bracket_root(f64::cos, 0.0, 1.0, 3.0, 3f64.cos(), 1e-13);
        assert!((t - std::f64::consts::FRAC_PI_2).abs() < 1e-12, "{t}");
        assert!(
            t.cos() < 0.0 || t.cos() == 0.0,
            "the returned end is on the new sign's side"
        );
    }

    #[test]
    fn handles_a_flat_side() {
        // Regula falsi alone stalls on this convex function.
        let g = |x: f64| x.powi(9) - 1e-3;
        let root = 1e-3f64.powf(1.0 / 9.0);
        let t = bracket_root(g, 0.0, g(0.0), 2.0, g(2.0), 1e-14);
        assert!((t - root).abs() < 1e-12);
    }
}
