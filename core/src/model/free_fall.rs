//! The free-fall frame that `reduced` and `direct` share (docs/model.md, "Equations of
//! motion"): X = X₀ + x, Z = Z₀ − ½gt² + z, with the frame velocity (ẋ, ż) = V(cos γ, sin γ),
//! so the world velocity is (ẋ, ż − gt). Both states are (α, α̇, ·, γ, x, z); only the third
//! component differs.

use super::aero::Aero;
use super::atmosphere::G0;
use super::formulation::{EventKind, Sample, State6};
use super::sin_cos::sin_cos;

/// Where the free-fall frame starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeFall {
    pub x0: f64,
    pub z0: f64,
}

/// The state's layout in the free-fall frame.
const ALPHA: usize = 0;
const ALPHA_RATE: usize = 1;
const GAMMA: usize = 3;
const X: usize = 4;
const Z: usize = 5;

impl FreeFall {
    /// World altitude Z(t) = Z₀ − ½gt² + z.
    #[inline]
    pub fn altitude(&self, t: f64, y: &State6) -> f64 {
        self.z0 - 0.5 * G0 * t * t + y[Z]
    }

    /// The initial state, with `third` the formulation's own component (q or V).
    pub fn initial_state(initial: [f64; 4], third: f64) -> State6 {
        let [alpha, alpha_rate, _, gamma] = initial;
        State6::from([alpha, alpha_rate, third, gamma, 0.0, 0.0])
    }

    /// α̇, ẋ, ż: the kinematic rows of the right-hand side.
    #[inline]
    pub fn kinematics(&self, y: &State6, speed: f64) -> (f64, f64, f64) {
        let (sg, cg) = sin_cos(y[GAMMA]);
        (y[ALPHA_RATE], speed * cg, speed * sg)
    }

    /// The state's meaning, given the frame speed V and the pitch acceleration.
    pub fn sample(&self, t: f64, y: &State6, speed: f64, alpha_acc: f64) -> Sample {
        let (sg, cg) = sin_cos(y[GAMMA]);
        Sample {
            frame_speed: speed,
            x: self.x0 + y[X],
            altitude: self.altitude(t, y),
            world_vx: speed * cg,
            world_vz: speed * sg - G0 * t,
            ..Self::attitude(t, y, alpha_acc)
        }
    }

    /// [`Self::sample`]'s attitude part alone (see `Formulation::attitude_after`).
    pub fn attitude(t: f64, y: &State6, alpha_acc: f64) -> Sample {
        Sample {
            t,
            alpha: y[ALPHA],
            alpha_rate: y[ALPHA_RATE],
            alpha_acc,
            gamma: y[GAMMA],
            ..Sample::default()
        }
    }

    /// The event function of each kind.
    pub fn event(&self, aero: &Aero, kind: Option<EventKind>, t: f64, y: &State6) -> f64 {
        match kind {
            Some(EventKind::MomentZero) => aero.moment_shape(y[ALPHA]),
            Some(EventKind::Ground) => self.altitude(t, y),
            Some(EventKind::TurningPoint) => y[ALPHA_RATE],
            None => 1.0,
        }
    }

    pub fn alpha(y: &State6) -> f64 {
        y[ALPHA]
    }

    pub fn alpha_rate(y: &State6) -> f64 {
        y[ALPHA_RATE]
    }

    pub fn gamma(y: &State6) -> f64 {
        y[GAMMA]
    }
}
