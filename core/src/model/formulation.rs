//! The seam between the physics and the solver: each formulation (docs/model.md, "Equations
//! of motion") is an ODE system on its own six-component state that says where it starts,
//! which events it watches (by kind) and what a state means physically. Nothing above a
//! formulation reads its state by index. Adding one is a new file, an arm of
//! [`super::ModelKind`] and a line in `sim::run_with`.

use super::body::Body;
use crate::solver::{Direction, EventAction, EventSpec, OdeSystem, State};

pub type State6 = State<6>;

/// What an event means, whatever its place in a formulation's list.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// A zero of C_M(α): the reduced form's q̇ jumps there and the wake drag has a kink.
    MomentZero,
    /// Ground contact while falling.
    Ground,
    /// A zero of α̇.
    TurningPoint,
}

/// A formulation's events: the solver's specs and, beside them, what each one means.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Events<const K: usize> {
    pub specs: [EventSpec; K],
    pub kinds: [EventKind; K],
}

impl<const K: usize> Events<K> {
    pub fn kind(&self, index: usize) -> Option<EventKind> {
        self.kinds.get(index).copied()
    }
}

/// The events every formulation watches: zeros of C_M, ground contact while falling, and
/// zeros of α̇.
pub fn standard_events(stop_at_ground: bool) -> Events<3> {
    let switch = EventSpec {
        action: EventAction::Switch,
        direction: Direction::Both,
    };
    let ground = EventSpec {
        action: if stop_at_ground {
            EventAction::Stop
        } else {
            EventAction::Record
        },
        direction: Direction::Falling,
    };
    let record = EventSpec {
        action: EventAction::Record,
        direction: Direction::Both,
    };
    Events {
        specs: [switch, ground, record],
        kinds: [
            EventKind::MomentZero,
            EventKind::Ground,
            EventKind::TurningPoint,
        ],
    }
}

/// What one state means, in SI units and radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    pub t: f64,
    /// Angle of attack: attitude minus flight-path angle, in the model's frame.
    pub alpha: f64,
    pub alpha_rate: f64,
    /// The aerodynamic pitch acceleration (q C_M, plus damping where the model has it).
    pub alpha_acc: f64,
    /// The model's speed V in its own frame: relative to the free-fall frame in `reduced`
    /// and `direct`, relative to the air in `planar`. Not the ground speed.
    pub frame_speed: f64,
    /// The flight-path angle of that same velocity.
    pub gamma: f64,
    pub x: f64,
    pub altitude: f64,
    /// World (ground-fixed) velocity.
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

    /// The attitude θ = α + γ of the body axis above the horizontal.
    pub fn pitch(&self) -> f64 {
        self.alpha + self.gamma
    }
}

pub trait Formulation: OdeSystem<6> {
    fn initial_state(&self) -> State6;
    fn sample(&self, t: f64, y: &State6) -> Sample;
    fn body(&self) -> &Body;
    /// What `events()[index]` means.
    fn event_kind(&self, index: usize) -> Option<EventKind>;
    /// The sample at (t, y) that follows `previous` in time: a model whose γ comes from
    /// atan2 takes the branch nearest the previous γ here, so that γ and α are continuous.
    /// Like `sample` it must depend on its arguments only, never on state the system
    /// switches during a run: the recorder samples from a copy made at the start.
    fn sample_after(&self, t: f64, y: &State6, _previous: Option<&Sample>) -> Sample {
        self.sample(t, y)
    }
    /// What the run's digest reads of `sample_after` (t, α, α̇, α̈, γ, the same bits), with the
    /// rest left at zero where that is cheaper: for the grid points a run does not keep.
    fn attitude_after(&self, t: f64, y: &State6, previous: Option<&Sample>) -> Sample {
        self.sample_after(t, y, previous)
    }
}
