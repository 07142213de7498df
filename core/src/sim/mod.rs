//! One run: validated inputs → time series + summary. Every front end reaches it through
//! [`crate::run`], which validates first.

pub mod analytic;
pub mod mode;
mod record;
pub mod summary;

use crate::model::body::Body;
use crate::model::direct::Direct;
use crate::model::formulation::{Formulation, Sample};
use crate::model::planar::Planar;
use crate::model::reduced::Reduced;
use crate::model::{Inputs, ModelKind, SolverKind, Valid, Wind};
use crate::solver::{Dopri5, Options, Rosenbrock23, SolveError, integrate};
use analytic::Analytic;
pub use record::PointKind;
use record::Recorder;
use std::sync::atomic::AtomicBool;
use summary::Summary;

/// Accepted plus rejected steps after which a run gives up: far above what any valid preset
/// needs at the tightest tolerance (a 200-s Ariane run takes a few hundred).
pub const STEP_BUDGET: u64 = 2_000_000;

/// The result of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The output grid plus every event, in time order.
    pub samples: Vec<Sample>,
    pub kinds: Vec<PointKind>,
    pub summary: Summary,
}

impl Run {
    pub fn impact(&self) -> Option<&Sample> {
        impact_index(&self.kinds).map(|i| &self.samples[i])
    }
}

fn impact_index(kinds: &[PointKind]) -> Option<usize> {
    kinds.iter().position(|&k| k == PointKind::Impact)
}

/// Runs `inputs`; `cancel` is checked at every step.
pub fn run(inputs: Valid, cancel: &AtomicBool) -> Result<Run, SolveError> {
    run_with_step_budget(inputs, cancel, STEP_BUDGET)
}

/// [`run`] with another step budget (accepted plus rejected steps).
pub fn run_with_step_budget(
    inputs: Valid,
    cancel: &AtomicBool,
    budget: u64,
) -> Result<Run, SolveError> {
    let inputs = inputs.inputs();
    let body = Body::new(inputs);
    let initial = initial_of(inputs);
    let stop = inputs.run.stop_at_ground;
    match inputs.run.model {
        ModelKind::Reduced => solve(
            Reduced::new(body, inputs.run.root, stop, initial),
            inputs,
            cancel,
            budget,
        ),
        ModelKind::Direct => solve(Direct::new(body, stop, initial), inputs, cancel, budget),
        ModelKind::Planar => {
            let wind = Wind::new(&inputs.wind);
            solve(
                Planar::new(body, wind, stop, initial),
                inputs,
                cancel,
                budget,
            )
        }
    }
}

/// `planar` with another g: a test hook for docs/model.md, "planar" (g → 0 against
/// `direct`), not an input.
#[doc(hidden)]
pub fn run_planar_with_gravity(
    inputs: Valid,
    gravity: f64,
    cancel: &AtomicBool,
) -> Result<Run, SolveError> {
    let inputs = inputs.inputs();
    let sys = Planar::with_gravity(
        Body::new(inputs),
        Wind::new(&inputs.wind),
        inputs.run.stop_at_ground,
        initial_of(inputs),
        gravity,
    );
    solve(sys, inputs, cancel, STEP_BUDGET)
}

/// (α₀, α̇₀, V₀, γ₀) in radians and m/s.
fn initial_of(inputs: &Inputs) -> [f64; 4] {
    let i = &inputs.initial;
    [
        i.alpha_deg.to_radians(),
        i.alpha_rate_deg_s.to_radians(),
        i.speed_m_s,
        i.flight_path_deg.to_radians(),
    ]
}

fn solve<F: Formulation>(
    mut sys: F,
    inputs: &Inputs,
    cancel: &AtomicBool,
    budget: u64,
) -> Result<Run, SolveError> {
    let r = &inputs.run;
    // No step is longer than two output steps: two zeros of α̇ or C_M inside one step would
    // cancel out unseen, and a loose tolerance would then misread the fall mode (at rtol 1e-2
    // the 85° case took 7-s steps and came out OM). At rtol 1e-8 the cap never binds.
    let opts = Options {
        max_steps: budget,
        max_step: 2.0 * r.output_step_s,
        ..Options::adaptive(r.rtol, r.atol)
    };
    let kinds = (0..sys.events().len()).map(|i| sys.event_kind(i)).collect();
    let mut recorder = Recorder::new(r.output_step_s, r.duration_s, kinds);
    let y0 = sys.initial_state();
    let initial = sys.sample(0.0, &y0);
    // A body that starts on the ground moving down has landed at t = 0.
    let lands_at_start = initial.altitude <= 0.0 && initial.world_vz <= 0.0;
    let duration = if lands_at_start && r.stop_at_ground {
        0.0
    } else {
        r.duration_s
    };
    let outcome = match r.solver {
        SolverKind::Dopri5 => integrate(
            &mut sys,
            &mut Dopri5::new(),
            (0.0, y0),
            duration,
            &opts,
            cancel,
            &mut recorder,
        ),
        SolverKind::Rosenbrock23 => integrate(
            &mut sys,
            &mut Rosenbrock23::new(),
            (0.0, y0),
            duration,
            &opts,
            cancel,
            &mut recorder,
        ),
    }?;
    let points = recorder.finish(outcome.t, outcome.y);
    let mut samples: Vec<Sample> = points.iter().map(|(t, y, _)| sys.sample(*t, y)).collect();
    sys.finish_samples(&mut samples);
    let mut kinds: Vec<PointKind> = points.iter().map(|p| p.2).collect();
    if lands_at_start {
        kinds[0] = PointKind::Impact;
    }
    let turning: Vec<usize> = (0..kinds.len())
        .filter(|&i| kinds[i] == PointKind::TurningPoint)
        .collect();
    let fall_mode = mode::analyse(&samples, &turning);
    let body = sys.body();
    let analytic = Analytic::new(body, body.initial_density());
    let impact = impact_index(&kinds).map(|i| &samples[i]);
    let summary = Summary::new(
        (r.model, r.root, r.solver),
        fall_mode,
        analytic,
        &samples,
        impact,
        outcome.stats,
    );
    Ok(Run {
        samples,
        kinds,
        summary,
    })
}
