//! The small-angle closed form of docs/model.md, "Small-angle analysis": the regime a body is in before any
//! integration, and the exact α(t) that validates the solvers.

use crate::model::body::Body;
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Regime {
    /// 0 < ε̄ < 8 (or no friction drag with a restoring moment): the short-period oscillation.
    Oscillatory,
    /// ε̄ ≥ 8: two real exponents, no oscillation.
    Monotonic,
    /// ε̄ < 0: statically unstable, diverges from α = 0.
    Divergent,
    /// C_Mα = 0 (|ε̄| = ∞): no moment, fixed attitude or constant rotation.
    Neutral,
}

/// ε̄ and the exponents ν± = [real, imaginary] at the initial state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Analytic {
    pub epsilon_bar: Option<f64>,
    pub nu_plus: Option<[f64; 2]>,
    pub nu_minus: Option<[f64; 2]>,
    pub case: Regime,
}

/// ν± = (1 ± √(1 − 8/ε̄)) / 2 as [real, imaginary] pairs.
fn exponents(epsilon_bar: f64) -> ([f64; 2], [f64; 2]) {
    let disc = 1.0 - 8.0 / epsilon_bar;
    if disc < 0.0 {
        let im = 0.5 * (-disc).sqrt();
        ([0.5, im], [0.5, -im])
    } else {
        let r = 0.5 * disc.sqrt();
        ([0.5 + r, 0.0], [0.5 - r, 0.0])
    }
}

impl Analytic {
    pub fn new(body: &Body, initial_density: f64) -> Self {
        let cm_alpha = body.aero.moment_slope;
        let cd0 = body.aero.friction_drag;
        if cm_alpha == 0.0 {
            return Self {
                epsilon_bar: None,
                nu_plus: Some([1.0, 0.0]),
                nu_minus: Some([0.0, 0.0]),
                case: Regime::Neutral,
            };
        }
        let epsilon_bar = -body.epsilon(initial_density) * cd0 * cd0 / cm_alpha;
        if epsilon_bar == 0.0 {
            // No friction drag: τ₀ is infinite and the oscillation (or divergence) undamped.
            let case = if cm_alpha < 0.0 {
                Regime::Oscillatory
            } else {
                Regime::Divergent
            };
            return Self {
                epsilon_bar: Some(0.0),
                nu_plus: None,
                nu_minus: None,
                case,
            };
        }
        let (nu_plus, nu_minus) = exponents(epsilon_bar);
        let case = if epsilon_bar < 0.0 {
            Regime::Divergent
        } else if epsilon_bar < 8.0 {
            Regime::Oscillatory
        } else {
            Regime::Monotonic
        };
        Self {
            epsilon_bar: Some(epsilon_bar),
            nu_plus: Some(nu_plus),
            nu_minus: Some(nu_minus),
            case,
        }
    }
}

/// The exact α(t) of the Euler equation τ² α″ = K α, τ = t + τ₀, with K = q₀ τ₀² C_Mα = −2/ε̄
/// (small-angle coefficients, constant density, `direct`, C_D0 > 0).
#[derive(Debug, Clone, Copy)]
pub struct EulerSolution {
    tau0: f64,
    form: EulerForm,
}

#[derive(Debug, Clone, Copy)]
enum EulerForm {
    /// α = e^{s/2}(c cos ωs + d sin ωs), s = ln(τ/τ₀).
    Oscillating { omega: f64, c: f64, d: f64 },
    /// α = a e^{ν₊ s} + b e^{ν₋ s}.
    Real {
        nu_plus: f64,
        nu_minus: f64,
        a: f64,
        b: f64,
    },
    /// α = e^{s/2}(c + d s).
    Repeated { c: f64, d: f64 },
}

impl EulerSolution {
    /// For a body with initial q₀ = ρSlV₀²/(2I), mass ratio ε and friction drag C_D0 > 0.
    pub fn new(q0: f64, epsilon: f64, cd0: f64, cm_alpha: f64, alpha0: f64, rate0: f64) -> Self {
        let tau0 = 2.0 / (cd0 * (2.0 * epsilon * q0).sqrt());
        let k = q0 * tau0 * tau0 * cm_alpha;
        let disc = 1.0 + 4.0 * k;
        // dα/ds at s = 0 is τ₀ α̇₀.
        let slope = tau0 * rate0;
        let form = if disc < 0.0 {
            let omega = 0.5 * (-disc).sqrt();
            EulerForm::Oscillating {
                omega,
                c: alpha0,
                d: (slope - 0.5 * alpha0) / omega,
            }
        } else if disc > 0.0 {
            let (nu_plus, nu_minus) = (0.5 * (1.0 + disc.sqrt()), 0.5 * (1.0 - disc.sqrt()));
            let a = (slope - nu_minus * alpha0) / (nu_plus - nu_minus);
            EulerForm::Real {
                nu_plus,
                nu_minus,
                a,
                b: alpha0 - a,
            }
        } else {
            EulerForm::Repeated {
                c: alpha0,
                d: slope - 0.5 * alpha0,
            }
        };
        Self { tau0, form }
    }

    pub fn alpha(&self, t: f64) -> f64 {
        let s = ((t + self.tau0) / self.tau0).ln();
        match self.form {
            EulerForm::Oscillating { omega, c, d } => {
                (0.5 * s).exp() * (c * (omega * s).cos() + d * (omega * s).sin())
            }
            EulerForm::Real {
                nu_plus,
                nu_minus,
                a,
                b,
            } => a * (nu_plus * s).exp() + b * (nu_minus * s).exp(),
            EulerForm::Repeated { c, d } => (0.5 * s).exp() * (c + d * s),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponents_match_the_source_regimes() {
        let (p, m) = exponents(1.9e-6);
        assert_eq!(p[0], 0.5);
        assert!((p[1] - 0.5 * (8.0 / 1.9e-6 - 1.0f64).sqrt()).abs() < 1e-9);
        assert_eq!(m[1], -p[1]);
        let (p, m) = exponents(16.0);
        assert!(p[0] > 0.0 && p[0] < 1.0 && m[0] > 0.0 && m[0] < 1.0);
        let (p, m) = exponents(-1.0);
        assert!(p[0] > 1.0 && m[0] < 0.0);
    }

    #[test]
    fn euler_solution_starts_at_the_initial_state() {
        for (cm, cd0) in [(-1e-3, 0.5), (-1e-7, 2.0), (1e-3, 0.5)] {
            let sol = EulerSolution::new(4.0, 1e-4, cd0, cm, 0.1, 0.02);
            assert!((sol.alpha(0.0) - 0.1).abs() < 1e-12);
            let h = 1e-6;
            let rate = (sol.alpha(h) - sol.alpha(-h)) / (2.0 * h);
            assert!((rate - 0.02).abs() < 1e-6, "{rate}");
        }
    }
}
