//! The rigid body in a vertical plane over a flat Earth, gravity in the force balance, with
//! wind and pitch damping (docs/model.md, "planar"): state (θ, θ̇, u, w, X, Z), the attitude,
//! its rate, the world velocity and the world position.

use super::aero::{Coefficients, initial_sin_sign, sin_sign_after_moment_zero};
use super::atmosphere::G0;
use super::body::Body;
use super::formulation::{EventKind, Events, Formulation, Sample, State6, standard_events};
use super::sin_cos::sin_cos;
use super::wind::Wind;
use crate::solver::{EventSpec, OdeSystem};
use std::f64::consts::{PI, TAU};

const THETA: usize = 0;
const THETA_RATE: usize = 1;
const U: usize = 2;
const W: usize = 3;
const X: usize = 4;
const Z: usize = 5;

#[derive(Debug, Clone)]
pub struct Planar {
    body: Body,
    wind: Wind,
    /// g; a parameter only so that a test can turn it off (docs/model.md, "planar", checks).
    gravity: f64,
    events: Events<3>,
    /// sign(sin α) on the current stretch (see `Aero::at_on_branch`).
    sin_sign: f64,
    /// γ at the end of the last accepted step: the right-hand side takes atan2's branch
    /// within π of it, so that α is continuous for coefficients that are not periodic.
    gamma_ref: f64,
    /// γ₀ as given: the time series is unwrapped from it.
    gamma0: f64,
    y0: State6,
    /// S l / (2I).
    moment_per_inertia: f64,
    /// S l² C_mq / (4I).
    damping_per_inertia: f64,
    /// S / (2m).
    force_per_mass: f64,
}

/// What the right-hand side works out on the way, which the samples and events also need.
struct Local {
    /// Air-relative velocity.
    vx: f64,
    vz: f64,
    speed: f64,
    gamma: f64,
    alpha: f64,
    rho: f64,
    coefficients: Coefficients,
}

/// `a` moved by whole turns to within π of `reference`.
fn nearest_branch(a: f64, reference: f64) -> f64 {
    a - TAU * ((a - reference + PI) / TAU).floor()
}

impl Planar {
    /// `initial` is (α₀, α̇₀, V₀, γ₀), with V₀ and γ₀ air-relative as in every formulation.
    pub fn new(body: Body, wind: Wind, stop_at_ground: bool, initial: [f64; 4]) -> Self {
        Self::with_gravity(body, wind, stop_at_ground, initial, G0)
    }

    /// [`Planar::new`] with another g: a test hook (g → 0 compares with `direct`), not an input.
    #[doc(hidden)]
    pub fn with_gravity(
        body: Body,
        wind: Wind,
        stop_at_ground: bool,
        initial: [f64; 4],
        gravity: f64,
    ) -> Self {
        let [alpha, alpha_rate, speed, gamma] = initial;
        let (sg, cg) = sin_cos(gamma);
        let z0 = body.z0;
        let u0 = speed * cg + wind.speed(z0);
        let y = State6::from([alpha + gamma, 0.0, u0, speed * sg, body.x0, z0]);
        let mut planar = Self {
            events: standard_events(stop_at_ground),
            sin_sign: initial_sin_sign(alpha, alpha_rate),
            gamma_ref: gamma,
            gamma0: gamma,
            y0: y,
            moment_per_inertia: body.q(1.0, 1.0),
            damping_per_inertia: body.damping_per_inertia(),
            force_per_mass: body.force_per_mass(),
            body,
            wind,
            gravity,
        };
        // θ̇₀ = α̇₀ + γ̇(0), so that `initial.alpha_rate_deg_s` is the rate of α here too; γ̇
        // does not depend on θ̇.
        let gamma_rate = planar.gamma_rate(&y, &planar.local(&y));
        planar.y0[THETA_RATE] = alpha_rate + gamma_rate;
        planar
    }

    /// The local quantities with atan2's branch taken within π of `gamma_ref`, and the drag's
    /// branch the integration is on (for the right-hand side and events) or, with `on_branch`
    /// false, the plain coefficients (for samples).
    #[inline]
    fn local_near(&self, y: &State6, gamma_ref: f64, on_branch: bool) -> Local {
        let (vx, vz, gamma) = self.air_velocity(y, gamma_ref);
        let alpha = y[THETA] - gamma;
        Local {
            vx,
            vz,
            speed: vx.hypot(vz),
            gamma,
            alpha,
            rho: self.body.density(y[Z]),
            coefficients: if on_branch {
                self.body.aero.at_on_branch(alpha, self.sin_sign)
            } else {
                self.body.aero.at(alpha)
            },
        }
    }

    /// The air-relative velocity (v_x, v_z) and its γ, within π of `gamma_ref`.
    #[inline]
    fn air_velocity(&self, y: &State6, gamma_ref: f64) -> (f64, f64, f64) {
        let vx = y[U] - self.wind.speed(y[Z]);
        let vz = y[W];
        (vx, vz, nearest_branch(vz.atan2(vx), gamma_ref))
    }

    #[inline]
    fn local(&self, y: &State6) -> Local {
        self.local_near(y, self.gamma_ref, true)
    }

    /// World acceleration (u̇, ẇ): drag against the air-relative velocity, lift across it,
    /// and weight.
    #[inline]
    fn acceleration(&self, l: &Local) -> (f64, f64) {
        let c = &l.coefficients;
        // ½ρV²S C / m along a unit vector = (S/2m) ρ V C times the velocity's components.
        let k = self.force_per_mass * l.rho * l.speed;
        let drag = c.drag.abs();
        (
            k * (-drag * l.vx - c.lift * l.vz),
            k * (-drag * l.vz + c.lift * l.vx) - self.gravity,
        )
    }

    /// θ̈ = ½ρV²Sl C_M / I + ¼ρVSl² C_mq θ̇ / I.
    #[inline]
    fn pitch_acc(&self, y: &State6, l: &Local) -> f64 {
        l.rho
            * l.speed
            * (self.moment_per_inertia * l.speed * l.coefficients.moment
                + self.damping_per_inertia * y[THETA_RATE])
    }

    /// γ̇ = (v_x v̇_z − v_z v̇_x)/V² with v̇ = (u̇ − W′(Z) w, ẇ); 0 where V = 0.
    fn gamma_rate(&self, y: &State6, l: &Local) -> f64 {
        let v2 = l.speed * l.speed;
        if v2 == 0.0 {
            return 0.0;
        }
        let (ax, az) = self.acceleration(l);
        let vx_rate = ax - self.wind.slope(y[Z]) * y[W];
        (l.vx * az - l.vz * vx_rate) / v2
    }
}

impl OdeSystem<6> for Planar {
    #[inline]
    fn rhs(&self, _t: f64, y: &State6) -> State6 {
        let l = self.local(y);
        let (ax, az) = self.acceleration(&l);
        State6::from([y[THETA_RATE], self.pitch_acc(y, &l), ax, az, y[U], y[W]])
    }

    fn events(&self) -> &[EventSpec] {
        &self.events.specs
    }

    fn event(&self, index: usize, _t: f64, y: &State6) -> f64 {
        match self.events.kind(index) {
            Some(EventKind::MomentZero) => self.body.aero.moment_shape(self.local(y).alpha),
            Some(EventKind::Ground) => y[Z],
            Some(EventKind::TurningPoint) => {
                let l = self.local(y);
                y[THETA_RATE] - self.gamma_rate(y, &l)
            }
            None => 1.0,
        }
    }

    fn switch(&mut self, index: usize, _t: f64, y: &State6, _sign_after: f64) {
        if self.events.kind(index) == Some(EventKind::MomentZero) {
            self.sin_sign = sin_sign_after_moment_zero(self.local(y).alpha, self.sin_sign);
        }
    }

    fn accepted(&mut self, _t: f64, y: &State6) {
        self.gamma_ref = self.air_velocity(y, self.gamma_ref).2;
    }
}

impl Formulation for Planar {
    fn initial_state(&self) -> State6 {
        self.y0
    }

    fn sample(&self, t: f64, y: &State6) -> Sample {
        self.sample_after(t, y, None)
    }

    /// γ continuous from γ₀ (atan2 gives it modulo a turn), and α, α̇ and α̈ on that branch.
    fn sample_after(&self, t: f64, y: &State6, previous: Option<&Sample>) -> Sample {
        let l = self.local_near(y, previous.map_or(self.gamma0, |p| p.gamma), false);
        Sample {
            t,
            alpha: l.alpha,
            alpha_rate: y[THETA_RATE] - self.gamma_rate(y, &l),
            alpha_acc: self.pitch_acc(y, &l),
            frame_speed: l.speed,
            gamma: l.gamma,
            x: y[X],
            altitude: y[Z],
            world_vx: y[U],
            world_vz: y[W],
        }
    }

    fn body(&self) -> &Body {
        &self.body
    }

    fn event_kind(&self, index: usize) -> Option<EventKind> {
        self.events.kind(index)
    }
}

#[cfg(test)]
mod tests {
    use super::nearest_branch;
    use std::f64::consts::PI;

    #[test]
    fn nearest_branch_moves_by_whole_turns() {
        assert!((nearest_branch(-0.9 * PI, 0.9 * PI) - 1.1 * PI).abs() < 1e-12);
        assert!((nearest_branch(0.1, 4.0 * PI) - (4.0 * PI + 0.1)).abs() < 1e-12);
        assert_eq!(nearest_branch(0.3, 0.0), 0.3);
    }
}
