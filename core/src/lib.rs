//! `tumble-core`: how a rocket, a spent stage or a large piece of debris falls once its
//! engines stop: trajectory, fall mode (oscillation or tumbling) and impact. The physics is
//! described in `docs/model.md`.
//!
//! No terminal, command-line or plotting crate is a dependency: the `tumble` binary's front
//! ends, and any other program, call [`run`] (or [`sim::run`] with inputs already validated).
//!
//! Layers, each using only those above it in this list: [`solver`] (integrators and events),
//! [`model`] (inputs and equations), [`sim`] (one run and its analysis), [`preset`] (TOML,
//! keys and validation), [`sweep`] (many runs), [`report`] (what people and scripts read).

pub mod dispersion;
pub mod model;
pub mod preset;
pub mod report;
pub mod sim;
pub mod solver;
pub mod sweep;

pub use model::Inputs;
use std::sync::atomic::AtomicBool;

/// Why a run gave no result: its inputs broke a rule, or the solve failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Input(#[from] preset::InputError),
    #[error("the run failed: {0}")]
    Solve(#[from] solver::SolveError),
}

/// Validates `inputs` and runs them; `cancel` is checked at every step.
pub fn run(inputs: &Inputs, cancel: &AtomicBool) -> Result<sim::Run, RunError> {
    run_with_step_budget(inputs, cancel, sim::STEP_BUDGET)
}

/// [`run`] with another step budget (accepted plus rejected steps).
pub fn run_with_step_budget(
    inputs: &Inputs,
    cancel: &AtomicBool,
    budget: u64,
) -> Result<sim::Run, RunError> {
    run_with(inputs, cancel, budget, sim::Keep::All)
}

/// [`run`] keeping only the points `keep` asks for; the summary still sees every point.
pub fn run_keeping(
    inputs: &Inputs,
    cancel: &AtomicBool,
    keep: sim::Keep,
) -> Result<sim::Run, RunError> {
    run_with(inputs, cancel, sim::STEP_BUDGET, keep)
}

/// [`run`] with both a step budget and the points to keep.
pub fn run_with(
    inputs: &Inputs,
    cancel: &AtomicBool,
    budget: u64,
    keep: sim::Keep,
) -> Result<sim::Run, RunError> {
    let valid = preset::validate(inputs)?;
    Ok(sim::run_with(valid, cancel, budget, keep)?)
}
