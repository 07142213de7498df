//! The physics of docs/model.md, "Inputs" to "Equations of motion": inputs, coefficients, atmosphere and the formulations.
//!
//! The equations of motion take their sines and cosines from `libm::sincos` (a port of musl's,
//! a third fewer instructions than the platform's `sin_cos` and the same bits everywhere), and
//! the right-hand side takes them near the last accepted step's α and γ by angle addition
//! ([`near_angle`]): these were a third of a dispersion run's time.

pub mod aero;
pub mod atmosphere;
pub mod body;
pub mod direct;
pub mod formulation;
pub mod free_fall;
pub mod inputs;
pub mod near_angle;
pub mod planar;
pub mod reduced;
pub mod table;
mod ussa76_lower;
mod ussa76_upper;
pub mod valid;
pub mod wind;

pub use inputs::{Inputs, ModelKind, Root, SolverKind};
pub use valid::Valid;
pub use wind::Wind;
