//! The free-fall frame with V as state and drag that always decelerates (docs/model.md, "direct"):
//! state (α, α̇, V, γ, x, z), with pitch damping ρVSl²C_mq α̇/(4I) in the pitch balance.

use super::aero::{initial_sin_sign, sin_sign_after_moment_zero};
use super::body::Body;
use super::formulation::{EventKind, Events, Formulation, Sample, State6, standard_events};
use super::free_fall::FreeFall;
use crate::solver::{EventSpec, OdeSystem};

/// The state component that is this formulation's own: the frame speed V.
const SPEED: usize = 2;

#[derive(Debug, Clone)]
pub struct Direct {
    body: Body,
    frame: FreeFall,
    events: Events<3>,
    /// sign(sin α) on the current stretch (see `Aero::at_on_branch`).
    sin_sign: f64,
    y0: State6,
    /// S l / (2I): α̈ = this · ρ V² C_M.
    moment_per_inertia: f64,
    /// S l² C_mq / (4I): the damping part of α̈ is this · ρ V α̇.
    damping_per_inertia: f64,
    /// S / (2m).
    force_per_mass: f64,
}

impl Direct {
    pub fn new(body: Body, stop_at_ground: bool, initial: [f64; 4]) -> Self {
        let [alpha, alpha_rate, speed, _] = initial;
        Self {
            frame: body.free_fall(),
            events: standard_events(stop_at_ground),
            sin_sign: initial_sin_sign(alpha, alpha_rate),
            y0: FreeFall::initial_state(initial, speed),
            moment_per_inertia: body.q(1.0, 1.0),
            damping_per_inertia: body.damping_per_inertia(),
            force_per_mass: body.force_per_mass(),
            body,
        }
    }

    #[inline]
    fn alpha_acc(&self, rho: f64, speed: f64, moment: f64, alpha_rate: f64) -> f64 {
        rho * speed
            * (self.moment_per_inertia * speed * moment + self.damping_per_inertia * alpha_rate)
    }

    /// α̈ at a sample, from the plain coefficients.
    fn sampled_alpha_acc(&self, t: f64, y: &State6) -> f64 {
        let moment = self.body.aero.at(FreeFall::alpha(y)).moment;
        self.alpha_acc(
            self.density(t, y),
            y[SPEED],
            moment,
            FreeFall::alpha_rate(y),
        )
    }

    #[inline]
    fn density(&self, t: f64, y: &State6) -> f64 {
        self.body.density(self.frame.altitude(t, y))
    }
}

impl OdeSystem<6> for Direct {
    #[inline]
    fn rhs(&self, t: f64, y: &State6) -> State6 {
        let speed = y[SPEED];
        let rho = self.density(t, y);
        let c = self
            .body
            .aero
            .at_on_branch(FreeFall::alpha(y), self.sin_sign);
        let k = self.force_per_mass * rho * speed;
        let (alpha_rate, x_rate, z_rate) = self.frame.kinematics(y, speed);
        State6::from([
            alpha_rate,
            self.alpha_acc(rho, speed, c.moment, alpha_rate),
            -k * speed * c.drag.abs(),
            k * c.lift,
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

    fn switch(&mut self, index: usize, _t: f64, y: &State6, _sign_after: f64) {
        if self.events.kind(index) == Some(EventKind::MomentZero) {
            self.sin_sign = sin_sign_after_moment_zero(FreeFall::alpha(y), self.sin_sign);
        }
    }
}

impl Formulation for Direct {
    fn initial_state(&self) -> State6 {
        self.y0
    }

    fn sample(&self, t: f64, y: &State6) -> Sample {
        self.frame
            .sample(t, y, y[SPEED], self.sampled_alpha_acc(t, y))
    }

    fn attitude_after(&self, t: f64, y: &State6, _previous: Option<&Sample>) -> Sample {
        FreeFall::attitude(t, y, self.sampled_alpha_acc(t, y))
    }

    fn body(&self) -> &Body {
        &self.body
    }

    fn event_kind(&self, index: usize) -> Option<EventKind> {
        self.events.kind(index)
    }
}
