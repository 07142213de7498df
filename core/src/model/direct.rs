//! The free-fall frame with V as state and drag that always decelerates (docs/model.md, "direct"):
//! state (α, α̇, V, γ, x, z).

use super::aero::{initial_sin_sign, sin_sign_after_moment_zero};
use super::body::Body;
use super::formulation::{
    EVENT_MOMENT_ZERO, Formulation, Sample, State6, frame_event, frame_sample, standard_events,
};
use crate::solver::{EventSpec, OdeSystem};

#[derive(Debug, Clone)]
pub struct Direct {
    body: Body,
    events: [EventSpec; 3],
    /// sign(sin α) on the current stretch (see `Aero::at_on_branch`).
    sin_sign: f64,
    y0: State6,
    /// S l / (2I): α̈ = this · ρ V² C_M.
    moment_per_inertia: f64,
    /// S / (2m).
    force_per_mass: f64,
}

impl Direct {
    pub fn new(body: Body, stop_at_ground: bool, initial: [f64; 4]) -> Self {
        let [alpha, alpha_rate, speed, gamma] = initial;
        Self {
            events: standard_events(stop_at_ground),
            sin_sign: initial_sin_sign(alpha, alpha_rate),
            y0: State6::from([alpha, alpha_rate, speed, gamma, 0.0, 0.0]),
            moment_per_inertia: body.q(1.0, 1.0),
            force_per_mass: body.force_per_mass(),
            body,
        }
    }

    #[inline]
    fn alpha_acc(&self, rho: f64, speed: f64, moment: f64) -> f64 {
        self.moment_per_inertia * rho * speed * speed * moment
    }
}

impl OdeSystem<6> for Direct {
    #[inline]
    fn rhs(&self, t: f64, y: &State6) -> State6 {
        let (alpha, alpha_rate, speed, gamma) = (y[0], y[1], y[2], y[3]);
        let rho = self.body.density(t, y[5]);
        let c = self.body.aero.at_on_branch(alpha, self.sin_sign);
        let k = self.force_per_mass * rho * speed;
        let (sg, cg) = gamma.sin_cos();
        State6::from([
            alpha_rate,
            self.alpha_acc(rho, speed, c.moment),
            -k * speed * c.drag.abs(),
            k * c.lift,
            speed * cg,
            speed * sg,
        ])
    }

    fn events(&self) -> &[EventSpec] {
        &self.events
    }

    fn event(&self, index: usize, t: f64, y: &State6) -> f64 {
        frame_event(&self.body, index, t, y)
    }

    fn switch(&mut self, index: usize, _t: f64, y: &State6, _sign_after: f64) {
        if index == EVENT_MOMENT_ZERO {
            self.sin_sign = sin_sign_after_moment_zero(y[0], self.sin_sign);
        }
    }
}

impl Formulation for Direct {
    fn initial_state(&self) -> State6 {
        self.y0
    }

    fn sample(&self, t: f64, y: &State6) -> Sample {
        let rho = self.body.density(t, y[5]);
        let acc = self.alpha_acc(rho, y[2], self.body.aero.at(y[0]).moment);
        frame_sample(&self.body, t, y, y[2], acc)
    }

    fn body(&self) -> &Body {
        &self.body
    }
}
