//! One run: validated inputs → time series + summary. Every front end reaches it through
//! [`crate::run`], which validates first.

pub mod analytic;
pub mod digest;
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
use record::Recorder;
pub use record::{Keep, PointKind};
use std::sync::atomic::AtomicBool;
use summary::Summary;

/// Accepted plus rejected steps after which a run gives up: far above what any valid preset
/// needs at the tightest tolerance (a 200-s Ariane run takes a few hundred).
pub const STEP_BUDGET: u64 = 2_000_000;

/// The result of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The output grid (or the part of it that [`Keep`] asked for) plus every event, in
    /// time order.
    pub samples: Vec<Sample>,
    pub kinds: Vec<PointKind>,
    pub summary: Summary,
    /// Whether α swept 180° or more between consecutive turning points, or between the
    /// start and the first or the last and the impact; `None` if the run never landed.
    pub tumbled_before_impact: Option<bool>,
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
    run_with(inputs, cancel, STEP_BUDGET, Keep::All)
}

/// [`run`] with another step budget, keeping the points `keep` asks for.
pub fn run_with(
    inputs: Valid,
    cancel: &AtomicBool,
    budget: u64,
    keep: Keep,
) -> Result<Run, SolveError> {
    let inputs = inputs.inputs();
    let body = Body::new(inputs);
    let initial = initial_of(inputs);
    let stop = inputs.run.stop_at_ground;
    let limits = (budget, keep);
    match inputs.run.model {
        ModelKind::Reduced => solve(
            Reduced::new(body, inputs.run.root, stop, initial),
            inputs,
            cancel,
            limits,
        ),
        ModelKind::Direct => solve(Direct::new(body, stop, initial), inputs, cancel, limits),
        ModelKind::Planar => {
            let wind = Wind::new(&inputs.wind);
            solve(
                Planar::new(body, wind, stop, initial),
                inputs,
                cancel,
                limits,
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
    solve(sys, inputs, cancel, (STEP_BUDGET, Keep::All))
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

fn solve<F: Formulation + Clone>(
    mut sys: F,
    inputs: &Inputs,
    cancel: &AtomicBool,
    (budget, keep): (u64, Keep),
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
    let y0 = sys.initial_state();
    let initial = sys.sample(0.0, &y0);
    // A body that starts on the ground moving down has landed at t = 0.
    let lands_at_start = initial.altitude <= 0.0 && initial.world_vz <= 0.0;
    let duration = if lands_at_start && r.stop_at_ground {
        0.0
    } else {
        r.duration_s
    };
    let mut recorder = Recorder::new(
        sys.clone(),
        r.output_step_s,
        r.duration_s,
        keep,
        lands_at_start,
    );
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
    recorder.finish(outcome.t, outcome.y);
    let digest = &recorder.digest;
    let fall_mode = mode::analyse(digest);
    let body = sys.body();
    let analytic = Analytic::new(body, body.initial_density());
    let summary = Summary::new(
        (r.model, r.root, r.solver),
        fall_mode,
        analytic,
        digest,
        outcome.stats,
    );
    Ok(Run {
        tumbled_before_impact: digest.tumbled_before_impact(),
        samples: recorder.samples,
        kinds: recorder.point_kinds,
        summary,
    })
}
