//! How much work a sweep or map asks for, estimated before it starts, so that one typo in a
//! range cannot start tens of hours of runs.
//!
//! A formula from the inputs alone ([`expected_steps`]) knows the output grid and the initial
//! spin but not the motion: light-debris-65km takes five times what it foresees (633 steps
//! foreseen, 3065 taken), ariane5-frm-planar, which lands after 40 s of its 200, an eighth
//! (411, 54). So a few runs of each formulation are probed,
//! each stopped after [`PROBE_STEPS`], and their steps against the formula's scale the
//! formula for every run of that formulation.

use crate::RunError;
use crate::model::{Inputs, ModelKind};
use crate::sim::{Keep, STEP_BUDGET};
use crate::solver::SolveError;
use rayon::prelude::*;
use std::sync::atomic::AtomicBool;

/// Solver steps one run is expected to take by its inputs alone: enough to cover its output
/// grid (no step spans more than two output steps) and to resolve its initial pitch rate
/// (about [`STEPS_PER_TURN`] per turn), plus a few hundred for the motion itself; at most the
/// step budget, where a run gives up.
pub fn expected_steps(inputs: &Inputs) -> f64 {
    let r = &inputs.run;
    let grid = r.duration_s / (2.0 * r.output_step_s);
    let turns = r.duration_s * inputs.initial.alpha_rate_deg_s.abs() / 360.0;
    (BASE_STEPS + grid + STEPS_PER_TURN * turns).min(STEP_BUDGET as f64)
}

/// Steps a run takes for its motion alone (a 200-s Ariane run takes about 200).
pub const BASE_STEPS: f64 = 300.0;
/// Steps per turn of the body at its initial pitch rate.
pub const STEPS_PER_TURN: f64 = 20.0;
/// Steps one core takes per second, measured on a release build (a run at its step budget
/// of 2e6 steps took 3.2 s of CPU).
pub const STEPS_PER_CORE_SECOND: f64 = 6e5;
/// Most work a sweep or map starts without being told to: about ten minutes on one core.
pub const MAX_STEPS: f64 = 6e5 * 600.0;
/// Steps after which a probe stops and its rate so far is carried to the run's end: about
/// 30 ms of one core, well past the few thousand any preset takes whole.
pub const PROBE_STEPS: u64 = 20_000;
/// Runs probed per formulation, spread evenly over its runs.
pub const PROBES_PER_MODEL: usize = 4;

/// Whether `runs` runs could be above [`MAX_STEPS`] at all: each stops at its step budget, so
/// fewer than 180 never are, and need no estimate.
pub fn may_be_large(runs: usize) -> bool {
    runs as f64 * STEP_BUDGET as f64 > MAX_STEPS
}

/// The steps `inputs` takes, from a run stopped after [`PROBE_STEPS`]: exact if it ends
/// before, else its steps so far carried at the same rate to `run.duration_s`. `None` when
/// it fails early for another reason (its inputs, the solver), which says nothing of its cost.
pub fn probed_steps(inputs: &Inputs) -> Option<f64> {
    let never = AtomicBool::new(false);
    let budget = STEP_BUDGET as f64;
    // Only the step count is read: the probe keeps none of its grid.
    match crate::run_with(inputs, &never, PROBE_STEPS, Keep::Events) {
        Ok(run) => {
            let s = &run.summary.stats;
            Some((s.steps_accepted + s.steps_rejected) as f64)
        }
        Err(RunError::Solve(SolveError::StepBudget { t, steps })) if t > 0.0 => {
            Some((steps as f64 / t * inputs.run.duration_s).min(budget))
        }
        Err(RunError::Solve(SolveError::StepBudget { .. })) => Some(budget),
        Err(_) => None,
    }
}

/// The expected work of some runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Work {
    pub runs: usize,
    pub steps: f64,
}

impl Work {
    /// The formula's steps of every run, scaled per formulation by its probes' steps against
    /// the formula's (see the module comment); each run at most its step budget.
    pub fn of(jobs: &[Inputs]) -> Self {
        let formula: Vec<f64> = jobs.iter().map(expected_steps).collect();
        let mut models: Vec<ModelKind> = Vec::new();
        for job in jobs {
            if !models.contains(&job.run.model) {
                models.push(job.run.model);
            }
        }
        let mut steps = 0.0;
        for model in models {
            let runs: Vec<usize> = (0..jobs.len())
                .filter(|&i| jobs[i].run.model == model)
                .collect();
            let scale = scale(&runs, jobs, &formula);
            steps += runs
                .iter()
                .map(|&i| (formula[i] * scale).min(STEP_BUDGET as f64))
                .sum::<f64>();
        }
        Work {
            runs: jobs.len(),
            steps,
        }
    }

    /// Expected wall-clock seconds on `cores` cores.
    pub fn seconds(&self, cores: usize) -> f64 {
        self.steps / STEPS_PER_CORE_SECOND / cores.max(1) as f64
    }

    pub fn is_large(&self) -> bool {
        self.steps > MAX_STEPS
    }
}

/// Probed steps over the formula's, for [`PROBES_PER_MODEL`] of `runs` spread evenly (the
/// first and the last among them); a probe that fails early counts as the formula.
fn scale(runs: &[usize], jobs: &[Inputs], formula: &[f64]) -> f64 {
    let n = runs.len();
    let k = n.min(PROBES_PER_MODEL);
    let picked: Vec<usize> = match k {
        0 => return 1.0,
        1 => vec![runs[0]],
        _ => (0..k).map(|p| runs[p * (n - 1) / (k - 1)]).collect(),
    };
    let (probed, foreseen) = picked
        .par_iter()
        .map(|&i| (probed_steps(&jobs[i]).unwrap_or(formula[i]), formula[i]))
        .reduce(|| (0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
    if foreseen > 0.0 {
        probed / foreseen
    } else {
        1.0
    }
}

/// Seconds as a person reads them: "40 s", "12 min", "3.5 h".
pub fn duration_words(seconds: f64) -> String {
    if seconds < 120.0 {
        format!("{:.0} s", seconds.ceil())
    } else if seconds < 7200.0 {
        format!("{:.0} min", seconds / 60.0)
    } else {
        format!("{:.1} h", seconds / 3600.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_that_spins_costs_its_whole_budget_and_a_plain_one_little() {
        let mut inputs = Inputs::default();
        assert!(
            expected_steps(&inputs) < 2000.0,
            "{}",
            expected_steps(&inputs)
        );
        inputs.initial.alpha_rate_deg_s = 1e6;
        assert_eq!(expected_steps(&inputs), STEP_BUDGET as f64);
        let spinning = vec![inputs; 100_000];
        let work = Work::of(&spinning);
        assert!(work.is_large() && work.seconds(2) > 3600.0 * 10.0);
        let plain = vec![Inputs::default(); 1000];
        assert!(!Work::of(&plain).is_large());
    }

    #[test]
    fn durations_read_as_words() {
        assert_eq!(duration_words(39.2), "40 s");
        assert_eq!(duration_words(720.0), "12 min");
        assert_eq!(duration_words(3.0 * 3600.0), "3.0 h");
    }
}
