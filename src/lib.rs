//! `tumble`: how a rocket, a spent stage or a large piece of debris falls once its engines
//! stop: trajectory, fall mode (oscillation or tumbling) and impact. The physics is MODEL.md.
//!
//! This library has no terminal dependency; the binary's `cli` and `tui` are thin front ends
//! over [`sim::run`].

pub mod model;
pub mod preset;
pub mod sim;
pub mod solver;
