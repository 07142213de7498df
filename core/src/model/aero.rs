//! Aerodynamic coefficients as functions of the angle of attack (docs/model.md, "Aerodynamic coefficients").

use super::sin_cos::sin_cos;
use super::table::Table;
use crate::solver::sign;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::sync::Arc;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum AeroKind {
    /// Valid over the whole circle of angles of attack; π-periodic.
    #[default]
    FullCircle,
    /// Linear lift and moment, friction drag only: for validation against docs/model.md, "Small-angle analysis".
    SmallAngle,
    /// A user table (`aero.table`), interpolated periodically (docs/model.md, "Coefficient tables").
    Table,
}

/// Lift, moment and drag coefficients at one angle of attack.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    pub lift: f64,
    pub moment: f64,
    pub drag: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Aero {
    pub kind: AeroKind,
    /// The data of `AeroKind::Table`; its slopes at 0 are then `lift_slope`, `moment_slope`.
    pub table: Option<Arc<Table>>,
    /// C_Lα, 1/rad.
    pub lift_slope: f64,
    /// C_Mα = a·C_Lα/l, 1/rad.
    pub moment_slope: f64,
    /// C_D0.
    pub friction_drag: f64,
    /// K of the parabolic polar.
    pub induced_drag_factor: f64,
}

impl Aero {
    #[inline(always)]
    pub fn at(&self, alpha: f64) -> Coefficients {
        match self.kind {
            AeroKind::FullCircle => {
                let (s, c) = sin_cos(alpha);
                self.full_circle(s, c, s.abs())
            }
            AeroKind::SmallAngle => self.small_angle(alpha),
            AeroKind::Table => self.tabulated(alpha),
        }
    }

    #[inline]
    fn tabulated(&self, alpha: f64) -> Coefficients {
        match &self.table {
            Some(t) => t.at(alpha),
            // Validation refuses a table model without its data; no force rather than a panic.
            None => Coefficients {
                lift: 0.0,
                moment: 0.0,
                drag: 0.0,
            },
        }
    }

    /// The coefficients with |sin α| taken as `sin_sign`·sin α, where `sin_sign` is the sign
    /// of sin α on the current stretch: equal to [`Aero::at`] there, and continued smoothly
    /// past α = 0° or 180°, where the wake drag has a kink that the solver meets as an event.
    #[inline(always)]
    pub fn at_on_branch(&self, alpha: f64, sin_sign: f64) -> Coefficients {
        match self.kind {
            AeroKind::FullCircle => {
                let (s, c) = sin_cos(alpha);
                self.full_circle(s, c, sin_sign * s)
            }
            AeroKind::SmallAngle => self.small_angle(alpha),
            // The interpolant is smooth between its knots: no branch to follow.
            AeroKind::Table => self.tabulated(alpha),
        }
    }

    #[inline]
    fn full_circle(&self, s: f64, c: f64, abs_s: f64) -> Coefficients {
        let half_sin_2a = s * c;
        let lift = self.lift_slope * half_sin_2a;
        // Friction, induced (parabolic polar) and Rayleigh's flat-plate wake drag.
        let drag = self.friction_drag
            + self.induced_drag_factor * lift * lift
            + 2.0 * PI * abs_s / (4.0 + PI * abs_s);
        Coefficients {
            lift,
            moment: self.moment_slope * half_sin_2a,
            drag,
        }
    }

    fn small_angle(&self, alpha: f64) -> Coefficients {
        Coefficients {
            lift: self.lift_slope * alpha,
            moment: self.moment_slope * alpha,
            drag: self.friction_drag,
        }
    }

    /// C_M / C_Mα for the formulas, C_M itself for a table: its zeros are those of C_M,
    /// and `shape_sign()` · its sign is the sign of C_M.
    #[inline]
    pub fn moment_shape(&self, alpha: f64) -> f64 {
        match self.kind {
            AeroKind::FullCircle => {
                let (s, c) = sin_cos(alpha);
                s * c
            }
            AeroKind::SmallAngle => alpha,
            AeroKind::Table => self.tabulated(alpha).moment,
        }
    }

    /// sign(C_M) / sign(`moment_shape`).
    pub fn shape_sign(&self) -> f64 {
        match self.kind {
            AeroKind::Table => 1.0,
            _ => sign(self.moment_slope),
        }
    }

    /// dC_M/dα, whose sign gives the sign C_M takes just after one of its zeros.
    pub fn moment_derivative(&self, alpha: f64) -> f64 {
        match self.kind {
            AeroKind::FullCircle => self.moment_slope * (2.0 * alpha).cos(),
            AeroKind::SmallAngle => self.moment_slope,
            AeroKind::Table => self
                .table
                .as_ref()
                .map_or(0.0, |t| t.moment_derivative(alpha)),
        }
    }
}

/// sign(sin α) just after the start: that of sin α, or where sin α = 0 the sign it takes as
/// α moves (+1 at rest, where either branch gives the same drag).
pub fn initial_sin_sign(alpha: f64, alpha_rate: f64) -> f64 {
    let (s, c) = sin_cos(alpha);
    match sign(s) {
        0.0 => match sign(c * alpha_rate) {
            0.0 => 1.0,
            k => k,
        },
        k => k,
    }
}

/// sign(sin α) after a zero of C_M ∝ sin α cos α: it flips where sin α is the factor that
/// vanished.
pub fn sin_sign_after_moment_zero(alpha: f64, sin_sign: f64) -> f64 {
    let (s, c) = sin_cos(alpha);
    if s.abs() < c.abs() {
        -sin_sign
    } else {
        sin_sign
    }
}
