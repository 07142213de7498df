//! The physics of docs/model.md, "Inputs" to "Equations of motion": inputs, coefficients, atmosphere and the formulations.
//!
//! The equations of motion take their sines and cosines from [`sin_cos`] (a table and short
//! series: the same bits everywhere, a third of `libm::sincos`'s instructions): they were a
//! third of a dispersion run's time.

pub mod aero;
pub mod atmosphere;
pub mod body;
pub mod direct;
pub mod formulation;
pub mod free_fall;
pub mod inputs;
pub mod planar;
pub mod reduced;
pub mod sin_cos;
pub mod table;
mod ussa76_lower;
mod ussa76_upper;
pub mod valid;
pub mod wind;

pub use inputs::{Inputs, ModelKind, Root, SolverKind};
pub use valid::Valid;
pub use wind::Wind;
