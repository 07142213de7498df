//! The source's formulation in its regular q-form (docs/model.md, "reduced"): state (α, α̇, q, γ, x, z).

use super::aero::{initial_sin_sign, sin_sign_after_moment_zero};
use super::body::Body;
use super::formulation::{EventKind, Events, Formulation, Sample, State6, standard_events};
use super::free_fall::FreeFall;
use super::inputs::Root;
use crate::solver::{EventSpec, OdeSystem, sign};

/// Divergence thresholds of docs/model.md, "reduced": q a millionfold, "the speed a thousandfold". The
/// two are the same only at constant density: V = √(2Iq/(ρSl)) can also run away while q stays
/// bounded, when the body climbs into thin air, so both are checked.
const Q_GROWTH_LIMIT: f64 = 1e6;
const SPEED_GROWTH_LIMIT: f64 = 1e3;
// `check` relies on it: below the start, the bound on q is the bound on V.
const _: () = assert!(Q_GROWTH_LIMIT == SPEED_GROWTH_LIMIT * SPEED_GROWTH_LIMIT);

/// The state component that is this formulation's own: q = ρ S l V² / (2I).
const Q: usize = 2;

#[derive(Debug, Clone)]
pub struct Reduced {
    body: Body,
    root: f64,
    /// sign(C_M) on the current stretch between two of its zeros.
    moment_sign: f64,
    frame: FreeFall,
    events: Events<3>,
    /// sign(sin α) on the current stretch (see `Aero::at_on_branch`).
    sin_sign: f64,
    y0: State6,
    q0: f64,
    v0: f64,
    /// S I / (m² l): ε per unit density.
    eps_per_rho: f64,
    /// 2I / (S l): V² = this · q / ρ.
    speed2_per_q_over_rho: f64,
    /// S / (2m).
    force_per_mass: f64,
}

impl Reduced {
    pub fn new(body: Body, root: Root, stop_at_ground: bool, initial: [f64; 4]) -> Self {
        let [alpha, alpha_rate, speed, _] = initial;
        let q0 = body.q(body.initial_density(), speed);
        let aero = &body.aero;
        let shape = aero.moment_shape(alpha);
        let moment_sign = if shape != 0.0 {
            aero.shape_sign() * sign(shape)
        } else {
            sign(aero.moment_derivative(alpha) * alpha_rate)
        };
        Self {
            root: root.sign(),
            moment_sign,
            frame: body.free_fall(),
            events: standard_events(stop_at_ground),
            sin_sign: initial_sin_sign(alpha, alpha_rate),
            y0: FreeFall::initial_state(initial, q0),
            q0,
            v0: speed,
            eps_per_rho: body.epsilon(1.0),
            speed2_per_q_over_rho: 1.0 / body.q(1.0, 1.0),
            force_per_mass: body.force_per_mass(),
            body,
        }
    }

    #[inline]
    fn speed(&self, q: f64, rho: f64) -> f64 {
        (self.speed2_per_q_over_rho * q.max(0.0) / rho).sqrt()
    }

    /// α̈ = q C_M(α), as samples give it.
    #[inline]
    fn alpha_acc(&self, y: &State6) -> f64 {
        y[Q] * self.body.aero.at(FreeFall::alpha(y)).moment
    }

    #[inline]
    fn density(&self, t: f64, y: &State6) -> f64 {
        self.body.density(self.frame.altitude(t, y))
    }
}

impl OdeSystem<6> for Reduced {
    #[inline]
    fn rhs(&self, t: f64, y: &State6) -> State6 {
        let q = y[Q];
        let rho = self.density(t, y);
        let c = self
            .body
            .aero
            .at_on_branch(FreeFall::alpha(y), self.sin_sign);
        let speed = self.speed(q, rho);
        // q̇ = s·sign(C_M)·√(2ε)|C_D| q^{3/2}; q·√|q| keeps q = 0 a fixed point if a step
        // overshoots it.
        let q_rate = self.root
            * self.moment_sign
            * (2.0 * self.eps_per_rho * rho * q.abs()).sqrt()
            * c.drag.abs()
            * q;
        let (alpha_rate, x_rate, z_rate) = self.frame.kinematics(y, speed);
        State6::from([
            alpha_rate,
            q * c.moment,
            q_rate,
            self.force_per_mass * rho * speed * c.lift,
            x_rate,
            z_rate,
        ])
    }

    fn events(&self) -> &[EventSpec] {
        &self.events.specs
    }

    fn event(&self, index: usize, t: f64, y: &State6) -> f64 {
        self.frame
            .event(&self.body.aero, self.events.kind(index), t, y)
    }

    fn switch(&mut self, index: usize, _t: f64, y: &State6, sign_after: f64) {
        if self.events.kind(index) == Some(EventKind::MomentZero) {
            self.moment_sign = self.body.aero.shape_sign() * sign_after;
            self.sin_sign = sin_sign_after_moment_zero(FreeFall::alpha(y), self.sin_sign);
        }
    }

    fn check(&self, t: f64, y: &State6) -> Result<(), String> {
        if y[Q] > Q_GROWTH_LIMIT * self.q0 {
            return Err(format!(
                "q grew past {Q_GROWTH_LIMIT:e} times q(0) (the speed a thousandfold); \
                 this root has no bounded solution here"
            ));
        }
        let z = self.frame.altitude(t, y);
        // ρ falls with altitude: below the start ρ ≥ ρ(Z₀), where the bound on q already
        // keeps V within the limit.
        if z <= self.frame.z0 {
            return Ok(());
        }
        let rho = self.body.density(z);
        if self.speed(y[Q], rho) > SPEED_GROWTH_LIMIT * self.v0 {
            let rho0 = self.body.initial_density();
            return Err(format!(
                "the speed V = √(2Iq/(ρSl)) grew past {SPEED_GROWTH_LIMIT:e} times V0 (q changed by a \
                 factor {}, ρ fell by a factor {}); run.model = direct ties V to neither",
                readable_factor(y[Q] / self.q0),
                readable_factor(rho0 / rho)
            ));
        }
        Ok(())
    }
}

impl Formulation for Reduced {
    fn initial_state(&self) -> State6 {
        self.y0
    }

    fn sample(&self, t: f64, y: &State6) -> Sample {
        let rho = self.density(t, y);
        let speed = self.speed(y[Q], rho);
        self.frame.sample(t, y, speed, self.alpha_acc(y))
    }

    fn attitude_after(&self, t: f64, y: &State6, _previous: Option<&Sample>) -> Sample {
        FreeFall::attitude(t, y, self.alpha_acc(y))
    }

    fn body(&self) -> &Body {
        &self.body
    }

    fn event_kind(&self, index: usize) -> Option<EventKind> {
        self.events.kind(index)
    }
}

fn readable_factor(v: f64) -> String {
    if (0.01..1000.0).contains(&v) {
        format!("{v:.2}")
    } else {
        format!("{v:.1e}")
    }
}
