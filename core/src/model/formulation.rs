//! The seam between the physics and the solver: each formulation (docs/model.md, "Equations of motion") is an ODE
//! system on its own six-component state that can say where it starts and what a state
//! means physically. Adding one (e.g. `planar`, §4.3) is a new file and an enum arm in `sim`.

use super::atmosphere::G0;
use super::body::Body;
use crate::solver::{Direction, EventAction, EventSpec, OdeSystem, State};

pub type State6 = State<6>;

/// Index of each event in `Formulation::events()`.
pub const EVENT_MOMENT_ZERO: usize = 0;
pub const EVENT_GROUND: usize = 1;
pub const EVENT_TURNING_POINT: usize = 2;

/// The events every formulation watches: zeros of C_M (where the reduced form's q̇ jumps and
/// the wake drag has a kink), ground contact while falling, and zeros of α̇.
pub fn standard_events(stop_at_ground: bool) -> [EventSpec; 3] {
    [
        EventSpec {
            action: EventAction::Switch,
            direction: Direction::Both,
        },
        EventSpec {
            action: if stop_at_ground {
                EventAction::Stop
            } else {
                EventAction::Record
            },
            direction: Direction::Falling,
        },
        EventSpec {
            action: EventAction::Record,
            direction: Direction::Both,
        },
    ]
}

/// What one state means, in SI units and radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    pub t: f64,
    pub alpha: f64,
    pub alpha_rate: f64,
    pub alpha_acc: f64,
    /// The model's speed V, relative to the free-fall frame.
    pub speed: f64,
    pub gamma: f64,
    pub x: f64,
    pub altitude: f64,
    /// World velocity (ẋ, ż − g t).
    pub world_vx: f64,
    pub world_vz: f64,
}

impl Sample {
    pub fn world_speed(&self) -> f64 {
        self.world_vx.hypot(self.world_vz)
    }

    pub fn world_flight_path(&self) -> f64 {
        self.world_vz.atan2(self.world_vx)
    }
}

pub trait Formulation: OdeSystem<6> {
    fn initial_state(&self) -> State6;
    fn sample(&self, t: f64, y: &State6) -> Sample;
    fn body(&self) -> &Body;
}

/// Fills in the parts of a sample that every formulation computes alike from
/// (α, α̇, V, γ, x, z) in the free-fall frame.
pub fn frame_sample(body: &Body, t: f64, y: &State6, speed: f64, alpha_acc: f64) -> Sample {
    let (sg, cg) = y[3].sin_cos();
    Sample {
        t,
        alpha: y[0],
        alpha_rate: y[1],
        alpha_acc,
        speed,
        gamma: y[3],
        x: body.x0 + y[4],
        altitude: body.altitude(t, y[5]),
        world_vx: speed * cg,
        world_vz: speed * sg - G0 * t,
    }
}

/// The event functions shared by the formulations whose state starts with (α, α̇) and ends
/// with the frame offsets (x, z).
pub fn frame_event(body: &Body, index: usize, t: f64, y: &State6) -> f64 {
    match index {
        EVENT_MOMENT_ZERO => body.aero.moment_shape(y[0]),
        EVENT_GROUND => body.altitude(t, y[5]),
        _ => y[1],
    }
}
